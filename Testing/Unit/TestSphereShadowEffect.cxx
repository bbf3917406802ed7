// vtkFXSphereShadowEffect read back as floats. A white ground (ambient 0,
// diffuse 1) under one white light reads N.L times the part of the light it
// sees, so each pixel is checked against CPU models in double precision:
// - the book's level of shadowing w multiplied over every sphere (brute
//   force): the grid must find each sphere that shadows a point, once;
// - the true visible fraction of the spherical light past the true spheres
//   (Monte Carlo over the light's disc): the book's approximation's error;
// - VTK's own picture where no sphere is near: the lighting drawn again is
//   VTK's.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXSphereCaster.h"
#include "vtkFXSphereImpostorMapper.h"
#include "vtkFXSphereShadowEffect.h"
#include "vtkFXToonEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderStepsPass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace vtkfx::test;

namespace
{
struct Ball
{
  glm::dvec3 C;
  double R;
};

// The book's w (chapter 35) in double precision, as the shader computes it.
double BookLevel(const glm::dvec3& S, double r, const glm::dvec3& L, double lightDistance,
  double rl, bool positional)
{
  const double sd = glm::length(S);
  if (!(sd > 0))
  {
    return 0;
  }
  const glm::dvec3 Sd = S / sd;
  auto smoothstep = [](double a, double b, double x) {
    const double t = std::min(1.0, std::max(0.0, (x - a) / (b - a)));
    return t * t * (3 - 2 * t);
  };
  const double d = lightDistance *
    (std::asin(std::min(1.0, glm::length(glm::cross(L, Sd)))) - std::asin(std::min(1.0, r / sd)));
  double w = smoothstep(-1, 1, -d / std::max(rl, 1e-6));
  w *= smoothstep(0, 0.2, glm::dot(L, Sd));
  if (positional)
  {
    w *= smoothstep(0, r, lightDistance - sd);
  }
  return w;
}

struct ShadowScene
{
  int Width, Height;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkNew<vtkLight> Light;
  vtkNew<vtkFXSphereShadowEffect> Shadows;
  vtkNew<vtkActor> Ground, Caster;
  vtkNew<vtkFXSphereImpostorMapper> Spheres;
  std::vector<Ball> Balls;
  glm::dvec3 Offset{ 0.0 };
  double Scale = 1.0;
  vtkSmartPointer<vtkRenderWindow> Window;

  ShadowScene(int width, int height, glm::dvec3 offset = glm::dvec3(0.0), double scale = 1.0)
    : Width(width)
    , Height(height)
    , Offset(offset)
    , Scale(scale)
  {
    this->Capture->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Capture);
    this->Renderer->AddLight(this->Light);
    vtkNew<vtkPlaneSource> plane; // the ground z = 0, 2 x 2, under the spheres
    plane->SetOrigin(offset.x - scale, offset.y - scale, offset.z);
    plane->SetPoint1(offset.x + scale, offset.y - scale, offset.z);
    plane->SetPoint2(offset.x - scale, offset.y + scale, offset.z);
    plane->Update();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(plane->GetOutput());
    this->Ground->SetMapper(mapper);
    vtkProperty* p = this->Ground->GetProperty();
    p->SetColor(1, 1, 1);
    p->SetAmbient(0);
    p->SetDiffuse(1);
    p->SetSpecular(0);
    this->Renderer->AddActor(this->Ground);
    // the casters' actor is not drawn: every ground pixel is a receiver
    this->Spheres->SetRadiusArrayName("radius");
    this->Caster->SetMapper(this->Spheres);
    this->Shadows->AddCaster(this->Caster);
    vtkFXEffectStack::For(this->Ground)->AddEffect(this->Shadows);
    this->Window = NewWindow(this->Renderer, width, height);
  }
  ~ShadowScene() { this->Window->Finalize(); }

