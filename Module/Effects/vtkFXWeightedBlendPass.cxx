#include "vtkFXWeightedBlendPass.h"

#include "vtkCamera.h"                 // clipping range for the depth weights
#include "vtkFXRenderTarget.h"         // the area drawn
#include "vtkFXTranslucentTargets.h"   // float targets and the composite
#include "vtkFXWeightedBlendFinalFS.h" // GLSL: the final composite
#include "vtkFXWeightedBlendWeights.h" // GLSL: the paper's weight functions
#include "vtkObjectFactory.h"          // for vtkStandardNewMacro
#include "vtkOpenGLRenderWindow.h"     // state
#include "vtkOpenGLState.h"            // blend and depth state
#include "vtkRenderState.h"            // the renderer
#include "vtkRenderer.h"               // camera, window
#include "vtkShaderProgram.h"          // Substitute, uniforms
#include "vtkfxOpenGL.h"               // GL enums

vtkStandardNewMacro(vtkFXWeightedBlendPass);

//------------------------------------------------------------------------------
vtkFXWeightedBlendPass::vtkFXWeightedBlendPass()
  : Targets(new vtkFXTranslucentTargets)
{
}

//------------------------------------------------------------------------------
vtkFXWeightedBlendPass::~vtkFXWeightedBlendPass()
{
  this->ReleaseWhileTheWindowLives();
}

//------------------------------------------------------------------------------
void vtkFXWeightedBlendPass::SetWeightFunction(int function)
{
  if (function != 0 && (function < 7 || function > 10))
  {
    vtkErrorMacro(<< "WeightFunction " << function
                  << " is not one of McGuire and Bavoil's equations 7-10, nor 0 (w = 1)");
    return;
  }
  if (function != this->WeightFunction)
  {
    this->WeightFunction = function; // a uniform: no rebuild
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkFXWeightedBlendPass::Render(const vtkRenderState* s)
{
  if (!this->ShouldRender(s))
  {
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int width, height, x0, y0;
  vtkfx::GetTargetArea(s, width, height, x0, y0);
  vtkCamera* camera = renderer->GetActiveCamera();
  double range[2];
  camera->GetClippingRange(range);
  this->DepthRange[0] = static_cast<float>(range[0]);
  this->DepthRange[1] = static_cast<float>(range[1]);
  this->DepthRange[2] = camera->GetParallelProjection() ? 1.0f : 0.0f;

  // 1. accumulate: rgb sums (w a C into the colour, w a into the weights),
  // alpha the revealage prod(1 - a)
  this->Targets->Prepare(window, width, height, vtkFXTranslucentTargets::Accumulation);
  {
    // every state this pass changes is given back as it was
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    vtkOpenGLState::ScopedglDepthMask depthMask(state);
    vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    this->Targets->BeginAccumulation(window, x0, y0);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglEnable(GL_BLEND);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
    this->PreRender(s); // our shader hooks on every prop
    this->TranslucentPass->Render(s);
    this->PostRender(s);
    this->Targets->EndAccumulation(window);
  }
  // 2. the weighted average over what is drawn, as premultiplied alpha
  this->Targets->Composite(window, vtkFXWeightedBlendFinalFS, x0, y0);
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
bool vtkFXWeightedBlendPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fs, vtkAbstractMapper*, vtkProp*)
{
  vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Dec",
    std::string("uniform int vtkfxOITWeightFunction;\nuniform vec3 vtkfxOITDepthRange;\n") +
      vtkFXWeightedBlendWeights);
  // view-space depth from the window depth and the clipping range
  vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Impl",
    "  {\n"
    "    float a = gl_FragData[0].a;\n"
    "    float n = vtkfxOITDepthRange.x, f = vtkfxOITDepthRange.y, d = gl_FragCoord.z;\n"
    "    float z = (vtkfxOITDepthRange.z > 0.5) ? n + d * (f - n)\n"
    "      : 2.0 * n * f / ((f + n) - (2.0 * d - 1.0) * (f - n));\n"
    "    float w = vtkfxOITWeight(vtkfxOITWeightFunction, a, z, d);\n"
    "    gl_FragData[0] = vec4(gl_FragData[0].rgb * a * w, a);\n"
    "    gl_FragData[1].r = a * w;\n"
    "  }\n");
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXWeightedBlendPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (program->IsUniformUsed("vtkfxOITWeightFunction"))
  {
    program->SetUniformi("vtkfxOITWeightFunction", this->WeightFunction);
    program->SetUniform3f("vtkfxOITDepthRange", this->DepthRange);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXWeightedBlendPass::ReleaseOwnResources(vtkWindow* w)
{
  this->Targets->Release(w);
}

//------------------------------------------------------------------------------
void vtkFXWeightedBlendPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WeightFunction: " << this->WeightFunction << "\n";
}
