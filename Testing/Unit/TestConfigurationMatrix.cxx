// The configuration matrix (issue 36): every effect of the descriptions, in the rendering
// configurations VTK applications use, one factor at a time changed from a lit sphere in a
// plain vtkRenderer (no vtkfx pass: the renderer as an application has it). In each cell the
// picture with the effect must differ from the same configuration's picture without it, or
// VTK or vtkfx must report, in that frame, a message the plain frame did not have (a refusal).
// A cell whose picture the effect leaves unchanged without a word fails: that is an effect
// that silently does nothing. The outcome of every cell is written, one table per effect, to
// Testing/Output/configuration-matrix-EFFECT.md (Documentation/effect-framework.md shows it).
// What each effect draws is checked against its CPU model in its own tests; this matrix
// checks that it is drawn at all, everywhere.
#include "vtkFXEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkfxDescriptions.h"
#include "vtkfxRenderScene.h"
#include "vtkfxTestUtilities.h"

#include <vtkAssembly.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkConeSource.h>
#include <vtkElevationFilter.h>
#include <vtkFloatArray.h>
#include <vtkFollower.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLODActor.h>
#include <vtkLight.h>
#include <vtkLightsPass.h>
#include <vtkLookupTable.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkOpaquePass.h>
#include <vtkOverlayPass.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkRenderPassCollection.h>
#include <vtkSequencePass.h>
#include <vtkTexture.h>
#include <vtkTextureMapToSphere.h>
#include <vtkToneMappingPass.h>
#include <vtkTranslucentPass.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace vtkfx::test;

namespace
{
constexpr int Size = 64;

/// What a cell is built from; each configuration changes some of it.
struct Build
{
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkPolyDataMapper> Mapper;
  vtkSmartPointer<vtkActor> Actor; ///< the actor that carries the effect
  vtkSmartPointer<vtkProp3D> Prop; ///< what the renderer holds: the actor or its assembly
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderPass> Pass; ///< the renderer's pass, or null: VTK's own path
  int MultiSamples = 0;
  bool Translucent = false; ///< opacity 0.4 (after the configuration, on its actor)
};

struct Configuration
{
  std::string Name;
  std::function<void(Build&)> Apply;
};

/// A sphere of radius 0.5 open at the top (phi from 30 degrees), so that the camera sees
/// back faces through the opening (two-sided lighting, backface properties, cutaway caps).
vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> source;
  source->SetThetaResolution(32);
  source->SetPhiResolution(32);
  source->SetRadius(0.5);
  source->SetStartPhi(30);
  vtkNew<vtkTextureMapToSphere> tcoords; // texture coordinates for the texture cell
  tcoords->SetInputConnection(source->GetOutputPort());
  tcoords->PreventSeamOff();
  tcoords->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(tcoords->GetOutput());
  return mesh;
}

/// RGB (or RGBA, alpha 100) colours varying over points or cells.
void DirectColours(Build& b, bool cells, int components)
{
  const vtkIdType n = cells ? b.Mesh->GetNumberOfCells() : b.Mesh->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(components);
  colours->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const unsigned char c[4] = { 220, static_cast<unsigned char>(40 + (i * 37) % 180), 60, 100 };
    for (int k = 0; k < components; ++k)
    {
      colours->SetTypedComponent(i, k, c[k]);
    }
  }
  (cells ? static_cast<vtkDataSetAttributes*>(b.Mesh->GetCellData()) : b.Mesh->GetPointData())
    ->SetScalars(colours);
  b.Mapper->SetColorModeToDirectScalars();
  b.Mapper->ScalarVisibilityOn();
  b.Mapper->SetScalarModeToDefault();
}

