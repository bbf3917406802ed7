#include "vtkFXProjectorPass.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkFXEffectTexture.h"        // the image as a GL texture
#include "vtkFXProjectorCompositeFS.h" // GLSL: stage 2
#include "vtkFXRenderTarget.h"         // the target's area, the depth copy

#include "vtkCamera.h"                  // the view
#include "vtkImageData.h"               // the image's aspect
#include "vtkMath.h"                    // the pose
#include "vtkMatrix4x4.h"               // the projector's matrix
#include "vtkNew.h"                     // matrices
#include "vtkObjectFactory.h"           // for vtkStandardNewMacro
#include "vtkOpenGLFramebufferObject.h" // stage 1's target
#include "vtkOpenGLQuadHelper.h"        // stage 2
#include "vtkOpenGLRenderWindow.h"      // the context
#include "vtkOpenGLShaderCache.h"       // stage 2's program
#include "vtkOpenGLState.h"             // blending
#include "vtkRenderState.h"             // the renderer
#include "vtkRenderer.h"                // the camera
#include "vtkShaderProgram.h"           // uniforms
#include "vtkTextureObject.h"           // the depth, the wrap modes
#include "vtkfxOpenGL.h"                // GL enums

#include <cmath> // tan

vtkStandardNewMacro(vtkFXProjectorPass);
vtkCxxSetObjectMacro(vtkFXProjectorPass, OpaquePass, vtkRenderPass);

//------------------------------------------------------------------------------
vtkFXProjectorPass::vtkFXProjectorPass()
  : Image(new vtkfx::EffectTexture)
{
}

vtkFXProjectorPass::~vtkFXProjectorPass()
{
  this->SetOpaquePass(nullptr);
}

void vtkFXProjectorPass::SetImage(vtkImageData* image)
{
  if (image != this->Image->GetImage())
  {
    this->Image->SetImage(image);
    this->Modified();
  }
}

vtkImageData* vtkFXProjectorPass::GetImage()
{
  return this->Image->GetImage();
}

const char* vtkFXProjectorPass::GetBlendAsString(int blend)
{
  return blend == Modulate ? "modulate" : "add";
}

