#include "vtkFXEffectStack.h"

#include "vtkCallbackCommand.h" // leaving a dying actor
#include "vtkCollection.h"      // GetEnabledEffects
#include "vtkCommand.h"         // DeleteEvent

#include "vtkActor.h"                          // the actor given to the effects
#include "vtkCamera.h"                         // the projection, for V from the pixel
#include "vtkCellArray.h"                      // the triangles in strips
#include "vtkFXCommonFunctions.h"              // GLSL: vtkfxSafeNormalize
#include "vtkFXEffect.h"                       // the effects
#include "vtkFXMeshTurns.h"                    // DrawScale: the mesh's spans
#include "vtkFXTriangleCopyGS.h"               // GLSL: the geometry shader for triangle copies
#include "vtkInformation.h"                    // the actor's property keys
#include "vtkInformationIntegerKey.h"          // MapperMergesEffects
#include "vtkInformationObjectBaseVectorKey.h" // RenderPasses()
#include "vtkMath.h"                           // AreBoundsInitialized
#include "vtkMatrix3x3.h"                      // GetKeyMatrices
#include "vtkMatrix4x4.h"                      // the actor's transform mirrors or not
#include "vtkNew.h"                            // matrices
#include "vtkObjectFactory.h"                  // for vtkStandardNewMacro
#include "vtkOpenGLCamera.h"                   // the projection VTK draws with
#include "vtkOpenGLPolyDataMapper.h"           // the polydata drawn now (CurrentInput)
#include "vtkPointData.h"                      // does the input have point normals
#include "vtkPolyData.h"                       // the mapper's input
#include "vtkPolyDataMapper.h"                 // the mapper's input
#include "vtkProperty.h"                       // flat interpolation drops normals
#include "vtkRenderWindow.h"                   // whose context is current
#include "vtkRenderer.h"                       // the renderer drawing the actor, for its camera
#include "vtkShader.h"                         // the trial compile
#include "vtkShaderProgram.h"                  // Substitute, uniforms
#include "vtkVersionMacros.h"                  // the VTK the shader reading is checked against
#include "vtk_glew.h"                          // the viewport

#include <algorithm>  // std::find
#include <cmath>      // std::asin
#include <functional> // std::hash
#include <sstream>    // code and messages

vtkStandardNewMacro(vtkFXEffectStack);
vtkInformationKeyMacro(vtkFXEffectStack, MapperMergesEffects, Integer);

namespace
{
// The VTK whose generated shaders ReadVTKShaders was written for.
const char* const WrittenForVTK = "9.1";

// A vtkfx mapper calls the stack's merge itself, with its own effects first.
bool MergedByMapper(vtkAbstractMapper* mapper)
{
  vtkInformation* info = mapper ? mapper->GetInformation() : nullptr;
  return info && info->Has(vtkFXEffectStack::MapperMergesEffects());
}

// The polydata the mapper draws now: VTK's CurrentInput, which composite mappers' helpers
// (vtkCompositePolyDataMapper2, ParaView's surfaces) set to each block while their own
// GetInput() is empty; a plain mapper's input otherwise.
vtkPolyData* DrawnPolyData(vtkAbstractMapper* mapper)
{
  if (auto* opengl = vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    if (opengl->CurrentInput)
    {
      return opengl->CurrentInput;
    }
  }
  auto* polyMapper = vtkPolyDataMapper::SafeDownCast(mapper);
  return polyMapper ? polyMapper->GetInput() : nullptr;
}

// The renderer drawing `holder` now. VTK's render-pass hook does not pass it,
// but a renderer is a consumer of the props it holds (vtkViewport::
// AddViewProp). A prop in several renderers: one of the window whose context
// is current, whose viewport is GL's now (by size alone inside a framebuffer
// pass, which draws at its own origin).
vtkRenderer* RendererDrawing(vtkProp* holder)
{
  std::vector<vtkRenderer*> renderers, all;
  for (int c = 0; holder && c < holder->GetNumberOfConsumers(); ++c)
  {
    if (auto* r = vtkRenderer::SafeDownCast(holder->GetConsumer(c)))
    {
      all.push_back(r);
      if (r->GetRenderWindow() && r->GetRenderWindow()->IsCurrent())
      {
        renderers.push_back(r);
      }
    }
  }
  if (renderers.empty())
  {
    renderers = all;
  }
  if (renderers.size() <= 1)
  {
    return renderers.empty() ? nullptr : renderers[0];
  }
  GLint viewport[4] = { 0, 0, 0, 0 };
  glGetIntegerv(GL_VIEWPORT, viewport);
  int bySize = -1;
  for (size_t k = 0; k < renderers.size(); ++k)
  {
    int w, h, x, y;
    renderers[k]->GetTiledSizeAndOrigin(&w, &h, &x, &y);
    if (w == viewport[2] && h == viewport[3])
    {
      if (x == viewport[0] && y == viewport[1])
      {
        return renderers[k];
      }
      bySize = bySize == -1 ? static_cast<int>(k) : bySize;
    }
  }
  return renderers[bySize >= 0 ? bySize : 0];
}

// The projection VTK draws `renderer`'s props with (view to clip, VTK's row
// order), or null.
vtkMatrix4x4* DrawnProjection(vtkRenderer* renderer, vtkMatrix4x4* projection)
{
  auto* camera = renderer ? vtkOpenGLCamera::SafeDownCast(renderer->GetActiveCamera()) : nullptr;
  if (!camera)
  {
    return nullptr;
  }
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* normals;
  camera->GetKeyMatrices(renderer, wcvc, normals, vcdc, wcdc); // transposed, for GL
  vtkMatrix4x4::Transpose(vcdc, projection);
  return projection;
}

// V from the pixel: under a projection whose view rays all pass through the
// eye at the view-space origin (VTK's perspective camera, window centre and
// off-axis frustum included) or are all parallel to z, the direction to the
// viewer at window pixel (x, y) is (a x + b, c y + d, 1), or (0, 0, 1). False
// for other projections (view shear, stereo, an explicit matrix that mixes x
// and y): there V needs the position.
bool PixelRay(const vtkMatrix4x4* p, const GLint viewport[4], float ray[4])
{
  auto e = [p](int i, int j) { return p->GetElement(i, j); };
  if (e(0, 1) != 0.0 || e(1, 0) != 0.0 || e(3, 0) != 0.0 || e(3, 1) != 0.0)
  {
    return false;
  }
  if (e(3, 2) == 0.0 && e(3, 3) != 0.0)
  {
    ray[0] = ray[1] = ray[2] = ray[3] = 0.0f; // parallel: the view direction
    return true;
  }
  if (e(3, 2) >= 0.0 || e(3, 3) != 0.0 || e(0, 3) != 0.0 || e(1, 3) != 0.0 || e(0, 0) == 0.0 ||
    e(1, 1) == 0.0 || viewport[2] <= 0 || viewport[3] <= 0)
  {
    return false;
  }
  // clip w = -w z (VTK: w = 1), so x_ndc = -(p00 x / z + p02) with p = P / w, and
  // V ~ -(x, y, z) ~ (x / z, y / z, 1) = (-(x_ndc + p02) / p00, -(y_ndc + p12) / p11, 1)
  const double w = -e(3, 2);
  const double p00 = e(0, 0) / w, p02 = e(0, 2) / w, p11 = e(1, 1) / w, p12 = e(1, 2) / w;
  // xn = 2 (x - x0) / width - 1
  ray[0] = static_cast<float>(-2.0 / (viewport[2] * p00));
  ray[1] = static_cast<float>((2.0 * viewport[0] / viewport[2] + 1.0 - p02) / p00);
  ray[2] = static_cast<float>(-2.0 / (viewport[3] * p11));
  ray[3] = static_cast<float>((2.0 * viewport[1] / viewport[3] + 1.0 - p12) / p11);
  return true;
}

// The renderer drawing `actor`, the projection it draws with and its
// viewport (x, y, width, height), or null.
vtkRenderer* DrawnView(vtkActor* actor, vtkMatrix4x4* projection, GLint viewport[4])
{
  vtkRenderer* renderer = RendererDrawing(actor);
  if (!renderer || !DrawnProjection(renderer, projection))
  {
    return nullptr;
  }
  renderer->GetTiledSizeAndOrigin(&viewport[2], &viewport[3], &viewport[0], &viewport[1]);
  return renderer;
}

// The actor's triangles over the pixels its bounds cover on screen, or 0
// (no triangles, no bounds, a corner behind the eye).
double TrianglesPerPixel(
  vtkActor* actor, vtkRenderer* renderer, vtkMatrix4x4* projection, const GLint viewport[4])
{
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  vtkPolyData* input = mapper ? mapper->GetInput() : nullptr;
  if (!input)
  {
    return 0.0;
  }
  vtkCellArray* strips = input->GetStrips();
  const double triangles = static_cast<double>(input->GetNumberOfPolys()) +
    static_cast<double>(strips->GetNumberOfConnectivityIds() - 2 * strips->GetNumberOfCells());
  const double* b = actor->GetBounds();
  if (triangles <= 0 || !b || !vtkMath::AreBoundsInitialized(b))
  {
    return 0.0;
  }
  vtkNew<vtkMatrix4x4> worldToClip;
  vtkMatrix4x4::Multiply4x4(
    projection, renderer->GetActiveCamera()->GetViewTransformMatrix(), worldToClip);
  double lo[2] = { static_cast<double>(viewport[2]), static_cast<double>(viewport[3]) };
  double hi[2] = { 0.0, 0.0 };
  for (int k = 0; k < 8; ++k)
  {
    const double corner[4] = { b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)], 1.0 };
    double clip[4];
    worldToClip->MultiplyPoint(corner, clip);
    if (!(clip[3] > 0.0))
    {
      return 0.0;
    }
    for (int i = 0; i < 2; ++i)
    {
      const double pixel = (clip[i] / clip[3] + 1.0) * 0.5 * viewport[2 + i];
      lo[i] = std::min(lo[i], std::max(pixel, 0.0));
      hi[i] = std::max(hi[i], std::min(pixel, static_cast<double>(viewport[2 + i])));
    }
  }
  return triangles / std::max(1.0, (hi[0] - lo[0]) * (hi[1] - lo[1]));
}

