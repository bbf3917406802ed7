#include "vtkfxBenchScenes.h"

#include "vtkFXBodyThicknessPass.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFrameReport.h"           // what the auto rows chose
#include "vtkFXOffscreenRenderWindow.h" // vtkfx::Headless
#include "vtkFXOrderIndependentPass.h"
#include "vtkFXSilhouetteEffect.h"
#include "vtkFXTwoSidedLightingEffect.h"
#include "vtkfxPixelCompare.h" // the error against the reference

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkClipClosedSurface.h> // the cutaway rows' filters, held by the bench
#include <vtkDualDepthPeelingPass.h>
#include <vtkLightCollection.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOrderIndependentTranslucentPass.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib> // std::getenv

namespace vtkfx
{
namespace bench
{
namespace
{
// Three nested spheres (the translucent scene needs layers), sharing the
// triangle budget.
const double Radii[3] = { 0.5, 0.36, 0.22 };
const double Colours[3][3] = { { 0.9, 0.3, 0.2 }, { 0.3, 0.8, 0.3 }, { 0.2, 0.4, 0.9 } };

std::string Count(int n)
{
  return n >= 1000000 ? std::to_string(n / 1000000) + "M"
    : n >= 1000       ? std::to_string(n / 1000) + "k"
                      : std::to_string(n);
}
}

std::string Case::Name() const
{
  const std::string size = !this->Spheres.empty() || this->SphereShadows
    ? "spheres" + Count(this->Triangles)
    : !this->Shadow.empty()                    ? "caster" + Count(this->Triangles)
    : this->Texture.rfind("parallax-", 0) == 0 ? std::to_string(this->Resolution) + "deg"
    : this->Resolution > 0
    ? std::to_string(this->Resolution) + "x" + std::to_string(this->Resolution)
    : this->Layers > 0 ? std::to_string(this->Layers) + "layers"
                       : Count(this->Triangles);
  return this->Scene + "/" + this->Method + "/" + size;
}

std::vector<Case> BaselineCases()
{
  std::vector<Case> cases;
  for (int triangles : { 10000, 100000, 1000000 })
  {
    Case opaque;
    opaque.Scene = "opaque";
    opaque.Method = opaque.Baseline = "plain VTK";
    opaque.Triangles = triangles;
    cases.push_back(opaque);

    Case oit = opaque;
    oit.Scene = "translucent";
    oit.Method = oit.Baseline = "plain VTK (default OIT, w=1)";
    oit.Opacity = 0.4;
    oit.Approximate = true;
    cases.push_back(oit);

    Case peeling = oit;
    peeling.Method = "VTK dual depth peeling (8 peels)";
    peeling.Peels = 8;
    cases.push_back(peeling);
  }
  return cases;
}

namespace
{
// A row of `base`'s scene: another method, drawn with `effect` (one of the
// two the auto row chooses between: `choice`).
Case Variant(
  const Case& base, const std::string& method, const std::string& effect, bool choice = false)
{
  Case c = base;
  c.Method = method;
  c.Effect = effect;
  c.AutoChoice = choice;
  return c;
}
}

Case HarnessCheck(const Case& plain)
{
  Case twin = plain;
  twin.Method = "plain VTK again (harness check)";
  twin.Effect = twin.Cut.empty() ? HarnessCheckEffect : "";
  twin.Cut = twin.Cut.empty() ? "" : "none";
  twin.Approximate = false;
  return twin;
}

std::vector<Case> SilhouetteCases()
{
  std::vector<Case> cases;
  for (int resolution : { 20, 100, 300, 1000 })
  {
    for (bool lit : { false, true })
    {
      Case plain;
      plain.Lit = lit;
      plain.Scene = lit ? "silhouette sphere, lit" : "silhouette sphere";
      plain.Method = plain.Baseline = "plain VTK translucent";
      plain.Resolution = resolution;
      plain.Triangles = 2 * resolution * (resolution - 2);
      plain.Opacity = 0.3;
      plain.Approximate = true; // the error of leaving the effect out
      cases.push_back(plain);
      const Case fragment = Variant(plain, "silhouette fragment", "silhouette-fragment", true);
      cases.push_back(fragment);
      if (!lit) // lit, VTK interpolates the position anyway
      {
        // the two ways the automatic row chooses between, side by side
        cases.push_back(Variant(fragment, "silhouette fragment, V interpolated",
          "silhouette-fragment-interpolated", false));
        cases.push_back(Variant(
          fragment, "silhouette fragment, V from the pixel", "silhouette-fragment-pixel", false));
      }
      cases.push_back(Variant(plain, "silhouette vertex", "silhouette-vertex", true));
      // the accuracy budget's choice (1/255) among the three
      cases.push_back(Variant(plain, "silhouette auto", "silhouette-auto"));
      Case idle = plain;
      idle.Method = "silhouette exponent 0 (idle)";
      idle.Effect = "silhouette-idle";
      idle.Approximate = false; // alpha' = alpha: plain VTK's error
      cases.push_back(idle);
      cases.push_back(HarnessCheck(plain));
      if (!lit && (resolution == 100 || resolution == 300))
      {
        // the same figure in the other arrangement: plain VTK's actor and this
        // row's in one renderer, a frame each by visibility
        Case shared = fragment;
        shared.Method = "silhouette fragment, one renderer";
        shared.OneRenderer = true;
        shared.AutoChoice = false;
        cases.push_back(shared);
        Case twin = HarnessCheck(plain);
        twin.Method = "plain VTK again, one renderer (harness check)";
        twin.OneRenderer = true;
        cases.push_back(twin);
      }
    }
  }
  return cases;
}

std::vector<Case> TwoSidedCases()
{
  std::vector<Case> cases;
  for (int resolution : { 20, 100, 300, 1000 })
  {
    Case plain;
    plain.TwoSided = true;
    plain.Scene = "two-sided half sphere";
    plain.Method = plain.Baseline = "plain VTK lit";
    plain.Resolution = resolution;
    plain.Triangles = resolution * (resolution - 2);
    plain.Approximate = true; // the error of leaving the effect out: the back in the front material
    cases.push_back(plain);
    cases.push_back(Variant(plain, "two-sided pixel", "two-sided-pixel", true));
    cases.push_back(Variant(plain, "two-sided vertex", "two-sided-vertex", true));
    cases.push_back(Variant(plain, "two-sided auto", "two-sided-auto")); // the budget's choice
  }
  return cases;
}

namespace
{
// The two-sided scene's materials: blue outside (front), orange inside (back).
const double TwoSidedFront[3] = { 0.2, 0.45, 0.8 }, TwoSidedBack[3] = { 0.9, 0.5, 0.1 };
const double TwoSidedKa = 0.1, TwoSidedKd = 0.7, TwoSidedKs = 0.3;
const double TwoSidedFrontPower = 20, TwoSidedBackPower = 5;

// Layer k of n: a quad at z in [1, -1], its colour (one for all: the one-colour
// scenes), opacity 0.3; drawn in an order that is not the depth order.
struct LayerSpec
{
  double Z, Colour[3], Alpha;
};
std::vector<LayerSpec> LayerSpecs(const Case& c)
{
  const int n = c.Layers;
  std::vector<LayerSpec> layers;
  for (int k = 0; k < n; ++k)
  {
    const double h = c.OneColour ? 0.5 : static_cast<double>(k) / std::max(1, n - 1);
    const double odd = c.OneColour ? 0.5 : k % 2;
    layers.push_back({ 1.0 - 2.0 * static_cast<double>(k) / std::max(1, n - 1),
      { 1.0 - h, 0.3 + 0.5 * h, 0.2 + 0.7 * odd }, 0.3 });
  }
  std::rotate(layers.begin(), layers.begin() + n / 2, layers.end());
  return layers;
}
const double LayerBackground[3] = { 0.2, 0.3, 0.4 };
}

std::vector<Case> OITCases()
{
  std::vector<Case> cases;
  // With nothing translucent in view the pass must cost nothing.
  Case opaque;
  opaque.Scene = "oit, opaque layers only";
  opaque.Method = opaque.Baseline = "no OIT pass";
  opaque.Layers = 8;
  opaque.Triangles = 16;
  opaque.Opacity = 1.0;
  opaque.PlainSteps = true;
  cases.push_back(opaque);
  Case opaqueWithPass = opaque;
  opaqueWithPass.PlainSteps = false;
  opaqueWithPass.Method = "vtkfx weighted eq.7";
  opaqueWithPass.OIT = "weighted";
  cases.push_back(opaqueWithPass);
  for (int size : { 512, 1024 })
  {
    for (int layers : { 2, 8, 32, 128 })
    {
      Case base;
      base.Scene = "oit " + std::to_string(layers) + " layers " + std::to_string(size) + "px";
      base.Method = base.Baseline = "VTK default (w=1, half floats)";
      base.Layers = layers;
      base.Triangles = 2 * layers;
      base.Size = size;
      base.Approximate = true;
      base.Opacity = 0.3;
      cases.push_back(base);
      for (const char* method : { "book", "weighted" })
      {
        Case c = base;
        c.OIT = method;
        c.Method = std::string("vtkfx ") + method + (c.OIT == "weighted" ? " eq.7" : "");
        c.AutoChoice = c.OIT == "weighted";
        cases.push_back(c);
      }
      Case lists = base;
      lists.OIT = "lists";
      lists.Method = "vtkfx per-pixel lists";
      lists.AutoChoice = true;
      cases.push_back(lists);
      Case uniform = base;
      uniform.OIT = "weighted";
      uniform.Weight = 0;
      uniform.Method = "vtkfx weighted w=1";
      cases.push_back(uniform);
      // auto draws the lists here (the layers' colours differ): to 32 layers,
      // as peeling, since at 128 each lists frame takes seconds on llvmpipe;
      // at 512x512 (1024 adds only time: the suite's smoke run draws every case)
      if (layers <= 32 && size == 512)
      {
        Case automatic = base;
        automatic.OIT = "auto";
        automatic.Method = "vtkfx auto";
        cases.push_back(automatic);
      }
      // dual depth peeling redraws every layer per peel: at 128 layers that is
      // minutes a frame on llvmpipe, so it is measured up to 32 layers
      for (int peels : { layers / 4, layers / 2 }) // dual peeling takes two layers a peel
      {
        if (layers > 32 || peels < 1 || (peels == layers / 4 && layers / 4 == layers / 2))
        {
          continue;
        }
        Case p = base;
        p.OIT = "peeling";
        p.Peels = std::max(1, peels);
        p.Method = "vtkfx peeling " + std::to_string(p.Peels) + " peels";
        cases.push_back(p);
      }
    }
  }
  // Layers of one colour: weighted blending is exact there, and auto takes it:
  // unlit, from the actors' colours; lit (head-on under the headlight: each
  // layer still its diffuse colour), from its measurement of each frame.
  for (const auto& [layers, lit] :
    { std::make_pair(8, false), std::make_pair(32, false), std::make_pair(8, true) })
  {
    Case base;
    base.Scene = std::string("oit one colour") + (lit ? " lit " : " ") + std::to_string(layers) +
      " layers 512px";
    base.Lit = lit;
    base.Method = base.Baseline = "VTK default (w=1, half floats)";
    base.Layers = layers;
    base.OneColour = true;
    base.Triangles = 2 * layers;
    base.Approximate = true;
    base.Opacity = 0.3;
    cases.push_back(base);
    for (const char* method : { "weighted", "lists", "auto" })
    {
      Case c = base;
      c.OIT = method;
      c.Method = std::string("vtkfx ") + (c.OIT == "weighted" ? "weighted eq.7" : method);
      c.Method = c.OIT == "lists" ? "vtkfx per-pixel lists" : c.Method;
      c.AutoChoice = c.OIT != "auto";
      cases.push_back(c);
    }
  }
  return cases;
}

Bench::Bench(int width, int height)
  : Width(width)
  , Height(height)
{
  this->Window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  this->Window->SetSize(width, height);
}

namespace
{
std::string& GLDescription()
{
  static std::string description;
  return description;
}
}

std::string GLInUse()
{
  return GLDescription();
}

void Bench::RecordGL()
{
  auto* headless = vtkFXOffscreenRenderWindow::SafeDownCast(this->Window);
  if (headless && GLDescription().empty())
  {
    const std::string gl = headless->GetGLVersionString();
    const std::string display = headless->GetDisplayDescription();
    GLDescription() = gl + (display.empty() || gl.empty() ? "" : ", " + display);
  }
}

Bench::~Bench()
{
  // Renderers not in the window at the end still hold GL resources.
  this->Window->MakeCurrent();
  for (auto& entry : this->Renderers)
  {
    entry.second->ReleaseGraphicsResources(this->Window);
  }
  this->Window->Finalize();
}

vtkRenderer* Bench::RendererFor(const Case& c)
{
  const std::string key = c.Name();
  auto found = this->Renderers.find(key);
  if (found != this->Renderers.end())
  {
    return found->second;
  }
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  if (!c.Texture.empty())
  {
    this->AddTextureScene(c, renderer);
  }
  else if (!c.Toon.empty())
  {
    this->AddToonScene(c, renderer);
  }
  else if (!c.Cut.empty())
  {
    this->AddCutawayScene(c, renderer);
  }
  else if (c.TwoSided)
  {
    this->AddTwoSidedScene(c, renderer);
  }
  else if (!c.Lighting.empty())
  {
    this->AddLightingScene(c, renderer);
  }
  else if (!c.Body.empty())
  {
    this->AddBodyScene(c, renderer);
  }
  else if (!c.Spheres.empty())
  {
    this->AddSphereScene(c, renderer);
  }
  else if (c.SphereShadows)
  {
    this->AddSphereShadowScene(c, renderer);
  }
  else if (!c.Shadow.empty())
  {
    this->AddShadowScene(c, renderer);
  }
  else if (c.Resolution > 0)
  {
    this->AddSilhouetteScene(c, renderer);
  }
  else if (c.Layers > 0)
  {
    this->AddLayers(c, renderer);
  }
  else
  {
    this->AddNestedSpheres(c, renderer);
  }
  vtkNew<vtkRenderStepsPass> steps;
  if (c.PlainSteps)
  {
    // the steps' own (unsorted) translucent pass
  }
  else if (!c.OIT.empty())
  {
    vtkNew<vtkFXOrderIndependentPass> oit;
    oit->SetMethod(vtkFXOrderIndependentPass::GetMethodFromString(c.OIT.c_str()));
    oit->SetWeightFunction(c.Weight);
    oit->SetNumberOfPeels(std::max(1, c.Peels));
    oit->SetMaximumNumberOfNodes(vtkIdType(1) << 26); // 2 GiB: 128 layers at 512x512
    oit->SetTranslucentPass(steps->GetTranslucentPass());
    steps->SetTranslucentPass(oit);
  }
  else if (!c.Body.empty())
  {
    steps->SetTranslucentPass(this->BodyPass(steps->GetTranslucentPass()));
  }
  else if (c.Peels > 0)
  {
    vtkNew<vtkDualDepthPeelingPass> peeling;
    peeling->SetTranslucentPass(steps->GetTranslucentPass());
    peeling->SetMaximumNumberOfPeels(c.Peels);
    peeling->SetOcclusionRatio(0.0);
    steps->SetTranslucentPass(peeling);
  }
  else
  {
    vtkNew<vtkOrderIndependentTranslucentPass> oit; // VTK's default translucency
    oit->SetTranslucentPass(steps->GetTranslucentPass());
    steps->SetTranslucentPass(oit);
  }
  this->AddProjector(c, steps); // the projector rows' pass around the opaque step
  if (!c.Shadow.empty())
  {
    renderer->SetPass(this->ShadowPass(c, steps));
  }
  else
  {
    renderer->SetPass(this->ToonPass(c, steps)); // the steps alone but for screen outlines
  }
  this->Renderers[key] = renderer;
  return renderer;
}

void Bench::AddNestedSpheres(const Case& c, vtkRenderer* renderer)
{
  std::vector<vtkSmartPointer<vtkPolyData>>& meshes = this->Meshes[c.Triangles];
  if (meshes.empty())
  {
    // A sphere of resolution r has 2r(r-2) triangles; split the budget by area.
    double areas = 0;
    for (double r : Radii)
    {
      areas += r * r;
    }
    for (double r : Radii)
    {
      const double share = c.Triangles * r * r / areas;
      const int resolution = static_cast<int>(std::ceil(1 + std::sqrt(1 + share / 2)));
      vtkNew<vtkSphereSource> sphere;
      sphere->SetRadius(r);
      sphere->SetThetaResolution(resolution);
      sphere->SetPhiResolution(resolution);
      sphere->Update();
      meshes.emplace_back(sphere->GetOutput());
    }
  }
  for (size_t i = 0; i < meshes.size(); ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(meshes[i]);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(Colours[i][0], Colours[i][1], Colours[i][2]);
    actor->GetProperty()->SetOpacity(c.Opacity);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(20);
    renderer->AddActor(actor);
  }
  renderer->SetBackground(1, 1, 1);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
}

void Bench::AddLayers(const Case& c, vtkRenderer* renderer)
{
  for (const LayerSpec& l : LayerSpecs(c))
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-2, -2, l.Z);
    plane->SetPoint1(2, -2, l.Z);
    plane->SetPoint2(-2, 2, l.Z);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(l.Colour[0], l.Colour[1], l.Colour[2]);
    actor->GetProperty()->SetOpacity(c.Opacity < 1 ? l.Alpha : 1.0);
    actor->GetProperty()->SetLighting(c.Lit); // lit: head-on, N.L = 1: the same colour
    renderer->AddActor(actor);
  }
  renderer->SetBackground(LayerBackground[0], LayerBackground[1], LayerBackground[2]);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetParallelScale(0.5);
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetClippingRange(0.5, 100.0);
}

