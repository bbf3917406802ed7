#include "vtkFXWeightedBlendPass.h"

#include "vtkCamera.h"                 // clipping range for the depth weights
#include "vtkFXRenderTarget.h"         // the area drawn
#include "vtkFXTranslucentTargets.h"   // float targets and the composite
#include "vtkFXWeightedBlendBoundCS.h" // GLSL: the frame's error bound
#include "vtkFXWeightedBlendFinalFS.h" // GLSL: the final composite
#include "vtkFXWeightedBlendWeights.h" // GLSL: the paper's weight functions
#include "vtkObjectFactory.h"          // for vtkStandardNewMacro
#include "vtkOpenGLRenderWindow.h"     // state
#include "vtkOpenGLShaderCache.h"      // to give VTK's program binding back
#include "vtkOpenGLState.h"            // blend and depth state
#include "vtkRenderState.h"            // the renderer
#include "vtkRenderer.h"               // camera, window
#include "vtkShaderProgram.h"          // Substitute, uniforms
#include "vtkTextureObject.h"          // the targets' handles
#include "vtkfxOpenGL.h"               // GL enums

#include <cmath>   // HUGE_VAL
#include <cstring> // memcpy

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
void vtkFXWeightedBlendPass::SetMeasureErrorBound(bool measure)
{
  if (measure != this->MeasureErrorBound)
  {
    this->MeasureErrorBound = measure;
    this->CodeTime.Modified(); // the fragments write the range or not
    this->Modified();
  }
}

vtkMTimeType vtkFXWeightedBlendPass::GetShaderStageMTime()
{
  return this->CodeTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkFXWeightedBlendPass::Render(const vtkRenderState* s)
{
  this->LastErrorBound = -1.0;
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
  // alpha the revealage prod(1 - a); measuring, the layers' colour range
  this->Targets->Prepare(window, width, height,
    this->MeasureErrorBound ? vtkFXTranslucentTargets::AccumulationWithRange
                            : vtkFXTranslucentTargets::Accumulation);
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
  // 2. measuring: the frame's bound from the range
  if (this->MeasureErrorBound)
  {
    this->LastErrorBound = this->MeasureBound(window, width, height);
  }
  // 3. the weighted average over what is drawn, as premultiplied alpha
  this->Targets->Composite(window, vtkFXWeightedBlendFinalFS, x0, y0);
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
double vtkFXWeightedBlendPass::MeasureBound(vtkOpenGLRenderWindow* window, int width, int height)
{
  if (!this->BoundProgram)
  {
    std::string log;
    this->BoundProgram = vtkfx::MakeComputeProgram(vtkFXWeightedBlendBoundCS, log);
    if (!this->BoundProgram)
    {
      vtkErrorMacro(<< "weighted blending: the error bound's compute shader failed to compile "
                       "(it needs GL 4.3):\n"
                    << log);
      return HUGE_VAL;
    }
    glGenBuffers(1, &this->BoundBuffer);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->BoundBuffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
  }
  const GLuint zero = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->BoundBuffer);
  glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(zero), &zero);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
  window->GetShaderCache()->ReleaseCurrentShader(); // VTK must rebind its own next
  glUseProgram(this->BoundProgram);
  glUniform2i(glGetUniformLocation(this->BoundProgram, "vtkfxViewportSize"), width, height);
  glBindImageTexture(
    0, this->Targets->GetColor()->GetHandle(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(
    1, this->Targets->GetHighest()->GetHandle(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindImageTexture(
    2, this->Targets->GetLowest()->GetHandle(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_RGBA32F);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->BoundBuffer);
  glDispatchCompute((width + 7) / 8, (height + 7) / 8, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  GLuint bits = 0;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->BoundBuffer);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, sizeof(bits), &bits);
  float bound = 0.0f;
  std::memcpy(&bound, &bits, sizeof(bound));
  return std::isfinite(bound) ? bound : HUGE_VAL; // a NaN colour bounds nothing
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
    "    float a = gl_FragData[0].a;\n" +
      std::string(this->MeasureErrorBound
          ? "    // the colour range of the layers that show (by maximum)\n"
            "    gl_FragData[2] = a > 0.0 ? vec4(gl_FragData[0].rgb, 0.0) : vec4(-3.0e38);\n"
            "    gl_FragData[3] = a > 0.0 ? vec4(-gl_FragData[0].rgb, 0.0) : vec4(-3.0e38);\n"
          : "") +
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
  if (this->BoundProgram)
  {
    glDeleteProgram(this->BoundProgram);
    glDeleteBuffers(1, &this->BoundBuffer);
    this->BoundProgram = this->BoundBuffer = 0;
  }
}

//------------------------------------------------------------------------------
void vtkFXWeightedBlendPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WeightFunction: " << this->WeightFunction << "\n";
  os << indent << "MeasureErrorBound: " << (this->MeasureErrorBound ? "on" : "off") << "\n";
  os << indent << "LastErrorBound: " << this->LastErrorBound << "\n";
}
