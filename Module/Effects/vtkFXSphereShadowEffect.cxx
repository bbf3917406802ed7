#include "vtkFXSphereShadowEffect.h"

#include "vtkfxParameterDescription.h" // the description

#include "vtkActor.h"                   // casters, receivers
#include "vtkCamera.h"                  // view coordinates
#include "vtkFXLightModel.h"            // the lighting drawn again
#include "vtkFXSphereCaster.h"          // the casters' spheres
#include "vtkFXSphereShadowFunctions.h" // GLSL: the grid walk and the book's w
#include "vtkLight.h"                   // the lights
#include "vtkLightCollection.h"         // the renderer's lights
#include "vtkMapper.h"                  // a caster's class, named in errors
#include "vtkMath.h"                    // finite checks
#include "vtkMatrix4x4.h"               // transforms
#include "vtkObjectFactory.h"           // for vtkStandardNewMacro
#include "vtkOpenGLBufferObject.h"      // the grid's buffer
#include "vtkOpenGLRenderWindow.h"      // the buffer's context
#include "vtkProperty.h"                // lit or not
#include "vtkRenderer.h"                // camera, lights
#include "vtkShaderProgram.h"           // uniforms
#include "vtkTextureObject.h"           // the grid's buffer texture

#include <algorithm> // std::max
#include <array>     // spheres
#include <cmath>     // std::cbrt, std::floor
#include <sstream>   // generated code

vtkStandardNewMacro(vtkFXSphereShadowEffect);

namespace
{
const int MaximumLights = 8;                        // the GLSL arrays' size
const vtkIdType MaximumTexels = vtkIdType(1) << 24; // float texel indices stay exact
}

struct vtkFXSphereShadowEffect::Grid
{
  std::vector<float> Texels; // cells (first texel, count, 0, 0), then the cells' spheres
  vtkIdType Spheres = 0, Cells = 0, Entries = 0;
  int Dims[3] = { 1, 1, 1 };
  double Origin[3] = { 0, 0, 0 }, CellSize = 1.0, MaxRadius = 0.0;
  // what the grid was built from
  vtkMTimeType CasterTime = 0;
  std::vector<vtkActor*> BuiltFrom;
  bool Directional = false;
  double PositionalMargin = -1.0;
  bool Uploaded = false;
  vtkWeakPointer<vtkOpenGLRenderWindow> Window;
  vtkSmartPointer<vtkOpenGLBufferObject> Buffer;
  vtkSmartPointer<vtkTextureObject> Texture;

  void Release()
  {
    if (this->Texture)
    {
      if (this->Window)
      {
        this->Window->MakeCurrent();
        this->Texture->Deactivate();
        this->Texture->ReleaseGraphicsResources(this->Window);
        this->Buffer->ReleaseGraphicsResources();
      }
      this->Texture = nullptr;
      this->Buffer = nullptr;
    }
    this->Uploaded = false;
  }
};

//------------------------------------------------------------------------------
vtkFXSphereShadowEffect::vtkFXSphereShadowEffect()
  : Cells(new Grid)
{
}

//------------------------------------------------------------------------------
vtkFXSphereShadowEffect::~vtkFXSphereShadowEffect()
{
  this->Cells->Release();
}

namespace
{
std::vector<vtkActor*> Live(const std::vector<vtkWeakPointer<vtkActor>>& casters)
{
  std::vector<vtkActor*> live;
  for (vtkActor* actor : casters)
  {
    if (actor)
    {
      live.push_back(actor);
    }
  }
  return live;
}
}