vtkSmartPointer<vtkRenderPass> Bench::BodyPass(vtkRenderPass* geometry)
{
  vtkNew<vtkOrderIndependentTranslucentPass> oit; // VTK's default translucency
  oit->SetTranslucentPass(geometry);
  auto thickness = vtkSmartPointer<vtkFXBodyThicknessPass>::New();
  thickness->SetTranslucentPass(oit);
  return thickness;
}

vtkSmartPointer<vtkFXFloatCapturePass> Bench::RenderToFloat(
  vtkRenderer* renderer, vtkRenderPass* steps)
{
  auto capture = vtkSmartPointer<vtkFXFloatCapturePass>::New();
  capture->SetDelegatePass(steps);
  renderer->SetPass(capture);
  this->Window->GetRenderers()->RemoveAllItems();
  this->Window->AddRenderer(renderer);
  this->Window->SetSize(this->Width, this->Height);
  this->Window->Render();
  return capture;
}

vtkPolyData* Bench::SphereMesh(int resolution)
{
  std::vector<vtkSmartPointer<vtkPolyData>>& meshes = this->Meshes[-resolution];
  if (meshes.empty())
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.5);
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->Update();
    meshes.emplace_back(sphere->GetOutput());
  }
  return meshes[0];
}

void Bench::AddSilhouetteScene(const Case& c, vtkRenderer* renderer)
{
  if (c.OneRenderer)
  {
    Case plain = c; // plain VTK's actor first, with a mapper of its own
    plain.OneRenderer = false;
    plain.Effect.clear();
    this->AddSilhouetteScene(plain, renderer);
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->SphereMesh(c.Resolution));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->GetProperty()->SetOpacity(c.Opacity);
  actor->GetProperty()->SetLighting(c.Lit);
  actor->GetProperty()->SetSpecular(c.Lit ? 0.4 : 0.0);
  actor->GetProperty()->BackfaceCullingOn(); // one layer: red (unlit) or alpha is alpha'
  if (!c.Effect.empty() && c.Effect != HarnessCheckEffect)
  {
    vtkNew<vtkFXSilhouetteEffect> silhouette;
    silhouette->SetMode(c.Effect == "silhouette-vertex" ? vtkFXSilhouetteEffect::Vertex
        : c.Effect == "silhouette-auto"                 ? vtkFXSilhouetteEffect::Auto
                                                        : vtkFXSilhouetteEffect::Fragment);
    silhouette->SetExponent(c.Effect == "silhouette-idle" ? 0.0 : 1.0);
    vtkFXEffectStack* stack = vtkFXEffectStack::For(actor);
    stack->AddEffect(silhouette);
    const bool interpolated = c.Effect == "silhouette-fragment-interpolated";
    const bool pixel = c.Effect == "silhouette-fragment-pixel";
    stack->SetViewVectorSource(interpolated ? vtkFXEffectStack::InterpolatedViewVector
        : pixel                             ? vtkFXEffectStack::PixelViewVector
                                            : vtkFXEffectStack::AutomaticViewVector);
    if (interpolated || pixel)
    {
      silhouette->SetCosineTolerance(0.0); // N and V per fragment at every density
    }
  }
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
}