// Whether the stack should compute V from the pixel for `actor` now (when
// the effects need no position: PlanSharedValues decides); `always`: if the
// projection allows it. On llvmpipe that costs more per fragment than
// interpolating the view-space position, and saves the position's three
// varyings a triangle: it pays where triangles are smaller than pixels (bench
// rows "silhouette sphere", issue 14). The density is the actor's triangles
// over the pixels its bounds cover; `now`, the current choice, gives a band
// (2 to 4 triangles a pixel) in which a mesh near the threshold keeps its
// shader.
bool ViewFromPixelPays(vtkActor* actor, bool now, bool always)
{
  vtkNew<vtkMatrix4x4> projection;
  GLint viewport[4] = { 0, 0, 0, 0 };
  float ray[4];
  vtkRenderer* renderer = DrawnView(actor, projection, viewport);
  if (!renderer || !PixelRay(projection, viewport, ray))
  {
    return false;
  }
  return always || TrianglesPerPixel(actor, renderer, projection, viewport) >= (now ? 2.0 : 4.0);
}

// The actor's transform as a similarity (rotation, mirror, uniform scale):
// its scale, or 0 if it is none (angles between normals then change).
double SimilarityScale(vtkActor* actor)
{
  vtkMatrix4x4* m = actor->GetMatrix();
  double c[3][3];
  for (int j = 0; j < 3; ++j)
  {
    for (int i = 0; i < 3; ++i)
    {
      c[j][i] = m->GetElement(i, j);
    }
  }
  const double s2 = vtkMath::Dot(c[0], c[0]);
  const double tolerance = 1e-9 * s2;
  for (int j = 0; j < 3; ++j)
  {
    for (int k = j; k < 3; ++k)
    {
      const double expected = j == k ? s2 : 0.0;
      if (!(std::abs(vtkMath::Dot(c[j], c[k]) - expected) <= tolerance))
      {
        return 0.0;
      }
    }
  }
  return std::sqrt(s2);
}

// vtkFXShaderCode::DrawScale of `actor` now. The normals' and the edges'
// spans are measured (once per mesh) only where the mesh is fine enough on
// screen for an effect to interpolate: at least half a triangle a pixel.
vtkFXShaderCode::DrawScale MeasureDrawScale(vtkActor* actor, vtkfx::MeshTurnsCache& cache)
{
  vtkFXShaderCode::DrawScale scale;
  vtkNew<vtkMatrix4x4> projection;
  GLint viewport[4] = { 0, 0, 0, 0 };
  vtkRenderer* renderer = DrawnView(actor, projection, viewport);
  if (!renderer)
  {
    return scale;
  }
  scale.TrianglesPerPixel = TrianglesPerPixel(actor, renderer, projection, viewport);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  const double similarity = SimilarityScale(actor);
  if (scale.TrianglesPerPixel < 0.5 || !mapper || similarity <= 0.0)
  {
    return scale;
  }
  const vtkfx::MeshTurns& turns = cache.Get(mapper->GetInput());
  if (actor->GetProperty()->GetInterpolation() != VTK_FLAT)
  {
    scale.NormalTurn = turns.NormalTurn;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  if (camera->GetParallelProjection())
  {
    scale.ViewTurn = 0.0;
    return scale;
  }
  // the eye's distance to the bounds bounds its distance to every triangle
  const double* b = actor->GetBounds();
  const double* eye = camera->GetPosition();
  double distance2 = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    const double outside = std::max({ b[2 * i] - eye[i], 0.0, eye[i] - b[2 * i + 1] });
    distance2 += outside * outside;
  }
  const double chord = turns.LongestEdge * similarity / (2.0 * std::sqrt(distance2));
  if (chord < 1.0) // else the eye is in the bounds or next to a triangle: pi
  {
    scale.ViewTurn = 2.0 * std::asin(chord);
  }
  return scale;
}