  // balls in the scene's own units, placed at Offset + Scale * C
  void SetBalls(const std::vector<Ball>& balls)
  {
    this->Balls.clear();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkFloatArray> radii;
    radii->SetName("radius");
    vtkNew<vtkCellArray> verts;
    for (const Ball& b : balls)
    {
      const glm::dvec3 c = this->Offset + this->Scale * b.C;
      const vtkIdType id = points->InsertNextPoint(c.x, c.y, c.z);
      radii->InsertNextValue(static_cast<float>(this->Scale * b.R));
      verts->InsertNextCell(1, &id);
      if (b.R > 0 && std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z))
      {
        this->Balls.push_back({ c, this->Scale * b.R }); // what the mapper draws
      }
    }
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(points);
    cloud->SetVerts(verts);
    cloud->GetPointData()->AddArray(radii);
    this->Spheres->SetInputData(cloud);
  }

  void Directional(const glm::dvec3& towards)
  {
    this->Light->SetLightTypeToSceneLight();
    this->Light->SetPositional(false);
    this->Light->SetFocalPoint(0, 0, 0);
    this->Light->SetPosition(towards.x, towards.y, towards.z);
  }

  void Positional(const glm::dvec3& at)
  {
    const glm::dvec3 p = this->Offset + this->Scale * at;
    this->Light->SetLightTypeToSceneLight();
    this->Light->SetPositional(true);
    this->Light->SetConeAngle(180);
    this->Light->SetAttenuationValues(1, 0, 0);
    this->Light->SetPosition(p.x, p.y, p.z);
    this->Light->SetFocalPoint(this->Offset.x, this->Offset.y, this->Offset.z);
  }

  // Straight down on the ground from above: every pixel sees it.
  void Render()
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    const glm::dvec3 eye = this->Offset + this->Scale * glm::dvec3(0, -0.01, 3);
    camera->SetPosition(eye.x, eye.y, eye.z);
    camera->SetFocalPoint(this->Offset.x, this->Offset.y, this->Offset.z);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(40);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
  }

  // The ground point under pixel (x, y), if the ray meets the ground.
  bool GroundPoint(const CameraModel& camera, int x, int y, glm::dvec3& g) const
  {
    glm::dvec3 o, d;
    camera.Ray(x, y, o, d);
    if (!(std::abs(d.z) > 0))
    {
      return false;
    }
    const double t = (this->Offset.z - o.z) / d.z;
    g = o + t * d;
    return t > 0 && std::abs(g.x - this->Offset.x) < 0.98 * this->Scale &&
      std::abs(g.y - this->Offset.y) < 0.98 * this->Scale;
  }

  // Towards the light from g (unit), its distance (1 directional), positional.
  void ToLight(const glm::dvec3& g, glm::dvec3& L, double& distance, bool& positional) const
  {
    double p[3], f[3];
    this->Light->GetTransformedPosition(p);
    this->Light->GetTransformedFocalPoint(f);
    positional = this->Light->GetPositional() != 0;
    if (positional)
    {
      L = glm::dvec3(p[0], p[1], p[2]) - g;
      distance = glm::length(L);
      L /= distance;
    }
    else
    {
      L = glm::normalize(glm::dvec3(p[0] - f[0], p[1] - f[1], p[2] - f[2]));
      distance = 1;
    }
  }

  // N.L of the ground at g: what it reads unshadowed.
  double FacingLight(const glm::dvec3& g) const
  {
    glm::dvec3 L;
    double distance;
    bool positional;
    this->ToLight(g, L, distance, positional);
    return std::max(0.0, L.z);
  }

  // The book's model: N.L times the product of 1 - w over every sphere.
  double Book(const glm::dvec3& g) const
  {
    glm::dvec3 L;
    double distance;
    bool positional;
    this->ToLight(g, L, distance, positional);
    double visible = 1;
    for (const Ball& b : this->Balls)
    {
      visible *=
        1 - BookLevel(b.C - g, b.R, L, distance, this->Shadows->GetLightRadius(), positional);
    }
    return std::max(0.0, L.z) * visible;
  }

  // The truth: N.L times the visible fraction of the light's disc (radius
  // rl as seen from g), by `samples` stratified rays past the true spheres.
  double True(const glm::dvec3& g, int samples) const
  {
    glm::dvec3 L;
    double distance;
    bool positional;
    this->ToLight(g, L, distance, positional);
    const double rl = this->Shadows->GetLightRadius();
    // the disc facing g: its radius as an angle (directional) or a length
    const glm::dvec3 u = glm::normalize(
      glm::cross(L, std::abs(L.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 v = glm::cross(L, u);
    const int n = static_cast<int>(std::sqrt(samples));
    int seen = 0, total = 0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        // a uniform point of the unit disc (concentric map of the stratum)
        const double a = 2 * (i + 0.5) / n - 1, b = 2 * (j + 0.5) / n - 1;
        double r, phi;
        if (std::abs(a) > std::abs(b))
        {
          r = a;
          phi = M_PI / 4 * (b / a);
        }
        else
        {
          r = b;
          phi = M_PI / 2 - M_PI / 4 * (a / b);
        }
        const glm::dvec3 offset = r * (std::cos(phi) * u + std::sin(phi) * v);
        glm::dvec3 d;
        double reach = 1e300;
        if (positional)
        {
          const glm::dvec3 target = g + distance * L + rl * offset;
          d = glm::normalize(target - g);
          reach = glm::length(target - g);
        }
        else
        {
          d = glm::normalize(L + std::tan(rl) * offset);
        }
        bool blocked = false;
        for (const Ball& ball : this->Balls)
        {
          const glm::dvec3 oc = g - ball.C;
          const double along = -glm::dot(oc, d);
          const double miss2 = glm::dot(oc, oc) - along * along;
          if (along > 0 && along < reach && miss2 < ball.R * ball.R)
          {
            blocked = true;
            break;
          }
        }
        seen += blocked ? 0 : 1;
        ++total;
      }
    }
    return std::max(0.0, L.z) * seen / total;
  }

  double Seen(int x, int y) const
  {
    float rgba[4];
    this->Capture->GetPixel(x, y, rgba);
    return rgba[0];
  }

  struct Errors
  {
    double Max = 0, Rms = 0;
    int Pixels = 0, Shadowed = 0, NotFinite = 0;
    int Off = 0; ///< pixels off by more than 0.01
  };

  // Every `stride`-th ground pixel against a model.
  template <class Model>
  Errors Compare(Model&& model, int stride = 1) const
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    Errors e;
    double sum = 0;
    for (int y = 0; y < this->Height; y += stride)
    {
      for (int x = 0; x < this->Width; x += stride)
      {
        glm::dvec3 g;
        if (!this->GroundPoint(camera, x, y, g))
        {
          continue;
        }
        const double want = model(g), seen = this->Seen(x, y);
        if (!std::isfinite(seen))
        {
          ++e.NotFinite;
          continue;
        }
        const double error = std::abs(seen - want);
        e.Max = std::max(e.Max, error);
        sum += error * error;
        ++e.Pixels;
        e.Shadowed += want < 0.95 * this->FacingLight(g) ? 1 : 0;
        e.Off += error > 0.01 ? 1 : 0;
      }
    }
    e.Rms = e.Pixels ? std::sqrt(sum / e.Pixels) : 0;
    return e;
  }
};