void Bench::AddTwoSidedScene(const Case& c, vtkRenderer* renderer)
{
  std::vector<vtkSmartPointer<vtkPolyData>>& meshes = this->Meshes[-c.Resolution - 1000000];
  if (meshes.empty())
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(0.5);
    sphere->SetThetaResolution(c.Resolution);
    sphere->SetPhiResolution(c.Resolution);
    sphere->SetEndTheta(180); // the half with y >= 0, open towards -y
    sphere->Update();
    meshes.emplace_back(sphere->GetOutput());
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(meshes[0]);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* front = actor->GetProperty();
  front->SetColor(TwoSidedFront[0], TwoSidedFront[1], TwoSidedFront[2]);
  front->SetAmbient(TwoSidedKa);
  front->SetDiffuse(TwoSidedKd);
  front->SetSpecular(TwoSidedKs);
  front->SetSpecularPower(TwoSidedFrontPower);
  if (!c.Effect.empty())
  {
    vtkNew<vtkProperty> back;
    back->DeepCopy(front);
    back->SetColor(TwoSidedBack[0], TwoSidedBack[1], TwoSidedBack[2]);
    back->SetSpecularPower(TwoSidedBackPower);
    vtkNew<vtkFXTwoSidedLightingEffect> twoSided;
    twoSided->SetBackProperty(back);
    twoSided->SetMode(c.Effect == "two-sided-vertex" ? vtkFXTwoSidedLightingEffect::Vertex
        : c.Effect == "two-sided-auto"               ? vtkFXTwoSidedLightingEffect::Auto
                                                     : vtkFXTwoSidedLightingEffect::Pixel);
    vtkFXEffectStack::For(actor)->AddEffect(twoSided);
  }
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.9, -1.6, 1.1); // into the open half: outside and inside in view
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
}