// The private tags, each inserted on a line of its own next to a VTK tag.
const char* const VertexDec = "//VTKFX::Dec";
const char* const VertexImpl = "//VTKFX::Impl";
const char* const FragmentDec = "//VTKFX::Dec";
const char* const FragmentUniformFlow = "//VTKFX::UniformFlow::Impl";
const char* const FragmentEarly = "//VTKFX::Early::Impl";
const char* const FragmentPreLight = "//VTKFX::PreLight::Impl";
const char* const FragmentPostLight = "//VTKFX::PostLight::Impl";
const char* const FragmentFinal = "//VTKFX::Final::Impl";
const char* const GeometryDec = "//VTKFX::Dec";
const char* const GeometryImpl = "//VTKFX::Impl";
const char* const GeometryCopyImpl = "//VTKFX::CopyImpl";

bool Has(const std::string& source, const std::string& text)
{
  return source.find(text) != std::string::npos;
}

// Inserts `tag` on its own line before or after VTK's `anchor`.
bool InsertTag(std::string& source, const std::string& anchor, const char* tag, bool after)
{
  const std::string replacement = after ? anchor + "\n" + tag : std::string(tag) + "\n" + anchor;
  return vtkShaderProgram::Substitute(source, anchor, replacement, false);
}

// Replaces a private tag with code, or removes the tag and its line break.
void FillTag(std::string& source, const char* tag, const std::string& code)
{
  if (code.empty())
  {
    if (!vtkShaderProgram::Substitute(source, std::string("\n") + tag, "", false))
    {
      vtkShaderProgram::Substitute(source, std::string(tag) + "\n", "", false);
    }
    return;
  }
  vtkShaderProgram::Substitute(source, tag, code, false);
}

void RemoveAllTags(std::string& vs, std::string& gs, std::string& fs)
{
  for (const char* tag : { VertexDec, VertexImpl })
  {
    FillTag(vs, tag, "");
  }
  for (const char* tag : { FragmentDec, FragmentUniformFlow, FragmentEarly, FragmentPreLight,
         FragmentPostLight, FragmentFinal })
  {
    FillTag(fs, tag, "");
  }
  for (const char* tag : { GeometryDec, GeometryImpl })
  {
    FillTag(gs, tag, "");
  }
  if (Has(gs, GeometryCopyImpl))
  {
    gs.clear(); // the stack's own geometry shader goes with the effects
  }
}

// What the shader cache does last (vtkOpenGLShaderCache::ReplaceShaderValues
// in VTK 9.1), so that the trial compile sees what the driver will see.
std::string FinalSource(std::string source, vtkShader::Type type, bool geometryShader)
{
  std::string version = "#version 150\n#define highp\n#define mediump\n#define lowp\n";
  if (type == vtkShader::Vertex)
  {
    version += "#define attribute in\n#define varying out\n";
  }
  else if (type == vtkShader::Fragment)
  {
    version += "#define varying in\n#define texelFetchBuffer texelFetch\n"
               "#define texture1D texture\n#define texture2D texture\n#define texture3D texture\n";
  }
  vtkShaderProgram::Substitute(source, "//VTK::System::Dec", version, false);
  if (type == vtkShader::Fragment)
  {
    if (geometryShader)
    {
      vtkShaderProgram::Substitute(source, "VSOut", "GSOut", true);
    }
    std::string outputs;
    for (int i = 0; Has(source, "gl_FragData[" + std::to_string(i) + "]"); ++i)
    {
      const std::string name = "fragOutput" + std::to_string(i);
      vtkShaderProgram::Substitute(source, "gl_FragData[" + std::to_string(i) + "]", name, true);
      outputs += "out vec4 " + name + ";\n";
    }
    vtkShaderProgram::Substitute(source, "//VTK::Output::Dec", outputs, false);
  }
  return source;
}

// The uniform prefix of the i-th enabled effect, made once: SetShaderParameters
// runs on every draw.
const std::string& Prefix(size_t i)
{
  static std::vector<std::string> prefixes;
  while (prefixes.size() <= i)
  {
    prefixes.push_back("vtkfx" + std::to_string(prefixes.size()) + "_");
  }
  return prefixes[i];
}

// The uniforms of the shared values (vtkFXShaderCode's Require flags).
void SetSharedUniforms(vtkShaderProgram* program, vtkActor* actor)
{
  if (program->IsUniformUsed("vtkfxMirrored"))
  {
    program->SetUniformi("vtkfxMirrored", actor && actor->GetMatrix()->Determinant() < 0.0 ? 1 : 0);
  }
  if (program->IsUniformUsed("vtkfxViewport"))
  {
    GLint v[4] = { 0, 0, 1, 1 };
    glGetIntegerv(GL_VIEWPORT, v); // the renderer's, set before its props draw
    const float size[2] = { static_cast<float>(std::max(v[2], 1)),
      static_cast<float>(std::max(v[3], 1)) };
    program->SetUniform2f("vtkfxViewport", size);
  }
}

std::string Declare(const std::string& source, const std::string& declaration)
{
  // VTK declares e.g. "uniform mat4 MCVCMatrix;" only when it needs it.
  return Has(source, declaration) ? std::string() : declaration + "\n";
}
}

//------------------------------------------------------------------------------
vtkFXEffectStack::vtkFXEffectStack()
  : MeshTurns(new vtkfx::MeshTurnsCache)
{
  this->ListTime.Modified();
}

