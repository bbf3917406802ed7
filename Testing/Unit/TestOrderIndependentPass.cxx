// vtkFXOrderIndependentPass against CPU models (double precision) of layers
// of translucent quads seen head-on: the exactly sorted composite, and each
// method's own formula. Float readback, so the comparisons are on values.
#include "vtkFXBlendingPass.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFrameReport.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkFXPerPixelListPass.h"
#include "vtkFXPerPixelListStatistics.h"
#include "vtkFXWeightedBlendPass.h"
#include "vtkfxTestUtilities.h"

#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkPlaneSource.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

using namespace vtkfx::test;

namespace
{
struct Layer
{
  double Z; // world z of the quad (the camera looks down -z)
  double Colour[3];
  double Alpha;
};

using Rgb = std::array<double, 3>;

// Front (largest z) to back.
std::vector<Layer> Sorted(std::vector<Layer> layers)
{
  std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) { return a.Z > b.Z; });
  return layers;
}

Rgb Exact(const std::vector<Layer>& layers, const Rgb& bg)
{
  Rgb c{ 0, 0, 0 };
  double through = 1;
  for (const Layer& l : Sorted(layers))
  {
    for (int i = 0; i < 3; ++i)
    {
      c[i] += through * l.Alpha * l.Colour[i];
    }
    through *= 1 - l.Alpha;
  }
  for (int i = 0; i < 3; ++i)
  {
    c[i] += through * bg[i];
  }
  return c;
}

double Transmittance(const std::vector<Layer>& layers)
{
  double t = 1;
  for (const Layer& l : layers)
  {
    t *= 1 - l.Alpha;
  }
  return t;
}

// The paper's weights (McGuire and Bavoil 2013, eq. 7-10) times alpha.
double Weight(int function, double alpha, double z, double d)
{
  const double a = std::abs(z);
  auto clampw = [](double w) { return std::max(1e-2, std::min(3e3, w)); };
  switch (function)
  {
    case 7:
      return alpha * clampw(10.0 / (1e-5 + std::pow(a / 5, 2) + std::pow(a / 200, 6)));
    case 8:
      return alpha * clampw(10.0 / (1e-5 + std::pow(a / 10, 3) + std::pow(a / 200, 6)));
    case 9:
      return alpha * clampw(0.03 / (1e-5 + std::pow(a / 200, 4)));
    case 10:
      return alpha * std::max(1e-2, 3e3 * std::pow(1 - d, 3));
    default:
      return 1.0;
  }
}

struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXOrderIndependentPass> OIT;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkSmartPointer<vtkRenderWindow> Window;
  std::vector<Layer> Layers;
  Rgb Background{ 0.2, 0.3, 0.4 };
  double CameraZ = 10;

  // `method`: a method's own pass installed instead of the switch (OIT).
  explicit Scene(
    const std::vector<Layer>& layers, int size = 16, vtkFXTranslucentPass* method = nullptr)
    : Layers(layers)
  {
    for (const Layer& l : layers)
    {
      vtkNew<vtkPlaneSource> plane; // 4x4 quads, far larger than the view
      plane->SetOrigin(-2, -2, l.Z);
      plane->SetPoint1(2, -2, l.Z);
      plane->SetPoint2(-2, 2, l.Z);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(plane->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(l.Colour[0], l.Colour[1], l.Colour[2]);
      actor->GetProperty()->SetOpacity(l.Alpha);
      actor->GetProperty()->LightingOff();
      this->Renderer->AddActor(actor);
    }
    this->Renderer->SetBackground(this->Background.data());
    this->Renderer->SetBackgroundAlpha(0.0);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.5);
    camera->SetPosition(0, 0, this->CameraZ);
    camera->SetFocalPoint(0, 0, 0);
    vtkFXTranslucentPass* installed = method ? method : this->OIT.GetPointer();
    installed->SetTranslucentPass(this->Steps->GetTranslucentPass());
    this->Steps->SetTranslucentPass(installed);
    this->Capture->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Capture);
    this->Window = NewWindow(this->Renderer, size, size);
  }
  ~Scene() { this->Window->Finalize(); }

  std::array<float, 4> Render(int x = -1, int y = -1)
  {
    camera()->SetClippingRange(0.5, 100.0); // fixed: the weights depend on it
    this->Window->Render();
    const int w = this->Capture->GetCaptureWidth();
    std::array<float, 4> rgba{};
    this->Capture->GetPixel(x < 0 ? w / 2 : x, y < 0 ? w / 2 : y, rgba.data());
    return rgba;
  }
  vtkCamera* camera() { return this->Renderer->GetActiveCamera(); }

  // Every layer lit by VTK's headlight: seen head-on, each still draws its
  // diffuse colour (N.L = 1, no ambient or specular), so the models hold.
  void LightAll()
  {
    vtkActorCollection* actors = this->Renderer->GetActors();
    actors->InitTraversal();
    while (vtkActor* actor = actors->GetNextActor())
    {
      actor->GetProperty()->LightingOn();
    }
  }

  // The method's own formula.
  Rgb Model(int method, int weight = 7)
  {
    const Rgb& bg = this->Background;
    const double t = Transmittance(this->Layers);
    Rgb c{ 0, 0, 0 };
    switch (method)
    {
      case vtkFXOrderIndependentPass::Additive:
        for (int i = 0; i < 3; ++i)
        {
          c[i] = bg[i];
          for (const Layer& l : this->Layers)
          {
            c[i] += l.Alpha * l.Colour[i];
          }
        }
        return c;
      case vtkFXOrderIndependentPass::Multiplicative:
        return { bg[0] * t, bg[1] * t, bg[2] * t };
      case vtkFXOrderIndependentPass::Book:
        for (int i = 0; i < 3; ++i)
        {
          c[i] = bg[i] * t;
          for (const Layer& l : this->Layers)
          {
            c[i] += l.Alpha * l.Colour[i];
          }
        }
        return c;
      case vtkFXOrderIndependentPass::Weighted:
      {
        double sum[3] = { 0, 0, 0 }, weights = 0;
        const double n = 0.5, f = 100.0;
        for (const Layer& l : this->Layers)
        {
          const double z = this->CameraZ - l.Z; // view depth
          const double d = (z - n) / (f - n);   // window depth, parallel projection
          const double w = Weight(weight, l.Alpha, z, d);
          for (int i = 0; i < 3; ++i)
          {
            sum[i] += l.Colour[i] * l.Alpha * w;
          }
          weights += l.Alpha * w;
        }
        for (int i = 0; i < 3; ++i)
        {
          c[i] = sum[i] / weights * (1 - t) + bg[i] * t;
        }
        return c;
      }
      default:
        return Exact(this->Layers, bg);
    }
  }
};

