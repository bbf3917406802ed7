#include "vtkFXTranslucentPass.h"

#include "vtkOpenGLRenderWindow.h" // the context to release in
#include "vtkProp.h"               // HasTranslucentPolygonalGeometry
#include "vtkRenderState.h"        // props and renderer
#include "vtkRenderer.h"           // the window

//------------------------------------------------------------------------------
vtkFXTranslucentPass::~vtkFXTranslucentPass()
{
  this->SetTranslucentPass(nullptr);
}

//------------------------------------------------------------------------------
void vtkFXTranslucentPass::SetTranslucentPass(vtkRenderPass* pass)
{
  vtkSetObjectBodyMacro(TranslucentPass, vtkRenderPass, pass);
}

//------------------------------------------------------------------------------
bool vtkFXTranslucentPass::ShouldRender(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->TranslucentPass)
  {
    vtkWarningMacro(<< "no TranslucentPass delegate: nothing is rendered");
    return false;
  }
  bool translucent = false;
  for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
  {
    translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
  }
  if (translucent)
  {
    this->ContextWindow = s->GetRenderer()->GetRenderWindow();
  }
  return translucent;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->TranslucentPass)
  {
    this->TranslucentPass->ReleaseGraphicsResources(w);
  }
  this->ReleaseOwnResources(w);
  this->ContextWindow = nullptr;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentPass::ReleaseOwnResources(vtkWindow*) {}

//------------------------------------------------------------------------------
void vtkFXTranslucentPass::ReleaseWhileTheWindowLives()
{
  // A pass replaced in a renderer that still draws used to leave its GL
  // objects behind (8 MiB of node pool at 512x512 each time; the soak test
  // found it).
  if (auto* window = vtkOpenGLRenderWindow::SafeDownCast(this->ContextWindow.GetPointer()))
  {
    window->PushContext();
    this->ReleaseOwnResources(window);
    window->PopContext();
  }
  this->ContextWindow = nullptr;
}

//------------------------------------------------------------------------------
void vtkFXTranslucentPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TranslucentPass: " << (this->TranslucentPass ? "set" : "(none)") << "\n";
}