/// Point or cell scalars (the elevation along z) through a lookup table, opaque or with an
/// alpha range.
void MappedScalars(Build& b, bool cells, double alphaLow)
{
  vtkNew<vtkElevationFilter> elevation;
  elevation->SetInputData(b.Mesh);
  elevation->SetLowPoint(0, 0, -0.5);
  elevation->SetHighPoint(0, 0, 0.5);
  elevation->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(elevation->GetOutput());
  if (cells) // one value per cell: the first point's
  {
    vtkDataArray* values = mesh->GetPointData()->GetScalars();
    vtkNew<vtkFloatArray> perCell;
    perCell->SetName("elevation");
    perCell->SetNumberOfTuples(mesh->GetNumberOfCells());
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      perCell->SetValue(c, static_cast<float>(values->GetTuple1(mesh->GetCell(c)->GetPointId(0))));
    }
    mesh->GetPointData()->SetScalars(nullptr);
    mesh->GetCellData()->SetScalars(perCell);
  }
  b.Mesh = mesh;
  b.Mapper->SetInputData(mesh);
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.66, 0.0);
  table->SetAlphaRange(alphaLow, 1.0);
  table->Build();
  b.Mapper->SetLookupTable(table);
  b.Mapper->SetScalarRange(0, 1);
  b.Mapper->SetColorModeToMapScalars();
  b.Mapper->ScalarVisibilityOn();
}

/// A plain renderer whose translucent step is vtkfx's OIT switch with `method`.
void VtkfxOIT(Build& b, int method)
{
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXOrderIndependentPass> oit;
  oit->SetMethod(method);
  oit->SetTranslucentPass(steps->GetTranslucentPass());
  steps->SetTranslucentPass(oit);
  b.Pass = steps;
  b.Translucent = true;
}

/// The actor replaced by `actor` (same mapper and property).
void ReplaceActor(Build& b, vtkActor* actor)
{
  actor->SetMapper(b.Mapper);
  actor->SetProperty(b.Actor->GetProperty());
  b.Actor = actor;
  b.Prop = actor;
}

