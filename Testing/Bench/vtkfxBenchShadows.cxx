// The ground-shadow rows of vtkfx-bench (issue 17, book chapter 40): a
// sphere of 10k to 1M triangles floating over a lit ground under a
// directional light, drawn without shadows (plain VTK, the baseline), with
// vtkFXPlanarShadowPass (the projection onto the plane) and with VTK 9.1's
// vtkShadowMapPass at 512 to 4096 texels a side; frames interleaved with the
// baseline's. The error: the share of ground pixels whose state is wrong
// against the true sphere's hard shadow (a CPU ray from the ground point to
// the light), a pixel counting as shadowed where it is darker than 85 % of
// the unshadowed picture's.
#include "vtkfxBenchScenes.h"

#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXPlanarShadowPass.h"
#include "vtkFXSphereImpostorMapper.h"
#include "vtkFXSphereShadowEffect.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkLight.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSequencePass.h>
#include <vtkShadowMapBakerPass.h>
#include <vtkShadowMapPass.h>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <array>
#include <cmath>
#include <random>

namespace vtkfx
{
namespace bench
{
namespace
{
// The caster: a sphere of radius 0.6 centred 1 over the ground z = 0, 8 x 8.
const double Center[3] = { 0.0, 0.0, 1.0 }, Radius = 0.6, Half = 4.0;
// Towards the sun (directional): from high on one side.
const double ToLight[3] = { -1.0, 0.5, 2.0 };

// Rec. 709 luminance of a linear colour.
double Luminance(const float rgba[4])
{
  return 0.2126 * rgba[0] + 0.7152 * rgba[1] + 0.0722 * rgba[2];
}

// The nearest t > 0 where o + t d meets the true sphere, or -1.
double HitSphere(const double o[3], const double d[3])
{
  double oc[3] = { o[0] - Center[0], o[1] - Center[1], o[2] - Center[2] };
  const double b = vtkMath::Dot(oc, d);
  const double c = vtkMath::Dot(oc, oc) - Radius * Radius;
  const double disc = b * b - c; // d is a unit vector
  if (disc < 0)
  {
    return -1;
  }
  const double s = std::sqrt(disc);
  return -b - s > 0 ? -b - s : (-b + s > 0 ? -b + s : -1);
}
}

namespace
{
// A square z = 0 of half-width `half` in `renderer`, lit: the receiving ground.
vtkActor* AddGround(vtkRenderer* renderer, double half, double grey, double ambient, double diffuse)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-half, -half, 0);
  plane->SetPoint1(half, -half, 0);
  plane->SetPoint2(-half, half, 0);
  plane->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(plane->GetOutput());
  vtkNew<vtkActor> ground;
  ground->SetMapper(mapper);
  ground->GetProperty()->SetColor(grey, grey, grey);
  ground->GetProperty()->SetAmbient(ambient);
  ground->GetProperty()->SetDiffuse(diffuse);
  ground->GetProperty()->SetSpecular(0);
  renderer->AddActor(ground);
  return ground;
}

// The world-space ray (origin on the near plane, d not normalized) through
// the centre of pixel (x, y) of a width x height view, from the inverse of
// the camera's projection times its view.
void PixelRay(vtkMatrix4x4* toWorld, int x, int y, int width, int height, double o[3], double d[3])
{
  const double ndc[2] = { 2.0 * (x + 0.5) / width - 1, 2.0 * (y + 0.5) / height - 1 };
  double nearPoint[4] = { ndc[0], ndc[1], -1, 1 }, farPoint[4] = { ndc[0], ndc[1], 1, 1 };
  toWorld->MultiplyPoint(nearPoint, nearPoint);
  toWorld->MultiplyPoint(farPoint, farPoint);
  for (int k = 0; k < 3; ++k)
  {
    o[k] = nearPoint[k] / nearPoint[3];
    d[k] = farPoint[k] / farPoint[3] - o[k];
  }
}
}

int ShadowCasterResolution(int triangles)
{
  // a theta x phi sphere has about 2 theta phi triangles
  return static_cast<int>(std::lround(std::sqrt(triangles / 2.0)));
}