std::vector<Ball> RandomBalls(int n, unsigned seed, double radius)
{
  std::mt19937 random(seed);
  auto uniform = [&random]() { return random() / 4294967296.0; };
  std::vector<Ball> balls;
  balls.reserve(n);
  for (int i = 0; i < n; ++i)
  {
    balls.push_back({ { 1.6 * uniform() - 0.8, 1.6 * uniform() - 0.8, 0.3 + uniform() },
      radius * (0.5 + uniform()) });
  }
  return balls;
}
}

TEST(SphereShadowEffect, GridFindsEverySphereTheBookWeighs)
{
  for (int n : { 1, 40, 2000 })
  {
    SCOPED_TRACE(n);
    ShadowScene scene(160, 160);
    scene.SetBalls(RandomBalls(n, 5, n == 1 ? 0.3 : 0.3 / std::cbrt(n)));
    scene.Directional({ 0.3, -0.2, 1.0 });
    scene.Shadows->SetLightRadius(0.03);
    scene.Render();
    const auto e = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
    EXPECT_GT(e.Pixels, 20000);
    EXPECT_GT(e.Shadowed, n == 1 ? 300 : 2000);
    EXPECT_EQ(e.NotFinite, 0);
    EXPECT_LT(e.Max, 2e-3);
    EXPECT_EQ(scene.Shadows->GetNumberOfSpheres(), n);
  }
}