const std::vector<Configuration>& Configurations()
{
  static const std::vector<Configuration> all = {
    // the renderer's translucency
    { "opaque, VTK's own path", [](Build&) {} },
    { "translucent, VTK's default OIT", [](Build& b) { b.Translucent = true; } },
    { "translucent, renderer depth peeling",
      [](Build& b) {
        b.Translucent = true;
        b.Renderer->SetUseDepthPeeling(1);
        b.Renderer->SetOcclusionRatio(0.0);
      } },
    { "translucent, renderer depth peeling with occlusion ratio 0.1",
      [](Build& b) {
        b.Translucent = true;
        b.Renderer->SetUseDepthPeeling(1);
        b.Renderer->SetOcclusionRatio(0.1);
      } },
    { "translucent, renderer depth peeling, multisampled window",
      [](Build& b) {
        b.Translucent = true;
        b.Renderer->SetUseDepthPeeling(1);
        b.MultiSamples = 8;
      } },
    { "translucent, vtkfx oit lists",
      [](Build& b) { VtkfxOIT(b, vtkFXOrderIndependentPass::PerPixelLists); } },
    { "translucent, vtkfx oit weighted",
      [](Build& b) { VtkfxOIT(b, vtkFXOrderIndependentPass::Weighted); } },
    { "translucent, vtkfx oit peeling",
      [](Build& b) { VtkfxOIT(b, vtkFXOrderIndependentPass::Peeling); } },
    // colouring
    { "point RGB scalars", [](Build& b) { DirectColours(b, false, 3); } },
    { "cell RGB scalars", [](Build& b) { DirectColours(b, true, 3); } },
    { "point RGBA scalars with alpha", [](Build& b) { DirectColours(b, false, 4); } },
    { "cell RGBA scalars with alpha", [](Build& b) { DirectColours(b, true, 4); } },
    { "point scalars through a lookup table", [](Build& b) { MappedScalars(b, false, 1.0); } },
    { "cell scalars through a lookup table", [](Build& b) { MappedScalars(b, true, 1.0); } },
    { "lookup table with an alpha range", [](Build& b) { MappedScalars(b, false, 0.2); } },
    { "lookup table, scalars interpolated before mapping",
      [](Build& b) {
        MappedScalars(b, false, 1.0);
        b.Mapper->InterpolateScalarsBeforeMappingOn();
      } },
    { "texture",
      [](Build& b) {
        vtkNew<vtkImageData> image;
        image->SetDimensions(8, 8, 1);
        image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
        for (int y = 0; y < 8; ++y)
        {
          for (int x = 0; x < 8; ++x)
          {
            auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
            p[0] = p[1] = p[2] = ((x + y) % 2) ? 230 : 60;
          }
        }
        vtkNew<vtkTexture> texture;
        texture->SetInputData(image);
        b.Actor->SetTexture(texture);
      } },
    // colouring and the renderer's depth peeling together (the report)
    { "point RGB scalars, renderer depth peeling",
      [](Build& b) {
        DirectColours(b, false, 3);
        b.Translucent = true;
        b.Renderer->SetUseDepthPeeling(1);
      } },
    { "cell RGBA scalars, renderer depth peeling",
      [](Build& b) {
        DirectColours(b, true, 4);
        b.Renderer->SetUseDepthPeeling(1);
      } },
    { "lookup table, renderer depth peeling",
      [](Build& b) {
        MappedScalars(b, false, 1.0);
        b.Translucent = true;
        b.Renderer->SetUseDepthPeeling(1);
      } },
    // actor kinds
    { "vtkLODActor", [](Build& b) { ReplaceActor(b, vtkSmartPointer<vtkLODActor>::New()); } },
    { "vtkFollower",
      [](Build& b) {
        auto follower = vtkSmartPointer<vtkFollower>::New();
        ReplaceActor(b, follower);
        follower->SetCamera(b.Renderer->GetActiveCamera());
      } },
    { "a part of a vtkAssembly",
      [](Build& b) {
        vtkNew<vtkAssembly> assembly;
        assembly->AddPart(b.Actor);
        assembly->SetPosition(0.05, 0, 0);
        b.Prop = assembly;
      } },
    { "VTK's composite mapper (vtkfxTestUtilities.h's CompositeMapper), two blocks",
      [](Build& b) {
        vtkNew<vtkMultiBlockDataSet> blocks;
        blocks->SetNumberOfBlocks(2);
        blocks->SetBlock(0, b.Mesh);
        vtkNew<vtkPolyData> moved;
        moved->DeepCopy(b.Mesh);
        for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
        {
          double p[3];
          moved->GetPoint(i, p);
          moved->GetPoints()->SetPoint(i, 0.5 * p[0] + 0.45, 0.5 * p[1] + 0.3, 0.5 * p[2]);
        }
        blocks->SetBlock(1, moved);
        vtkNew<vtkfx::test::CompositeMapper> mapper;
        mapper->SetInputDataObject(blocks);
        b.Actor->SetMapper(mapper);
      } },
    { "vtkGlyph3DMapper instances (cones on the sphere's points)",
      [](Build& b) {
        vtkNew<vtkConeSource> cone;
        cone->SetResolution(12);
        cone->SetHeight(0.12);
        cone->SetRadius(0.04);
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputConnection(cone->GetOutputPort());
        normals->Update();
        vtkNew<vtkGlyph3DMapper> mapper;
        mapper->SetInputData(b.Mesh);
        mapper->SetSourceData(normals->GetOutput());
        mapper->SetOrientationArray(vtkDataSetAttributes::NORMALS);
        mapper->ScalarVisibilityOff();
        b.Actor->SetMapper(mapper);
      } },
    { "vtkPointGaussianMapper splats",
      [](Build& b) {
        vtkNew<vtkPointGaussianMapper> mapper;
        mapper->SetInputData(b.Mesh);
        mapper->SetScaleFactor(0.05);
        mapper->ScalarVisibilityOff();
        b.Actor->SetMapper(mapper);
      } },
    // representations
    { "wireframe", [](Build& b) { b.Actor->GetProperty()->SetRepresentationToWireframe(); } },
    { "points",
      [](Build& b) {
        b.Actor->GetProperty()->SetRepresentationToPoints();
        b.Actor->GetProperty()->SetPointSize(4);
      } },
    { "surface with edges",
      [](Build& b) {
        b.Actor->GetProperty()->EdgeVisibilityOn();
        b.Actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
      } },
    { "points as spheres",
      [](Build& b) {
        b.Actor->GetProperty()->SetRepresentationToPoints();
        b.Actor->GetProperty()->SetPointSize(6);
        b.Actor->GetProperty()->RenderPointsAsSpheresOn();
      } },
    { "lines as tubes",
      [](Build& b) {
        b.Actor->GetProperty()->SetRepresentationToWireframe();
        b.Actor->GetProperty()->SetLineWidth(4);
        b.Actor->GetProperty()->RenderLinesAsTubesOn();
      } },
    // interpolation and lighting
    { "flat interpolation", [](Build& b) { b.Actor->GetProperty()->SetInterpolationToFlat(); } },
    { "Phong interpolation", [](Build& b) { b.Actor->GetProperty()->SetInterpolationToPhong(); } },
    { "PBR interpolation",
      [](Build& b) {
        b.Actor->GetProperty()->SetInterpolationToPBR();
        b.Actor->GetProperty()->SetMetallic(0.2);
        b.Actor->GetProperty()->SetRoughness(0.4);
      } },
    { "lighting off", [](Build& b) { b.Actor->GetProperty()->LightingOff(); } },
    { "backface property",
      [](Build& b) {
        vtkNew<vtkProperty> back;
        back->SetColor(0.2, 0.8, 0.3);
        b.Actor->SetBackfaceProperty(back);
      } },
    { "multisampled window", [](Build& b) { b.MultiSamples = 8; } },
    // VTK's own passes around the actor
    { "renderer SSAO", [](Build& b) { b.Renderer->UseSSAOOn(); } },
    { "renderer shadows", [](Build& b) { b.Renderer->UseShadowsOn(); } },
    { "vtkToneMappingPass around the render steps",
      [](Build& b) {
        vtkNew<vtkRenderStepsPass> steps;
        vtkNew<vtkToneMappingPass> tone;
        tone->SetDelegatePass(steps);
        b.Pass = tone;
      } },
    { "vtkCameraPass over a vtkSequencePass (lights, opaque, translucent, overlay)",
      [](Build& b) {
        vtkNew<vtkLightsPass> lights;
        vtkNew<vtkOpaquePass> opaque;
        vtkNew<vtkTranslucentPass> translucent;
        vtkNew<vtkOverlayPass> overlay;
        vtkNew<vtkRenderPassCollection> list;
        list->AddItem(lights);
        list->AddItem(opaque);
        list->AddItem(translucent);
        list->AddItem(overlay);
        vtkNew<vtkSequencePass> sequence;
        sequence->SetPasses(list);
        vtkNew<vtkCameraPass> camera;
        camera->SetDelegatePass(sequence);
        b.Pass = camera;
        b.Translucent = true; // the sequence's translucent step draws it
      } },
  };
  return all;
}