std::vector<Case> ShadowCases()
{
  std::vector<Case> cases;
  for (int triangles : { 10000, 100000, 1000000 })
  {
    Case none;
    none.Scene = "ground shadows (x: caster triangles)";
    none.Shadow = "none";
    none.Method = none.Baseline = "plain VTK, no shadow";
    none.Triangles = triangles;
    cases.push_back(none);
    Case planar = none;
    planar.Shadow = "planar";
    planar.Method = "vtkfx planar shadow";
    planar.Approximate = true;
    cases.push_back(planar);
    for (int size : { 512, 1024, 2048, 4096 })
    {
      Case map = planar;
      map.Shadow = "map";
      map.ShadowMapSize = size;
      map.Method = "VTK shadow map " + std::to_string(size);
      cases.push_back(map);
    }
  }
  return cases;
}

void Bench::AddShadowScene(const Case& c, vtkRenderer* renderer)
{
  AddGround(renderer, Half, 0.8, 0.3, 0.7);

  vtkNew<vtkPolyDataMapper> casterMapper;
  casterMapper->SetInputData(this->SphereMesh(ShadowCasterResolution(c.Triangles)));
  vtkNew<vtkActor> caster; // the mesh has radius 0.5
  caster->SetMapper(casterMapper);
  caster->SetScale(2 * Radius);
  caster->SetPosition(Center[0], Center[1], Center[2]);
  caster->GetProperty()->SetColor(1.0, 0.5, 0.2);
  caster->GetProperty()->SetAmbient(0.3);
  caster->GetProperty()->SetDiffuse(0.7);
  renderer->AddActor(caster);

  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(ToLight[0], ToLight[1], ToLight[2]);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
  renderer->SetBackground(0, 0, 0);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -9, 7);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(4, 20);
}

vtkSmartPointer<vtkRenderPass> Bench::ShadowPass(const Case& c, vtkRenderStepsPass* steps)
{
  if (c.Shadow == "planar")
  {
    vtkNew<vtkFXPlanarShadowPass> shadow;
    shadow->SetPlane(0, 0, 1, 0);
    shadow->SetOpacity(0.5);
    shadow->SetOpaquePass(steps->GetOpaquePass());
    steps->SetOpaquePass(shadow);
    return steps;
  }
  if (c.Shadow == "map")
  {
    // as VTK's own TestShadowMapPass sets it up
    vtkNew<vtkShadowMapPass> shadows;
    shadows->GetShadowMapBakerPass()->SetResolution(c.ShadowMapSize);
    vtkNew<vtkRenderPassCollection> passes;
    passes->AddItem(shadows->GetShadowMapBakerPass());
    passes->AddItem(shadows);
    vtkNew<vtkSequencePass> sequence;
    sequence->SetPasses(passes);
    auto camera = vtkSmartPointer<vtkCameraPass>::New();
    camera->SetDelegatePass(sequence);
    return camera;
  }
  return steps;
}

