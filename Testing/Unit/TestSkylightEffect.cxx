// vtkFXSkylightEffect against a Monte-Carlo integration of the sky it
// documents (two uniform hemispheres around an up direction), not against its
// own formula: the irradiance a surface of normal N receives from the upper
// hemisphere, integrated on the CPU over cosine-weighted directions, then
// compared with the float readback at every covered pixel. Both sides of an
// open half sphere, unlit and lit (with VTK's Phong model beside it), per
// pixel and per vertex, and the extremes.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFrameReport.h"
#include "vtkFXSkylightEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>
#include <vtkTransform.h>

#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

using namespace vtkfx::test;

namespace
{
// The fraction of the whole sky's irradiance that the upper hemisphere
// (directions d with d.z > 0) gives a surface of unit normal
// N = (sqrt(1 - c^2), 0, c): (1 / pi) times the integral over the upper
// hemisphere of max(0, N.d), by cosine-weighted sampling about N on a jittered
// 256 x 256 grid (the estimate is the fraction of the samples above the
// horizon; error a few 1e-4).
double MonteCarloSkyFraction(double c)
{
  const glm::dvec3 N(std::sqrt(std::max(0.0, 1 - c * c)), 0, c);
  // a frame about N
  const glm::dvec3 t =
    glm::normalize(glm::cross(N, std::abs(N.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
  const glm::dvec3 b = glm::cross(N, t);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  const int n = 256;
  int above = 0;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double u1 = (i + jitter(random)) / n, u2 = (j + jitter(random)) / n;
      const double r = std::sqrt(u1), phi = 2 * glm::pi<double>() * u2;
      const glm::dvec3 d = r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(1 - u1) * N;
      above += d.z > 0 ? 1 : 0;
    }
  }
  return static_cast<double>(above) / (n * n);
}

// The Monte-Carlo fraction tabulated over c = U.N in [-1, 1] (65 values),
// read by linear interpolation.
class SkyTable
{
public:
  SkyTable()
  {
    for (int k = 0; k <= Steps; ++k)
    {
      this->Values[k] = MonteCarloSkyFraction(-1.0 + 2.0 * k / Steps);
    }
  }
  double operator()(double c) const
  {
    const double x = (std::max(-1.0, std::min(1.0, c)) + 1.0) * Steps / 2.0;
    const int k = std::min(Steps - 1, static_cast<int>(x));
    return this->Values[k] + (x - k) * (this->Values[k + 1] - this->Values[k]);
  }
  static constexpr int Steps = 64;
  double Values[Steps + 1];
};

const SkyTable& Sky()
{
  static const SkyTable table;
  return table;
}

vtkSmartPointer<vtkPolyData> HalfSphere(int resolution, double radius = 0.5)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetStartTheta(0);
  sphere->SetEndTheta(180); // open towards -y: the inside (back faces) shows
  sphere->SetRadius(radius);
  sphere->Update();
  return sphere->GetOutput();
}

const glm::dvec3 Upper(0.4, 0.6, 1.0), Lower(0.5, 0.35, 0.1), Colour(0.8, 0.7, 0.6);
const double Ka = 0.1, Kd = 0.8, Ks = 0.3, Shininess = 20;
const double Tolerance = 1e-3; // the Monte-Carlo reference's own error is a few 1e-4

struct Scene : MeshScene
{
  vtkNew<vtkFXSkylightEffect> Skylight;
  glm::dvec3 Up{ 0.3, 0.2, 1.0 }; // not normalized, not an axis

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    this->Skylight->SetUpperColor(Upper.x, Upper.y, Upper.z);
    this->Skylight->SetLowerColor(Lower.x, Lower.y, Lower.z);
    this->Skylight->SetUp(this->Up.x, this->Up.y, this->Up.z);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Skylight);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.9, -1.6, 1.1); // into the open half: outside and inside in view
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  struct Stats
  {
    int Front = 0, Back = 0;
    double Worst = 0;
  };

  // Every covered pixel against `want(hit, N seen, V, P, front)`.
  Stats Compare(const std::function<glm::dvec3(
                  const Hit&, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&, bool)>& want,
    double tolerance = Tolerance)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    Stats stats;
    int mismatches = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          mismatches += rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0;
          return;
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        const bool front = glm::dot(ToViewNormal(hit->FaceNormal, model, camera.View), V) > 0;
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View) * (front ? 1.0 : -1.0);
        const glm::dvec3 expected = want(*hit, N, V, P, front);
        (front ? stats.Front : stats.Back)++;
        for (int c = 0; c < 3; ++c)
        {
          stats.Worst = std::max(stats.Worst, std::abs(rgba[c] - expected[c]));
          EXPECT_NEAR(rgba[c], expected[c], tolerance)
            << "pixel " << x << "," << y << " channel " << c << (front ? " front" : " back");
        }
      });
    EXPECT_LE(mismatches, 6) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return stats;
  }

  // The up direction in view space, unit.
  glm::dvec3 ViewUp()
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    return glm::normalize(glm::dmat3(camera.View) * this->Up);
  }

  glm::dvec3 SkyLight(const glm::dvec3& N)
  {
    const double w = Sky()(glm::dot(N, this->ViewUp()));
    return (w * Upper + (1 - w) * Lower) * Kd * Colour;
  }
};
}