std::vector<Layer> Layers(int n, double alpha)
{
  std::vector<Layer> layers;
  for (int k = 0; k < n; ++k)
  {
    const double h = static_cast<double>(k) / std::max(1, n - 1);
    layers.push_back({ 1.0 - 2.0 * h, { 1.0 - h, 0.3 + 0.5 * h, 0.2 + 0.7 * (k % 2) }, alpha });
  }
  // draw order: not depth order
  std::rotate(layers.begin(), layers.begin() + n / 2, layers.end());
  return layers;
}

double MaxError(const std::array<float, 4>& got, const Rgb& want)
{
  double e = 0;
  for (int i = 0; i < 3; ++i)
  {
    e = std::max(e, std::abs(got[i] - want[i]));
  }
  return e;
}
}

TEST(OrderIndependentPass, EveryMethodMatchesItsFormula)
{
  for (int n : { 2, 8 })
  {
    const int last = vtkFXOrderIndependentPass::Weighted;
    for (int method = vtkFXOrderIndependentPass::Additive; method <= last; ++method)
    {
      for (int weight : { 0, 7, 8, 9, 10 })
      {
        if (method != vtkFXOrderIndependentPass::Weighted && weight != 0)
        {
          continue;
        }
        Scene scene(Layers(n, 0.3));
        scene.OIT->SetMethod(method);
        if (method == vtkFXOrderIndependentPass::Weighted)
        {
          scene.OIT->SetWeightFunction(weight);
        }
        const auto got = scene.Render();
        const Rgb want = scene.Model(method, weight);
        EXPECT_LT(MaxError(got, want), 1e-5) << vtkFXOrderIndependentPass::GetMethodAsString(method)
                                             << " w" << weight << ", " << n << " layers";
        // coverage: 1 - prod(1 - alpha) over a background of alpha 0
        EXPECT_NEAR(got[3], 1 - Transmittance(scene.Layers), 1e-5);
        std::cout << vtkFXOrderIndependentPass::GetMethodAsString(method) << " w" << weight << ", "
                  << n << " layers: error against the sorted composite "
                  << MaxError(got, Exact(scene.Layers, scene.Background)) << "\n";
        EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
      }
    }
  }
}

TEST(OrderIndependentPass, EachMethodsPassAloneDrawsWhatTheSwitchDraws)
{
  // The switch only picks a pass: each pass installed on its own gives the
  // switch's values, and its method's formula.
  using OIT = vtkFXOrderIndependentPass;
  for (int method :
    { OIT::Additive, OIT::Multiplicative, OIT::Book, OIT::Weighted, OIT::PerPixelLists })
  {
    const int weight = method == OIT::Weighted ? 9 : 7;
    vtkNew<vtkFXBlendingPass> blending;
    vtkNew<vtkFXWeightedBlendPass> weighted;
    vtkNew<vtkFXPerPixelListPass> lists;
    vtkFXTranslucentPass* alone = lists;
    if (method <= OIT::Book)
    {
      blending->SetMode(method);
      alone = blending;
    }
    else if (method == OIT::Weighted)
    {
      weighted->SetWeightFunction(weight);
      alone = weighted;
    }
    Scene own(Layers(5, 0.35), 16, alone);
    Scene switched(Layers(5, 0.35));
    switched.OIT->SetMethod(method);
    switched.OIT->SetWeightFunction(weight);
    const auto a = own.Render(), b = switched.Render();
    EXPECT_EQ(a, b) << OIT::GetMethodAsString(method);
    EXPECT_LT(MaxError(a, own.Model(method, weight)), 1e-5) << OIT::GetMethodAsString(method);
    EXPECT_EQ(alone->GetNumberOfRenderedProps(), 5) << OIT::GetMethodAsString(method);
  }
}