void Bench::MeasureShadowError(Case& c)
{
  Case none = c;
  none.Shadow = "none";
  vtkNew<vtkRenderer> plain;
  this->AddShadowScene(none, plain);
  vtkNew<vtkRenderStepsPass> plainSteps;
  vtkSmartPointer<vtkFXFloatCapturePass> unshadowed = this->RenderToFloat(plain, plainSteps);
  vtkNew<vtkRenderer> renderer;
  this->AddShadowScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> shadowed =
    this->RenderToFloat(renderer, this->ShadowPass(c, steps));

  // each pixel's ray, from the inverse of the camera's projection and view
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = static_cast<double>(this->Width) / this->Height;
  vtkNew<vtkMatrix4x4> toWorld;
  vtkMatrix4x4::Multiply4x4(
    camera->GetProjectionTransformMatrix(aspect, -1, 1), camera->GetViewTransformMatrix(), toWorld);
  toWorld->Invert();
  double toLight[3] = { ToLight[0], ToLight[1], ToLight[2] };
  vtkMath::Normalize(toLight);
  int ground = 0, wrong = 0;
  for (int y = 0; y < this->Height; ++y)
  {
    for (int x = 0; x < this->Width; ++x)
    {
      double o[3], d[3];
      PixelRay(toWorld, x, y, this->Width, this->Height, o, d);
      vtkMath::Normalize(d);
      if (!(d[2] < 0))
      {
        continue; // the ray never reaches the ground
      }
      const double t = -o[2] / d[2];
      const double g[3] = { o[0] + t * d[0], o[1] + t * d[1], 0.0 };
      const double sphere = HitSphere(o, d);
      if (std::abs(g[0]) >= Half || std::abs(g[1]) >= Half || (sphere > 0 && sphere < t))
      {
        continue; // not the ground that is seen
      }
      const bool inShadow = HitSphere(g, toLight) > 0;
      float seen[4], plainColor[4];
      shadowed->GetPixel(x, y, seen);
      unshadowed->GetPixel(x, y, plainColor);
      const bool darker = Luminance(seen) < 0.85 * Luminance(plainColor);
      ++ground;
      wrong += darker != inShadow ? 1 : 0;
    }
  }
  c.PercentOver = ground > 0 ? 100.0 * wrong / ground : -1;
  for (vtkRenderer* r : { plain.Get(), renderer.Get() })
  {
    r->ReleaseGraphicsResources(this->Window);
  }
  this->Window->GetRenderers()->RemoveAllItems();
}

// The sphere-shadow rows (issue 17, book chapter 35): n sphere impostors over
// a white floor (ambient 0, diffuse 1: it reads N.L times the part of the sun
// it sees) under a sun of SunRadius radians.
namespace
{
const double SunRadius = 0.03;
const double ToSun[3] = { -0.3, 0.2, 1.0 };

std::vector<std::array<double, 4>> Balls(int n)
{
  std::mt19937 random(11);
  auto uniform = [&random]() { return random() / 4294967296.0; };
  const double radius = 0.1 * std::cbrt(1000.0 / n);
  std::vector<std::array<double, 4>> balls;
  balls.reserve(n);
  for (int i = 0; i < n; ++i)
  {
    balls.push_back(
      { 2 * uniform() - 1, 2 * uniform() - 1, 0.3 + 1.2 * uniform(), radius * (0.5 + uniform()) });
  }
  return balls;
}
}

std::vector<Case> SphereShadowCases()
{
  std::vector<Case> cases;
  for (int n : { 10, 100, 1000, 10000, 100000 })
  {
    Case none;
    none.Scene = "sphere shadows (x: sphere count)";
    none.SphereShadows = true;
    none.Shadow = "none";
    none.Method = none.Baseline = "impostors, no shadow";
    none.Triangles = n;
    cases.push_back(none);
    Case effect = none;
    effect.Shadow = "spheres";
    effect.Method = "vtkfx sphere shadows";
    effect.Approximate = true;
    cases.push_back(effect);
    for (int size : { 1024, 2048, 4096 })
    {
      Case map = effect;
      map.Shadow = "map";
      map.ShadowMapSize = size;
      map.Method = "VTK shadow map " + std::to_string(size);
      cases.push_back(map);
    }
  }
  return cases;
}