TEST(SphereShadowEffect, PointLightGridAgainstTheBook)
{
  ShadowScene scene(160, 160);
  scene.SetBalls(RandomBalls(300, 9, 0.06));
  scene.Positional({ 0.4, 0.2, 2.2 });
  scene.Shadows->SetLightRadius(0.15);
  scene.Render();
  const auto e = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
  EXPECT_GT(e.Shadowed, 2000);
  EXPECT_EQ(e.NotFinite, 0);
  EXPECT_LT(e.Max, 2e-3);
}

TEST(SphereShadowEffect, HugeAndTinyCoordinates)
{
  for (const auto& [offset, scale] : { std::pair<glm::dvec3, double>{ { 2e5, -1e5, 3e4 }, 1.0 },
         { { 0, 0, 0 }, 1e-3 }, { { -5e3, 0, 0 }, 1e3 } })
  {
    SCOPED_TRACE(scale);
    ShadowScene scene(120, 120, offset, scale);
    scene.SetBalls(RandomBalls(60, 3, 0.1));
    scene.Positional({ 0.3, 0.1, 2.5 });
    scene.Shadows->SetLightRadius(0.1 * scale);
    scene.Render();
    const auto e = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
    EXPECT_GT(e.Shadowed, 500);
    EXPECT_EQ(e.NotFinite, 0);
    EXPECT_LT(e.Max, offset.x != 0 && scale == 1.0 ? 5e-3 : 2e-3); // 2e5: float view positions
  }
}

TEST(SphereShadowEffect, BookAgainstTheTrueVisibleFraction)
{
  // One sphere, then overlapping ones (where the book's product of 1 - w
  // over-darkens): max and RMS error of the approximation, per pixel.
  struct Case
  {
    std::vector<Ball> Balls;
    double RmsBound, MaxBound;
  };
  const Case cases[] = {
    { { { { 0.0, 0.0, 0.7 }, 0.35 } }, 0.015, 0.1 }, // measured: RMS 0.0076, max 0.053
    { { { { -0.2, 0.0, 0.7 }, 0.3 }, { { 0.2, 0.1, 0.9 }, 0.3 }, { { 0.0, -0.3, 0.5 }, 0.2 } },
      0.02, 0.15 }, // measured: RMS 0.0095, max 0.075
  };
  for (const Case& c : cases)
  {
    ShadowScene scene(96, 96);
    scene.SetBalls(c.Balls);
    scene.Directional({ 0.2, 0.1, 1.0 });
    scene.Shadows->SetLightRadius(0.08);
    scene.Render();
    const auto book = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
    EXPECT_LT(book.Max, 2e-3);
    const auto truth = scene.Compare([&](const glm::dvec3& g) { return scene.True(g, 1024); });
    std::cout << "[ book vs true ] " << c.Balls.size() << " spheres: max " << truth.Max << ", RMS "
              << truth.Rms << " over " << truth.Pixels << " pixels\n";
    EXPECT_LT(truth.Rms, c.RmsBound);
    EXPECT_LT(truth.Max, c.MaxBound);
    EXPECT_GT(truth.Shadowed, 300);
  }
}

TEST(SphereShadowEffect, UnshadowedPixelsAreVTKsOwn)
{
  // A lit, shiny ground with VTK's headlight and two scene lights: with the
  // spheres far off to the side (no shadow reaches the ground), the lighting
  // drawn again must be VTK's, pixel for pixel.
  ShadowScene scene(128, 128);
  vtkProperty* p = scene.Ground->GetProperty();
  p->SetColor(0.8, 0.6, 0.4);
  p->SetAmbient(0.2);
  p->SetSpecular(0.5);
  p->SetSpecularPower(20);
  vtkNew<vtkLight> second;
  second->SetLightTypeToSceneLight();
  second->SetPositional(true);
  second->SetPosition(0.5, 0.5, 1.5);
  second->SetFocalPoint(0, 0, 0);
  second->SetConeAngle(60);
  scene.Renderer->AddLight(second);
  scene.SetBalls({ { { 50.0, 50.0, 1.0 }, 0.5 } }); // far away, under no light's path
  scene.Directional({ 0.2, 0.3, 1.0 });
  scene.Render();
  std::vector<float> with(4 * 128 * 128);
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      scene.Capture->GetPixel(x, y, &with[4 * (y * 128 + x)]);
    }
  }
  scene.Shadows->EnabledOff();
  scene.Render();
  double worst = 0;
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      for (int k = 0; k < 4; ++k)
      {
        worst =
          std::max(worst, static_cast<double>(std::abs(rgba[k] - with[4 * (y * 128 + x) + k])));
      }
    }
  }
  EXPECT_LT(worst, 1e-4);
}

