#include "vtkFXOutlinePass.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkCamera.h"                  // the projection, to rebuild positions
#include "vtkFXOutlineCompositeFS.h"    // GLSL: step 4
#include "vtkFXOutlineEdgesFS.h"        // GLSL: step 2
#include "vtkFXOutlineRowsFS.h"         // GLSL: step 3
#include "vtkFXOutlineSurfaceFS.h"      // GLSL: step 1
#include "vtkFXRenderTarget.h"          // the area drawn, a depth texture a blit can fill
#include "vtkMath.h"                    // radians
#include "vtkMatrix4x4.h"               // the inverse projection
#include "vtkObjectFactory.h"           // for vtkStandardNewMacro
#include "vtkOpenGLFramebufferObject.h" // the steps' targets
#include "vtkOpenGLQuadHelper.h"        // the full-screen steps
#include "vtkOpenGLRenderWindow.h"      // state, shader cache
#include "vtkOpenGLShaderCache.h"       // the steps' programs
#include "vtkOpenGLState.h"             // framebuffer, blend and depth state
#include "vtkRenderState.h"             // the renderer
#include "vtkRenderer.h"                // viewport, camera
#include "vtkShaderProgram.h"           // uniforms
#include "vtkTextureObject.h"           // the steps' targets
#include "vtkfxOpenGL.h"                // GL enums

#include <cmath> // std::ceil, std::cos

vtkStandardNewMacro(vtkFXOutlinePass);

namespace
{
// Readies a full-screen step's program, made on first use.
vtkShaderProgram* Ready(vtkOpenGLQuadHelper*& quad, vtkOpenGLRenderWindow* window, const char* fs)
{
  if (!quad)
  {
    quad = new vtkOpenGLQuadHelper(window, nullptr, fs, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  return quad->Program;
}
}

//------------------------------------------------------------------------------
vtkFXOutlinePass::vtkFXOutlinePass() = default;

//------------------------------------------------------------------------------
vtkFXOutlinePass::~vtkFXOutlinePass()
{
  for (vtkTextureObject* texture :
    { this->DepthTexture, this->SurfaceTexture, this->EdgeTexture, this->RowTexture })
  {
    if (texture)
    {
      texture->Delete();
    }
  }
  for (vtkOpenGLFramebufferObject* framebuffer : { this->DepthFramebuffer, this->SurfaceFramebuffer,
         this->EdgeFramebuffer, this->RowFramebuffer })
  {
    if (framebuffer)
    {
      framebuffer->Delete();
    }
  }
  delete this->SurfaceQuad;
  delete this->EdgeQuad;
  delete this->RowQuad;
  delete this->CompositeQuad;
}

//------------------------------------------------------------------------------
void vtkFXOutlinePass::MakeTargets(vtkOpenGLRenderWindow* window, int width, int height)
{
  if (this->DepthFramebuffer)
  {
    this->DepthTexture->Resize(width, height);
    this->SurfaceTexture->Resize(width, height);
    this->EdgeTexture->Resize(width, height);
    this->RowTexture->Resize(width, height);
    return;
  }
  // normal and nearness; edge marks; distances in pixels, or 1e30
  this->SurfaceTexture = vtkfx::NewFloatTexture(window, width, height, GL_RGBA32F, GL_RGBA, 4);
  this->EdgeTexture = vtkfx::NewFloatTexture(window, width, height, GL_R8, GL_RED, 1);
  this->RowTexture = vtkfx::NewFloatTexture(window, width, height, GL_R32F, GL_RED, 1);
  this->DepthTexture = vtkTextureObject::New();
  this->DepthTexture->SetContext(window);
  vtkfx::AllocateDepthLikeReadFramebuffer(this->DepthTexture, width, height);
  this->DepthFramebuffer = vtkfx::NewFramebuffer(window, nullptr, this->DepthTexture);
  this->SurfaceFramebuffer = vtkfx::NewFramebuffer(window, this->SurfaceTexture, nullptr);
  this->EdgeFramebuffer = vtkfx::NewFramebuffer(window, this->EdgeTexture, nullptr);
  this->RowFramebuffer = vtkfx::NewFramebuffer(window, this->RowTexture, nullptr);
}

//------------------------------------------------------------------------------
void vtkFXOutlinePass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro(<< "outline pass: no DelegatePass, nothing is rendered");
    return;
  }
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  if (!(this->Width > 0.0))
  {
    return;
  }

  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  int width, height, x0, y0;
  vtkfx::GetTargetArea(s, width, height, x0, y0);
  if (width < 1 || height < 1)
  {
    return;
  }
  this->MakeTargets(window, width, height);