void Bench::AddSphereShadowScene(const Case& c, vtkRenderer* renderer)
{
  vtkActor* floor = AddGround(renderer, 3.0, 1.0, 0.0, 1.0); // reads N.L times the sun seen

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> radii;
  radii->SetName("radius");
  vtkNew<vtkCellArray> verts;
  for (const auto& b : Balls(c.Triangles))
  {
    const vtkIdType id = points->InsertNextPoint(b[0], b[1], b[2]);
    radii->InsertNextValue(static_cast<float>(b[3]));
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->SetVerts(verts);
  cloud->GetPointData()->AddArray(radii);
  vtkNew<vtkFXSphereImpostorMapper> spheres;
  spheres->SetInputData(cloud);
  spheres->SetRadiusArrayName("radius");
  vtkNew<vtkActor> balls;
  balls->SetMapper(spheres);
  balls->GetProperty()->SetColor(0.3, 0.6, 0.9);
  balls->GetProperty()->SetAmbient(0.2);
  balls->GetProperty()->SetDiffuse(0.8);
  renderer->AddActor(balls);
  if (c.Shadow == "spheres")
  {
    vtkNew<vtkFXSphereShadowEffect> shadows;
    shadows->SetLightRadius(SunRadius);
    shadows->AddCaster(balls);
    spheres->SetShadows(shadows);
    vtkFXEffectStack::For(floor)->AddEffect(shadows);
  }

  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPositional(false);
  sun->SetPosition(ToSun[0], ToSun[1], ToSun[2]);
  sun->SetFocalPoint(0, 0, 0);
  renderer->AddLight(sun);
  renderer->SetBackground(0, 0, 0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -6, 5);
  camera->SetFocalPoint(0, 0, 0.3);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  camera->SetClippingRange(3, 14);
}

void Bench::MeasureSphereShadowError(Case& c)
{
  Case none = c;
  none.Shadow = "none";
  vtkNew<vtkRenderer> plain;
  this->AddSphereShadowScene(none, plain);
  vtkNew<vtkRenderStepsPass> plainSteps;
  vtkSmartPointer<vtkFXFloatCapturePass> unshadowed = this->RenderToFloat(plain, plainSteps);
  vtkNew<vtkRenderer> renderer;
  this->AddSphereShadowScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> shadowed =
    this->RenderToFloat(renderer, this->ShadowPass(c, steps));

  // The truth: the visible fraction of the sun's disc from each floor point,
  // 8 x 8 stratified rays past the true spheres. The spheres are binned by
  // their projection on the plane facing the sun, grown by how far a ray
  // within the sun's disc drifts sideways across the scene.
  const std::vector<std::array<double, 4>> balls = Balls(c.Triangles);
  double L[3] = { ToSun[0], ToSun[1], ToSun[2] };
  vtkMath::Normalize(L);
  double u[3], v[3];
  vtkMath::Perpendiculars(L, u, v, 0.0);
  const double drift = 6.0 * std::tan(SunRadius);
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  double mean = 0;
  for (const auto& b : balls)
  {
    const double p[2] = { vtkMath::Dot(b.data(), u), vtkMath::Dot(b.data(), v) };
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], p[k] - b[3] - drift);
      hi[k] = std::max(hi[k], p[k] + b[3] + drift);
    }
    mean += b[3] / balls.size();
  }
  const double bin = std::max(2.0 * mean + drift, 1e-3);
  const int bx = std::max(1, std::min(1024, static_cast<int>(std::ceil((hi[0] - lo[0]) / bin))));
  const int by = std::max(1, std::min(1024, static_cast<int>(std::ceil((hi[1] - lo[1]) / bin))));
  const double sx = (hi[0] - lo[0]) / bx, sy = (hi[1] - lo[1]) / by;
  std::vector<std::vector<int>> bins(static_cast<size_t>(bx) * by);
  for (size_t i = 0; i < balls.size(); ++i)
  {
    const auto& b = balls[i];
    const double p[2] = { vtkMath::Dot(b.data(), u), vtkMath::Dot(b.data(), v) };
    const double grow = b[3] + drift;
    const int x0 = std::max(0, static_cast<int>((p[0] - grow - lo[0]) / sx));
    const int x1 = std::min(bx - 1, static_cast<int>((p[0] + grow - lo[0]) / sx));
    const int y0 = std::max(0, static_cast<int>((p[1] - grow - lo[1]) / sy));
    const int y1 = std::min(by - 1, static_cast<int>((p[1] + grow - lo[1]) / sy));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        bins[static_cast<size_t>(y) * bx + x].push_back(static_cast<int>(i));
      }
    }
  }
  auto visible = [&](const double g[3]) {
    const double p[2] = { vtkMath::Dot(g, u), vtkMath::Dot(g, v) };
    const int x = static_cast<int>((p[0] - lo[0]) / sx), y = static_cast<int>((p[1] - lo[1]) / sy);
    if (x < 0 || y < 0 || x >= bx || y >= by)
    {
      return 1.0;
    }
    const std::vector<int>& near = bins[static_cast<size_t>(y) * bx + x];
    const int n = 8;
    int seen = 0;
    for (int i = 0; i < n; ++i)
    {
      for (int j = 0; j < n; ++j)
      {
        // the stratum's point of the unit disc (Shirley's concentric map)
        const double a = 2 * (i + 0.5) / n - 1, b = 2 * (j + 0.5) / n - 1;
        const double r = std::abs(a) > std::abs(b) ? a : b;
        const double phi = std::abs(a) > std::abs(b)
          ? vtkMath::Pi() / 4 * (b / a)
          : vtkMath::Pi() / 2 - vtkMath::Pi() / 4 * (a / b);
        double d[3];
        for (int k = 0; k < 3; ++k)
        {
          d[k] = L[k] + std::tan(SunRadius) * r * (std::cos(phi) * u[k] + std::sin(phi) * v[k]);
        }
        vtkMath::Normalize(d);
        bool blocked = false;
        for (int index : near)
        {
          const auto& s = balls[index];
          const double oc[3] = { g[0] - s[0], g[1] - s[1], g[2] - s[2] };
          const double along = -vtkMath::Dot(oc, d);
          if (along > 0 && vtkMath::Dot(oc, oc) - along * along < s[3] * s[3])
          {
            blocked = true;
            break;
          }
        }
        seen += blocked ? 0 : 1;
      }
    }
    return seen / static_cast<double>(n * n);
  };

  // the floor's pixels: the unshadowed picture's depth is the plane's
  vtkCamera* camera = renderer->GetActiveCamera();
  const double aspect = static_cast<double>(this->Width) / this->Height;
  vtkNew<vtkMatrix4x4> toWorld;
  vtkMatrix4x4::Multiply4x4(
    camera->GetProjectionTransformMatrix(aspect, -1, 1), camera->GetViewTransformMatrix(), toWorld);
  vtkNew<vtkMatrix4x4> toClip;
  toClip->DeepCopy(toWorld);
  toWorld->Invert();
  double sum = 0, worst = 0;
  int floor = 0, over = 0;
  for (int y = 0; y < this->Height; y += 2)
  {
    for (int x = 0; x < this->Width; x += 2)
    {
      double o[3], d[3];
      PixelRay(toWorld, x, y, this->Width, this->Height, o, d);
      if (!(d[2] < 0))
      {
        continue;
      }
      const double t = -o[2] / d[2];
      double g[4] = { o[0] + t * d[0], o[1] + t * d[1], 0.0, 1.0 };
      if (std::abs(g[0]) >= 2.95 || std::abs(g[1]) >= 2.95)
      {
        continue;
      }
      double clip[4];
      toClip->MultiplyPoint(g, clip);
      const double depth = 0.5 * clip[2] / clip[3] + 0.5;
      if (std::abs(unshadowed->GetDepth(x, y) - depth) > 1e-4)
      {
        continue; // a sphere in front of the floor
      }
      float seen[4], base[4];
      shadowed->GetPixel(x, y, seen);
      unshadowed->GetPixel(x, y, base);
      if (!(base[0] > 0.05))
      {
        continue;
      }
      const double error = std::abs(seen[0] / base[0] - visible(g));
      sum += error * error;
      worst = std::max(worst, error);
      over += error * 255.0 > 1.0 ? 1 : 0;
      ++floor;
    }
  }
  c.ErrorRms = floor ? 255.0 * std::sqrt(sum / floor) : -1;
  c.ErrorMax = floor ? 255.0 * worst : -1;
  c.PercentOver = floor ? 100.0 * over / floor : -1;
  for (vtkRenderer* r : { plain.Get(), renderer.Get() })
  {
    r->ReleaseGraphicsResources(this->Window);
  }
  this->Window->GetRenderers()->RemoveAllItems();
}
}
}
