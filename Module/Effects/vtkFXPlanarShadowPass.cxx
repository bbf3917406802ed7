#include "vtkFXPlanarShadowPass.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                     // casters
#include "vtkAssembly.h"                  // casters: an assembly's parts
#include "vtkCamera.h"                    // view and projection
#include "vtkFXPlanarShadowCompositeFS.h" // GLSL: stage 3
#include "vtkFXRenderTarget.h"            // the area drawn, a depth texture a blit can fill
#include "vtkFXShaderComposer.h"          // the glyph template, the model position
#include "vtkLight.h"                     // the light
#include "vtkLightCollection.h"           // the renderer's lights
#include "vtkMath.h"                      // finite checks
#include "vtkMatrix4x4.h"                 // view, projection, shadow matrices
#include "vtkObjectFactory.h"             // for vtkStandardNewMacro
#include "vtkOpenGLFramebufferObject.h"   // the stages' targets
#include "vtkOpenGLPolyDataMapper.h"      // casters
#include "vtkOpenGLQuadHelper.h"          // stage 3
#include "vtkOpenGLRenderWindow.h"        // state, shader cache
#include "vtkOpenGLShaderCache.h"         // stage 3's program
#include "vtkOpenGLState.h"               // framebuffer, blend and depth state
#include "vtkProp3DCollection.h"          // an assembly's parts
#include "vtkRenderState.h"               // the renderer, the props
#include "vtkRenderer.h"                  // camera, lights, viewport
#include "vtkShaderProgram.h"             // Substitute, uniforms
#include "vtkShaderProperty.h"            // actors with their own shaders
#include "vtkTextureObject.h"             // the stages' targets
#include "vtkfxOpenGL.h"                  // GL enums

#include <cmath>  // std::sqrt
#include <vector> // the casters

vtkStandardNewMacro(vtkFXPlanarShadowPass);
vtkCxxSetObjectMacro(vtkFXPlanarShadowPass, OpaquePass, vtkRenderPass);
vtkCxxSetObjectMacro(vtkFXPlanarShadowPass, Light, vtkLight);

namespace
{
// A 4x4 row-major matrix as GLSL's column-major floats.
void ToColumns(const double m[4][4], float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[c * 4 + r] = static_cast<float>(m[r][c]);
    }
  }
}

// Inserts `code` before the first occurrence of `marker` in `source`; false
// when it is not there.
bool InsertBefore(std::string& source, const std::string& marker, const std::string& code)
{
  const size_t at = source.find(marker);
  if (at == std::string::npos)
  {
    return false;
  }
  source.insert(at, code);
  return true;
}
}

//------------------------------------------------------------------------------
vtkFXPlanarShadowPass::vtkFXPlanarShadowPass() = default;