void Bench::MeasureTwoSidedError(Case& c)
{
  vtkNew<vtkRenderer> renderer;
  this->AddTwoSidedScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);

  // The model: the true half sphere (radius 0.5, y >= 0) under VTK's white
  // headlight, outside in the front material, inside in the back one.
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* eye = camera->GetPosition();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  double sum = 0, worst = 0;
  int covered = 0;
  for (int y = 0; y < this->Height; ++y)
  {
    for (int x = 0; x < this->Width; ++x)
    {
      renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.0);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      double d[3] = { w[0] / w[3] - eye[0], w[1] / w[3] - eye[1], w[2] / w[3] - eye[2] };
      vtkMath::Normalize(d);
      const double b = vtkMath::Dot(eye, d), cc = vtkMath::Dot(eye, eye) - 0.25;
      const double disc = b * b - cc;
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      if (disc < 0)
      {
        continue;
      }
      // the nearer hit on the kept half; the far one is the inside
      double t = -b - std::sqrt(disc);
      bool outside = eye[1] + t * d[1] >= 0;
      if (!outside)
      {
        t = -b + std::sqrt(disc);
        if (eye[1] + t * d[1] < 0)
        {
          continue;
        }
      }
      const double p[3] = { eye[0] + t * d[0], eye[1] + t * d[1], eye[2] + t * d[2] };
      if (std::abs(p[1]) < 0.01 || rgba[0] + rgba[1] + rgba[2] <= 0.0f)
      {
        continue; // the rim: triangles and the true surface end apart
      }
      double n[3] = { 2 * p[0], 2 * p[1], 2 * p[2] }; // outward, unit
      if (!outside)
      {
        n[0] = -n[0], n[1] = -n[1], n[2] = -n[2]; // the back is lit from inside
      }
      const double nz = view->GetElement(2, 0) * n[0] + view->GetElement(2, 1) * n[1] +
        view->GetElement(2, 2) * n[2];
      const double* colour = outside ? TwoSidedFront : TwoSidedBack;
      const double power = outside ? TwoSidedFrontPower : TwoSidedBackPower;
      const double df = std::max(0.0, nz), sf = df > 0 ? std::pow(df, power) : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        // (vtkProperty::SetColor sets the specular colour too)
        const double exact = (TwoSidedKa + TwoSidedKd * df + TwoSidedKs * sf) * colour[k];
        const double error = std::abs(rgba[k] - exact);
        sum += error * error;
        worst = std::max(worst, error);
      }
      ++covered;
    }
  }
  c.ErrorRms = covered ? std::sqrt(sum / (3 * covered)) * 255.0 : -1;
  c.ErrorMax = worst * 255.0;
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}