//------------------------------------------------------------------------------
vtkFXEffectStack::~vtkFXEffectStack()
{
  this->RemoveAllEffects();
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::Find(vtkProp* prop)
{
  vtkInformation* info = prop ? prop->GetPropertyKeys() : nullptr;
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return nullptr;
  }
  const int n = info->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < n; ++i)
  {
    if (auto* stack =
          vtkFXEffectStack::SafeDownCast(info->Get(vtkOpenGLRenderPass::RenderPasses(), i)))
    {
      return stack;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
vtkFXEffectStack* vtkFXEffectStack::For(vtkActor* actor)
{
  if (!actor)
  {
    vtkGenericWarningMacro(<< "vtkFXEffectStack::For: no actor given");
    return nullptr;
  }
  if (vtkFXEffectStack* existing = vtkFXEffectStack::Find(actor))
  {
    return existing;
  }
  vtkInformation* info = actor->GetPropertyKeys();
  if (!info)
  {
    vtkNew<vtkInformation> keys;
    actor->SetPropertyKeys(keys);
    info = keys;
  }
  vtkNew<vtkFXEffectStack> stack;
  stack->Owner = actor;
  info->Append(vtkOpenGLRenderPass::RenderPasses(), stack);
  // VTK 9.1's vtkInformationObjectBaseVectorKey::Append takes two references;
  // Remove(info, value) gives both back, but destroying the information gives
  // back one, so a stack left on a dying actor leaked (LeakSanitizer). The
  // stack takes itself off when the actor goes, if no other prop shares the
  // actor's keys (vtkProp::ShallowCopy shares them).
  vtkNew<vtkCallbackCommand> release;
  release->SetClientData(stack);
  release->SetCallback([](vtkObject* caller, unsigned long, void* self, void*) {
    vtkInformation* keys = static_cast<vtkProp*>(caller)->GetPropertyKeys();
    if (keys && keys->GetReferenceCount() == 1)
    {
      keys->Remove(vtkOpenGLRenderPass::RenderPasses(), static_cast<vtkFXEffectStack*>(self));
    }
  });
  stack->OwnerObserver = actor->AddObserver(vtkCommand::DeleteEvent, release);
  actor->Modified();
  return stack;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Detach(vtkActor* actor)
{
  vtkFXEffectStack* stack = vtkFXEffectStack::Find(actor);
  if (!stack)
  {
    return;
  }
  actor->RemoveObserver(stack->OwnerObserver); // the stack leaves by Remove, balanced
  stack->OwnerObserver = 0;
  vtkInformation* info = actor->GetPropertyKeys();
  info->Remove(vtkOpenGLRenderPass::RenderPasses(), stack);
  if (info->Length(vtkOpenGLRenderPass::RenderPasses()) == 0)
  {
    info->Remove(vtkOpenGLRenderPass::RenderPasses());
  }
  actor->Modified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::ListModified()
{
  this->ListTime.Modified();
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::AddEffect(vtkFXEffect* effect)
{
  this->InsertEffect(this->GetNumberOfEffects(), effect);
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::InsertEffect(int index, vtkFXEffect* effect)
{
  if (!effect)
  {
    vtkErrorMacro(<< "InsertEffect: no effect given");
    return;
  }
  effect->Register(this);
  this->RemoveEffect(effect);
  index = std::max(0, std::min(index, this->GetNumberOfEffects()));
  this->Effects.insert(this->Effects.begin() + index, effect);
  this->ListModified();
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::RemoveEffect(vtkFXEffect* effect)
{
  auto it = std::find(this->Effects.begin(), this->Effects.end(), effect);
  if (it != this->Effects.end())
  {
    this->Effects.erase(it);
    effect->UnRegister(this);
    this->ListModified();
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::RemoveAllEffects()
{
  while (!this->Effects.empty())
  {
    this->RemoveEffect(this->Effects.back());
  }
}

//------------------------------------------------------------------------------
vtkFXEffect* vtkFXEffectStack::GetEffect(int index) const
{
  return index >= 0 && index < this->GetNumberOfEffects() ? this->Effects[index] : nullptr;
}

//------------------------------------------------------------------------------
std::vector<vtkFXEffect*> vtkFXEffectStack::EnabledEffects() const
{
  std::vector<vtkFXEffect*> enabled;
  for (vtkFXEffect* effect : this->Effects)
  {
    if (effect->GetEnabled())
    {
      enabled.push_back(effect);
    }
  }
  return enabled;
}

//------------------------------------------------------------------------------
std::vector<vtkFXEffect*> vtkFXEffectStack::ActiveEffects(vtkActor* actor)
{
  std::vector<vtkFXEffect*> active;
  bool hides = false;
  for (vtkFXEffect* effect : this->EnabledEffects())
  {
    if (!actor || !effect->IsIdle(actor))
    {
      active.push_back(effect);
      hides = hides || (actor && effect->HidesActor(actor));
    }
  }
  const bool pixel = actor && !active.empty() && this->ViewFromPixelPossible &&
    this->ViewVectorSource != InterpolatedViewVector &&
    ViewFromPixelPays(actor, this->ViewFromPixel, this->ViewVectorSource == PixelViewVector);
  // the effects that may interpolate their values on fine meshes weigh the
  // actor's scale on screen; the scale is measured only for them
  std::vector<bool> perVertex(active.size(), false);
  bool measured = false;
  vtkFXShaderCode::DrawScale scale;
  for (size_t i = 0; actor && i < active.size(); ++i)
  {
    if (active[i]->UsesDrawScale())
    {
      if (!measured)
      {
        scale = MeasureDrawScale(actor, *this->MeshTurns);
        measured = true;
      }
      perVertex[i] = active[i]->InterpolatesPerVertex(actor, scale, this->PerVertex(active[i]));
    }
  }
  if (active != this->LastActive || hides != this->LastHides || pixel != this->ViewFromPixel ||
    perVertex != this->LastPerVertex)
  {
    // the code changes with the set: the mapper rebuilds (or finds the
    // shader in its cache) once, not every frame
    this->LastActive = active;
    this->LastHides = hides;
    this->ViewFromPixel = pixel;
    this->LastPerVertex = perVertex;
    this->ActiveTime.Modified();
  }
  return active;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PerVertex(vtkFXEffect* effect) const
{
  auto at = std::find(this->LastActive.begin(), this->LastActive.end(), effect);
  return at != this->LastActive.end() &&
    this->LastPerVertex[static_cast<size_t>(at - this->LastActive.begin())];
}

//------------------------------------------------------------------------------
vtkMTimeType vtkFXEffectStack::GetShaderStageMTime()
{
  if (auto* owner = vtkActor::SafeDownCast(this->Owner))
  {
    this->ActiveEffects(owner); // before each draw: an effect may have become idle
  }
  vtkMTimeType time = std::max(this->ListTime.GetMTime(), this->ActiveTime.GetMTime());
  for (vtkFXEffect* effect : this->Effects)
  {
    time = std::max(time, effect->GetCodeMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
vtkActor* vtkFXEffectStack::ActorFor(vtkProp* prop) const
{
  // a vtkFollower's device actor is drawn for the stack's owner
  auto* owner = vtkActor::SafeDownCast(this->Owner);
  return owner ? owner : vtkActor::SafeDownCast(prop);
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Render(const vtkRenderState*)
{
  vtkErrorMacro(<< "a vtkFXEffectStack belongs to an actor (vtkFXEffectStack::For(actor)), "
                   "not to vtkRenderer::SetPass");
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PreReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!MergedByMapper(mapper))
  {
    this->Pre(this->ActiveEffects(this->ActorFor(prop)), vs, gs, fs, mapper, prop);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Pre(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (effects.empty())
  {
    return; // VTK's own shaders, untouched
  }
  // A copy of every triangle needs a geometry shader taking triangles: only
  // for surfaces of polygons alone (VTK draws lines, vertices, wireframes and
  // edges with the same templates, or with its own geometry shader).
  auto* actor = vtkActor::SafeDownCast(prop);
  vtkPolyData* input = DrawnPolyData(mapper);
  if (gs.empty() && actor && input)
  {
    bool copy = false;
    for (vtkFXEffect* effect : effects)
    {
      copy = copy || effect->GetDrawsTriangleCopy(actor, input);
    }
    vtkProperty* property = actor->GetProperty();
    const bool trianglesOnly = input->GetNumberOfVerts() == 0 && input->GetNumberOfLines() == 0 &&
      property->GetRepresentation() == VTK_SURFACE && !property->GetEdgeVisibility() &&
      !property->GetVertexVisibility();
    if (copy && trianglesOnly)
    {
      gs = vtkFXTriangleCopyGS;
    }
  }
  bool ok = InsertTag(vs, "//VTK::CustomUniforms::Dec", VertexDec, true) &&
    InsertTag(vs, "//VTK::CustomEnd::Impl", VertexImpl, false) &&
    InsertTag(fs, "//VTK::CustomUniforms::Dec", FragmentDec, true) &&
    InsertTag(fs, "//VTK::UniformFlow::Impl", FragmentUniformFlow, true) &&
    InsertTag(fs, FragmentUniformFlow, FragmentEarly, true) &&
    InsertTag(fs, "//VTK::Light::Impl", FragmentPreLight, false) &&
    InsertTag(fs, "//VTK::Light::Impl", FragmentPostLight, true) &&
    // after VTK applies its texture (TCoord::Impl comes after Light::Impl in VTK 9.1 to 9.3)
    (InsertTag(fs, "//VTK::TCoord::Impl", FragmentFinal, true) ||
      InsertTag(fs, FragmentPostLight, FragmentFinal, true));
  if (ok && !gs.empty())
  {
    ok = InsertTag(gs, "//VTK::Output::Dec", GeometryDec, true) &&
      InsertTag(gs, "//VTK::Picking::Impl", GeometryImpl, true);
  }
  if (!ok)
  {
    vtkErrorMacro(<< "the actor's shader templates lack VTK's tags (replaced whole by a "
                     "vtkShaderProperty?): its effects are left out");
    RemoveAllTags(vs, gs, fs);
  }
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::PostReplaceShaderValues(
  std::string& vs, std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!MergedByMapper(mapper))
  {
    this->Post(this->ActiveEffects(this->ActorFor(prop)), vs, gs, fs, mapper, prop);
  }
  return true;
}

//------------------------------------------------------------------------------
// Post: the stages of the merge after VTK's replacements.
namespace
{
// What VTK generated for this draw, as the effects and the stack need it.
struct VTKShaders
{
  vtkFXShaderCode::Context Context;
  bool Position = false;      // VTK interpolates vertexVCVSOutput (lit shaders)
  bool Normal = false;        // VTK interpolates normalVCVSOutput (lit, point normals)
  bool ViewFromPixel = false; // V from the pixel pays (ActiveEffects), if the effects allow
};

// Stage 1, the one place that reads the text VTK generated. Written for the
// shaders of VTK 9.1's vtkOpenGLPolyDataMapper; with another VTK it checks
// that what it reads is still there, and says what is not.
bool ReadVTKShaders(const std::string& vs, const std::string& gs, const std::string& fs,
  vtkAbstractMapper* mapper, vtkActor* actor, VTKShaders& out, std::string& problem)
{
  // the variables effects write and read, which every fragment shader VTK
  // 9.1 generates declares (Color::Dec, Light::Impl)
  for (const char* needed :
    { "vec3 ambientColor", "vec3 diffuseColor", "float opacity", "gl_FragData[0] =" })
  {
    if (!Has(fs, needed))
    {
      problem = std::string("VTK's fragment shader has no \"") + needed + "\"";
      return false;
    }
  }
  vtkFXShaderCode::Context& context = out.Context;
  // VTK 9.1 may declare light uniforms for unlit actors too; the specular
  // material appears only when it computes lighting
  context.Lit =
    Has(fs, "uniform vec3 lightColor0") && Has(fs, "uniform float specularPowerUniform;");
  context.GeometryShader = !gs.empty();
  while (Has(fs, "uniform vec3 lightColor" + std::to_string(context.NumberOfLights) + ";"))
  {
    ++context.NumberOfLights;
  }
  context.LightComplexity = !context.Lit         ? 0
    : Has(fs, "uniform vec3 lightPositionVC0;")  ? 3
    : Has(fs, "uniform vec3 lightDirectionVC0;") ? 2
                                                 : 1;
  // Color::Impl: a colour texture or cell scalars in texColor, point scalars
  // in vertexColorVSOutput (renamed by the cache with a geometry shader)
  context.ScalarColor = Has(fs, "vec4 texColor =") ? "texColor"
    : Has(fs, "vertexColorVSOutput.rgb;")          ? "vertexColorVSOutput"
                                                   : "";
  context.Edges = Has(fs, "float emix =");
  context.TriangleCopy = Has(gs, GeometryCopyImpl);
  vtkPolyData* input = DrawnPolyData(mapper);
  context.PointNormals = input && input->GetPointData()->GetNormals() &&
    !(actor && actor->GetProperty()->GetInterpolation() == VTK_FLAT);
  vtkDataArray* tangents = input ? input->GetPointData()->GetTangents() : nullptr;
  context.PointTangents = tangents && tangents->IsA("vtkFloatArray") &&
    tangents->GetNumberOfComponents() == 3; // what VTK 9.1's VBO takes as tangentMC
  // lit shaders already interpolate the view-space position and normal
  out.Position = Has(vs, "out vec4 vertexVCVSOutput;") && Has(fs, "in vec4 vertexVCVSOutput;");
  out.Normal = context.PointNormals && Has(vs, "out vec3 normalVCVSOutput;") &&
    Has(fs, "in vec3 normalVCVSOutput;");
  // VTK 9.1 negates its normal on back faces
  context.NormalFlippedOnBackFaces = out.Normal;
  context.PositionVC = out.Position ? "vertexVCVSOutput.xyz" : "vtkfxPositionVCVSOutput";
  return true;
}

// Stage 2: every effect's code, in order, and what the merged code asks for.
// The fragment shader needs N (V) where an effect asks for it other than in
// the vertex shader alone (vtkFXShaderCode::VertexValuesOnly).
struct FragmentNeeds
{
  bool Normal = false, View = false;
};

vtkFXShaderCode CollectCode(const std::vector<vtkFXEffect*>& effects,
  const std::vector<bool>& perVertex, vtkFXShaderCode::Context context, std::string& names,
  FragmentNeeds& fragment)
{
  vtkFXShaderCode merged;
  for (size_t i = 0; i < effects.size(); ++i)
  {
    context.Prefix = Prefix(i);
    context.PerVertex = perVertex[i];
    vtkFXShaderCode code;
    effects[i]->GetShaderCode(context, code);
    if (!(code.VertexValuesOnly && code.RequireVertexValues))
    {
      fragment.Normal = fragment.Normal || code.RequireNormal || code.RequireSeenNormal;
      fragment.View = fragment.View || code.RequireView || code.RequireSeenNormal;
    }
    merged.Append(code);
    names += (i ? ", " : "") + std::string(effects[i]->GetEffectName());
  }
  if (merged.RequireSeenNormal)
  {
    merged.RequireNormal = merged.RequireView = merged.RequireSide = true;
  }
  return merged;
}

// Stage 3: how the shared values are had, from VTK's values or the stack's.
struct SharedValues
{
  bool FragmentNormal;        // the fragment shader has vtkfxN
  bool FragmentView;          // ... and vtkfxV
  bool NormalVarying;         // the normal is interpolated (point normals)
  bool VertexNormal;          // the vertex shader reads the point normal
  bool ViewFromPixelPossible; // the effects need V alone: V could come from the pixel
  bool ViewFromPixel;         // V from gl_FragCoord (vtkfxPixelRay), not from the position
  bool PositionVarying;       // the view-space position is needed in the fragment shader
  bool VertexPosition;        // the vertex shader computes vtkfxPosVC
  std::string PositionName, NormalName;
  std::vector<vtkFXShaderCode::Varying> Varyings; // the effects' and the stack's own
  std::string Functions;
};

SharedValues PlanSharedValues(
  const vtkFXShaderCode& merged, const FragmentNeeds& fragment, const VTKShaders& vtk)
{
  SharedValues plan;
  const bool pointNormals = vtk.Context.PointNormals;
  plan.FragmentNormal = fragment.Normal;
  plan.FragmentView = fragment.View;
  plan.NormalVarying = fragment.Normal && pointNormals;
  plan.VertexNormal =
    pointNormals && (plan.NormalVarying || (merged.RequireNormal && merged.RequireVertexValues));
  // V alone, and no effect reads the position (Context::PositionVC names the
  // stack's varying where VTK has none): V can come from the pixel
  auto readsPosition = [](const std::string& code) {
    return code.find("vtkfxPositionVC") != std::string::npos;
  };
  bool positionRead = readsPosition(merged.FragmentDeclarations) ||
    readsPosition(merged.FragmentEarly) || readsPosition(merged.FragmentPreLight) ||
    readsPosition(merged.FragmentPostLight) || readsPosition(merged.FragmentFinal) ||
    readsPosition(merged.GeometryCopyImpl);
  for (const auto& function : merged.Functions)
  {
    positionRead = positionRead || readsPosition(function.second);
  }
  plan.ViewFromPixelPossible =
    fragment.View && !merged.RequireVertexValues && !vtk.Position && pointNormals && !positionRead;
  plan.ViewFromPixel = vtk.ViewFromPixel && plan.ViewFromPixelPossible;
  plan.PositionVarying =
    (fragment.View && !plan.ViewFromPixel) || (fragment.Normal && !pointNormals);
  plan.VertexPosition =
    (plan.PositionVarying && !vtk.Position) || (merged.RequireView && merged.RequireVertexValues);
  plan.PositionName = vtk.Position ? "vertexVCVSOutput" : "vtkfxPositionVCVSOutput";
  plan.NormalName = vtk.Normal ? "normalVCVSOutput" : "vtkfxNormalVCVSOutput";
  plan.Varyings = merged.Varyings;
  if (plan.NormalVarying && !vtk.Normal)
  {
    plan.Varyings.push_back({ "vec3", "vtkfxNormalVC" });
  }
  if (plan.PositionVarying && !vtk.Position)
  {
    plan.Varyings.push_back({ "vec3", "vtkfxPositionVC" }); // w is 1: three floats to interpolate
  }
  if (merged.RequireTangent && vtk.Context.PointTangents)
  {
    plan.Varyings.push_back({ "vec3", "vtkfxTangentVC" });
  }
  plan.Functions = std::string(vtkFXCommonFunctions) + "\n";
  for (const auto& function : merged.Functions)
  {
    plan.Functions += function.second + "\n";
  }
  return plan;
}

// The code the tags receive.
struct TagCode
{
  std::string VertexDec, VertexImpl;
  std::string FragmentDec, FragmentFlow, FragmentEarly, FragmentPreLight, FragmentPostLight,
    FragmentFinal;
  std::string GeometryDec, GeometryImpl, GeometryCopyImpl;
};

// Stage 4: the vertex shader.
void EmitVertex(const std::string& vs, const vtkFXShaderCode& merged, const VTKShaders& vtk,
  const SharedValues& plan, const std::string& names, TagCode& tags)
{
  std::ostringstream dec, impl;
  dec << "// vtkfx: " << names << "\n";
  if (plan.VertexPosition || merged.RequireModelFromView)
  {
    dec << Declare(vs, "uniform mat4 MCVCMatrix;");
  }
  if (merged.RequireView && merged.RequireVertexValues)
  {
    dec << Declare(vs, "uniform int cameraParallel;");
  }
  if (plan.VertexNormal && !vtk.Normal)
  {
    dec << Declare(vs, "in vec3 normalMC;") << Declare(vs, "uniform mat3 normalMatrix;");
  }
  const bool tangents = merged.RequireTangent && vtk.Context.PointTangents;
  if (tangents)
  {
    dec << Declare(vs, "in vec3 tangentMC;")
        << (plan.VertexNormal && !vtk.Normal ? "" : Declare(vs, "uniform mat3 normalMatrix;"));
  }
  if (merged.RequireViewport && merged.RequireVertexValues)
  {
    dec << "uniform vec2 vtkfxViewport; // the viewport's size in pixels\n";
  }
  for (const auto& v : plan.Varyings)
  {
    dec << "out " << v.Type << " " << v.Name << "VSOutput;\n";
  }
  dec << plan.Functions << merged.VertexDeclarations;
  impl << "  // vtkfx: " << names << "\n";
  if (plan.VertexPosition)
  {
    impl << (vtk.Position ? "  vec4 vtkfxPosVC = vertexVCVSOutput;\n"
                          : "  vec4 vtkfxPosVC = MCVCMatrix * vertexMC;\n");
  }
  if (plan.PositionVarying && !vtk.Position)
  {
    impl << "  vtkfxPositionVCVSOutput = vtkfxPosVC.xyz;\n";
  }
  if (plan.NormalVarying && !vtk.Normal)
  {
    impl << "  vtkfxNormalVCVSOutput = normalMatrix * normalMC;\n";
  }
  if (tangents)
  {
    impl << "  vtkfxTangentVCVSOutput = normalMatrix * tangentMC; // as VTK turns tangents\n";
  }
  if (merged.RequireNormal && merged.RequireVertexValues)
  {
    const std::string normal =
      plan.NormalVarying || vtk.Normal ? plan.NormalName : "(normalMatrix * normalMC)";
    impl << (plan.VertexNormal ? "  vec3 vtkfxN = " + normal +
          ";\n"
          "  bool vtkfxHasN = vtkfxSafeNormalize(vtkfxN);\n"
                               : "  vec3 vtkfxN = vec3(0.0, 0.0, 1.0);\n"
                                 "  bool vtkfxHasN = false; // no point normals\n");
  }
  if (merged.RequireView && merged.RequireVertexValues)
  {
    // under parallel projection the viewer is along +z, not at the camera position
    impl << "  vec3 vtkfxV = (cameraParallel == 1) ? vec3(0.0, 0.0, 1.0) : -vtkfxPosVC.xyz;\n"
            "  bool vtkfxHasV = vtkfxSafeNormalize(vtkfxV);\n";
  }
  if (merged.RequireModelFromView)
  {
    // VBO shift and scale included: MCVCMatrix holds them
    impl << "  mat3 vtkfxMCFromVC = inverse(mat3(MCVCMatrix));\n";
  }
  impl << merged.VertexImpl;
  tags.VertexDec = dec.str();
  tags.VertexImpl = impl.str();
}

// Stage 5: the fragment shader.
void EmitFragment(const std::string& fs, const vtkFXShaderCode& merged, const VTKShaders& vtk,
  const SharedValues& plan, const std::string& names, TagCode& tags)
{
  const vtkFXShaderCode::Context& context = vtk.Context;
  std::ostringstream dec, flow, early, pre;
  dec << "// vtkfx: " << names << "\n";
  if (plan.ViewFromPixel)
  {
    dec << "uniform vec4 vtkfxPixelRay; // V = (x a + b, y c + d, 1) at pixel (x, y)\n";
  }
  else if (plan.FragmentView)
  {
    dec << Declare(fs, "uniform int cameraParallel;");
  }
  if (merged.RequireSide)
  {
    dec << "uniform int vtkfxMirrored; // the actor's transform mirrors: winding reversed\n";
  }
  if (merged.RequireViewport)
  {
    dec << "uniform vec2 vtkfxViewport; // the viewport's size in pixels\n";
  }
  for (const auto& v : plan.Varyings)
  {
    dec << "in " << v.Type << " " << v.Name << "VSOutput;\n";
  }
  if (context.TriangleCopy)
  {
    dec << "flat in int vtkfxCopyVSOutput; // 1 on the triangle copy\n";
  }
  if (context.PathMeasurement)
  {
    dec << "uniform int vtkfxMeasuring; // a pass measures the paths through the actor\n";
  }
  dec << plan.Functions << merged.FragmentDeclarations;
  if (plan.FragmentNormal && !context.PointNormals)
  {
    // derivatives only in uniform control flow, before any discard
    flow << "  vec3 vtkfxFdx = dFdx(" << plan.PositionName << ".xyz);\n"
         << "  vec3 vtkfxFdy = dFdy(" << plan.PositionName << ".xyz);\n";
  }
  if (merged.RequireSide)
  {
    early << "  bool vtkfxFront = gl_FrontFacing != (vtkfxMirrored != 0); // the mesh's front\n";
  }
  if (context.PathMeasurement)
  {
    early
      << "  bool vtkfxPathKept = true; // not removed by an effect\n"
         "  bool vtkfxPathEntry = false; // a cap: a back face where the ray enters what is kept\n"
         "  float vtkfxPathCut = 0.0; // the share of the ray to here that effects remove\n";
  }
  early << merged.FragmentEarly;
  pre << "  // vtkfx: " << names << "\n";
  if (plan.FragmentNormal)
  {
    pre << (plan.NormalVarying
               ? "  vec3 vtkfxNRaw = " + plan.NormalName + ";\n"
               : std::string("  vec3 vtkfxNRaw = cross(vtkfxFdx, vtkfxFdy); // face normal\n"))
        << "  vec3 vtkfxN = vtkfxNRaw;\n"
           "  bool vtkfxHasN = vtkfxSafeNormalize(vtkfxN);\n";
  }
  if (plan.ViewFromPixel)
  {
    pre << "  vec3 vtkfxVRaw = vec3(gl_FragCoord.xy * vtkfxPixelRay.xz + vtkfxPixelRay.yw, 1.0);\n";
  }
  else if (plan.FragmentView)
  {
    pre << "  vec3 vtkfxVRaw = (cameraParallel == 1) ? vec3(0.0, 0.0, 1.0) : -" << plan.PositionName
        << ".xyz;\n";
  }
  if (plan.FragmentView)
  {
    pre << "  vec3 vtkfxV = vtkfxVRaw;\n"
           "  bool vtkfxHasV = vtkfxSafeNormalize(vtkfxV);\n";
  }
  if (merged.RequireSeenNormal)
  {
    pre << "  vec3 vtkfxNSeen = vtkfxN; // towards the side seen\n";
    if (!context.PointNormals)
    {
      pre << "  if (dot(vtkfxNSeen, vtkfxV) < 0.0) vtkfxNSeen = -vtkfxNSeen; // a face normal\n";
    }
    else if (context.NormalFlippedOnBackFaces)
    {
      pre << "  if (gl_FrontFacing != vtkfxFront) vtkfxNSeen = -vtkfxNSeen; // VTK's flip, "
             "mirrored\n";
    }
    else
    {
      pre << "  if (!vtkfxFront) vtkfxNSeen = -vtkfxNSeen;\n";
    }
    pre << "  if (!vtkfxHasN) vtkfxNSeen = vtkfxV; // no usable normal: facing the viewer\n";
  }
  if (merged.RequireTangent)
  {
    pre << (context.PointTangents ? "  vec3 vtkfxT = vtkfxTangentVCVSOutput; // point tangent\n"
                                  : "  vec3 vtkfxT = vec3(0.0); // no point tangents\n");
  }
  pre << merged.FragmentPreLight;
  tags.FragmentDec = dec.str();
  tags.FragmentFlow = flow.str();
  tags.FragmentEarly = early.str();
  tags.FragmentPreLight = pre.str();
  tags.FragmentPostLight = merged.FragmentPostLight;
  tags.FragmentFinal = merged.FragmentFinal;
}

// Stage 6: the geometry shader (edges shown, or the triangle copy): every
// varying passed through.
void EmitGeometry(
  const vtkFXShaderCode& merged, const VTKShaders& vtk, const SharedValues& plan, TagCode& tags)
{
  std::ostringstream dec, impl;
  for (const auto& v : plan.Varyings)
  {
    dec << "in " << v.Type << " " << v.Name << "VSOutput[];\nout " << v.Type << " " << v.Name
        << "GSOutput;\n";
    impl << "    " << v.Name << "GSOutput = " << v.Name << "VSOutput[i];\n";
  }
  if (vtk.Context.TriangleCopy)
  {
    if (merged.RequireSide)
    {
      dec << "uniform int vtkfxMirrored;\n";
    }
    dec << merged.GeometryDeclarations;
    tags.GeometryCopyImpl = merged.GeometryCopyImpl;
  }
  tags.GeometryDec = dec.str();
  tags.GeometryImpl = impl.str();
}

// Stage 7: the tags filled.
void FillTags(const TagCode& tags, std::string& vs, std::string& gs, std::string& fs)
{
  FillTag(vs, VertexDec, tags.VertexDec);
  FillTag(vs, VertexImpl, tags.VertexImpl);
  FillTag(fs, FragmentDec, tags.FragmentDec);
  FillTag(fs, FragmentUniformFlow, tags.FragmentFlow);
  FillTag(fs, FragmentEarly, tags.FragmentEarly);
  FillTag(fs, FragmentPreLight, tags.FragmentPreLight);
  FillTag(fs, FragmentPostLight, tags.FragmentPostLight);
  FillTag(fs, FragmentFinal, tags.FragmentFinal);
  FillTag(gs, GeometryDec, tags.GeometryDec);
  FillTag(gs, GeometryImpl, tags.GeometryImpl);
  FillTag(gs, GeometryCopyImpl, tags.GeometryCopyImpl);
}
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::Post(const std::vector<vtkFXEffect*>& effects, std::string& vs,
  std::string& gs, std::string& fs, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (effects.empty() || !Has(fs, FragmentPreLight))
  {
    return;
  }
  VTKShaders vtk;
  std::string problem;
  if (!ReadVTKShaders(vs, gs, fs, mapper, vtkActor::SafeDownCast(prop), vtk, problem))
  {
    if (!this->ReportedUnreadable)
    {
      vtkErrorMacro(<< "vtkfx reads the shaders VTK " << WrittenForVTK
                    << " generates, and this VTK (" << VTK_VERSION << ") generated one it cannot "
                    << "read: " << problem << ". The effects on " << prop->GetClassName() << " ("
                    << prop << ") are left out; vtkFXEffectStack's ReadVTKShaders needs updating");
      this->ReportedUnreadable = true;
    }
    RemoveAllTags(vs, gs, fs);
    return;
  }
  std::string names;
  auto* actor = vtkActor::SafeDownCast(prop);
  for (vtkFXEffect* effect : effects)
  {
    if (actor && effect->HidesActor(actor))
    {
      // every pixel removed: every vertex beyond the far plane, nothing rasterized
      FillTag(vs, VertexImpl,
        std::string("  // vtkfx: ") + effect->GetEffectName() +
          " removes all of the actor: not rasterized\n  gl_Position = vec4(0.0, 0.0, 2.0, 1.0);\n");
      FillTag(fs, FragmentEarly, "  discard;\n");
      RemoveAllTags(vs, gs, fs); // and the stack's own geometry shader, if any
      return;
    }
  }
  for (vtkFXEffect* effect : effects)
  {
    vtk.Context.PathMeasurement = vtk.Context.PathMeasurement || effect->MeasuresPaths();
    const char* visibility = effect->GetLightVisibilityFunction();
    if (visibility && vtk.Context.LightVisibility.empty() && vtk.Context.LightComplexity > 0)
    {
      vtk.Context.LightVisibility = visibility;
    }
  }
  vtk.ViewFromPixel = this->ViewFromPixel;
  std::vector<bool> perVertex;
  perVertex.reserve(effects.size());
  for (vtkFXEffect* effect : effects)
  {
    perVertex.push_back(this->PerVertex(effect));
  }
  FragmentNeeds fragment;
  const vtkFXShaderCode merged = CollectCode(effects, perVertex, vtk.Context, names, fragment);
  const SharedValues plan = PlanSharedValues(merged, fragment, vtk);
  // ActiveEffects weighs V from the pixel before each draw only where it could be taken
  this->ViewFromPixelPossible = plan.ViewFromPixelPossible;
  TagCode tags;
  EmitVertex(vs, merged, vtk, plan, names, tags);
  EmitFragment(fs, merged, vtk, plan, names, tags);
  EmitGeometry(merged, vtk, plan, tags);
  std::string newVS = vs, newGS = gs, newFS = fs;
  FillTags(tags, newVS, newGS, newFS);
  if (!this->UseIfItCompiles(newVS, newGS, newFS, names, prop))
  {
    RemoveAllTags(vs, gs, fs);
    return;
  }
  vs = newVS;
  gs = newGS;
  fs = newFS;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::UseIfItCompiles(const std::string& vs, const std::string& gs,
  const std::string& fs, const std::string& names, vtkProp* prop)
{
  // Stage 8: each new configuration compiled once before VTK does; on
  // failure, reported, and the actor drawn without effects.
  const size_t key = std::hash<std::string>()(vs + "\x1f" + gs + "\x1f" + fs);
  if (this->Compiled.count(key))
  {
    return true;
  }
  if (this->Failed.count(key))
  {
    return false;
  }
  std::string stage, log;
  if (this->TestCompile(vs, gs, fs, stage, log))
  {
    this->Compiled.insert(key);
    return true;
  }
  this->Failed.insert(key);
  vtkErrorMacro(<< "effects [" << names << "] on " << prop->GetClassName() << " (" << prop
                << "): the " << stage
                << " shader failed to compile, so the actor is drawn without them."
                << " GLSL log:\n"
                << log);
  return false;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::TestCompile(const std::string& vs, const std::string& gs,
  const std::string& fs, std::string& stage, std::string& log) const
{
  const struct
  {
    vtkShader::Type Type;
    const std::string* Source;
    const char* Name;
  } stages[] = { { vtkShader::Vertex, &vs, "vertex" }, { vtkShader::Geometry, &gs, "geometry" },
    { vtkShader::Fragment, &fs, "fragment" } };
  for (const auto& s : stages)
  {
    if (s.Source->empty())
    {
      continue;
    }
    vtkNew<vtkShader> shader;
    shader->SetType(s.Type);
    shader->SetSource(FinalSource(*s.Source, s.Type, !gs.empty()));
    if (!shader->Compile())
    {
      stage = s.Name;
      log = shader->GetError();
      return false;
    }
    shader->Cleanup();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXEffectStack::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  if (!MergedByMapper(mapper))
  {
    vtkFXEffectStack::SetUniforms(
      this->ActiveEffects(this->ActorFor(prop)), program, prop, nullptr, this->Owner);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::SetUniforms(const std::vector<vtkFXEffect*>& effects,
  vtkShaderProgram* program, vtkProp* prop, vtkRenderer* renderer, vtkProp* owner)
{
  // A prop in no renderer is drawn on behalf of the stack's owner (a
  // vtkFollower's device actor, which has no mapper of its own either): the
  // effects then see the owner, with its mapper, input and renderers.
  auto inRenderer = [](vtkProp* p) {
    for (int c = 0; p && c < p->GetNumberOfConsumers(); ++c)
    {
      if (vtkRenderer::SafeDownCast(p->GetConsumer(c)))
      {
        return true;
      }
    }
    return false;
  };
  vtkProp* holder = !inRenderer(prop) && inRenderer(owner) ? owner : prop;
  auto* actor = vtkActor::SafeDownCast(holder);
  SetSharedUniforms(program, actor);
  for (size_t i = 0; i < effects.size(); ++i)
  {
    effects[i]->SetUniforms(program, Prefix(i), actor);
  }
  // the renderer drawing the prop, for effects that need its camera
  renderer = renderer ? renderer : RendererDrawing(holder);
  if (program->IsUniformUsed("vtkfxPixelRay"))
  {
    GLint viewport[4] = { 0, 0, 1, 1 };
    glGetIntegerv(GL_VIEWPORT, viewport); // the pixels gl_FragCoord counts
    vtkNew<vtkMatrix4x4> projection;
    float ray[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    if (!DrawnProjection(renderer, projection) || !PixelRay(projection, viewport, ray))
    {
      // ActiveEffects checked this projection before the draw
      vtkGenericWarningMacro(<< "vtkfx: V from the pixel under a projection it does not fit");
    }
    program->SetUniform4f("vtkfxPixelRay", ray);
  }
  for (size_t i = 0; renderer && i < effects.size(); ++i)
  {
    effects[i]->SetRendererUniforms(program, Prefix(i), actor, renderer);
  }
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::SetViewVectorSource(int source)
{
  source = std::min(
    std::max(source, static_cast<int>(AutomaticViewVector)), static_cast<int>(PixelViewVector));
  if (source != this->ViewVectorSource)
  {
    this->ViewVectorSource = source;
    this->ActiveTime.Modified(); // decided again before the next draw
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkFXEffectStack::GetViewVectorSourceAsString(int source)
{
  return source == InterpolatedViewVector ? "interpolated"
    : source == PixelViewVector           ? "pixel"
                                          : "automatic";
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ViewVectorSource: " << GetViewVectorSourceAsString(this->ViewVectorSource)
     << (this->ViewFromPixel ? " (from the pixel now)" : "") << "\n";
  os << indent << "Effects (" << this->Effects.size() << ", in composition order):\n";
  for (vtkFXEffect* effect : this->Effects)
  {
    os << indent.GetNextIndent() << effect->GetEffectName()
       << (effect->GetEnabled() ? "" : " (off)") << "\n";
  }
  os << indent << "NumberOfFailedConfigurations: " << this->Failed.size() << "\n";
}

//------------------------------------------------------------------------------
void vtkFXEffectStack::GetEnabledEffects(vtkCollection* effects) const
{
  effects->RemoveAllItems();
  for (vtkFXEffect* effect : this->EnabledEffects())
  {
    effects->AddItem(effect);
  }
}