//------------------------------------------------------------------------------
std::string vtkFXProjectorPass::PoseProblem() const
{
  double d[3], side[3];
  for (int k = 0; k < 3; ++k)
  {
    d[k] = this->FocalPoint[k] - this->Position[k];
    if (!std::isfinite(this->Position[k]) || !std::isfinite(this->FocalPoint[k]) ||
      !std::isfinite(this->ViewUp[k]))
    {
      return "its position, focal point and view-up must be finite";
    }
  }
  if (vtkMath::Norm(d) == 0.0)
  {
    return "its position and focal point are the same point: it has no direction";
  }
  vtkMath::Cross(d, this->ViewUp, side);
  if (!(vtkMath::Norm(side) > 1e-9 * vtkMath::Norm(d) * vtkMath::Norm(this->ViewUp)))
  {
    return "its view-up is along its direction (or 0): the image has no up";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkFXProjectorPass::GetProjectorMatrix(vtkMatrix4x4* clipFromWorld)
{
  vtkImageData* image = this->Image->CurrentImage();
  const int* dims = image ? image->GetDimensions() : nullptr;
  if (!clipFromWorld || !dims || dims[0] < 1 || dims[1] < 1 || !this->PoseProblem().empty())
  {
    return false;
  }
  // the projector as a camera: VTK's own view and perspective matrices
  vtkNew<vtkCamera> camera;
  camera->SetPosition(this->Position);
  camera->SetFocalPoint(this->FocalPoint);
  camera->SetViewUp(this->ViewUp);
  camera->SetViewAngle(this->ViewAngle);
  camera->SetClippingRange(1e-3, 1e3); // depth unused: only x, y and w are read
  const double aspect = static_cast<double>(dims[0]) / dims[1];
  vtkMatrix4x4::Multiply4x4(camera->GetProjectionTransformMatrix(aspect, -1, 1),
    camera->GetViewTransformMatrix(), clipFromWorld);
  return true;
}

//------------------------------------------------------------------------------
void vtkFXProjectorPass::Say(const std::string& problem, bool error)
{
  if (problem == this->Said)
  {
    return;
  }
  this->Said = problem;
  if (problem.empty())
  {
    return;
  }
  if (error)
  {
    vtkErrorMacro(<< "projector: " << problem);
  }
  else
  {
    vtkWarningMacro(<< "projector: " << problem);
  }
}

//------------------------------------------------------------------------------
void vtkFXProjectorPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->OpaquePass)
  {
    vtkWarningMacro(<< "projector pass: no OpaquePass, nothing is rendered");
    return;
  }
  this->OpaquePass->Render(s);
  this->NumberOfRenderedProps = this->OpaquePass->GetNumberOfRenderedProps();
  vtkRenderer* renderer = s->GetRenderer();
  const std::string image = this->Image->Problem();
  if (!image.empty())
  {
    this->Say("it has no usable image (" + image + "): nothing is projected", false);
    return;
  }
  const std::string pose = this->PoseProblem();
  if (!pose.empty())
  {
    this->Say(pose + ": nothing is projected", true);
    return;
  }
  if (!(this->Intensity > 0.0))
  {
    return;
  }
  GLint samples = 0; // of the framebuffer drawn into
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples > 1)
  {
    this->Say("the framebuffer drawn into is multisampled (" + std::to_string(samples) +
        " samples), where this pass projects nothing: give the window SetMultiSamples(0)",
      false);
    return;
  }
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  int width, height, x0, y0;
  vtkfx::GetTargetArea(s, width, height, x0, y0);
  if (width < 1 || height < 1)
  {
    return;
  }
  // 1. the scene's depth, from the framebuffer the opaque pass drew into
  if (this->DepthFramebuffer)
  {
    this->DepthTexture->Resize(width, height);
  }
  else
  {
    this->DepthTexture = vtkTextureObject::New();
    this->DepthTexture->SetContext(window);
    vtkfx::AllocateDepthLikeReadFramebuffer(this->DepthTexture, width, height);
    this->DepthFramebuffer = vtkfx::NewFramebuffer(window, nullptr, this->DepthTexture);
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->DepthFramebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  state->vtkglBlitFramebuffer(
    x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();
  // 2. the image over the picture
  this->Composite(renderer, window, width, height, x0, y0);
}

//------------------------------------------------------------------------------
void vtkFXProjectorPass::Composite(
  vtkRenderer* renderer, vtkOpenGLRenderWindow* window, int width, int height, int x0, int y0)
{
  std::string error;
  vtkfx::EffectTexture::Sampling clamped;
  clamped.WrapS = clamped.WrapT = vtkTextureObject::ClampToEdge;
  const int unit = this->Image->Bind(renderer, clamped, error);
  if (unit < 0)
  {
    this->Say(error + ": nothing is projected", true);
    return;
  }
  this->Say(std::string(), false);
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglViewport viewport(state);
  state->vtkglViewport(x0, y0, width, height);
  state->vtkglEnable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  // Add: the book's Blend One One; Modulate: the picture times the source (its alpha kept)
  if (this->Blend == Modulate)
  {
    state->vtkglBlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ZERO, GL_ONE);
  }
  else
  {
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
  }
  state->vtkglDepthMask(GL_FALSE);
  if (!this->CompositeQuad)
  {
    this->CompositeQuad = new vtkOpenGLQuadHelper(window, nullptr, vtkFXProjectorCompositeFS, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->CompositeQuad->Program);
  }
  vtkShaderProgram* program = this->CompositeQuad->Program;
  if (!program)
  {
    return; // the cache reported the compile error
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = renderer->GetTiledAspectRatio();
  // SetUniformMatrix uploads rows as GLSL columns: upload the transposes
  vtkNew<vtkMatrix4x4> inverseProjection, clipFromWorld, worldFromView, clipFromView;
  vtkMatrix4x4::Invert(camera->GetProjectionTransformMatrix(aspect, -1, 1), inverseProjection);
  inverseProjection->Transpose();
  this->GetProjectorMatrix(clipFromWorld);
  vtkMatrix4x4::Invert(camera->GetModelViewTransformMatrix(), worldFromView);
  vtkMatrix4x4::Multiply4x4(clipFromWorld, worldFromView, clipFromView);
  clipFromView->Transpose();
  double projector[4] = { this->Position[0], this->Position[1], this->Position[2], 1.0 };
  camera->GetModelViewTransformMatrix()->MultiplyPoint(projector, projector);
  const float projectorVC[3] = { static_cast<float>(projector[0]), static_cast<float>(projector[1]),
    static_cast<float>(projector[2]) };
  const int size[2] = { width, height };
  this->DepthTexture->Activate();
  program->SetUniformi("depthTexture", this->DepthTexture->GetTextureUnit());
  program->SetUniformi("image", unit);
  program->SetUniformMatrix("inverseProjection", inverseProjection);
  program->SetUniformMatrix("projectorFromView", clipFromView);
  program->SetUniform3f("projectorVC", projectorVC);
  program->SetUniform2i("size", size);
  program->SetUniformi("modulate", this->Blend == Modulate ? 1 : 0);
  program->SetUniformi("parallel", camera->GetParallelProjection() ? 1 : 0);
  program->SetUniformf("intensity", static_cast<float>(this->Intensity));
  this->CompositeQuad->Render();
  this->DepthTexture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkFXProjectorPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->OpaquePass)
  {
    this->OpaquePass->ReleaseGraphicsResources(w);
  }
  if (this->DepthFramebuffer)
  {
    this->DepthFramebuffer->ReleaseGraphicsResources(w);
    this->DepthFramebuffer->Delete();
    this->DepthFramebuffer = nullptr;
  }
  if (this->DepthTexture)
  {
    this->DepthTexture->ReleaseGraphicsResources(w);
    this->DepthTexture->Delete();
    this->DepthTexture = nullptr;
  }
  if (this->CompositeQuad)
  {
    this->CompositeQuad->ReleaseGraphicsResources(w);
    delete this->CompositeQuad;
    this->CompositeQuad = nullptr;
  }
  this->Image->Release();
}