using Picture = std::vector<unsigned char>;

/// What a matrix tests: an effect of the descriptions (on the actor) or a pass (on the
/// renderer, installed as vtkfx-render and Python's set_pass install it).
struct Subject
{
  const vtkfx::Description* D = nullptr;
  bool Pass = false;
  const char* Option() const { return this->Pass ? "--pass" : "--effect"; }
};

/// The parameters the description's scene gives the effect or pass (its --effect or --pass
/// NAME:k=v), else the matrix's own for a pass that needs them, else the defaults: a scene that
/// shows what it does.
vtkfx::NamedParameters ShowingParameters(const Subject& s)
{
  const vtkfx::Description& d = *s.D;
  const std::vector<std::string> scene = d.SceneIn(VTKFX_DATA_DIR);
  for (size_t i = 0; i + 1 < scene.size(); ++i)
  {
    const std::string& value = scene[i + 1];
    if (scene[i] == s.Option() && value.compare(0, value.find(':'), d.Name) == 0)
    {
      return vtkfx::NamedParameters::Parse(value, s.Option());
    }
  }
  if (s.Pass && d.Name == "planar-shadow")
  {
    // onto the matrix's ground (y = -0.55), under the sphere
    return vtkfx::NamedParameters::Parse("planar-shadow:plane=0,1,0,0.55", "--pass");
  }
  if (s.Pass && d.Name == "oit")
  {
    // per-pixel lists, exact: the default (weighted) draws one sphere's layers much as VTK's
    // own weighted blending does
    return vtkfx::NamedParameters::Parse("oit:method=lists", "--pass");
  }
  return vtkfx::NamedParameters{ d.Name, {} };
}