//------------------------------------------------------------------------------
int vtkFXSphereShadowEffect::GetNumberOfCasters() const
{
  return static_cast<int>(Live(this->Casters).size());
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::AddCaster(vtkActor* actor)
{
  if (!actor)
  {
    return;
  }
  if (!vtkFXSphereCaster::Of(actor))
  {
    vtkErrorMacro(<< "sphere-shadows: the caster " << actor->GetClassName() << " (" << actor
                  << ") is not drawn by a vtkFXSphereImpostorMapper (its mapper: "
                  << (actor->GetMapper() ? actor->GetMapper()->GetClassName() : "none")
                  << "); it casts no shadow");
    return;
  }
  if (std::find(this->Casters.begin(), this->Casters.end(), actor) != this->Casters.end())
  {
    return;
  }
  this->Casters.emplace_back(actor);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::RemoveAllCasters()
{
  if (!this->Casters.empty())
  {
    this->Casters.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkFXSphereShadowEffect::GetNumberOfSpheres() const
{
  return this->Cells->Spheres;
}
vtkIdType vtkFXSphereShadowEffect::GetNumberOfCells() const
{
  return this->Cells->Cells;
}
vtkIdType vtkFXSphereShadowEffect::GetNumberOfEntries() const
{
  return this->Cells->Entries;
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::AppendWorldSpheres(vtkActor* actor, std::vector<double>& spheres)
{
  if (vtkFXSphereCaster* caster = vtkFXSphereCaster::Of(actor))
  {
    caster->AppendWorldSpheres(actor, spheres);
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkFXSphereShadowEffect::UpdateGrid(vtkRenderer* renderer)
{
  Grid& g = *this->Cells;
  // 1. the spheres in world coordinates, as the impostor mapper draws them
  vtkMTimeType casterTime = this->GetMTime();
  std::vector<std::array<double, 4>> spheres;
  const std::vector<vtkActor*> casters = Live(this->Casters);
  for (vtkActor* actor : casters)
  {
    if (vtkFXSphereCaster* caster = vtkFXSphereCaster::Of(actor))
    {
      casterTime = std::max({ casterTime, actor->GetMTime(), caster->UpdateSpheres() });
    }
  }
  // the margin: how far from a sphere's outline a point's penumbra reaches
  double margin = 0.0;
  bool directional = false;
  if (renderer)
  {
    vtkCollectionSimpleIterator it;
    renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = renderer->GetLights()->GetNextLight(it))
    {
      if (light->GetSwitch())
      {
        directional = directional || !light->GetPositional();
        margin = std::max(margin, light->GetPositional() ? this->LightRadius : 0.0);
      }
    }
  }
  if (casterTime <= g.CasterTime && g.BuiltFrom == casters && g.Directional == directional &&
    g.PositionalMargin == margin)
  {
    return g.Spheres; // nothing changed
  }
  g.Directional = directional;
  g.PositionalMargin = margin;
  std::vector<double> numbers;
  for (vtkActor* actor : casters)
  {
    AppendWorldSpheres(actor, numbers);
  }
  for (size_t i = 0; i + 3 < numbers.size(); i += 4)
  {
    spheres.push_back({ numbers[i], numbers[i + 1], numbers[i + 2], numbers[i + 3] });
  }
  g.CasterTime = casterTime;
  g.BuiltFrom = casters;
  g.Spheres = static_cast<vtkIdType>(spheres.size());
  g.Uploaded = false;
  g.Texels.clear();
  if (spheres.empty())
  {
    g.Cells = g.Entries = 0;
    return 0;
  }
  // 2. the box of the spheres, and cells of about one sphere each
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  g.MaxRadius = 0.0;
  for (const auto& s : spheres)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], s[k] - s[3]);
      hi[k] = std::max(hi[k], s[k] + s[3]);
    }
    g.MaxRadius = std::max(g.MaxRadius, s[3]);
  }
  double volume = 1.0, diagonal = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double e = std::max(hi[k] - lo[k], 1e-300);
    volume *= e;
    diagonal += e * e;
  }
  diagonal = std::sqrt(diagonal);
  double h = std::max(std::cbrt(volume / static_cast<double>(spheres.size())), 0.5 * g.MaxRadius);
  if (directional)
  {
    margin = std::max(margin, this->LightRadius * diagonal);
  }
  // 3. list each sphere in the cells within its radius plus the margin (half
  // a cell at most: the entries stay within a few dozen a sphere), coarser
  // cells while the texels would not fit
  for (;;)
  {
    const double m = std::min(margin, 0.5 * h);
    vtkIdType cells = 1;
    for (int k = 0; k < 3; ++k)
    {
      g.Origin[k] = lo[k] - m;
      g.Dims[k] =
        std::max(1, std::min(512, static_cast<int>(std::ceil((hi[k] - lo[k] + 2 * m) / h))));
      cells *= g.Dims[k];
    }
    // calls f(cell) for each cell within a sphere's radius plus m
    auto forEachCell = [&](const std::array<double, 4>& s, auto&& f) {
      int first[3], last[3];
      for (int k = 0; k < 3; ++k)
      {
        first[k] = std::max(0, static_cast<int>(std::floor((s[k] - s[3] - m - g.Origin[k]) / h)));
        last[k] = std::min(
          g.Dims[k] - 1, static_cast<int>(std::floor((s[k] + s[3] + m - g.Origin[k]) / h)));
      }
      for (int z = first[2]; z <= last[2]; ++z)
        for (int y = first[1]; y <= last[1]; ++y)
          for (int x = first[0]; x <= last[0]; ++x)
          {
            f(x + g.Dims[0] * (y + static_cast<vtkIdType>(g.Dims[1]) * z));
          }
    };
    std::vector<vtkIdType> counts(static_cast<size_t>(cells) + 1, 0);
    vtkIdType entries = 0;
    for (const auto& s : spheres)
    {
      forEachCell(s, [&](vtkIdType c) {
        ++counts[c];
        ++entries;
      });
    }
    if (cells + entries >= MaximumTexels || cells > (vtkIdType(1) << 22))
    {
      h *= 1.26; // twice the volume a cell
      continue;
    }
    g.CellSize = h;
    g.Cells = cells;
    g.Entries = entries;
    g.Texels.assign(static_cast<size_t>(4 * (cells + entries)), 0.0f);
    std::vector<vtkIdType> next(static_cast<size_t>(cells));
    vtkIdType first = cells;
    for (vtkIdType c = 0; c < cells; ++c)
    {
      g.Texels[4 * c] = static_cast<float>(first);
      g.Texels[4 * c + 1] = static_cast<float>(counts[c]);
      next[c] = first;
      first += counts[c];
    }
    for (const auto& s : spheres)
    {
      forEachCell(s, [&](vtkIdType c) {
        float* t = &g.Texels[static_cast<size_t>(4 * next[c]++)];
        for (int k = 0; k < 3; ++k)
        {
          t[k] = static_cast<float>(s[k] - g.Origin[k]); // grid coordinates: small
        }
        t[3] = static_cast<float>(s[3]);
      });
    }
    break;
  }
  return g.Spheres;
}

//------------------------------------------------------------------------------
const char* vtkFXSphereShadowEffect::GetLightVisibilityFunction() const
{
  return "vtkfxSphereShadowVisibility";
}

const char* vtkFXSphereShadowEffect::GetLightVisibilityCode() const
{
  return vtkFXSphereShadowFunctions;
}

//------------------------------------------------------------------------------
bool vtkFXSphereShadowEffect::IsIdle(vtkActor* actor)
{
  return Live(this->Casters).empty() || (actor && !actor->GetProperty()->GetLighting());
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::GetShaderCode(
  const vtkFXShaderCode::Context& context, vtkFXShaderCode& code)
{
  if (!vtkFXLightModel::IsLit(context))
  {
    return;
  }
  code.AddFunction("vtkfxSphereShadow", vtkFXSphereShadowFunctions);
  // VTK's Phong lighting drawn again, each light's share times what the
  // point sees of it (vtkFXLightModel applies Context::LightFactors)
  code.FragmentPostLight += vtkFXLightModel::RedrawPhong(context, code);
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::SetUniforms(vtkShaderProgram*, const std::string&, vtkActor*)
{
  // all of them need the renderer: SetRendererUniforms
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::SetRendererUniforms(
  vtkShaderProgram* program, const std::string&, vtkActor*, vtkRenderer* renderer)
{
  if (!renderer || !program->IsUniformUsed("vtkfxShadowGrid"))
  {
    return;
  }
  Grid& g = *this->Cells;
  this->UpdateGrid(renderer);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    return;
  }
  if (g.Window != window)
  {
    g.Release(); // in the window that made them: it becomes current
    g.Window = window;
    window->MakeCurrent(); // drawing goes on in this one
  }
  if (!g.Uploaded)
  {
    g.Release();
    g.Window = window;
    std::vector<float> texels = g.Texels;
    if (texels.empty())
    {
      texels.assign(4, 0.0f); // one empty cell
    }
    g.Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    g.Buffer->Upload(texels, vtkOpenGLBufferObject::TextureBuffer);
    g.Texture = vtkSmartPointer<vtkTextureObject>::New();
    g.Texture->SetContext(window);
    g.Texture->CreateTextureBuffer(
      static_cast<unsigned int>(texels.size() / 4), 4, VTK_FLOAT, g.Buffer);
    g.Uploaded = true;
  }
  g.Texture->Activate(); // held while the effect lives: set again on every draw
  program->SetUniformi("vtkfxShadowGrid", g.Texture->GetTextureUnit());
  const bool empty = g.Texels.empty();
  const float dims[3] = { empty ? 1.0f : static_cast<float>(g.Dims[0]),
    empty ? 1.0f : static_cast<float>(g.Dims[1]), empty ? 1.0f : static_cast<float>(g.Dims[2]) };
  const float cell[3] = { static_cast<float>(g.CellSize), static_cast<float>(g.CellSize),
    static_cast<float>(g.CellSize) };
  program->SetUniform3f("vtkfxShadowDims", dims);
  program->SetUniform3f("vtkfxShadowCellSize", cell);
  program->SetUniformf("vtkfxShadowMaxRadius", static_cast<float>(g.MaxRadius));

  // view coordinates to grid coordinates, in double: T(-origin) V^-1
  vtkNew<vtkMatrix4x4> fromVC;
  vtkMatrix4x4::Invert(renderer->GetActiveCamera()->GetModelViewTransformMatrix(), fromVC);
  for (int k = 0; k < 3; ++k)
  {
    fromVC->SetElement(k, 3, fromVC->GetElement(k, 3) - g.Origin[k]);
  }
  float columns[16];
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      columns[c * 4 + r] = static_cast<float>(fromVC->GetElement(r, c));
    }
  }
  program->SetUniformMatrix4x4("vtkfxShadowFromVC", columns);

  // the lights as VTK numbers them: the switched-on ones in order
  float lights[MaximumLights][4] = {};
  float radii[MaximumLights] = {};
  int n = 0;
  vtkCollectionSimpleIterator it;
  renderer->GetLights()->InitTraversal(it);
  while (vtkLight* light = renderer->GetLights()->GetNextLight(it))
  {
    if (!light->GetSwitch() || n >= MaximumLights)
    {
      continue;
    }
    double position[3], focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    if (light->GetPositional())
    {
      for (int k = 0; k < 3; ++k)
      {
        lights[n][k] = static_cast<float>(position[k] - g.Origin[k]);
      }
      lights[n][3] = 1.0f;
    }
    else
    {
      double to[3] = { position[0] - focal[0], position[1] - focal[1], position[2] - focal[2] };
      if (vtkMath::Normalize(to) == 0.0)
      {
        to[2] = 1.0;
      }
      for (int k = 0; k < 3; ++k)
      {
        lights[n][k] = static_cast<float>(to[k]);
      }
    }
    radii[n] = static_cast<float>(this->LightRadius);
    ++n;
  }
  program->SetUniform4fv("vtkfxShadowLights", MaximumLights, lights);
  program->SetUniform1fv("vtkfxShadowLightRadius", MaximumLights, radii);
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::ReleaseGraphicsResources(vtkWindow*)
{
  this->Cells->Release();
}

//------------------------------------------------------------------------------
void vtkFXSphereShadowEffect::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LightRadius: " << this->LightRadius << "\n";
  os << indent << "Casters: " << this->GetNumberOfCasters() << "\n";
  os << indent << "Spheres: " << this->Cells->Spheres << ", cells: " << this->Cells->Cells
     << ", entries: " << this->Cells->Entries << "\n";
}

//------------------------------------------------------------------------------
// The description vtkfx-render, Python, vtkfx-viewer and ParaView read
// (vtkfxDescriptions.h lists it).
namespace vtkfx
{
namespace
{
// The casters (the scene's sphere impostors) and the lights' radius are set
// once the scene is built (BuildScene).
vtkSmartPointer<vtkFXEffect> MakeSphereShadows(const NamedParameters&, vtkProperty*)
{
  return vtkSmartPointer<vtkFXSphereShadowEffect>::New();
}
}

Description SphereShadowsDescription()
{
  return { "sphere-shadows",
    "soft shadows of the scene's sphere impostors (--input FILE.pdb, --source spheres) on "
    "this actor (book chapter 35), from every light, of the radius --light radius=R gives",
    {}, MakeSphereShadows,
    // the spheres cast shadows on a floor
    { "--source", "plane:size=4,center=0,0,-0.8", "--effect", "sphere-shadows", "--source",
      "spheres:count=30,seed=2,radius=0.15,size=1.2", "--light", "directional:dir=-0.3,-0.2,-1",
      "--camera-position", "0,-5,3", "--focal-point", "0,0,-0.3", "--view-up", "0,0,1" } };
}
}