//------------------------------------------------------------------------------
void vtkFXProjectorPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpaquePass: " << this->OpaquePass << "\n";
  os << indent << "Image: " << this->Image->GetImage() << "\n";
  os << indent << "Position: " << this->Position[0] << ", " << this->Position[1] << ", "
     << this->Position[2] << "\n";
  os << indent << "FocalPoint: " << this->FocalPoint[0] << ", " << this->FocalPoint[1] << ", "
     << this->FocalPoint[2] << "\n";
  os << indent << "ViewUp: " << this->ViewUp[0] << ", " << this->ViewUp[1] << ", "
     << this->ViewUp[2] << "\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "Blend: " << GetBlendAsString(this->Blend) << "\n";
  os << indent << "Intensity: " << this->Intensity << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
Description ProjectorDescription()
{
  return { "projector",
    "projectors (book chapter 25): an image projected from a camera pose onto every opaque "
    "surface that faces it (vtkFXProjectorPass)",
    { File("image", "none", "the projected image (PNG, JPEG, EXR, TIFF)"),
      Numbers("position", "0,0,1", "the projector's position X,Y,Z", 3, -1e30, 1e30),
      Numbers("focal-point", "0,0,0", "the point it aims at X,Y,Z", 3, -1e30, 1e30),
      Numbers("view-up", "0,1,0", "the image's up direction X,Y,Z", 3, -1e30, 1e30),
      Number("view-angle", "30",
        "the vertical angle of its frustum, degrees (the image's "
        "aspect sets the horizontal one)",
        1e-3, 179, 90),
      Choice("blend", "add", "added as light, or multiplying the picture (a slide, a shadow)",
        { "add", "modulate" }),
      Number("intensity", "1", "the image's strength", 0.0, 1e6, 4) },
    nullptr,
    { "--source", "sphere:resolution=48", "--pass",
      "projector:image={data}/planet_map.png,position=0.4,0.3,3,view-angle=20" } };
}
}
