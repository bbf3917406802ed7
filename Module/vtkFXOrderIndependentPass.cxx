#include "vtkFXOrderIndependentPass.h"

#include "vtkCamera.h"                    // clipping range for the depth weights
#include "vtkDualDepthPeelingPass.h"      // the Peeling method
#include "vtkFXWeightedBlendFinalFS.h"    // GLSL: the final composite
#include "vtkFXWeightedBlendWeights.h"    // GLSL: the paper's weight functions
#include "vtkObjectFactory.h"             // for vtkStandardNewMacro
#include "vtkOpenGLFramebufferObject.h"   // the accumulation targets
#include "vtkOpenGLQuadHelper.h"          // the final full-screen quad
#include "vtkOpenGLRenderWindow.h"        // state
#include "vtkOpenGLShaderCache.h"         // the final quad's program
#include "vtkOpenGLState.h"               // blend and depth state
#include "vtkProp.h"                      // HasTranslucentPolygonalGeometry
#include "vtkRenderState.h"               // props and renderer
#include "vtkRenderer.h"                  // viewport, camera
#include "vtkShaderProgram.h"             // Substitute, uniforms
#include "vtkTextureObject.h"             // the accumulation targets
#include "vtk_glew.h"                     // GL enums

vtkStandardNewMacro(vtkFXOrderIndependentPass);

//------------------------------------------------------------------------------
vtkFXOrderIndependentPass::vtkFXOrderIndependentPass()
{
  this->CodeTime.Modified();
}