TEST(SkylightEffect, TheMonteCarloSkyIsTheIrradianceOfAHemisphere)
{
  // The reference itself, where the integral is known without the formula:
  // facing the zenith all of it, facing the ground none, a vertical wall half.
  EXPECT_NEAR(MonteCarloSkyFraction(1.0), 1.0, 1e-9);
  EXPECT_NEAR(MonteCarloSkyFraction(-1.0), 0.0, 1e-9);
  EXPECT_NEAR(MonteCarloSkyFraction(0.0), 0.5, 2e-3);
  double worst = 0;
  for (int k = 0; k <= SkyTable::Steps; ++k)
  {
    const double c = -1.0 + 2.0 * k / SkyTable::Steps;
    worst = std::max(worst, std::abs(Sky().Values[k] - 0.5 * (1 + c)));
  }
  std::cout << "the book's w = (1 + U.N) / 2 against the Monte-Carlo integral: max difference "
            << worst << "\n";
  EXPECT_LT(worst, 2e-3) << "the book's formula is the hemisphere's irradiance";
}

TEST(SkylightEffect, UnlitPixelModeMatchesTheMonteCarloSkyOnBothSides)
{
  Scene scene(HalfSphere(48));
  scene.Actor->GetProperty()->LightingOff(); // the book's shader: the sky alone
  scene.Render();
  const auto stats =
    scene.Compare([&](const Hit&, const glm::dvec3& N, const glm::dvec3&, const glm::dvec3&, bool) {
      return Ka * Colour + scene.SkyLight(N);
    });
  EXPECT_GT(stats.Front, 200);
  EXPECT_GT(stats.Back, 2000) << "the inside sees the other hemisphere";
  std::cout << "unlit, per pixel: worst " << stats.Worst << " over " << stats.Front << " front and "
            << stats.Back << " back pixels\n";
}

namespace
{
// Renders, then every pixel against VTK's Phong with the renderer's lights plus the sky.
void ExpectSkyAndLights(Scene& scene)
{
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const std::vector<LightModel> lights = ViewLights(scene.Renderer, camera.View);
  const auto stats = scene.Compare(
    [&](const Hit&, const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& P, bool) {
      glm::dvec3 d(0.0), s(0.0);
      AddLights(lights, N, V, P, Shininess, d, s);
      return Ka * Colour + d * Kd * Colour + s * Ks * Colour + scene.SkyLight(N);
    });
  EXPECT_GT(stats.Front + stats.Back, 800);
}
}

TEST(SkylightEffect, LitAddsTheSkyToVTKsLights)
{
  Scene scene(HalfSphere(48));
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPosition(-1, -2, 3);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetIntensity(0.6);
  scene.Renderer->AddLight(sun);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(true);
  spot->SetPosition(1.5, -1.5, 1);
  spot->SetFocalPoint(0, 0, 0);
  spot->SetConeAngle(40);
  spot->SetColor(0.5, 0.6, 1.0);
  scene.Renderer->AddLight(spot);
  ExpectSkyAndLights(scene);
}

// Book chapter 15 (TestMultipleLights.cxx): the sky beside twelve lights of every kind
TEST(SkylightEffect, LitAddsTheSkyToTwelveLightsOfEveryKind)
{
  Scene scene(HalfSphere(48));
  AddLightsOfEveryKind(scene.Renderer, 12);
  ExpectSkyAndLights(scene);
}