struct Drawn
{
  Picture Pixels;
  int Errors = 0, Warnings = 0;
  std::string Text;
  /// the configuration drew something of its own that a pass chain replaces (the renderer's
  /// pass, UseSSAO, UseShadows, UseFXAA; UseDepthPeeling under a translucency pass)
  bool HasWhatPassesReplace = false;
  bool ActorTranslucent = false; ///< VTK drew the actor as translucent geometry
};

/// One frame of configuration `c`, with the subject (its description's parameters) or not, on
/// a translucent base actor (opacity 0.4) when `translucentBase`. The pass matrix's scenes have
/// a ground under the sphere (the planar shadow's receiver), with and without the pass.
Drawn Draw(const Configuration& c, const Subject& s, bool with, bool translucentBase)
{
  const vtkfx::Description* d = with ? s.D : nullptr;
  Build b;
  b.Mesh = Sphere();
  b.Mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  b.Mapper->SetInputData(b.Mesh);
  b.Actor = vtkSmartPointer<vtkActor>::New();
  b.Actor->SetMapper(b.Mapper);
  b.Actor->GetProperty()->SetColor(0.9, 0.6, 0.3);
  b.Actor->GetProperty()->SetSpecular(0.3);
  b.Actor->GetProperty()->SetSpecularPower(20);
  b.Prop = b.Actor;
  b.Renderer = vtkSmartPointer<vtkRenderer>::New();
  b.Renderer->SetBackground(0.2, 0.3, 0.4);
  b.Renderer->GetActiveCamera()->SetPosition(0.6, 0.8, 2.2); // into the opening
  b.Translucent = translucentBase;
  c.Apply(b);
  if (b.Translucent)
  {
    b.Actor->GetProperty()->SetOpacity(0.4);
  }
  b.Renderer->AddActor(b.Prop);
  if (s.Pass)
  {
    vtkNew<vtkPlaneSource> ground;
    ground->SetOrigin(-1.2, -0.55, 1.2);
    ground->SetPoint1(1.2, -0.55, 1.2);
    ground->SetPoint2(-1.2, -0.55, -1.2);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(ground->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.85, 0.85, 0.8);
    b.Renderer->AddActor(actor);
    // a light from above and behind, so that the planar shadow falls in front of the sphere
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(-1.0, 3.0, -1.5);
    light->SetFocalPoint(0, 0, 0);
    b.Renderer->AddLight(light);
  }
  if (b.Pass)
  {
    b.Renderer->SetPass(b.Pass);
  }
  b.Renderer->ResetCamera();
  Drawn out;
  const bool translucency = s.Pass && (s.D->Name == "oit" || s.D->Name == "depth-peeling");
  out.HasWhatPassesReplace = b.Pass || b.Renderer->GetUseSSAO() || b.Renderer->GetUseShadows() ||
    b.Renderer->GetUseFXAA() || (translucency && b.Renderer->GetUseDepthPeeling());
  {
    CapturedMessages messages;
    if (d && s.Pass)
    {
      // as Python's vtkfx.set_passes installs it on the application's renderer
      vtkfx::Scene scene;
      scene.Renderer = b.Renderer;
      scene.Steps = vtkSmartPointer<vtkRenderStepsPass>::New();
      scene.TranslucentGeometry = scene.Steps->GetTranslucentPass();
      vtkfx::InstallPasses(scene, { ShowingParameters(s) }, {});
    }
    else if (d)
    {
      vtkSmartPointer<vtkFXEffect> effect = d->Make(ShowingParameters(s), b.Actor->GetProperty());
      const std::string why = effect->PrepareActor(b.Actor);
      if (!why.empty())
      {
        out.Errors = 1;
        out.Text = "PrepareActor: " + why;
        return out;
      }
      vtkFXEffectStack::For(b.Actor)->AddEffect(effect);
    }
    auto window = NewWindow();
    window->SetMultiSamples(b.MultiSamples);
    window->AddRenderer(b.Renderer);
    window->SetSize(Size, Size);
    window->Render();
    out.ActorTranslucent = b.Actor->HasTranslucentPolygonalGeometry() != 0;
    vtkNew<vtkUnsignedCharArray> rgba;
    window->GetRGBACharPixelData(0, 0, Size - 1, Size - 1, 0, rgba);
    out.Pixels.assign(rgba->GetPointer(0), rgba->GetPointer(0) + Size * Size * 4);
    window->Finalize();
    out.Errors = messages.Errors();
    out.Warnings = messages.Warnings();
    out.Text = messages.Text();
  }
  return out;
}