TEST(SphereShadowEffect, HardShadowsAndDegenerateSpheres)
{
  // Light radius 0: the book's smoothstep becomes a step; NaN positions,
  // radius 0 and a light inside a sphere give no NaN.
  ShadowScene scene(100, 100);
  std::vector<Ball> balls = RandomBalls(30, 4, 0.1);
  balls.push_back({ { 0.1, 0.1, 0.8 }, 0.0 });
  balls.push_back({ { std::nan(""), 0.0, 0.8 }, 0.2 });
  balls.push_back({ { 0.0, 0.0, 2.0 }, 0.3 }); // around the light
  scene.SetBalls(balls);
  scene.Positional({ 0.0, 0.0, 2.0 });
  scene.Shadows->SetLightRadius(0.0);
  scene.Render();
  EXPECT_EQ(scene.Shadows->GetNumberOfSpheres(), 31); // the zero and NaN spheres left out
  const auto e = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
  EXPECT_EQ(e.NotFinite, 0);
  EXPECT_GT(e.Shadowed, 1000); // the sphere around the light shadows most of the ground
  // a step: only pixels on an outline may fall on the other side of it
  EXPECT_LT(e.Off, e.Pixels / 50);
}

TEST(SphereShadowEffect, CastersMustBeImpostors)
{
  vtkNew<vtkFXSphereShadowEffect> shadows;
  vtkNew<vtkActor> mesh;
  vtkNew<vtkPolyDataMapper> mapper;
  mesh->SetMapper(mapper);
  CapturedMessages messages;
  shadows->AddCaster(mesh);
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_NE(messages.Text().find("vtkFXSphereImpostorMapper"), std::string::npos);
  EXPECT_EQ(shadows->GetNumberOfCasters(), 0);
  EXPECT_TRUE(shadows->IsIdle(mesh));
}

namespace
{
// A caster that is not an impostor mapper: a mapper of VTK's that lists its
// spheres through the interface alone (as another sphere mapper would).
class ListedSpheres
  : public vtkPolyDataMapper
  , public vtkFXSphereCaster
{
public:
  static ListedSpheres* New();
  vtkTypeMacro(ListedSpheres, vtkPolyDataMapper);
  std::vector<Ball> Balls;
  int Updates = 0;
  vtkMTimeType UpdateSpheres() override
  {
    ++this->Updates;
    return this->GetMTime();
  }
  void AppendWorldSpheres(vtkActor*, std::vector<double>& spheres) override
  {
    for (const Ball& b : this->Balls)
    {
      spheres.insert(spheres.end(), { b.C.x, b.C.y, b.C.z, b.R });
    }
  }
};
vtkStandardNewMacro(ListedSpheres);
}

TEST(SphereShadowEffect, AnySphereCasterCasts)
{
  // The effect knows casters only through vtkFXSphereCaster: the same balls
  // listed by another mapper shadow the ground as the book says, and a
  // change of the list (its mapper's time) rebuilds the grid.
  ShadowScene scene(160, 160);
  vtkNew<ListedSpheres> listed;
  listed->Balls = RandomBalls(40, 7, 0.3 / std::cbrt(40.0));
  scene.Balls = listed->Balls;
  scene.Caster->SetMapper(listed);
  scene.Directional({ 0.3, -0.2, 1.0 });
  scene.Shadows->SetLightRadius(0.03);
  scene.Render();
  EXPECT_GT(listed->Updates, 0);
  EXPECT_EQ(scene.Shadows->GetNumberOfSpheres(), 40);
  auto e = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
  EXPECT_GT(e.Shadowed, 2000);
  EXPECT_EQ(e.NotFinite, 0);
  EXPECT_LT(e.Max, 2e-3);
  listed->Balls.resize(20); // (the spheres' extent stays: a directional penumbra is complete)
  scene.Balls = listed->Balls;
  listed->Modified();
  scene.Render();
  EXPECT_EQ(scene.Shadows->GetNumberOfSpheres(), 20);
  e = scene.Compare([&](const glm::dvec3& g) { return scene.Book(g); });
  EXPECT_LT(e.Max, 2e-3);
}