void Bench::MeasureSilhouetteError(Case& c)
{
  // Float readback of alpha' (plain alpha blending into a float target)...
  vtkNew<vtkRenderer> renderer;
  this->AddSilhouetteScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXFloatCapturePass> capture;
  capture->SetDelegatePass(steps);
  renderer->SetPass(capture);
  this->Window->GetRenderers()->RemoveAllItems();
  this->Window->AddRenderer(renderer);
  this->Window->Render();

  // ...against the exact alpha' of the true sphere (radius 0.5 at the origin),
  // in double precision, over the pixels both cover.
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* eye = camera->GetPosition();
  vtkNew<vtkMatrix4x4> view;
  view->DeepCopy(camera->GetViewTransformMatrix());
  double sum = 0, worst = 0;
  int covered = 0;
  for (int y = 0; y < this->Height; ++y)
  {
    for (int x = 0; x < this->Width; ++x)
    {
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      // unlit white over black: red is alpha'; lit: the framebuffer alpha is
      // (background alpha 0, alpha blended with ONE, ONE_MINUS_SRC_ALPHA)
      const float measured = c.Lit ? rgba[3] : rgba[0];
      // the ray from the eye through the pixel centre, in world coordinates
      renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.0);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      double d[3] = { w[0] / w[3] - eye[0], w[1] / w[3] - eye[1], w[2] / w[3] - eye[2] };
      vtkMath::Normalize(d);
      // |eye + t d| = 0.5
      const double b = vtkMath::Dot(eye, d), cc = vtkMath::Dot(eye, eye) - 0.25;
      const double disc = b * b - cc;
      if (disc < 0 || measured <= 0.0f)
      {
        continue;
      }
      const double t = -b - std::sqrt(disc);
      double n[3] = { eye[0] + t * d[0], eye[1] + t * d[1], eye[2] + t * d[2] };
      vtkMath::Normalize(n); // the sphere's normal; V = -d: V.N in any frame
      const double vDotN = std::abs(vtkMath::Dot(n, d));
      const double exact = std::min(1.0, c.Opacity / vDotN);
      const double error = std::abs(measured - exact);
      sum += error * error;
      worst = std::max(worst, error);
      ++covered;
    }
  }
  c.ErrorRms = covered ? std::sqrt(sum / covered) * 255.0 : -1;
  c.ErrorMax = worst * 255.0;
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}