//------------------------------------------------------------------------------
vtkFXPlanarShadowPass::~vtkFXPlanarShadowPass()
{
  this->SetOpaquePass(nullptr);
  this->SetLight(nullptr);
  for (vtkTextureObject* texture : { this->DepthTexture, this->MaskTexture })
  {
    if (texture)
    {
      texture->Delete();
    }
  }
  for (vtkOpenGLFramebufferObject* framebuffer : { this->DepthFramebuffer, this->MaskFramebuffer })
  {
    if (framebuffer)
    {
      framebuffer->Delete();
    }
  }
  delete this->CompositeQuad;
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::SetPlane(double nx, double ny, double nz, double d)
{
  const double length = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(length > 0.0) || !vtkMath::IsFinite(length) || !vtkMath::IsFinite(d))
  {
    vtkErrorMacro(<< "planar shadow: Plane " << nx << ", " << ny << ", " << nz << ", " << d
                  << " is not a plane (the normal must be finite and not zero, D finite); the "
                     "plane stays "
                  << this->Plane[0] << ", " << this->Plane[1] << ", " << this->Plane[2] << ", "
                  << this->Plane[3]);
    return;
  }
  if (nx != this->Plane[0] || ny != this->Plane[1] || nz != this->Plane[2] || d != this->Plane[3])
  {
    this->Plane[0] = nx;
    this->Plane[1] = ny;
    this->Plane[2] = nz;
    this->Plane[3] = d;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkFXPlanarShadowPass::CanCast(vtkProp* prop)
{
  if (auto* assembly = vtkAssembly::SafeDownCast(prop))
  {
    // drawn whole: the parts get the assembly's keys (this pass) as they draw
    vtkProp3DCollection* parts = assembly->GetParts();
    vtkCollectionSimpleIterator it;
    parts->InitTraversal(it);
    bool any = false;
    while (vtkProp3D* part = parts->GetNextProp3D(it))
    {
      any = any || CanCast(part);
    }
    return assembly->GetVisibility() && any;
  }
  auto* actor = vtkActor::SafeDownCast(prop);
  if (!actor || !actor->GetVisibility() || !actor->GetMapper())
  {
    return false;
  }
  vtkMapper* mapper = actor->GetMapper();
  // mappers that replace the vertex shader draw billboards, not their geometry; the glyph
  // mapper draws its instances through a polydata mapper (vtkOpenGLGlyph3DHelper)
  const bool glyphs = mapper->IsA("vtkOpenGLGlyph3DMapper");
  if ((!mapper->IsA("vtkOpenGLPolyDataMapper") && !glyphs) ||
    mapper->IsA("vtkOpenGLSphereMapper") || mapper->IsA("vtkOpenGLStickMapper") ||
    mapper->IsA("vtkFXSphereImpostorMapper"))
  {
    return false;
  }
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  return !(shaders &&
    (shaders->HasVertexShaderCode() || shaders->HasFragmentShaderCode() ||
      shaders->HasGeometryShaderCode()));
}

//------------------------------------------------------------------------------
bool vtkFXPlanarShadowPass::ComputeProjection(vtkRenderer* renderer)
{
  vtkLight* light = this->Light;
  if (!light)
  {
    vtkLightCollection* lights = renderer->GetLights();
    vtkCollectionSimpleIterator it;
    lights->InitTraversal(it);
    while (vtkLight* l = lights->GetNextLight(it))
    {
      if (l->GetSwitch())
      {
        light = l;
        break;
      }
    }
  }
  if (!light || !light->GetSwitch())
  {
    return false;
  }
  double position[3], focal[3];
  light->GetTransformedPosition(position);
  light->GetTransformedFocalPoint(focal);
  double lightWC[4];
  if (light->GetPositional())
  {
    lightWC[0] = position[0];
    lightWC[1] = position[1];
    lightWC[2] = position[2];
    lightWC[3] = 1.0;
  }
  else
  {
    // towards the light: against the way it travels
    double to[3] = { position[0] - focal[0], position[1] - focal[1], position[2] - focal[2] };
    if (vtkMath::Normalize(to) == 0.0)
    {
      return false;
    }
    lightWC[0] = to[0];
    lightWC[1] = to[1];
    lightWC[2] = to[2];
    lightWC[3] = 0.0;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix(); // world to view
  vtkNew<vtkMatrix4x4> inverseView;
  vtkMatrix4x4::Invert(view, inverseView);

  // the plane, unit normal, as a row vector: pi_VC = pi_WC V^-1
  const double length = std::sqrt(this->Plane[0] * this->Plane[0] +
    this->Plane[1] * this->Plane[1] + this->Plane[2] * this->Plane[2]);
  double plane[4], lightVC[4];
  for (int j = 0; j < 4; ++j)
  {
    plane[j] = 0.0;
    for (int i = 0; i < 4; ++i)
    {
      plane[j] += this->Plane[i] / length * inverseView->GetElement(i, j);
    }
  }
  view->MultiplyPoint(lightWC, lightVC);
  const double lightHeight =
    plane[0] * lightVC[0] + plane[1] * lightVC[1] + plane[2] * lightVC[2] + plane[3] * lightVC[3];
  // the plane's lit side must face the light and the camera
  const bool seenFromAbove = camera->GetParallelProjection() ? plane[2] > 0.0 : plane[3] > 0.0;
  if (!(lightHeight > 0.0) || !seenFromAbove)
  {
    return false;
  }
  // S = (pi . l) I - l pi^T: every point to where the line from the light
  // through it meets the plane (homogeneous: w is the height under the light)
  double shadow[4][4];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      shadow[r][c] = (r == c ? lightHeight : 0.0) - lightVC[r] * plane[c];
    }
  }
  vtkMatrix4x4* projection =
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  double projected[4][4];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      projected[r][c] = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        projected[r][c] += projection->GetElement(r, k) * shadow[k][c];
      }
    }
  }
  ToColumns(shadow, this->ShadowVC);
  ToColumns(projected, this->ProjectionShadowVC);
  for (int j = 0; j < 4; ++j)
  {
    this->PlaneVC[j] = static_cast<float>(plane[j]);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::MakeTargets(vtkOpenGLRenderWindow* window, int width, int height)
{
  if (this->DepthFramebuffer)
  {
    this->DepthTexture->Resize(width, height);
    this->MaskTexture->Resize(width, height);
    return;
  }
  this->MaskTexture = vtkTextureObject::New();
  this->MaskTexture->SetContext(window);
  this->MaskTexture->Allocate2D(width, height, 1, VTK_UNSIGNED_CHAR);
  this->DepthTexture = vtkTextureObject::New();
  this->DepthTexture->SetContext(window);
  vtkfx::AllocateDepthLikeReadFramebuffer(this->DepthTexture, width, height);
  this->DepthFramebuffer = vtkfx::NewFramebuffer(window, nullptr, this->DepthTexture);
  this->MaskFramebuffer = vtkfx::NewFramebuffer(window, this->MaskTexture, nullptr);
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  this->NumberOfCasters = 0;
  if (!this->OpaquePass)
  {
    vtkWarningMacro(<< "planar shadow pass: no OpaquePass, nothing is rendered");
    return;
  }
  this->OpaquePass->Render(s);
  this->NumberOfRenderedProps = this->OpaquePass->GetNumberOfRenderedProps();
  vtkRenderer* renderer = s->GetRenderer();
  if (!(this->Opacity > 0.0) || !this->ComputeProjection(renderer))
  {
    return;
  }
  GLint samples = 0; // of the framebuffer drawn into
  glGetIntegerv(GL_SAMPLES, &samples);
  if (samples > 1)
  {
    if (!this->ReportedMultisampled)
    {
      vtkWarningMacro(<< "planar shadow: the framebuffer drawn into is multisampled (" << samples
                      << " samples), where this pass draws no shadow: give the window "
                         "SetMultiSamples(0) (vtkRenderWindow's default is 8)");
      this->ReportedMultisampled = true;
    }
    return;
  }
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  int width, height, x0, y0;
  vtkfx::GetTargetArea(s, width, height, x0, y0);
  if (width < 1 || height < 1)
  {
    return;
  }
  this->MakeTargets(window, width, height);
  vtkOpenGLState* state = window->GetState();
  // 1. the scene's depth, from the framebuffer the opaque pass drew into
  state->PushFramebufferBindings();
  this->DepthFramebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
  state->vtkglBlitFramebuffer(
    x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  // 2. the casters, projected, into the mask
  this->DrawMask(s, window, width, height);
  state->PopFramebufferBindings();
  // 3. the shadow over the image
  if (this->NumberOfCasters > 0)
  {
    this->Composite(renderer, window, width, height, x0, y0);
  }
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::DrawMask(
  const vtkRenderState* s, vtkOpenGLRenderWindow* window, int width, int height)
{
  vtkRenderer* renderer = s->GetRenderer();
  std::vector<vtkProp*> casters;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (CanCast(prop) && prop->HasKeys(s->GetRequiredKeys()))
    {
      casters.push_back(prop);
    }
    else if (prop->GetVisibility() && prop->HasOpaqueGeometry() && prop->IsA("vtkActor") &&
      this->ReportedNonCasters.insert(prop).second)
    {
      // said once per actor
      auto* actor = static_cast<vtkActor*>(prop);
      vtkWarningMacro(<< "planar shadow: " << prop->GetClassName() << " (" << prop << ") casts "
                      << "no shadow: its mapper ("
                      << (actor->GetMapper() ? actor->GetMapper()->GetClassName() : "none")
                      << ") draws billboards or its own shaders, not its geometry");
    }
  }
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglClearColor clearColor(state);
  vtkOpenGLState::ScopedglColorMask colorMask(state);
  this->MaskFramebuffer->Bind();
  this->MaskFramebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, width, height);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST); // every projected fragment marks its pixel, once
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  if (casters.empty())
  {
    return;
  }
  // what lies on or under the plane, or above a point light, casts nothing
  glEnable(GL_CLIP_DISTANCE0);
  glEnable(GL_CLIP_DISTANCE1);
  vtkRenderState casting(renderer);
  casting.SetPropArrayAndCount(casters.data(), static_cast<int>(casters.size()));
  casting.SetFrameBuffer(this->MaskFramebuffer);
  this->PreRender(&casting); // our shader hooks on the casters
  for (vtkProp* prop : casters)
  {
    this->NumberOfCasters += prop->RenderOpaqueGeometry(renderer) > 0 ? 1 : 0;
  }
  this->PostRender(&casting);
  glDisable(GL_CLIP_DISTANCE0);
  glDisable(GL_CLIP_DISTANCE1);
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::Composite(
  vtkRenderer* renderer, vtkOpenGLRenderWindow* window, int width, int height, int x0, int y0)
{
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglViewport viewport(state);
  state->vtkglViewport(x0, y0, width, height);
  state->vtkglEnable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  // the receiver's colour mixed towards the shadow's; its alpha stays
  state->vtkglBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  state->vtkglDepthMask(GL_FALSE);
  if (!this->CompositeQuad)
  {
    this->CompositeQuad =
      new vtkOpenGLQuadHelper(window, nullptr, vtkFXPlanarShadowCompositeFS, "");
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
  // SetUniformMatrix uploads rows as GLSL columns: upload the transpose
  vtkNew<vtkMatrix4x4> inverseProjection;
  vtkMatrix4x4::Invert(camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1),
    inverseProjection);
  inverseProjection->Transpose();
  const int size[2] = { width, height };
  const float color[4] = { static_cast<float>(this->Color[0]), static_cast<float>(this->Color[1]),
    static_cast<float>(this->Color[2]), static_cast<float>(this->Opacity) };
  this->DepthTexture->Activate();
  this->MaskTexture->Activate();
  program->SetUniformi("depthTexture", this->DepthTexture->GetTextureUnit());
  program->SetUniformi("maskTexture", this->MaskTexture->GetTextureUnit());
  program->SetUniformMatrix("inverseProjection", inverseProjection);
  program->SetUniform2i("size", size);
  program->SetUniform4f("planeVC", this->PlaneVC);
  program->SetUniformf("tolerance", static_cast<float>(this->Tolerance));
  program->SetUniform4f("color", color);
  this->CompositeQuad->Render();
  this->MaskTexture->Deactivate();
  this->DepthTexture->Deactivate();
}

//------------------------------------------------------------------------------
bool vtkFXPlanarShadowPass::PreReplaceShaderValues(
  std::string& vs, std::string&, std::string&, vtkAbstractMapper*, vtkProp*)
{
  vtkfx::ShaderComposer::CompleteGlyphTemplate(vs); // the glyph template's end of main
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXPlanarShadowPass::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper*, vtkProp*)
{
  std::string declarations = "uniform vec4 vtkfxShadowPlaneVC;\n"
                             "uniform float vtkfxShadowTolerance;\n"
                             "uniform mat4 vtkfxShadowVC;\n"
                             "uniform mat4 vtkfxShadowDC;\n";
  if (vs.find("uniform mat4 MCVCMatrix") == std::string::npos)
  {
    declarations += "uniform mat4 MCVCMatrix;\n"; // VTK declares it for lit actors only
  }
  // Clip distances: 0 the height over the plane (less the tolerance), 1 the
  // height under a point light (the shadow matrix's w; constant for a
  // directional light). The GPU clips each triangle exactly where they change
  // sign: what is under the plane or over the light casts nothing.
  const std::string project =
    "  { // vtkfx planar shadow (vtkFXPlanarShadowPass): the vertex along the light, onto the "
    "plane\n"
    "    vec4 vtkfxShadowP = MCVCMatrix * " +
    std::string(vtkfx::ShaderComposer::ModelPosition(vs)) +
    ";\n"
    "    gl_ClipDistance[0] = dot(vtkfxShadowPlaneVC, vtkfxShadowP)\n"
    "      - vtkfxShadowTolerance * length(vtkfxShadowP.xyz);\n"
    "    gl_ClipDistance[1] = (vtkfxShadowVC * vtkfxShadowP).w;\n"
    "    gl_Position = vtkfxShadowDC * vtkfxShadowP;\n"
    "  }\n";
  bool ok = InsertBefore(vs, "void main", declarations) &&
    InsertBefore(vs, "//VTK::CustomEnd::Impl", project) &&
    InsertBefore(fs, "//VTK::DepthPeeling::Impl", "  gl_FragData[0] = vec4(1.0); // shadowed\n");
  if (ok && !gs.empty())
  {
    ok = InsertBefore(gs, "EmitVertex",
      "gl_ClipDistance[0] = gl_in[i].gl_ClipDistance[0];\n"
      "    gl_ClipDistance[1] = gl_in[i].gl_ClipDistance[1];\n    ");
  }
  if (!ok)
  {
    vtkErrorMacro(<< "planar shadow: a caster's shaders lack VTK's tags; it casts no shadow");
    // nothing of it reaches the mask
    vtkShaderProgram::Substitute(fs, "//VTK::DepthPeeling::Impl", "  discard;\n");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXPlanarShadowPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  if (program->IsUniformUsed("vtkfxShadowDC"))
  {
    program->SetUniform4f("vtkfxShadowPlaneVC", this->PlaneVC);
    program->SetUniformf("vtkfxShadowTolerance", static_cast<float>(this->Tolerance));
    program->SetUniformMatrix4x4("vtkfxShadowVC", this->ShadowVC);
    program->SetUniformMatrix4x4("vtkfxShadowDC", this->ProjectionShadowVC);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->OpaquePass)
  {
    this->OpaquePass->ReleaseGraphicsResources(w);
  }
  for (vtkOpenGLFramebufferObject** framebuffer :
    { &this->DepthFramebuffer, &this->MaskFramebuffer })
  {
    if (*framebuffer)
    {
      (*framebuffer)->ReleaseGraphicsResources(w);
      (*framebuffer)->Delete();
      *framebuffer = nullptr;
    }
  }
  for (vtkTextureObject** texture : { &this->DepthTexture, &this->MaskTexture })
  {
    if (*texture)
    {
      (*texture)->ReleaseGraphicsResources(w);
      (*texture)->Delete();
      *texture = nullptr;
    }
  }
  if (this->CompositeQuad)
  {
    this->CompositeQuad->ReleaseGraphicsResources(w);
    delete this->CompositeQuad;
    this->CompositeQuad = nullptr;
  }
}

//------------------------------------------------------------------------------
void vtkFXPlanarShadowPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpaquePass: " << this->OpaquePass << "\n";
  os << indent << "Plane: " << this->Plane[0] << ", " << this->Plane[1] << ", " << this->Plane[2]
     << ", " << this->Plane[3] << "\n";
  os << indent << "Color: " << this->Color[0] << ", " << this->Color[1] << ", " << this->Color[2]
     << "\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Light: " << this->Light << "\n";
  os << indent << "NumberOfCasters: " << this->NumberOfCasters << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
Description PlanarShadowDescription()
{
  return { "planar-shadow",
    "hard shadows of the opaque actors projected onto a plane, from the first --light "
    "(book chapter 40, vtkFXPlanarShadowPass)",
    { Numbers("plane", "0,1,0,0",
        "the receiving plane NX,NY,NZ,D (NX x + NY y + NZ z + D = 0, normal to the lit side)", 4,
        -1e30, 1e30)
        .Writes("NX,NY,NZ,D"),
      Color("color", "0,0,0", "the shadow's colour R,G,B"),
      Number("opacity", "0.5", "how much of the shadow's colour covers the receiver", 0.0, 1.0, 1),
      Number("tolerance", "0.001",
        "how near the plane a point is on it, relative to its distance from the camera", 0.0, 1.0,
        0.1) },
    nullptr };
}
}