int Changed(const Picture& a, const Picture& b)
{
  int n = 0;
  for (size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
  {
    n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
  }
  return n;
}

/// Pixels not of the background's colour (the corner's: the sphere never reaches it).
int NotBackground(const Picture& a)
{
  int n = 0;
  for (size_t i = 0; i + 3 < a.size(); i += 4)
  {
    n += a[i] != a[0] || a[i + 1] != a[1] || a[i + 2] != a[2];
  }
  return n;
}

std::string FirstLine(const std::string& text)
{
  // VTK's messages: "ERROR: In FILE, line N\nCLASS (ADDRESS): message": the message line
  std::istringstream lines(text);
  std::string line, last;
  while (std::getline(lines, line))
  {
    // "CLASS (0x...): message"; a generic warning's line is the message itself
    const size_t open = line.find(" (0x");
    const size_t close = line.find("): ");
    if (open != std::string::npos && close != std::string::npos && open < close &&
      line.find(' ') == open)
    {
      return line.substr(close + 3);
    }
    if (line.rfind("vtkfx", 0) == 0)
    {
      return line;
    }
    if (!line.empty())
    {
      last = line;
    }
  }
  return last;
}

/// Cells where VTK itself draws nothing of the actor (plain VTK as much as with the effect):
/// the whole actor is missing, which no effect can change. Allowed only while the plain
/// picture there is empty; where a VTK version draws these, the effect must be drawn there.
const std::vector<std::pair<std::string, std::string>>& VtkDrawsNothing()
{
  static const std::vector<std::pair<std::string, std::string>> cells = {
    { "translucent, renderer depth peeling, multisampled window",
      "VTK's dual depth peeling (9.1 and 9.3 measured) draws no translucent geometry in a "
      "multisampled window "
      "(vtkfx's oit pass draws with per-pixel lists there)" },
    { "renderer shadows",
      "VTK's vtkShadowMapPass (vtkRenderer::UseShadows) draws opaque geometry only: a "
      "translucent actor is not drawn" },
  };
  return cells;
}

/// Cells where the effect's model changes no pixel (the effect is drawn, and what it draws
/// equals VTK's picture), each with the reason. The test checks that they are unchanged.
const std::vector<std::pair<std::pair<std::string, std::string>, std::string>>& UnchangedByModel()
{
  static const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cells = {
    { { "two-sided", "points" },
      "points have no back side: gl_FrontFacing is true for every point" },
    { { "two-sided", "wireframe" },
      "VTK (9.1, 9.3) draws a wireframe as lines, and lines have no back side (gl_FrontFacing)" },
  };
  return cells;
}

const std::string* ReasonIn(
  const std::vector<std::pair<std::string, std::string>>& list, const std::string& key)
{
  for (const auto& entry : list)
  {
    if (entry.first == key)
    {
      return &entry.second;
    }
  }
  return nullptr;
}

/// Cells where the pass's model changes no pixel, each with the reason; checked unchanged.
const std::vector<std::pair<std::pair<std::string, std::string>, std::string>>& PassUnchanged()
{
  static const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cells = {
    { { "depth-peeling", "translucent, renderer depth peeling" },
      "the renderer's depth peeling is VTK's dual depth peeling already: the same pass" },
    { { "depth-peeling", "point RGB scalars, renderer depth peeling" },
      "the renderer's depth peeling is VTK's dual depth peeling already: the same pass" },
    { { "depth-peeling", "cell RGBA scalars, renderer depth peeling" },
      "the renderer's depth peeling is VTK's dual depth peeling already: the same pass" },
    { { "depth-peeling", "lookup table, renderer depth peeling" },
      "the renderer's depth peeling is VTK's dual depth peeling already: the same pass" },
    { { "depth-peeling", "translucent, vtkfx oit peeling" },
      "vtkfx's peeling and VTK's dual depth peeling composite the same layers of one sphere" },
    { { "oit", "translucent, vtkfx oit lists" },
      "the configuration's own pass is vtkfx's oit with per-pixel lists already" },
  };
  return cells;
}

/// Effects the matrix leaves to their own tests, each with the reason.
const std::vector<std::pair<std::string, std::string>>& NotInTheMatrix()
{
  static const std::vector<std::pair<std::string, std::string>> skipped = {
    { "sphere-shadows", "needs sphere impostors casting (TestSphereShadowEffect.cxx)" },
  };
  return skipped;
}

std::vector<std::string> MatrixEffects()
{
  std::vector<std::string> names;
  for (const vtkfx::Description& d : vtkfx::EffectDescriptions())
  {
    const bool skipped = std::any_of(NotInTheMatrix().begin(), NotInTheMatrix().end(),
      [&](const std::pair<std::string, std::string>& s) { return s.first == d.Name; });
    if (d.Make && !skipped)
    {
      names.push_back(d.Name);
    }
  }
  return names;
}

class ConfigurationMatrix : public ::testing::TestWithParam<std::string>
{
};
}