TEST(OrderIndependentPass, SwitchingMethodsOnOnePassRebuildsTheShaders)
{
  // Each method's pass brings its own shader code: going back and forth on
  // one switch draws each method's formula every time.
  Scene scene(Layers(4, 0.4));
  using OIT = vtkFXOrderIndependentPass;
  for (int method : { OIT::PerPixelLists, OIT::Weighted, OIT::PerPixelLists, OIT::Book,
         OIT::Weighted, OIT::Peeling, OIT::PerPixelLists })
  {
    scene.OIT->SetMethod(method);
    const double tolerance = method == OIT::Peeling ? 2.5 / 255 : 1e-5; // 8-bit peels
    EXPECT_LT(MaxError(scene.Render(), scene.Model(method)), tolerance)
      << OIT::GetMethodAsString(method);
  }
}

TEST(OrderIndependentPass, ExactIsTheFormerNameOfPerPixelLists)
{
  vtkNew<vtkFXOrderIndependentPass> pass;
  pass->SetMethodToExact();
  EXPECT_EQ(pass->GetMethod(), vtkFXOrderIndependentPass::PerPixelLists);
  EXPECT_STREQ(vtkFXOrderIndependentPass::GetMethodAsString(pass->GetMethod()), "lists");
  pass->SetMethod(99); // clamped
  EXPECT_EQ(pass->GetMethod(), vtkFXOrderIndependentPass::Auto);
  // names, both ways
  for (int m = vtkFXOrderIndependentPass::Additive; m <= vtkFXOrderIndependentPass::Auto; ++m)
  {
    EXPECT_EQ(vtkFXOrderIndependentPass::GetMethodFromString(
                vtkFXOrderIndependentPass::GetMethodAsString(m)),
      m);
  }
  EXPECT_EQ(vtkFXOrderIndependentPass::GetMethodFromString("exact"),
    vtkFXOrderIndependentPass::PerPixelLists);
  EXPECT_EQ(vtkFXOrderIndependentPass::GetMethodFromString("sorted"), -1);
  EXPECT_EQ(vtkFXOrderIndependentPass::GetMethodFromString(nullptr), -1);
}

TEST(OrderIndependentPass, EveryMethodSurvivesResizes)
{
  // Each method drawn, resized larger and odd, to 1x1 and back, and after
  // ReleaseGraphicsResources: the formula at every size, no VTK error. (The
  // per-pixel lists used to lose its list heads' format on a resize.)
  const int last = vtkFXOrderIndependentPass::Auto;
  for (int method = vtkFXOrderIndependentPass::Additive; method <= last; ++method)
  {
    CapturedMessages messages;
    Scene scene(Layers(3, 0.4));
    scene.OIT->SetMethod(method);
    const Rgb want = scene.Model(method);
    const char* name = vtkFXOrderIndependentPass::GetMethodAsString(method);
    // dual depth peeling blends in 8-bit textures (PeelingIsExactUpToItsPeelCount)
    const double tolerance = method == vtkFXOrderIndependentPass::Peeling ? 2.5 / 255 : 1e-5;
    EXPECT_LT(MaxError(scene.Render(), want), tolerance) << name << " 16x16";
    for (const std::array<int, 2> size : { std::array<int, 2>{ 33, 17 }, { 1, 1 }, { 16, 16 } })
    {
      scene.Window->SetSize(size[0], size[1]);
      EXPECT_LT(MaxError(scene.Render(), want), tolerance)
        << name << " " << size[0] << "x" << size[1];
    }
    scene.OIT->ReleaseGraphicsResources(scene.Window);
    EXPECT_LT(MaxError(scene.Render(), want), tolerance)
      << name << " after ReleaseGraphicsResources";
    EXPECT_EQ(messages.Errors(), 0) << name << ": " << messages.Text();
  }
}

TEST(OrderIndependentPass, WeightOneIsVTKsAverage)
{
  // VTK's vtkOrderIndependentTranslucentPass: red over green, alpha 0.5 each,
  // gives the same colour whichever is in front.
  Scene front({ { 0.5, { 1, 0, 0 }, 0.5 }, { -0.5, { 0, 1, 0 }, 0.5 } });
  Scene back({ { -0.5, { 1, 0, 0 }, 0.5 }, { 0.5, { 0, 1, 0 }, 0.5 } });
  front.OIT->SetWeightFunction(0);
  back.OIT->SetWeightFunction(0);
  const auto a = front.Render(), b = back.Render();
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(a[i], b[i], 1e-6);
  }
  EXPECT_NEAR(a[0], 0.5 * 0.75 + 0.2 * 0.25, 1e-6); // average 0.5, coverage 0.75
}

TEST(OrderIndependentPass, PeelingIsExactUpToItsPeelCount)
{
  for (int n : { 2, 8, 32 })
  {
    Scene scene(Layers(n, 0.4));
    scene.OIT->SetMethodToPeeling();
    scene.OIT->SetNumberOfPeels(n + 2);
    const auto got = scene.Render();
    // dual depth peeling blends in 8-bit textures
    EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 2.5 / 255) << n << " layers";
  }
}