namespace
{
// Frees a renderer's GL resources between the runs of its case, for it to
// draw again in the next run. VTK 9.1's vtkShadowMapBakerPass frees its maps
// there but bakes again only when a light or prop changed, and
// vtkShadowMapPass then reads the freed maps (a null read: the ground-shadow
// rows crashed on their second run). A light collection marked modified makes
// the baker bake.
void ReleaseKeptRenderer(vtkRenderer* renderer, vtkRenderWindow* window)
{
  renderer->ReleaseGraphicsResources(window);
  renderer->GetLights()->Modified();
}
}

void Bench::Run(Case& c, benchmark::State& state)
{
  // the baseline's frames interleaved with this row's, in one window: both
  // ratios' terms come from the same seconds of a shared machine
  const Case* base = c.BaselineCase && c.BaselineCase != &c && c.BaselineCase->Size == c.Size
    ? c.BaselineCase
    : nullptr;
  // A case's renderer lives through all of the case's runs (Google Benchmark
  // calls Run for its iteration estimate, then once per repetition), as the
  // baseline's does. Made anew for each run, a renderer drew the very frames
  // of a renderer kept from an earlier run 1.05-1.16x slower (the harness
  // row at 720 to 20k triangles; 1.00 once kept), more than warm-up frames
  // explain (100 changed nothing).
  if (!this->KeptCase.empty() && this->KeptCase != c.Name() &&
    !(base && this->KeptCase == base->Name()))
  {
    this->Renderers.erase(this->KeptCase); // its GL resources were released after its runs
  }
  this->KeptCase = c.Name();
  vtkRenderer* renderer = this->RendererFor(c);
  // OneRenderer: the baseline's actor is the first in this row's renderer
  const bool shared = c.OneRenderer && base;
  vtkRenderer* baseRenderer = shared ? renderer : base ? this->RendererFor(*base) : nullptr;
  this->Window->SetSize(c.Size, c.Size);
  // one renderer in the window at a time (two in it, one drawing, gave the
  // second a bias of its own: an idle effect, VTK's own shader, came out at
  // 1.1-1.2x at 720 triangles); in one renderer, one actor visible at a time
  auto frame = [&](vtkRenderer* drawn, bool own) {
    if (shared)
    {
      vtkActorCollection* actors = renderer->GetActors();
      vtkActor::SafeDownCast(actors->GetItemAsObject(0))->SetVisibility(!own);
      vtkActor::SafeDownCast(actors->GetItemAsObject(1))->SetVisibility(own);
    }
    this->Window->GetRenderers()->RemoveAllItems();
    this->Window->AddRenderer(drawn);
    const auto start = std::chrono::steady_clock::now();
    this->Window->Render();
    this->Window->WaitForCompletion(); // glFinish: llvmpipe queues the work, wait for the frame
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // Outside the timing: build the shaders and buffers, and let llvmpipe touch
  // every page of them (the first frames of a large mesh are slower).
  for (int warmup = 0; warmup < this->WarmupFrames; ++warmup)
  {
    frame(renderer, true);
    if (baseRenderer)
    {
      frame(baseRenderer, false);
    }
  }
  this->RecordGL();
  double baseSeconds = 0;
  int baseFrames = 0;
  bool baseFirst = true; // the order alternates, so neither is always the one after a switch
  for (auto _ : state)
  {
    double own = 0;
    if (baseRenderer && baseFirst)
    {
      baseSeconds += frame(baseRenderer, false);
      own = frame(renderer, true);
    }
    else
    {
      own = frame(renderer, true);
      if (baseRenderer)
      {
        baseSeconds += frame(baseRenderer, false);
      }
    }
    baseFrames += baseRenderer ? 1 : 0;
    baseFirst = !baseFirst;
    state.SetIterationTime(own);
  }
  this->Window->GetRenderers()->RemoveAllItems();
  this->Window->AddRenderer(renderer);
  // what the accuracy budget chose in the last frame (the auto rows)
  c.Chose.clear();
  if (vtkFXFrameReport* report = vtkFXFrameReport::Find(renderer))
  {
    for (int i = 0; i < report->GetNumberOfEntries(); ++i)
    {
      c.Chose +=
        std::string(c.Chose.empty() ? "" : "; ") + report->GetWhat(i) + ": " + report->GetMode(i);
    }
  }
  if (baseRenderer)
  {
    state.counters["baseline_ms"] = 1000.0 * baseSeconds / std::max(baseFrames, 1);
    ReleaseKeptRenderer(baseRenderer, this->Window);
  }
  c.ActualTriangles = c.Layers > 0 ? c.Triangles : 0;
  const int meshKey = c.TwoSided ? -c.Resolution - 1000000
    : c.Resolution > 0           ? -c.Resolution
                                 : c.Triangles;
  for (const auto& mesh : this->Meshes[meshKey])
  {
    c.ActualTriangles += c.Layers > 0 ? 0 : static_cast<int>(mesh->GetNumberOfPolys());
  }
  if (!c.Toon.empty())
  {
    c.ActualTriangles = static_cast<int>(this->ToonMeshFor(c)->GetNumberOfPolys());
  }
  if (!c.Cut.empty())
  {
    c.ActualTriangles = static_cast<int>(this->CutawayMeshes[c.Triangles]->GetNumberOfPolys());
    this->TimeCutterMoves(c);
  }
  if (!c.Spheres.empty())
  {
    c.ActualTriangles = c.Triangles; // the sphere count, the scene's x axis
  }
  if (c.SphereShadows)
  {
    c.ActualTriangles = c.Triangles; // the sphere count, the scene's x axis
  }
  if (!c.Texture.empty())
  {
    c.ActualTriangles = c.Triangles; // vtkTexturedSphereSource's 2 n^2
  }
  else if (!c.Shadow.empty())
  {
    c.ActualTriangles =
      static_cast<int>(this->SphereMesh(ShadowCasterResolution(c.Triangles))->GetNumberOfPolys());
  }
  state.counters["triangles"] = c.ActualTriangles;
  // Free this case's buffers before the next case: with the renderers of
  // earlier cases holding their (large) buffers, frame times of later cases
  // swung by 3x on the 2-core machine (the renderer itself is dropped when
  // the next case starts).
  ReleaseKeptRenderer(renderer, this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}

std::vector<unsigned char> Bench::Capture(const Case& c)
{
  this->Window->GetRenderers()->RemoveAllItems();
  this->Window->AddRenderer(this->RendererFor(c));
  this->Window->SetSize(c.Size, c.Size);
  this->Window->Render();
  vtkNew<vtkUnsignedCharArray> rgba;
  this->Window->GetRGBACharPixelData(0, 0, c.Size - 1, c.Size - 1, 0, rgba);
  return std::vector<unsigned char>(
    rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
}

void Bench::MeasureErrors(std::vector<Case>& cases)
{
  for (Case& c : cases)
  {
    if (!c.Approximate)
    {
      continue;
    }
    if (c.TwoSided)
    {
      this->MeasureTwoSidedError(c);
      continue;
    }
    if (!c.Texture.empty())
    {
      this->MeasureTextureError(c);
      continue;
    }
    if (!c.Lighting.empty())
    {
      this->MeasureLightingError(c);
      continue;
    }
    if (!c.Body.empty())
    {
      this->MeasureBodyError(c);
      continue;
    }
    if (!c.Spheres.empty())
    {
      this->MeasureSphereError(c);
      continue;
    }
    if (c.SphereShadows)
    {
      this->MeasureSphereShadowError(c);
      continue;
    }
    if (!c.Shadow.empty())
    {
      this->MeasureShadowError(c);
      continue;
    }
    if (!c.Toon.empty())
    {
      this->MeasureToonQuality(c);
      continue;
    }
    if (!c.Cut.empty())
    {
      this->MeasureCutawayError(c);
      continue;
    }
    if (c.Resolution > 0)
    {
      this->MeasureSilhouetteError(c);
      continue;
    }
    if (c.Layers > 0)
    {
      // the exactly sorted composite of the layers over the background
      std::vector<LayerSpec> layers = LayerSpecs(c);
      std::sort(layers.begin(), layers.end(),
        [](const LayerSpec& a, const LayerSpec& b) { return a.Z > b.Z; });
      double exact[3] = { 0, 0, 0 }, through = 1;
      for (const LayerSpec& l : layers)
      {
        for (int i = 0; i < 3; ++i)
        {
          exact[i] += through * l.Alpha * l.Colour[i];
        }
        through *= 1 - l.Alpha;
      }
      const std::vector<unsigned char> image = this->Capture(c);
      double sum = 0, worst = 0;
      size_t over = 0;
      const size_t pixels = image.size() / 4;
      for (size_t p = 0; p < pixels; ++p)
      {
        double pixelWorst = 0;
        for (int i = 0; i < 3; ++i)
        {
          const double e =
            std::abs(image[4 * p + i] - 255.0 * (exact[i] + through * LayerBackground[i]));
          sum += e * e;
          pixelWorst = std::max(pixelWorst, e);
        }
        worst = std::max(worst, pixelWorst);
        over += pixelWorst > 1.0 ? 1 : 0;
      }
      c.PercentOver = 100.0 * over / pixels;
      c.ErrorRms = std::sqrt(sum / (3.0 * pixels));
      c.ErrorMax = worst;
      this->Renderers[c.Name()]->ReleaseGraphicsResources(this->Window);
      this->Renderers.erase(c.Name());
      continue;
    }
    // The exact reference: dual depth peeling until no fragment is left.
    Case exact = c;
    exact.Method = "reference (dual depth peeling, 64 peels)";
    exact.Peels = 64;
    const std::vector<unsigned char> reference = this->Capture(exact);
    const std::vector<unsigned char> image = this->Capture(c);
    const ImageComparison diff =
      CompareRGBA8(image.data(), reference.data(), this->Width, this->Height, ImageTolerance());
    c.ErrorRms = diff.Rms;
    c.ErrorMax = diff.MaxError;
    this->Renderers[exact.Name()]->ReleaseGraphicsResources(this->Window);
    this->Renderers.erase(exact.Name());
  }
}

//------------------------------------------------------------------------------
std::string DataDir()
{
  const char* dir = std::getenv("VTKFX_DATA_DIR");
  return dir && *dir ? dir : VTKFX_DATA_DIR;
}
}
}