TEST(SphereShadowEffect, ImpostorsTakeOnlyEffectsThatShadowLights)
{
  vtkNew<vtkFXSphereImpostorMapper> mapper;
  vtkNew<vtkFXSphereShadowEffect> shadows;
  mapper->SetShadows(shadows);
  EXPECT_EQ(mapper->GetShadows(), shadows.Get());
  vtkNew<vtkFXToonEffect> toon;
  CapturedMessages messages;
  mapper->SetShadows(toon);
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_NE(messages.Text().find("toon shadows no lights"), std::string::npos);
  EXPECT_EQ(mapper->GetShadows(), nullptr);
}

TEST(SphereShadowEffect, ImpostorsReceiveFromEachOther)
{
  // A small sphere in the penumbra of a big one, both impostors and both
  // casters; each pixel of the small one against N.L times the book's
  // visibility at the ray's hit on the true sphere (its own sphere included:
  // it never shadows its lit side).
  const int size = 160;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXFloatCapturePass> capture;
  capture->SetDelegatePass(steps);
  renderer->SetPass(capture);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPositional(false);
  light->SetPosition(0.2, 0.1, 1.0);
  light->SetFocalPoint(0, 0, 0);
  renderer->AddLight(light);
  const std::vector<Ball> balls = { { { 0.0, 0.0, 1.0 }, 0.4 }, { { 0.1, 0.05, 0.0 }, 0.25 } };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> radii;
  radii->SetName("radius");
  vtkNew<vtkCellArray> verts;
  for (const Ball& b : balls)
  {
    const vtkIdType id = points->InsertNextPoint(b.C.x, b.C.y, b.C.z);
    radii->InsertNextValue(static_cast<float>(b.R));
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  cloud->GetPointData()->AddArray(radii);
  vtkNew<vtkFXSphereImpostorMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->SetRadiusArrayName("radius");
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 1, 1);
  actor->GetProperty()->SetAmbient(0);
  actor->GetProperty()->SetDiffuse(1);
  actor->GetProperty()->SetSpecular(0);
  renderer->AddActor(actor);
  vtkNew<vtkFXSphereShadowEffect> shadows;
  shadows->AddCaster(actor);
  shadows->SetLightRadius(0.1);
  mapper->SetShadows(shadows);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(1.5, -3.0, 0.3); // from the side: the small sphere's top in view
  camera->SetFocalPoint(0.1, 0.05, 0.1);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  auto window = NewWindow(renderer, size, size);
  renderer->ResetCameraClippingRange();
  window->Render();

  const CameraModel model(camera, size, size);
  const glm::dvec3 L = glm::normalize(glm::dvec3(0.2, 0.1, 1.0));
  double worst = 0;
  int checked = 0, shadowed = 0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      glm::dvec3 o, d;
      model.Ray(x, y, o, d);
      // the nearest sphere the ray meets, away from the outlines
      double best = 1e300;
      int index = -1;
      bool edge = false;
      for (size_t i = 0; i < balls.size(); ++i)
      {
        const glm::dvec3 oc = o - balls[i].C;
        const double along = -glm::dot(oc, d);
        const double miss = glm::length(oc + along * d);
        edge = edge || std::abs(miss - balls[i].R) < 0.03 * balls[i].R;
        if (miss < balls[i].R)
        {
          const double t = along - std::sqrt(balls[i].R * balls[i].R - miss * miss);
          if (t < best)
          {
            best = t;
            index = static_cast<int>(i);
          }
        }
      }
      if (index != 1 || edge)
      {
        continue; // the small sphere only
      }
      const glm::dvec3 P = o + best * d, N = glm::normalize(P - balls[1].C);
      double visible = 1;
      for (const Ball& b : balls)
      {
        visible *= 1 - BookLevel(b.C - P, b.R, L, 1.0, 0.1, false);
      }
      const double want = std::max(0.0, glm::dot(N, L)) * visible;
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      worst = std::max(worst, std::abs(rgba[0] - want));
      ++checked;
      shadowed += visible < 0.9 && glm::dot(N, L) > 0.2 ? 1 : 0;
    }
  }
  window->Finalize();
  EXPECT_GT(checked, 800);
  EXPECT_GT(shadowed, 100);
  EXPECT_LT(worst, 5e-3); // the impostor's hit in float, against the double one
}