TEST(OrderIndependentPass, OpaqueGeometryIsUntouchedAndHidesWhatIsBehind)
{
  const int last = vtkFXOrderIndependentPass::Auto;
  for (int method = vtkFXOrderIndependentPass::Additive; method <= last; ++method)
  {
    // an opaque quad between two translucent ones
    Scene scene(
      { { 0.5, { 1, 0, 0 }, 0.5 }, { 0.0, { 0, 0, 1 }, 1.0 }, { -0.5, { 0, 1, 0 }, 0.5 } });
    scene.OIT->SetMethod(method);
    const auto got = scene.Render();
    const std::vector<Layer> visible = { scene.Layers[0] };
    Scene reference(visible); // the model: the front quad over the opaque blue
    reference.Background = { 0, 0, 1 };
    const Rgb want = reference.Model(method);
    EXPECT_LT(MaxError(got, want), method == vtkFXOrderIndependentPass::Peeling ? 2.5 / 255 : 1e-5)
      << vtkFXOrderIndependentPass::GetMethodAsString(method);
  }
}

TEST(OrderIndependentPass, ExtremesStayFinite)
{
  const int last = vtkFXOrderIndependentPass::Auto;
  for (int method = vtkFXOrderIndependentPass::Additive; method <= last; ++method)
  {
    // alpha -> 0: the background shows unchanged
    {
      Scene scene(Layers(8, 1e-6));
      scene.OIT->SetMethod(method);
      const auto got = scene.Render();
      EXPECT_LT(MaxError(got, scene.Background), 1e-4)
        << vtkFXOrderIndependentPass::GetMethodAsString(method);
      EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    }
    // near-opaque layers over a depth range of 1e-3 to 1e4 (weights at their clamps)
    {
      Scene scene({ { 9.999, { 1, 0, 0 }, 0.999 }, { 0.0, { 0, 1, 0 }, 0.999 },
        { -9990.0, { 0, 0, 1 }, 0.999 } });
      scene.OIT->SetMethod(method);
      scene.camera()->SetClippingRange(1e-3, 1e4);
      scene.Window->Render();
      EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u)
        << vtkFXOrderIndependentPass::GetMethodAsString(method);
    }
  }
}

TEST(OrderIndependentPass, CoplanarLayersAreDeterministic)
{
  Scene scene({ { 0.0, { 1, 0, 0 }, 0.5 }, { 0.0, { 0, 1, 0 }, 0.5 } });
  const auto first = scene.Render();
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(scene.Render(), first);
  }
}

TEST(OrderIndependentPass, TinyAndHugeViewports)
{
  for (int size : { 1, 4096 })
  {
    Scene scene(Layers(4, 0.3), size);
    CapturedMessages messages;
    const auto got = scene.Render();
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
    EXPECT_LT(MaxError(got, scene.Model(vtkFXOrderIndependentPass::Weighted, 7)), 1e-5) << size;
  }
}

TEST(OrderIndependentPass, NoTranslucentGeometryNoWork)
{
  Scene scene({ { 0.0, { 0, 0, 1 }, 1.0 } }); // opaque only
  const auto got = scene.Render();
  EXPECT_EQ(scene.OIT->GetNumberOfRenderedProps(), 0);
  EXPECT_NEAR(got[2], 1.0, 1e-6);
}

TEST(OrderIndependentPass, PrintSelfAndBadWeights)
{
  vtkNew<vtkFXOrderIndependentPass> pass;
  CapturedMessages messages;
  pass->SetWeightFunction(3);
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_EQ(pass->GetWeightFunction(), 7);
  pass->SetMethodToBook();
  pass->SetNumberOfPeels(0);
  pass->SetMaximumNumberOfNodes(10); // clamped to 1024
  std::ostringstream out;
  pass->Print(out);
  EXPECT_NE(out.str().find("Method: book"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("WeightFunction: 7"), std::string::npos);
  EXPECT_NE(out.str().find("NumberOfPeels: 1"), std::string::npos);
  EXPECT_NE(out.str().find("MaximumNumberOfNodes: 1024"), std::string::npos);
  EXPECT_NE(out.str().find("NumberOfOverflows: 0"), std::string::npos);
}

// ---- actors carrying per-actor effects composite correctly ----------------
#include "vtkFXEffectStack.h"
#include "vtkFXSilhouetteEffect.h"

#include <vtkSphereSource.h>

TEST(OrderIndependentPass, ActorsWithEffectsCompositeCorrectly)
{
  // An unlit white sphere with silhouette enhancement, back faces culled,
  // over black: one layer, so every method composites alpha' exactly as
  // plain alpha blending does (VTK's unsorted translucent pass, checked
  // against the CPU model in TestSilhouetteEffect).
  auto render = [](int method) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1, 1, 1);
    actor->GetProperty()->SetOpacity(0.25);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->BackfaceCullingOn();
    vtkNew<vtkFXSilhouetteEffect> silhouette;
    vtkFXEffectStack::For(actor)->AddEffect(silhouette);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->SetBackground(0, 0, 0);
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkFXOrderIndependentPass> oit;
    if (method >= 0)
    {
      oit->SetMethod(method);
      oit->SetTranslucentPass(steps->GetTranslucentPass());
      steps->SetTranslucentPass(oit);
    }
    vtkNew<vtkFXFloatCapturePass> capture;
    capture->SetDelegatePass(steps);
    renderer->SetPass(capture);
    auto window = NewWindow(renderer, 48, 48);
    window->Render();
    std::vector<float> red;
    for (size_t i = 0; i < capture->GetRGBA().size(); i += 4)
    {
      red.push_back(capture->GetRGBA()[i]);
    }
    window->Finalize();
    return red;
  };
  const std::vector<float> reference = render(-1);
  for (int method : { vtkFXOrderIndependentPass::Book, vtkFXOrderIndependentPass::Weighted,
         vtkFXOrderIndependentPass::Peeling, vtkFXOrderIndependentPass::PerPixelLists })
  {
    const std::vector<float> got = render(method);
    ASSERT_EQ(got.size(), reference.size());
    double worst = 0;
    for (size_t i = 0; i < got.size(); ++i)
    {
      worst = std::max(worst, static_cast<double>(std::abs(got[i] - reference[i])));
    }
    EXPECT_LT(worst, method == vtkFXOrderIndependentPass::Peeling ? 2.5 / 255 : 1e-5)
      << vtkFXOrderIndependentPass::GetMethodAsString(method);
    EXPECT_GT(*std::max_element(got.begin(), got.end()), 0.9f) << "the opaque rim is there";
  }
}