  vtkCamera* camera = renderer->GetActiveCamera();
  // SetUniformMatrix uploads rows as GLSL columns: upload the transpose.
  // (vtkCamera::GetProjectionTransformMatrix(vtkRenderer*) in VTK 9.1 returns
  // a new, transposed matrix for the caller to delete; the aspect form is the
  // camera's own, untransposed.)
  vtkNew<vtkMatrix4x4> inverseProjection;
  vtkMatrix4x4::Invert(camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1),
    inverseProjection);
  inverseProjection->Transpose();
  const int size[2] = { width, height };
  const int halfSpan = static_cast<int>(std::ceil(this->Width / 2.0 + 0.5));

  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->PushFramebufferBindings();
  // the scene's depth, from the framebuffer the delegate drew into
  this->DepthFramebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  state->vtkglBlitFramebuffer(
    x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglViewport(0, 0, width, height);

  // 1. the normal buffer, from the depths
  this->SurfaceFramebuffer->Bind();
  this->SurfaceFramebuffer->ActivateDrawBuffers(1);
  if (vtkShaderProgram* program = Ready(this->SurfaceQuad, window, vtkFXOutlineSurfaceFS))
  {
    this->DepthTexture->Activate();
    program->SetUniformi("depthTexture", this->DepthTexture->GetTextureUnit());
    program->SetUniformMatrix("inverseProjection", inverseProjection);
    program->SetUniform2i("size", size);
    program->SetUniformi("parallel", camera->GetParallelProjection());
    this->SurfaceQuad->Render();
    this->DepthTexture->Deactivate();
  }
  // 2. edge pixels
  this->EdgeFramebuffer->Bind();
  this->EdgeFramebuffer->ActivateDrawBuffers(1);
  if (vtkShaderProgram* program = Ready(this->EdgeQuad, window, vtkFXOutlineEdgesFS))
  {
    this->SurfaceTexture->Activate();
    program->SetUniformi("surface", this->SurfaceTexture->GetTextureUnit());
    program->SetUniform2i("size", size);
    program->SetUniformf("depthThreshold", static_cast<float>(this->DepthThreshold));
    program->SetUniformf("creaseCosine",
      this->CreaseAngle >= 180.0
        ? -2.0f
        : static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(this->CreaseAngle))));
    this->EdgeQuad->Render();
    this->SurfaceTexture->Deactivate();
  }
  // 3. distances along the rows
  this->RowFramebuffer->Bind();
  this->RowFramebuffer->ActivateDrawBuffers(1);
  if (vtkShaderProgram* program = Ready(this->RowQuad, window, vtkFXOutlineRowsFS))
  {
    this->EdgeTexture->Activate();
    program->SetUniformi("edges", this->EdgeTexture->GetTextureUnit());
    program->SetUniform2i("size", size);
    program->SetUniformi("radius", halfSpan);
    this->RowQuad->Render();
    this->EdgeTexture->Deactivate();
  }
  state->PopFramebufferBindings();

  // 4. the outline over the scene (depth mask and blending given back as they were)
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->vtkglViewport(x0, y0, width, height);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDepthMask(GL_FALSE); // the scene's depth stays
  if (vtkShaderProgram* program = Ready(this->CompositeQuad, window, vtkFXOutlineCompositeFS))
  {
    this->RowTexture->Activate();
    program->SetUniformi("rows", this->RowTexture->GetTextureUnit());
    program->SetUniform2i("size", size);
    program->SetUniformi("radius", halfSpan);
    program->SetUniformf("halfWidth", static_cast<float>(this->Width / 2.0));
    const float color[4] = { static_cast<float>(this->Color[0]), static_cast<float>(this->Color[1]),
      static_cast<float>(this->Color[2]), static_cast<float>(this->Opacity) };
    program->SetUniform4f("color", color);
    this->CompositeQuad->Render();
    this->RowTexture->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkFXOutlinePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w); // the delegate's
  for (vtkTextureObject* texture :
    { this->DepthTexture, this->SurfaceTexture, this->EdgeTexture, this->RowTexture })
  {
    if (texture)
    {
      texture->ReleaseGraphicsResources(w);
    }
  }
  for (vtkOpenGLFramebufferObject** framebuffer : { &this->DepthFramebuffer,
         &this->SurfaceFramebuffer, &this->EdgeFramebuffer, &this->RowFramebuffer })
  {
    if (*framebuffer)
    {
      (*framebuffer)->ReleaseGraphicsResources(w);
      (*framebuffer)->Delete();
      *framebuffer = nullptr;
    }
  }
  for (vtkTextureObject** texture :
    { &this->DepthTexture, &this->SurfaceTexture, &this->EdgeTexture, &this->RowTexture })
  {
    if (*texture)
    {
      (*texture)->Delete();
      *texture = nullptr;
    }
  }
  for (vtkOpenGLQuadHelper** quad :
    { &this->SurfaceQuad, &this->EdgeQuad, &this->RowQuad, &this->CompositeQuad })
  {
    if (*quad)
    {
      (*quad)->ReleaseGraphicsResources(w);
      delete *quad;
      *quad = nullptr;
    }
  }
}

//------------------------------------------------------------------------------
void vtkFXOutlinePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Color: " << this->Color[0] << ", " << this->Color[1] << ", " << this->Color[2]
     << "\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << "\n";
  os << indent << "CreaseAngle: " << this->CreaseAngle << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
Description OutlineDescription()
{
  return { "outline", "screen-space outlines from the depth buffer (vtkFXOutlinePass)",
    { Number("width", "2", "outline width in pixels", 0.0, 256.0, 20),
      Color("color", "0,0,0", "outline colour R,G,B"),
      Number("opacity", "1", "outline opacity", 0.0, 1.0, 1),
      Number("depth-threshold", "0.02", "relative depth jump that is an edge", 1e-6, 1e6, 0.2),
      Number("crease-angle", "40", "normal change in degrees that is a crease (180: none)", 0.0,
        180.0, 180) },
    nullptr };
}
}