TEST(ConfigurationMatrixSetup, EveryEffectIsInTheMatrixOrSaysWhyNot)
{
  for (const auto& s : NotInTheMatrix())
  {
    EXPECT_NO_THROW(vtkfx::FindDescription("--effect", s.first)) << s.first;
  }
  EXPECT_EQ(MatrixEffects().size() + NotInTheMatrix().size(), vtkfx::EffectDescriptions().size());
}

namespace
{
/// Every configuration with the subject and without: drawn, refused, unchanged as its model
/// says, or VTK drawing nothing; never silently unchanged. A pass chain must also say what of
/// the configuration's own it replaces. The table goes to Testing/Output.
void CheckEveryCell(const Subject& subject)
{
  const vtkfx::Description& d = *subject.D;
  // The base: opaque where the subject changes the opaque sphere, else translucent (the
  // silhouette changes only opacity, the translucency passes only translucent actors)
  const Configuration& first = Configurations().front();
  bool translucentBase = false;
  if (Changed(
        Draw(first, subject, false, false).Pixels, Draw(first, subject, true, false).Pixels) == 0)
  {
    translucentBase = true;
  }
  std::ostringstream table;
  table << "| " << d.Name << " in | plain pixels | changed by the "
        << (subject.Pass ? "pass" : "effect") << " | outcome |\n"
        << "|---|---|---|---|\n";
  std::vector<std::string> silent;
  for (const Configuration& c : Configurations())
  {
    const Drawn plain = Draw(c, subject, false, translucentBase);
    const Drawn with = Draw(c, subject, true, translucentBase);
    const int drawn = NotBackground(plain.Pixels);
    const int changed = Changed(plain.Pixels, with.Pixels);
    const bool reported = with.Errors + with.Warnings > plain.Errors + plain.Warnings;
    // drawn: at least 1% of the actor's pixels changed (and 3): a pixel or two of rounding
    // between VTK's shader and the merged one is no effect
    const bool visible = changed >= std::max(3, drawn / 100);
    const std::string* byModel = nullptr;
    for (const auto& cell : subject.Pass ? PassUnchanged() : UnchangedByModel())
    {
      byModel = cell.first.first == d.Name && cell.first.second == c.Name ? &cell.second : byModel;
    }
    static const std::string opaqueCasters =
      "translucent actors cast no planar shadow (the book's model: the casters are opaque)";
    const bool saysReplaced = with.Text.find("no longer draw") != std::string::npos;
    // (where the chain replaces the configuration's own pass, the picture changes by that)
    if (subject.Pass && d.Name == "planar-shadow" && with.ActorTranslucent && !saysReplaced)
    {
      byModel = &opaqueCasters;
    }
    const std::string* vtkNothing = ReasonIn(VtkDrawsNothing(), c.Name);
    std::string outcome;
    if (byModel)
    {
      outcome = "unchanged by the model: " + *byModel;
      EXPECT_FALSE(visible) << d.Name << " in " << c.Name << ": listed as unchanged by the model";
    }
    else if (visible && with.Errors <= plain.Errors && (saysReplaced || !reported))
    {
      outcome = saysReplaced ? "drawn; says what it replaces: " + FirstLine(with.Text) : "drawn";
    }
    else if (reported)
    {
      // an error is a refusal even where the picture changes: by what PrepareActor set on
      // the actor (translucent-body's ForceTranslucent), not by the effect's code
      outcome = "refused: " + FirstLine(with.Text);
    }
    else if (drawn == 0 && NotBackground(with.Pixels) == 0 && vtkNothing)
    {
      outcome = "VTK draws nothing of the actor (plain VTK too): " + *vtkNothing;
    }
    else
    {
      outcome = drawn == 0 ? "SILENTLY UNCHANGED (VTK draws nothing)" : "SILENTLY UNCHANGED";
      silent.push_back(c.Name);
    }
    if (subject.Pass)
    {
      // what the pass chain replaces of the configuration's own is said, and only that
      EXPECT_EQ(saysReplaced, with.HasWhatPassesReplace)
        << d.Name << " in " << c.Name << ": " << with.Text;
    }
    EXPECT_EQ(plain.Errors, 0) << c.Name << ": plain VTK reported: " << plain.Text;
    table << "| " << c.Name << " | " << drawn << " | " << changed << " | " << outcome << " |\n";
  }
  std::ofstream(std::string(VTKFX_TEST_OUTPUT_DIR) + "/configuration-matrix-" +
    (subject.Pass ? "pass-" : "") + d.Name + (vtkfx::test::WindowIsX() ? "-x" : "") + ".md")
    << table.str();
  std::ostringstream list;
  for (const std::string& name : silent)
  {
    list << "\n  " << name;
  }
  EXPECT_TRUE(silent.empty()) << d.Name << " silently does nothing in:" << list.str() << "\n"
                              << table.str();
}

std::vector<std::string> MatrixPasses()
{
  std::vector<std::string> names;
  for (const vtkfx::Description& d : vtkfx::PassDescriptions())
  {
    names.push_back(d.Name);
  }
  return names;
}

class PassConfigurationMatrix : public ::testing::TestWithParam<std::string>
{
};

std::string ParamName(const ::testing::TestParamInfo<std::string>& info)
{
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}
}

TEST_P(ConfigurationMatrix, EveryCellDrawsTheEffectOrRefusesIt)
{
  CheckEveryCell({ &vtkfx::FindDescription("--effect", GetParam()), false });
}

// The passes of the descriptions (a new one joins without an edit), installed on the
// configuration's renderer as vtkfx-render and Python's set_pass install them.
TEST_P(PassConfigurationMatrix, EveryCellDrawsThePassOrSaysWhatItReplaces)
{
  CheckEveryCell({ &vtkfx::FindDescription("--pass", GetParam()), true });
}

INSTANTIATE_TEST_SUITE_P(
  Passes, PassConfigurationMatrix, ::testing::ValuesIn(MatrixPasses()), ParamName);

INSTANTIATE_TEST_SUITE_P(
  Effects, ConfigurationMatrix, ::testing::ValuesIn(MatrixEffects()), ParamName);