// ---- per-pixel linked lists (vtkFXPerPixelListPass) --------------------------------

TEST(OrderIndependentPass, PerPixelListsMatchTheSortedCompositeUpTo128Layers)
{
  for (int n : { 2, 8, 32, 128 })
  {
    Scene scene(Layers(n, 0.3));
    scene.OIT->SetMethodToPerPixelLists();
    const auto got = scene.Render();
    const Rgb want = Exact(scene.Layers, scene.Background);
    EXPECT_LT(MaxError(got, want), 1.0 / 255) << n << " layers";
    EXPECT_LT(MaxError(got, want), 1e-5) << n << " layers: float32 all the way";
    EXPECT_NEAR(got[3], 1 - Transmittance(scene.Layers), 1e-5);
    EXPECT_EQ(scene.OIT->GetLastNumberOfFragments(), static_cast<vtkIdType>(n) * 16 * 16);
    EXPECT_EQ(scene.OIT->GetLastNumberOfDeepPixels(), 0);
    EXPECT_EQ(scene.OIT->GetNumberOfOverflows(), 0);
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    // what the frame did: every pixel's list of n fragments sorted, nothing cut short
    vtkFXPerPixelListStatistics* stats = scene.OIT->GetLastFrameStatistics();
    EXPECT_EQ(stats->GetFragments(), static_cast<vtkIdType>(n) * 16 * 16);
    EXPECT_EQ(stats->GetNodesUsed(), static_cast<vtkIdType>(n) * 16 * 16);
    EXPECT_EQ(stats->GetPixelsSorted(), 16 * 16);
    EXPECT_EQ(stats->GetDeepestPixel(), n);
    EXPECT_EQ(stats->GetPixelsOverSortLimit(), 0);
    EXPECT_FALSE(stats->GetFellBack());
    EXPECT_TRUE(stats->IsExact()) << n << " layers";
    // the first frame sorted with the smallest local array (16 layers) and,
    // where pixels were deeper, again with 128; the next starts with the one
    // that holds the last frame's deepest pixel: the same values
    EXPECT_EQ(scene.Render(), got) << n << " layers, second frame";
    EXPECT_TRUE(stats->IsExact()) << n << " layers, second frame";
  }
}

TEST(OrderIndependentPass, PerPixelListsDeeperThanTheSortLimit)
{
  // 140 layers: the nearest 128 sorted, the 12 behind them averaged; at
  // alpha 0.3 what is behind 128 layers weighs 0.7^128, nothing.
  Scene scene(Layers(140, 0.3));
  scene.OIT->SetMethodToPerPixelLists();
  const auto got = scene.Render();
  EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5);
  EXPECT_EQ(scene.OIT->GetLastNumberOfDeepPixels(), 16 * 16) << "every pixel is counted";
  vtkFXPerPixelListStatistics* stats = scene.OIT->GetLastFrameStatistics();
  EXPECT_EQ(stats->GetDeepestPixel(), 140);
  EXPECT_EQ(stats->GetPixelsOverSortLimit(), 16 * 16);
  EXPECT_EQ(stats->GetSortLimit(), 128);
  EXPECT_FALSE(stats->IsExact()) << "beyond the sort limit the frame says so";
}