TEST(SkylightEffect, VertexModeInterpolatesTheBooksPerVertexFraction)
{
  // A coarse mesh, where the modes differ: per vertex w is (1 + U.n) / 2 for
  // the unit vertex normals, interpolated, i.e. (1 + U.N) / 2 for the
  // interpolated normal before it is normalized.
  Scene scene(HalfSphere(8));
  scene.Actor->GetProperty()->LightingOff();
  scene.Skylight->SetModeToVertex();
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const glm::dmat4 model = ToGLM(scene.Actor->GetMatrix());
  const glm::dvec3 U = scene.ViewUp();
  double fromPixelModel = 0;
  const auto stats = scene.Compare(
    [&](const Hit& hit, const glm::dvec3& N, const glm::dvec3&, const glm::dvec3&, bool front) {
      const glm::dvec3 n = ToViewNormal(hit.Normal, model, camera.View); // not normalized
      const double outward = 0.5 * (1 + glm::dot(U, n));
      const double w = front ? outward : 1 - outward;
      const glm::dvec3 vertexModel = Ka * Colour + (w * Upper + (1 - w) * Lower) * Kd * Colour;
      const glm::dvec3 pixelModel = Ka * Colour + scene.SkyLight(N);
      fromPixelModel = std::max(fromPixelModel, glm::length(vertexModel - pixelModel));
      return vertexModel;
    },
    1e-4);
  EXPECT_GT(fromPixelModel, 0.003) << "on 8x8 facets the modes differ (measured 0.0069)";
  std::cout << "vertex mode on an 8x8 half sphere: worst " << stats.Worst
            << "; it differs from the pixel model by up to " << fromPixelModel << "\n";
}

// The bound VertexInterpolationError gives, against w from the normalised
// normal: random small triangles with normals turning up to 0.6 rad and a
// random up direction. w per vertex, interpolated, never moves the sky's
// colour by more than the bound, and the bound is not far above what happens
// (0.61 of it reached).
TEST(SkylightEffect, VertexInterpolationBoundHolds)
{
  vtkNew<vtkFXSkylightEffect> effect;
  effect->SetUpperColor(Upper.x, Upper.y, Upper.z);
  effect->SetLowerColor(Lower.x, Lower.y, Lower.z);
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(HalfSphere(8));
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(Colour.x, Colour.y, Colour.z);
  actor->GetProperty()->SetDiffuse(Kd);
  std::mt19937 random(32);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  auto randomUnit = [&]() { return RandomUnit(random); };
  double closest = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const glm::dvec3 U = randomUnit(), base = randomUnit();
    const double spread = 0.3 * fraction(random);
    glm::dvec3 N[3];
    for (int i = 0; i < 3; ++i)
    {
      N[i] = glm::normalize(base + spread * randomUnit());
    }
    const glm::dvec3 P[3] = { glm::dvec3(0, 0, -1), glm::dvec3(0.1, 0, -1),
      glm::dvec3(0, 0.1, -1) };
    const vtkFXShaderCode::DrawScale scale = TriangleScale(P, N); // its normal turn alone counts
    const double bound = effect->VertexInterpolationError(actor, scale);
    glm::dvec3 w(fraction(random), fraction(random), fraction(random));
    w /= w.x + w.y + w.z;
    double perVertex = 0.0;
    glm::dvec3 n(0.0);
    for (int i = 0; i < 3; ++i)
    {
      perVertex += w[i] * 0.5 * (1.0 + glm::dot(U, N[i]));
      n += w[i] * N[i];
    }
    const double perPixel = 0.5 * (1.0 + glm::dot(U, glm::normalize(n)));
    const glm::dvec3 change =
      std::abs(perVertex - perPixel) * glm::abs(Upper - Lower) * Kd * Colour;
    const double worst = std::max({ change.x, change.y, change.z });
    ASSERT_LE(worst, bound + 1e-12) << "trial " << trial;
    if (bound > 0.0)
    {
      closest = std::max(closest, worst / bound);
    }
  }
  std::cout << "skylight vertex bound: closest " << closest << " of it\n";
  EXPECT_GT(closest, 0.5) << "the bound is not far above what happens";
  vtkFXShaderCode::DrawScale unknown;
  EXPECT_EQ(effect->VertexInterpolationError(actor, unknown), HUGE_VAL);
}