//------------------------------------------------------------------------------
vtkFXOrderIndependentPass::~vtkFXOrderIndependentPass()
{
  this->SetTranslucentPass(nullptr);
  if (this->PeelingPass)
  {
    this->PeelingPass->Delete();
  }
  for (vtkTextureObject* texture :
    { this->AccumulationTexture, this->WeightTexture, this->DepthTexture })
  {
    if (texture)
    {
      texture->Delete();
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->Delete();
  }
  delete this->FinalQuad;
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetTranslucentPass(vtkRenderPass* pass)
{
  vtkSetObjectBodyMacro(TranslucentPass, vtkRenderPass, pass);
  if (this->PeelingPass)
  {
    this->PeelingPass->SetTranslucentPass(pass);
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetMethod(int method)
{
  method = std::max(static_cast<int>(Additive), std::min(method, static_cast<int>(Peeling)));
  if (method != this->Method)
  {
    this->Method = method;
    this->CodeTime.Modified();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXOrderIndependentPass::GetMethodAsString(int method)
{
  switch (method)
  {
    case Additive:
      return "additive";
    case Multiplicative:
      return "multiplicative";
    case Book:
      return "book";
    case Weighted:
      return "weighted";
    default:
      return "peeling";
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::SetWeightFunction(int function)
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
vtkMTimeType vtkFXOrderIndependentPass::GetShaderStageMTime()
{
  return this->CodeTime.GetMTime();
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->TranslucentPass)
  {
    vtkWarningMacro(<< "no TranslucentPass delegate: nothing is rendered");
    return;
  }
  bool translucent = false;
  for (int i = 0; i < s->GetPropArrayCount() && !translucent; ++i)
  {
    translucent = s->GetPropArray()[i]->HasTranslucentPolygonalGeometry() != 0;
  }
  if (!translucent)
  {
    return; // no extra work without translucent geometry
  }
  switch (this->Method)
  {
    case Peeling:
      this->RenderPeeling(s);
      break;
    case Weighted:
      this->RenderWeighted(s);
      break;
    default:
      this->RenderBlended(s);
      break;
  }
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderBlended(const vtkRenderState* s)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST); // against the opaque depth; translucent actors do not write it
  // The framebuffer's alpha is coverage in every method: a' = a + a_dst (1 - a).
  if (this->Method == Multiplicative || this->Method == Book)
  {
    state->vtkglBlendFuncSeparate(GL_ZERO, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->TranslucentPass->Render(s);
  }
  if (this->Method == Additive || this->Method == Book)
  {
    // in the book's two passes coverage was counted by the first
    state->vtkglBlendFuncSeparate(
      GL_SRC_ALPHA, GL_ONE, this->Method == Book ? GL_ZERO : GL_ONE,
      this->Method == Book ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA);
    this->TranslucentPass->Render(s);
  }
  state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderPeeling(const vtkRenderState* s)
{
  if (!this->PeelingPass)
  {
    this->PeelingPass = vtkDualDepthPeelingPass::New();
    this->PeelingPass->SetTranslucentPass(this->TranslucentPass);
  }
  this->PeelingPass->SetMaximumNumberOfPeels(this->NumberOfPeels);
  this->PeelingPass->SetOcclusionRatio(0.0);
  this->PeelingPass->Render(s);
  this->NumberOfRenderedProps = this->PeelingPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::RenderWeighted(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int width, height, x0, y0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->GetClippingRange(this->ClippingRange);
  this->ParallelProjection = camera->GetParallelProjection() != 0;

  // Lazily made targets: 32-bit float accumulation (weights up to 3e3 times
  // many layers overflow half floats), a weight sum, and a depth copy.
  if (!this->Framebuffer)
  {
    auto makeTexture = [&](int internalFormat, int format, int components) {
      vtkTextureObject* texture = vtkTextureObject::New();
      texture->SetContext(window);
      texture->SetInternalFormat(internalFormat);
      texture->SetFormat(format);
      texture->SetDataType(GL_FLOAT);
      texture->Allocate2D(width, height, components, VTK_FLOAT);
      return texture;
    };
    this->AccumulationTexture = makeTexture(GL_RGBA32F, GL_RGBA, 4);
    this->WeightTexture = makeTexture(GL_R32F, GL_RED, 1);
    this->DepthTexture = vtkTextureObject::New();
    this->DepthTexture->SetContext(window);
    // The depth is blitted from the framebuffer being drawn (VTK's render
    // framebuffer, or a vtkFramebufferPass's float depth): a depth blit needs
    // the same format on both sides, so ask the source what it holds.
    GLint readBinding = 0;
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readBinding);
    const GLenum depthAttachment = readBinding ? GL_DEPTH_ATTACHMENT : GL_DEPTH;
    GLint componentType = GL_UNSIGNED_NORMALIZED, depthBits = 24, stencilBits = 0;
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER, depthAttachment,
      GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
    glGetFramebufferAttachmentParameteriv(
      GL_READ_FRAMEBUFFER, depthAttachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
    glGetFramebufferAttachmentParameteriv(GL_READ_FRAMEBUFFER,
      readBinding ? GL_STENCIL_ATTACHMENT : GL_STENCIL, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
      &stencilBits);
    while (glGetError() != GL_NO_ERROR)
    {
      // an attachment that is not there: keep the defaults
    }
    if (componentType == GL_FLOAT)
    {
      this->DepthTexture->AllocateDepth(width, height, vtkTextureObject::Float32);
    }
    else if (stencilBits > 0)
    {
      this->DepthTexture->AllocateDepthStencil(width, height);
    }
    else
    {
      this->DepthTexture->AllocateDepth(
        width, height, depthBits == 32 ? vtkTextureObject::Fixed32 : vtkTextureObject::Fixed24);
    }
    this->Framebuffer = vtkOpenGLFramebufferObject::New();
    this->Framebuffer->SetContext(window);
    state->PushFramebufferBindings();
    this->Framebuffer->Bind();
    this->Framebuffer->AddDepthAttachment(this->DepthTexture);
    this->Framebuffer->AddColorAttachment(0, this->AccumulationTexture);
    this->Framebuffer->AddColorAttachment(1, this->WeightTexture);
    state->PopFramebufferBindings();
  }
  else
  {
    this->AccumulationTexture->Resize(width, height);
    this->WeightTexture->Resize(width, height);
    this->DepthTexture->Resize(width, height);
  }

  state->PushFramebufferBindings();
  this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  this->Framebuffer->ActivateDrawBuffers(2);
  state->vtkglViewport(0, 0, width, height);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0); // revealage starts at 1, sums at 0
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // the opaque depth, so that hidden translucent fragments are rejected
  state->vtkglBlitFramebuffer(x0, y0, x0 + width, y0 + height, 0, 0, width, height,
    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  this->Framebuffer->Bind();

  this->PreRender(s); // our shader hooks on every prop
  this->InWeightedStep = true;
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  // rgb: sums (w a C into target 0, w a into target 1); a: revealage prod(1 - a)
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  this->TranslucentPass->Render(s);
  this->InWeightedStep = false;
  this->PostRender(s);
  state->PopFramebufferBindings();

  // Composite over what is drawn, as premultiplied alpha.
  state->vtkglViewport(x0, y0, width, height);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglDepthFunc(GL_ALWAYS);
  if (!this->FinalQuad)
  {
    this->FinalQuad = new vtkOpenGLQuadHelper(window, nullptr, vtkFXWeightedBlendFinalFS, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->FinalQuad->Program);
  }
  if (this->FinalQuad->Program)
  {
    this->AccumulationTexture->Activate();
    this->WeightTexture->Activate();
    this->FinalQuad->Program->SetUniformi(
      "accumulation", this->AccumulationTexture->GetTextureUnit());
    this->FinalQuad->Program->SetUniformi("weights", this->WeightTexture->GetTextureUnit());
    this->FinalQuad->Render();
    this->AccumulationTexture->Deactivate();
    this->WeightTexture->Deactivate();
  }
  state->vtkglDepthFunc(GL_LEQUAL);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  this->NumberOfRenderedProps = this->TranslucentPass->GetNumberOfRenderedProps();
}

//------------------------------------------------------------------------------
bool vtkFXOrderIndependentPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fs, vtkAbstractMapper*, vtkProp*)
{
  if (this->Method != Weighted)
  {
    return true;
  }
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
bool vtkFXOrderIndependentPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (this->InWeightedStep && program->IsUniformUsed("vtkfxOITWeightFunction"))
  {
    program->SetUniformi("vtkfxOITWeightFunction", this->WeightFunction);
    const float range[3] = { static_cast<float>(this->ClippingRange[0]),
      static_cast<float>(this->ClippingRange[1]), this->ParallelProjection ? 1.0f : 0.0f };
    program->SetUniform3f("vtkfxOITDepthRange", range);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->TranslucentPass)
  {
    this->TranslucentPass->ReleaseGraphicsResources(w);
  }
  if (this->PeelingPass)
  {
    this->PeelingPass->ReleaseGraphicsResources(w);
  }
  for (vtkTextureObject* texture :
    { this->AccumulationTexture, this->WeightTexture, this->DepthTexture })
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(w);
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(w);
    this->Framebuffer->Delete();
    this->Framebuffer = nullptr;
    for (vtkTextureObject** texture :
      { &this->AccumulationTexture, &this->WeightTexture, &this->DepthTexture })
    {
      (*texture)->Delete();
      *texture = nullptr;
    }
  }
  delete this->FinalQuad;
  this->FinalQuad = nullptr;
}

//------------------------------------------------------------------------------
void vtkFXOrderIndependentPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << GetMethodAsString(this->Method) << "\n";
  os << indent << "WeightFunction: " << this->WeightFunction << "\n";
  os << indent << "NumberOfPeels: " << this->NumberOfPeels << "\n";
  os << indent << "TranslucentPass: " << (this->TranslucentPass ? "set" : "(none)") << "\n";
}