TEST(OrderIndependentPass, PerPixelListPoolGrowsAndOverflowFallsBack)
{
  // 8 layers over 64x64 pixels: 32768 fragments, more than the first pool
  // (one node a pixel): the pool grows within the frame, the result is exact.
  Scene grows(Layers(8, 0.3), 64);
  grows.OIT->SetMethodToPerPixelLists();
  const auto a = grows.Render();
  EXPECT_LT(MaxError(a, Exact(grows.Layers, grows.Background)), 1e-5);
  EXPECT_GE(grows.OIT->GetNodeCapacity(), 8 * 64 * 64);
  EXPECT_EQ(grows.OIT->GetNumberOfOverflows(), 0);
  EXPECT_EQ(grows.OIT->GetLastFrameStatistics()->GetFragments(), 8 * 64 * 64);
  EXPECT_EQ(grows.OIT->GetLastFrameStatistics()->GetPixelsSorted(), 64 * 64);
  EXPECT_TRUE(grows.OIT->GetLastFrameStatistics()->IsExact());

  // A cap below the need: the frame is drawn with the weighted method,
  // counted and warned about; no garbage, no crash.
  Scene capped(Layers(8, 0.3), 64);
  capped.OIT->SetMethodToPerPixelLists();
  capped.OIT->SetMaximumNumberOfNodes(1024);
  CapturedMessages messages;
  const auto b = capped.Render();
  EXPECT_EQ(capped.OIT->GetNumberOfOverflows(), 1);
  EXPECT_LE(capped.OIT->GetNodeCapacity(), 1024);
  EXPECT_NE(messages.Text().find("exceed MaximumNumberOfNodes"), std::string::npos)
    << messages.Text();
  vtkFXPerPixelListStatistics* fell = capped.OIT->GetLastFrameStatistics();
  EXPECT_TRUE(fell->GetFellBack());
  EXPECT_FALSE(fell->IsExact());
  EXPECT_EQ(fell->GetFragments(), 8 * 64 * 64);
  EXPECT_EQ(std::string(fell->GetFallbackReason()),
    "32768 translucent fragments exceed MaximumNumberOfNodes (1024)");
  EXPECT_LT(MaxError(b, capped.Model(vtkFXOrderIndependentPass::Weighted, 7)), 1e-5);
  // the fallback draws with the switch's weight function
  capped.OIT->SetWeightFunction(9);
  EXPECT_LT(MaxError(capped.Render(), capped.Model(vtkFXOrderIndependentPass::Weighted, 9)), 1e-5);
  EXPECT_EQ(capped.OIT->GetNumberOfOverflows(), 2);
}

TEST(OrderIndependentPass, PerPixelListsAreDeterministicForCoplanarLayers)
{
  Scene scene({ { 0.0, { 1, 0, 0 }, 0.5 }, { 0.0, { 0, 1, 0 }, 0.5 }, { 0.0, { 0, 0, 1 }, 0.5 } });
  scene.OIT->SetMethodToPerPixelLists();
  const auto first = scene.Render();
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(scene.Render(), first);
  }
}

TEST(OrderIndependentPass, PerPixelListBudgetAt4096)
{
  // 2 layers over 4096^2 pixels need 2^25 nodes (1 GiB): above the default
  // cap of 2^24 (512 MiB), so the pool stays at the cap and the frame falls
  // back to the weighted method, counted; memory stays within the budget.
  Scene scene(Layers(2, 0.3), 4096);
  scene.OIT->SetMethodToPerPixelLists();
  CapturedMessages messages;
  const auto got = scene.Render();
  EXPECT_EQ(messages.Errors(), 0) << messages.Text();
  EXPECT_LE(scene.OIT->GetNodeCapacity(), scene.OIT->GetMaximumNumberOfNodes());
  EXPECT_EQ(scene.OIT->GetNumberOfOverflows(), 1);
  EXPECT_EQ(scene.OIT->GetLastNumberOfFragments(), vtkIdType(2) * 4096 * 4096);
  EXPECT_LT(MaxError(got, scene.Model(vtkFXOrderIndependentPass::Weighted, 7)), 1e-5);
  scene.Window->Finalize(); // frees the pool now
}

// ---- the automatic method (the accuracy budget, vtkFXFrameReport) ----------------

namespace
{
// The bound weighted blending keeps to (vtkFXWeightedBlendPass::
// GetLastErrorBound), from the layers: (1 - prod(1 - a)) times the largest
// channel's range of the colours of the layers with alpha above 0.
double WeightedBound(const std::vector<Layer>& layers)
{
  double range = 0;
  for (int i = 0; i < 3; ++i)
  {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const Layer& l : layers)
    {
      if (l.Alpha > 0)
      {
        lo = std::min(lo, l.Colour[i]);
        hi = std::max(hi, l.Colour[i]);
      }
    }
    range = std::max(range, hi - lo);
  }
  return (1 - Transmittance(layers)) * range;
}

// What the last frame reported for the scene's switch.
struct Reported
{
  std::string Mode;
  double Bound = -1;
  bool Within = false;
};
Reported ReportOf(Scene& scene)
{
  Reported r;
  vtkFXFrameReport* report = vtkFXFrameReport::Find(scene.Renderer);
  const int i = report ? report->FindEntry(scene.OIT, "oit") : -1;
  if (i >= 0)
  {
    r.Mode = report->GetMode(i);
    r.Bound = report->GetErrorBound(i);
    r.Within = report->GetWithinTolerance(i);
  }
  return r;
}

// n layers of one colour, of different opacities, not in depth order.
std::vector<Layer> OneColour(int n, const Rgb& colour, double spread = 0)
{
  std::vector<Layer> layers = Layers(n, 0.3);
  for (int k = 0; k < n; ++k)
  {
    layers[k].Alpha = 0.15 + 0.6 * ((k * 7) % n) / n;
    for (int i = 0; i < 3; ++i)
    {
      layers[k].Colour[i] = colour[i] + spread * (((k + i) % 3) - 1.0); // within +-spread
    }
  }
  return layers;
}
}

