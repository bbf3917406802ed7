#include "vtkFXBlendingPass.h"

#include "vtkObjectFactory.h"      // for vtkStandardNewMacro
#include "vtkOpenGLRenderWindow.h" // state
#include "vtkOpenGLState.h"        // blend and depth state
#include "vtkRenderState.h"        // the renderer
#include "vtkRenderer.h"           // the window
#include "vtkfxOpenGL.h"           // GL enums

vtkStandardNewMacro(vtkFXBlendingPass);

//------------------------------------------------------------------------------
const char* vtkFXBlendingPass::GetModeAsString(int mode)
{
  switch (mode)
  {
    case Additive:
      return "additive";
    case Multiplicative:
      return "multiplicative";
    default:
      return "book";
  }
}

//------------------------------------------------------------------------------
void vtkFXBlendingPass::Render(const vtkRenderState* s)
{
  if (!this->ShouldRender(s))
  {
    return;
  }
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  // every state this pass changes is given back as it was
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST); // against the opaque depth; translucent actors do not write it
  // The framebuffer's alpha is coverage in every mode: a' = a + a_dst (1 - a).
  if (this->Mode == Multiplicative || this->Mode == Book)
  {
    state->vtkglBlendFuncSeparate(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->TranslucentPass->Render(s);
  }
  if (this->Mode == Additive || this->Mode == Book)
  {
    // in the book's two passes coverage was counted by the first
    state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, this->Mode == Book ? GL_ZERO : GL_ONE,
      this->Mode == Book ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
    this->TranslucentPass->Render(s);
  }
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkFXBlendingPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << GetModeAsString(this->Mode) << "\n";
}