// Mode auto on both sides of an open half sphere, unlit: w per vertex where
// its bound is within the budget (48 x 48: 4.7e-4 under 1/255), per pixel
// where it is not (8 x 8: 0.019), per vertex there too once the tolerance
// allows it, per pixel at tolerance 0; each against the Monte-Carlo sky, and
// the frame report says which.
TEST(SkylightEffect, AutoTakesTheVertexFractionWithinTheTolerance)
{
  auto check = [](int resolution, double tolerance, const char* mode) {
    Scene scene(HalfSphere(resolution));
    scene.Actor->GetProperty()->LightingOff();
    scene.Skylight->SetModeToAuto();
    vtkFXFrameReport* report = vtkFXFrameReport::For(scene.Renderer);
    report->SetTolerance(tolerance);
    scene.Render();
    const int at = report->FindEntry(scene.Actor, "skylight");
    EXPECT_GE(at, 0);
    EXPECT_STREQ(report->GetMode(at), mode) << resolution << " x " << resolution;
    const double bound = report->GetErrorBound(at);
    EXPECT_LE(bound, tolerance);
    const auto stats =
      scene.Compare([&](const Hit&, const glm::dvec3& N, const glm::dvec3&, const glm::dvec3&,
                      bool) { return Ka * Colour + scene.SkyLight(N); },
        Tolerance + bound);
    EXPECT_GT(stats.Back, 2000);
    std::cout << resolution << " x " << resolution << ", tolerance " << tolerance << ": " << mode
              << ", bound " << bound << ", worst " << stats.Worst << "\n";
    return bound;
  };
  const double fine = check(48, 1.0 / 255.0, "vertex");
  EXPECT_GT(fine, 1e-4);
  check(8, 1.0 / 255.0, "pixel");
  EXPECT_GT(check(8, 0.1, "vertex"), 1.0 / 255.0);
  EXPECT_EQ(check(48, 0.0, "pixel"), 0.0);
}

TEST(SkylightEffect, FacingTheSkyOrTheGroundGivesOneColour)
{
  // Up towards the camera: the nearest point of a sphere faces the sky (its
  // colour exactly), and with Up away from the camera it faces the ground.
  for (double sign : { 1.0, -1.0 })
  {
    Scene scene(HalfSphere(64), 65, 65);
    scene.Actor->GetProperty()->LightingOff();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0, 3, 0); // looking at the closed outside, along -y
    camera->SetViewUp(0, 0, 1);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.6);
    scene.Up = glm::dvec3(0, 7 * sign, 0); // not unit
    scene.Skylight->SetUp(0, 7 * sign, 0);
    scene.Render();
    float rgba[4];
    scene.Capture->GetPixel(32, 32, rgba); // the centre: N = (0, 1, 0) within the facets
    const glm::dvec3 sky = sign > 0 ? Upper : Lower;
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(rgba[c], Ka * Colour[c] + sky[c] * Kd * Colour[c], 2e-3) << sign;
    }
  }
}

TEST(SkylightEffect, ExtremesStayFinite)
{
  // zero and NaN normals; tiny and huge spheres; a sky brighter than 1
  auto mesh = HalfSphere(24);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (i % 3 == 0)
    {
      normals->SetTuple3(i, 0, 0, 0);
    }
    else if (i % 3 == 1)
    {
      normals->SetTuple3(i, nan, 0, 0);
    }
  }
  {
    Scene scene(mesh);
    scene.Skylight->SetUpperColor(4, 4, 4);
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
  for (double radius : { 1e-6, 1e6 })
  {
    Scene scene(HalfSphere(32, radius));
    scene.Actor->GetProperty()->LightingOff();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0.9 * radius / 0.5, -1.6 * radius / 0.5, 1.1 * radius / 0.5);
    scene.Render();
    scene.Compare([&](const Hit&, const glm::dvec3& N, const glm::dvec3&, const glm::dvec3&,
                    bool) { return Ka * Colour + scene.SkyLight(N); },
      2e-3); // float positions at 1e6 and 1e-6 move the normals a little
  }
}

TEST(SkylightEffect, BadParametersAreErrorsThatKeepThePreviousValue)
{
  vtkNew<vtkFXSkylightEffect> skylight;
  CapturedMessages messages;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  skylight->SetUp(0, 0, 0);
  skylight->SetUp(nan, 1, 0);
  skylight->SetUp(inf, 0, 0);
  skylight->SetUpperColor(-0.1, 0, 0);
  skylight->SetLowerColor(0, inf, 0);
  EXPECT_EQ(messages.Errors(), 5) << messages.Text();
  EXPECT_NE(messages.Text().find("skylight: Up (0, 0, 0) is not a direction; kept (0, 1, 0)"),
    std::string::npos)
    << messages.Text();
  EXPECT_NE(messages.Text().find("skylight: UpperColor (-0.1, 0, 0)"), std::string::npos);
  EXPECT_EQ(skylight->GetUp()[1], 1.0);
  EXPECT_EQ(skylight->GetUpperColor()[0], 1.0);
  EXPECT_EQ(skylight->GetLowerColor()[1], 0.0);
  skylight->SetModeToVertex();
  skylight->SetUp(0, 0, 2);
  std::ostringstream out;
  skylight->Print(out);
  for (const char* line :
    { "UpperColor: 1, 1, 1", "LowerColor: 0, 0, 0", "Up: 0, 0, 2", "Mode: vertex", "Enabled: On" })
  {
    EXPECT_NE(out.str().find(line), std::string::npos) << line << " in\n" << out.str();
  }
}