TEST(OrderIndependentPass, WeightedBlendingsBoundHoldsOnRandomLayersAndIsNotVacuous)
{
  // The derivation on the CPU: both composites are (1 - T) times an average of
  // the layers' colours (over T times the background), so they differ by at
  // most (1 - T) times the colours' range. 20,000 random stacks, every weight
  // function, against the sorted composite.
  std::mt19937 random(33);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double tightest = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const int n = 1 + trial % 16;
    std::vector<Layer> layers;
    for (int k = 0; k < n; ++k)
    {
      const double alpha = trial % 5 == 0 && k == 0 ? 0.0 : unit(random); // some alpha 0
      layers.push_back(
        { -5.0 + 8.0 * unit(random), { unit(random), unit(random), unit(random) }, alpha });
    }
    const int weight = std::array<int, 5>{ 0, 7, 8, 9, 10 }[trial % 5];
    const Rgb bg{ unit(random), unit(random), unit(random) };
    // the weighted composite as vtkFXWeightedBlendPass draws it (camera at z 10,
    // parallel projection, clipping range 0.5 to 100)
    double sum[3] = { 0, 0, 0 }, weights = 0;
    for (const Layer& l : layers)
    {
      const double z = 10 - l.Z, d = (z - 0.5) / 99.5;
      const double w = Weight(weight, l.Alpha, z, d);
      for (int i = 0; i < 3; ++i)
      {
        sum[i] += l.Colour[i] * l.Alpha * w;
      }
      weights += l.Alpha * w;
    }
    const double t = Transmittance(layers);
    const Rgb exact = Exact(layers, bg);
    const double bound = WeightedBound(layers);
    double error = 0;
    for (int i = 0; i < 3; ++i)
    {
      const double blended = weights > 0 ? sum[i] / weights * (1 - t) + bg[i] * t : bg[i];
      error = std::max(error, std::abs(blended - exact[i]));
    }
    ASSERT_LE(error, bound + 1e-12) << "trial " << trial << ", " << n << " layers, w" << weight;
    tightest = std::max(tightest, bound > 1e-9 ? error / bound : 0.0);
  }
  std::cout << "weighted blending's bound: largest error reached, as a share of the bound: "
            << tightest << "\n";
  EXPECT_GT(tightest, 0.5) << "the bound is not vacuous";
}

TEST(OrderIndependentPass, AutoBlendsUnlitLayersOfOneColourFromTheFirstFrame)
{
  // unlit actors of one colour: the scene fixes every fragment's colour, so
  // weighted blending's bound is 0 before anything is drawn, and nothing is
  // measured
  Scene scene(OneColour(6, { 0.8, 0.4, 0.1 }));
  scene.OIT->SetMethodToAuto();
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(0.0); // exact only
  for (int frame = 1; frame <= 2; ++frame)
  {
    const auto got = scene.Render();
    const Reported r = ReportOf(scene);
    EXPECT_EQ(r.Mode, "weighted") << "frame " << frame;
    EXPECT_EQ(r.Bound, 0.0);
    EXPECT_TRUE(r.Within);
    EXPECT_EQ(scene.OIT->GetWeightedBlendPass()->GetLastErrorBound(), -1.0) << "not measured";
    EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5) << "frame " << frame;
    EXPECT_NEAR(got[3], 1 - Transmittance(scene.Layers), 1e-5);
  }
  // the colours differ by more than the tolerance: not from the colours
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(1.0 / 255);
  vtkActor* changed = vtkActor::SafeDownCast(scene.Renderer->GetActors()->GetItemAsObject(1));
  changed->GetProperty()->SetColor(0.8, 0.4, 0.2);
  scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "weighted") << "measured by the last frame";
  EXPECT_FALSE(ReportOf(scene).Within) << "but this frame is not within";
  scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "lists");
  // within it again, by the colours: weighted again, with their range as the bound
  changed->GetProperty()->SetColor(0.8, 0.4, 0.102);
  scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "weighted");
  EXPECT_NEAR(ReportOf(scene).Bound, 0.002, 2e-6);
  // one actor lit: its colours follow its normals, the scene does not fix them
  changed->GetProperty()->LightingOn();
  scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "weighted") << "the last frame's bound, measured next";
  EXPECT_GE(scene.OIT->GetWeightedBlendPass()->GetLastErrorBound(), 0.0) << "measured";
  // fixed weighted blending measures nothing (and its shader has no range)
  scene.OIT->SetMethodToWeighted();
  scene.Render();
  EXPECT_EQ(scene.OIT->GetWeightedBlendPass()->GetLastErrorBound(), -1.0);
  EXPECT_EQ(ReportOf(scene).Mode, "weighted");
  EXPECT_FALSE(ReportOf(scene).Within) << "its error is not known";
}

TEST(OrderIndependentPass, AutoMeasuresLitLayersOfOneColour)
{
  // lit by the headlight, head-on: each layer's colour is still its diffuse
  // colour (N.L = 1), but only a measurement can tell
  Scene scene(OneColour(6, { 0.8, 0.4, 0.1 }));
  scene.LightAll();
  scene.OIT->SetMethodToAuto();
  auto got = scene.Render(); // nothing measured yet: the lists, which measure
  Reported r = ReportOf(scene);
  EXPECT_EQ(r.Mode, "lists");
  EXPECT_EQ(r.Bound, 0.0);
  EXPECT_TRUE(r.Within);
  EXPECT_EQ(scene.OIT->GetLastFrameStatistics()->GetWeightedErrorBound(), 0.0);
  EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5);
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(0.0);
  for (int frame = 2; frame <= 3; ++frame)
  {
    got = scene.Render();
    r = ReportOf(scene);
    EXPECT_EQ(r.Mode, "weighted") << "frame " << frame;
    EXPECT_EQ(r.Bound, 0.0) << "frame " << frame;
    EXPECT_TRUE(r.Within) << "frame " << frame;
    EXPECT_EQ(scene.OIT->GetWeightedBlendPass()->GetLastErrorBound(), 0.0);
    EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5) << "frame " << frame;
  }
}

TEST(OrderIndependentPass, AutoKeepsTheListsWhereColoursDiffer)
{
  Scene scene(Layers(8, 0.3));
  scene.OIT->SetMethodToAuto();
  const double bound = WeightedBound(scene.Layers);
  ASSERT_GT(bound, 1.0 / 255) << "the scene must not allow blending";
  for (int frame = 1; frame <= 3; ++frame)
  {
    const auto got = scene.Render();
    const Reported r = ReportOf(scene);
    EXPECT_EQ(r.Mode, "lists") << "frame " << frame;
    EXPECT_EQ(r.Bound, 0.0);
    EXPECT_TRUE(r.Within);
    EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5) << "frame " << frame;
    // what blending would have cost in accuracy, as the lists measured it
    EXPECT_NEAR(scene.OIT->GetLastFrameStatistics()->GetWeightedErrorBound(), bound, 1e-5);
  }
  // and blending would indeed have been off by more than the tolerance
  EXPECT_GT(
    MaxError(Scene(Layers(8, 0.3)).Render(), Exact(scene.Layers, scene.Background)), 1.0 / 255);
}

TEST(OrderIndependentPass, AutoFollowsTheToleranceAndTheLayersFromFrameToFrame)
{
  // colours within 0.002 of each other, lit (measured): blending's bound is
  // below 1/255
  Scene scene(OneColour(5, { 0.5, 0.6, 0.3 }, 0.002));
  scene.LightAll();
  scene.OIT->SetMethodToAuto();
  const double bound = WeightedBound(scene.Layers);
  ASSERT_GT(bound, 0.0);
  ASSERT_LT(bound, 1.0 / 255);
  scene.Render(); // the lists measure
  auto got = scene.Render();
  Reported r = ReportOf(scene);
  EXPECT_EQ(r.Mode, "weighted");
  EXPECT_NEAR(r.Bound, bound, 1e-6);
  EXPECT_TRUE(r.Within);
  const double error = MaxError(got, Exact(scene.Layers, scene.Background));
  EXPECT_LE(error, r.Bound + 1e-6) << "the bound holds on the picture";
  EXPECT_LT(error, 1.0 / 255);
  // a tolerance below the bound: the next frame takes the lists
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(bound / 2);
  got = scene.Render();
  r = ReportOf(scene);
  EXPECT_EQ(r.Mode, "lists");
  EXPECT_TRUE(r.Within);
  EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5);
  // tolerance 0: the lists, exact
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(0.0);
  scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "lists");
  // back to 1/255: blending again at once (the lists measured the bound)
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(1.0 / 255);
  scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "weighted");
  // a layer changes colour: the frame drawn blended says it was not within,
  // and the next is drawn with the lists
  vtkActor* changed = vtkActor::SafeDownCast(scene.Renderer->GetActors()->GetItemAsObject(2));
  ASSERT_NE(changed, nullptr);
  changed->GetProperty()->SetColor(0.1, 0.9, 0.9);
  scene.Layers[2].Colour[0] = 0.1;
  scene.Layers[2].Colour[1] = scene.Layers[2].Colour[2] = 0.9;
  got = scene.Render();
  r = ReportOf(scene);
  EXPECT_EQ(r.Mode, "weighted");
  EXPECT_NEAR(r.Bound, WeightedBound(scene.Layers), 1e-5);
  EXPECT_FALSE(r.Within) << "a frame beyond the tolerance is never reported within it";
  EXPECT_LE(MaxError(got, Exact(scene.Layers, scene.Background)), r.Bound + 1e-6);
  got = scene.Render();
  EXPECT_EQ(ReportOf(scene).Mode, "lists");
  EXPECT_TRUE(ReportOf(scene).Within);
  EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5);
}

TEST(OrderIndependentPass, AutoMeasuresAtTinyAndLargeViewports)
{
  // the measurement's targets and its reduction at 1x1 and 1024x1024: lit
  // layers of one colour, the lists and then weighted blending, bound 0
  for (int size : { 1, 1024 })
  {
    Scene scene(OneColour(4, { 0.3, 0.7, 0.5 }), size);
    scene.LightAll();
    scene.OIT->SetMethodToAuto();
    CapturedMessages messages;
    EXPECT_EQ((scene.Render(), ReportOf(scene).Mode), "lists") << size;
    const auto got = scene.Render();
    const Reported r = ReportOf(scene);
    EXPECT_EQ(r.Mode, "weighted") << size;
    EXPECT_EQ(r.Bound, 0.0) << size;
    EXPECT_LT(MaxError(got, Exact(scene.Layers, scene.Background)), 1e-5) << size;
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u) << size;
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
  }
}
