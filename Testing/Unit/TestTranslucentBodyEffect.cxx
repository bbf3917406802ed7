// vtkFXTranslucentBodyEffect and vtkFXBodyThicknessPass: the thickness read
// back from the picture (a black unlit body over a white background shows
// exp(-sigma t)) against the analytic chord of a sphere (2 sqrt(R^2 - r^2))
// and of a torus along every pixel's ray, and against every crossing of the
// mesh itself (a CPU ray caster in double precision); the two-depth method
// wrong where a ray leaves and re-enters the torus; opaque geometry inside,
// the camera inside, nested bodies; the book's waxiness and backlight; the
// extremes and the errors.
#include "vtkFXBodyThicknessPass.h"
#include "vtkFXCutawayEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkFXTranslucentBodyEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkAppendPolyData.h>
#include <vtkDualDepthPeelingPass.h>
#include <vtkLight.h>
#include <vtkOrderIndependentTranslucentPass.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPlaneSource.h>
#include <vtkRenderStepsPass.h>
#include <vtkReverseSense.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>

using namespace vtkfx::test;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution, double cx = 0)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetCenter(cx, 0, 0);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

vtkSmartPointer<vtkPolyData> Torus(double ring, double tube, int resolution)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(ring);
  torus->SetCrossSectionRadius(tube);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(resolution);
  source->SetVResolution(resolution);
  source->Update();
  return source->GetOutput();
}

// The signed volume of a closed mesh: positive when its winding faces out.
double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0;
  vtkIdType n;
  const vtkIdType* ids;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    mesh->GetCellPoints(cell, n, ids);
    double a[3], b[3], c[3];
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      mesh->GetPoint(ids[0], a);
      mesh->GetPoint(ids[k], b);
      mesh->GetPoint(ids[k + 1], c);
      volume += glm::dot(glm::dvec3(a[0], a[1], a[2]),
                  glm::cross(glm::dvec3(b[0], b[1], b[2]), glm::dvec3(c[0], c[1], c[2]))) /
        6;
    }
  }
  return volume;
}

// Every crossing of a world-space ray (unit direction d, from o) with the
// mesh: (distance from o, entering?) in order; entering = the winding's
// front faces the ray (an outward-wound closed mesh).
std::vector<std::pair<double, bool>> Crossings(
  vtkPolyData* mesh, const glm::dvec3& o, const glm::dvec3& d)
{
  std::vector<std::pair<double, bool>> hits;
  ForEachRayHit(mesh, o, d, glm::dmat4(1.0),
    [&](double t, double, double, const vtkIdType*, const glm::dvec3& a, const glm::dvec3& b,
      const glm::dvec3& c) { hits.emplace_back(t, glm::dot(glm::cross(b - a, c - a), d) < 0); });
  std::sort(hits.begin(), hits.end());
  // a ray through a shared edge or vertex hits each triangle there: one crossing
  std::vector<std::pair<double, bool>> unique;
  for (const auto& h : hits)
  {
    if (unique.empty() || h.second != unique.back().second ||
      h.first - unique.back().first > 1e-9 * (1 + h.first))
    {
      unique.push_back(h);
    }
  }
  return unique;
}

// The stretches of the ray from o up to distance `end` inside the mesh:
// every entry/exit pair, a path open at o (o inside) starting there, one
// open at `end` (behind opaque geometry) ending there.
std::vector<std::pair<double, double>> MeshIntervals(
  const std::vector<std::pair<double, bool>>& hits, double end = 1e300)
{
  std::vector<std::pair<double, double>> inside;
  int depth = !hits.empty() && !hits[0].second ? 1 : 0; // the first crossing leaves: o is in
  double entered = 0;
  for (const auto& h : hits)
  {
    if (h.first > end)
    {
      break;
    }
    if (h.second)
    {
      if (depth++ == 0)
      {
        entered = h.first;
      }
    }
    else if (depth > 0)
    {
      --depth;
      if (depth == 0)
      {
        inside.emplace_back(entered, h.first);
      }
    }
  }
  if (depth > 0 && end < 1e300)
  {
    inside.emplace_back(entered, end);
  }
  return inside;
}

double MeshPath(vtkPolyData* mesh, const glm::dvec3& o, const glm::dvec3& d, double end = 1e300)
{
  double t = 0;
  for (const auto& i : MeshIntervals(Crossings(mesh, o, d), end))
  {
    t += i.second - i.first;
  }
  return t;
}

// The CPU model of a world-space cutaway (planes N.x > D, spheres' and
// boxes' insides; union or intersection; inverted): the stretches of a ray
// inside the region it removes, from the ray-shape intersections in double.
struct CutModel
{
  std::vector<std::function<std::pair<double, double>(const glm::dvec3&, const glm::dvec3&)>>
    Shapes;
  bool Intersection = false, Invert = false;

  void Plane(const glm::dvec3& n, double w)
  {
    this->Shapes.emplace_back([=](const glm::dvec3& o, const glm::dvec3& d) {
      const double f0 = glm::dot(n, o) - w, df = glm::dot(n, d);
      const double s = -f0 / df; // rays parallel to the plane are not used
      return df > 0 ? std::make_pair(s, 1e300) : std::make_pair(-1e300, s);
    });
  }
  void Sphere(const glm::dvec3& c, double r)
  {
    this->Shapes.emplace_back([=](const glm::dvec3& o, const glm::dvec3& d) {
      const double b = glm::dot(o - c, d), q = glm::dot(o - c, o - c) - r * r;
      const double disc = b * b - q;
      return disc < 0 ? std::make_pair(1.0, 0.0)
                      : std::make_pair(-b - std::sqrt(disc), -b + std::sqrt(disc));
    });
  }
  void Box(const glm::dvec3& lo, const glm::dvec3& hi)
  {
    this->Shapes.emplace_back([=](const glm::dvec3& o, const glm::dvec3& d) {
      double from = -1e300, to = 1e300;
      for (int k = 0; k < 3; ++k)
      {
        const double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
        from = std::max(from, std::min(a, b));
        to = std::min(to, std::max(a, b));
      }
      return std::make_pair(from, to);
    });
  }

  // How much of [a, b] along the ray the cutaway removes.
  double Removed(const glm::dvec3& o, const glm::dvec3& d, double a, double b) const
  {
    std::vector<std::pair<double, double>> parts;
    for (const auto& shape : this->Shapes)
    {
      const auto i = shape(o, d);
      parts.emplace_back(std::max(i.first, a), std::min(i.second, b));
    }
    double region = 0; // the measure of the region's part of [a, b]
    if (this->Intersection)
    {
      double from = a, to = b;
      for (const auto& i : parts)
      {
        from = std::max(from, i.first);
        to = std::min(to, i.second);
      }
      region = std::max(0.0, to - from);
    }
    else
    {
      std::sort(parts.begin(), parts.end());
      double reach = a;
      for (const auto& i : parts)
      {
        const double from = std::max(i.first, reach);
        if (i.second > from)
        {
          region += i.second - from;
          reach = i.second;
        }
      }
    }
    return this->Invert ? (b - a) - region : region;
  }
  bool Removes(const glm::dvec3& o, const glm::dvec3& d, double s) const
  {
    return this->Removed(o, d, s - 1e-9, s + 1e-9) > 1e-9;
  }
};

// The kept part's path along the ray (Kept), or -1 where nothing of the
// body is drawn though some of it is kept (every crossing before `end` cut,
// the kept stretch between them or behind them: nothing can carry its
// opacity, see translucent-body.md) or where a crossing lies within 1e-3 of
// the cut's boundary (the GPU's float and the cutaway's 1e-6 margin may
// judge it either way); and the uncut path (Whole).
struct KeptAndWhole
{
  double Kept, Whole;
};
KeptAndWhole KeptPath(vtkPolyData* mesh, const CutModel& cut, const glm::dvec3& o,
  const glm::dvec3& d, double end = 1e300)
{
  const auto hits = Crossings(mesh, o, d);
  KeptAndWhole path{ 0, 0 };
  for (const auto& i : MeshIntervals(hits, end))
  {
    path.Whole += i.second - i.first;
    path.Kept += (i.second - i.first) - cut.Removed(o, d, i.first, i.second);
  }
  int drawn = 0;
  for (const auto& h : hits)
  {
    if (h.first > end)
    {
      break;
    }
    if (cut.Removes(o, d, h.first - 1e-3) != cut.Removes(o, d, h.first + 1e-3))
    {
      path.Kept = -1;
      return path;
    }
    drawn += cut.Removes(o, d, h.first) ? 0 : 1;
  }
  if (drawn == 0 && path.Kept > 1e-6)
  {
    path.Kept = -1;
  }
  return path;
}

struct Scene : MeshScene
{
  vtkNew<vtkFXTranslucentBodyEffect> Body;
  vtkNew<vtkFXBodyThicknessPass> Thickness;

  explicit Scene(vtkPolyData* mesh, int width = 64, int height = 64)
    : MeshScene(mesh, width, height)
  {
    this->Thickness->SetTranslucentPass(this->Steps->GetTranslucentPass());
    this->Steps->SetTranslucentPass(this->Thickness);
    this->Renderer->SetBackground(1, 1, 1);
    this->Mapper->ScalarVisibilityOff();
    this->Actor->GetProperty()->SetColor(0, 0, 0);
    this->Actor->GetProperty()->LightingOff();
    this->Actor->ForceTranslucentOn();
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Body);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(40);
  }

  // parallel rays along +y, the torus's axis z up on screen
  void ViewTheTorusFromTheSide()
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, -5, 0);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.75);
  }

  // t at pixel (x, y) from the picture: value = exp(-sigma t)
  double ThicknessAt(int x, int y) const
  {
    float rgba[4];
    this->Capture->GetPixel(x, y, rgba);
    return -std::log(static_cast<double>(rgba[0])) / this->Body->GetSigma();
  }

  // Every pixel against want(origin, direction) (a negative want: skip the
  // pixel); returns the largest difference and the count compared.
  std::pair<double, int> Compare(
    const std::function<double(const glm::dvec3&, const glm::dvec3&)>& want, double tolerance)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    double worst = 0;
    int compared = 0;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        glm::dvec3 o, d;
        camera.Ray(x, y, o, d);
        const double expected = want(o, d);
        if (expected < 0)
        {
          continue;
        }
        ++compared;
        const double got = this->ThicknessAt(x, y);
        worst = std::max(worst, std::abs(got - expected));
        EXPECT_NEAR(got, expected, tolerance) << "pixel " << x << "," << y;
      }
    }
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return { worst, compared };
  }
};

// Analytic chord of the sphere (centre c, radius R) along a ray; -1 near the
// silhouette (r > limit R), where the mesh's facets differ from the sphere.
double SphereChord(
  const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, double R, double limit)
{
  const glm::dvec3 toCentre = c - o;
  const double along = glm::dot(toCentre, d);
  const double r2 = glm::dot(toCentre, toCentre) - along * along;
  if (r2 >= R * R)
  {
    return std::sqrt(r2) > R * 1.02 ? 0.0 : -1.0; // outside (0), or too close to tell
  }
  return std::sqrt(r2) > limit * R ? -1.0 : 2 * std::sqrt(R * R - r2);
}
}

TEST(TranslucentBodyEffect, ExactModeReadsTheSphereChordBackAtEveryPixel)
{
  // t = 2 sqrt(R^2 - r^2) for the ray at distance r from the centre; the mesh
  // (128 x 128 facets) is within 2e-4 of the sphere's radius, so the chord is
  // within 2.5e-3 of the sphere's wherever r < 0.9 R (where the chord's slope
  // is under 2.1)
  const double R = 1.0;
  vtkSmartPointer<vtkPolyData> mesh = Sphere(R, 128);
  ASSERT_GT(SignedVolume(mesh), 0) << "the sphere is wound outwards";
  Scene scene(mesh);
  scene.Body->SetSigma(0.7);
  scene.Render();
  EXPECT_EQ(scene.Thickness->GetNumberOfMeasuredBodies(), 1);
  const auto analytic =
    scene.Compare([&](const glm::dvec3& o,
                    const glm::dvec3& d) { return SphereChord(o, d, glm::dvec3(0.0), R, 0.9); },
      2.5e-3);
  EXPECT_GT(analytic.second, 1500) << "pixels compared with the analytic chord";
  // every crossing of the mesh itself, at every pixel the mesh covers
  const auto mesh_ = scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3& d) { return MeshPath(mesh, o, d); }, 2e-5);
  EXPECT_EQ(mesh_.second, 64 * 64);
  std::cout << "worst vs the sphere " << analytic.first << " (" << analytic.second
            << " pixels), vs the mesh " << mesh_.first << "\n";
}

TEST(TranslucentBodyEffect, EveryTranslucentTechniqueLetsTheSameLightThrough)
{
  // the body's fragments share exp(-sigma t) as a product, which every
  // technique computes exactly for a black body (weighted blending's
  // revealage is that product; the colour average it approximates is black):
  // the same thickness through VTK's default, VTK's weighted OIT, its dual
  // depth peeling, and vtkfx's weighted blending, per-pixel lists and peeling
  vtkSmartPointer<vtkPolyData> mesh = Torus(0.8, 0.35, 96);
  for (int technique = 0; technique < 6; ++technique)
  {
    Scene scene(mesh, 48, 48);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0, -3, 2.5); // the ring seen obliquely: two crossings on many rays
    camera->SetViewUp(0, 0, 1);
    vtkRenderPass* geometry = scene.Thickness->GetTranslucentPass();
    vtkSmartPointer<vtkRenderPass> delegate;
    if (technique == 1)
    {
      auto oit = vtkSmartPointer<vtkOrderIndependentTranslucentPass>::New();
      oit->SetTranslucentPass(geometry);
      delegate = oit;
    }
    else if (technique == 2)
    {
      auto peeling = vtkSmartPointer<vtkDualDepthPeelingPass>::New();
      peeling->SetTranslucentPass(geometry);
      peeling->SetMaximumNumberOfPeels(20);
      delegate = peeling;
    }
    else if (technique >= 3)
    {
      auto oit = vtkSmartPointer<vtkFXOrderIndependentPass>::New();
      oit->SetMethod(technique == 3 ? vtkFXOrderIndependentPass::Weighted
          : technique == 4          ? vtkFXOrderIndependentPass::PerPixelLists
                                    : vtkFXOrderIndependentPass::Peeling);
      oit->SetTranslucentPass(geometry);
      delegate = oit;
    }
    if (delegate)
    {
      scene.Thickness->SetTranslucentPass(delegate);
    }
    scene.Render();
    // 1e-4: as the torus above, grazing facets at its silhouettes; peeling
    // (VTK's dual depth peeling, also under vtkfx's switch) blends in 8-bit
    // targets: 2.5/255 of transmittance, 0.04 of t where exp(-t) >= 0.25
    const bool peeling = technique == 2 || technique == 5;
    const auto result =
      scene.Compare([&](const glm::dvec3& o, const glm::dvec3& d) { return MeshPath(mesh, o, d); },
        peeling ? 0.04 : 1e-4);
    EXPECT_GT(result.second, 0);
    std::cout << "technique " << technique << ": worst " << result.first << "\n";
  }
}

TEST(TranslucentBodyEffect, TheTorusSeenFromTheSideCountsBothCrossingsTheTwoDepthsDoNot)
{
  // parallel projection along +y: the ray at (x, z) crosses the tube where
  // x^2 + y^2 = (R +- s)^2, s = sqrt(c^2 - z^2): two chords where |x| < R - s
  // (through the hole), t = 2 (sqrt((R+s)^2 - x^2) - sqrt((R-s)^2 - x^2));
  // the two-depth method sees 2 sqrt((R+s)^2 - x^2) there, too thick by
  // 2 sqrt((R-s)^2 - x^2)
  const double R = 1.0, c = 0.35;
  vtkSmartPointer<vtkPolyData> mesh = Torus(R, c, 160);
  ASSERT_GT(SignedVolume(mesh), 0) << "the torus is wound outwards";
  auto analytic = [&](const glm::dvec3& o, const glm::dvec3&, bool twoDepths) {
    const double x = o.x, z = o.z;
    if (std::abs(z) > 0.9 * c)
    {
      return std::abs(z) > 1.02 * c ? 0.0 : -1.0;
    }
    const double s = std::sqrt(c * c - z * z), outer = R + s, inner = R - s;
    // away from where a ray grazes a wall (the facets differ most there)
    if (std::abs(std::abs(x) - outer) < 0.06 || std::abs(std::abs(x) - inner) < 0.06)
    {
      return -1.0;
    }
    if (std::abs(x) >= outer)
    {
      return 0.0;
    }
    const double all = 2 * std::sqrt(outer * outer - x * x);
    if (std::abs(x) >= inner || twoDepths)
    {
      return all;
    }
    return all - 2 * std::sqrt(inner * inner - x * x);
  };
  double worst[2] = { 0, 0 };
  for (int mode : { vtkFXTranslucentBodyEffect::Exact, vtkFXTranslucentBodyEffect::Depth })
  {
    const bool twoDepths = mode == vtkFXTranslucentBodyEffect::Depth;
    Scene scene(mesh, 96, 48);
    scene.Body->SetMode(mode);
    scene.Body->SetSigma(0.5);
    scene.ViewTheTorusFromTheSide();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    scene.Render();
    int hole = 0, wrong = 0;
    const auto result = scene.Compare(
      [&](const glm::dvec3& o, const glm::dvec3& d) { return analytic(o, d, twoDepths); }, 4e-3);
    worst[twoDepths] = result.first;
    // the two methods differ where the ray crosses the hole: by the hole's chord
    const CameraModel model(camera, 96, 48);
    for (int y = 0; y < 48; ++y)
    {
      for (int x = 0; x < 96; ++x)
      {
        glm::dvec3 o, d;
        model.Ray(x, y, o, d);
        const double exact = analytic(o, d, false), two = analytic(o, d, true);
        if (exact >= 0 && two - exact > 0.3)
        {
          ++hole;
          wrong += std::abs(scene.ThicknessAt(x, y) - exact) > 0.25;
        }
      }
    }
    EXPECT_GT(hole, 200) << "rays through the hole";
    EXPECT_EQ(wrong, twoDepths ? hole : 0) << "two depths: wrong through the hole; exact: never";
    // every crossing of the mesh, everywhere (exact mode)
    if (!twoDepths)
    {
      // 5e-5: near the tube's silhouettes the rays graze the facets, and a
      // 1e-7 error in where a ray meets a facet moves its distance ~50 times more
      scene.Compare(
        [&](const glm::dvec3& o, const glm::dvec3& d) { return MeshPath(mesh, o, d); }, 5e-5);
    }
  }
  std::cout << "worst vs the torus: exact " << worst[0] << ", two depths " << worst[1]
            << " (against their own formula)\n";
}

TEST(TranslucentBodyEffect, AlongTheTorusAxisEachRayCrossesTheTubeOnce)
{
  // looking down the axis (parallel): t = 2 sqrt(c^2 - (rho - R)^2)
  const double R = 1.0, c = 0.4;
  vtkSmartPointer<vtkPolyData> mesh = Torus(R, c, 160);
  Scene scene(mesh, 64, 64);
  scene.Body->SetSigma(1.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.5);
  scene.Render();
  const auto result = scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3&) {
      const double q = std::hypot(o.x, o.y) - R;
      if (std::abs(q) > 0.9 * c)
      {
        return std::abs(q) > 1.03 * c ? 0.0 : -1.0;
      }
      return 2 * std::sqrt(c * c - q * q);
    },
    4e-3);
  EXPECT_GT(result.second, 1000);
}

namespace
{
// An opaque white square, |x|, |y| < 0.6 at z = 0, facing the camera (white:
// the picture is exp(-sigma t) there too), and where a ray meets it: the
// distance, 1e300 for a ray past it, -1 near its edges.
vtkSmartPointer<vtkActor> Wall()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.6, -0.6, 0);
  plane->SetPoint1(0.6, -0.6, 0);
  plane->SetPoint2(-0.6, 0.6, 0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  auto wall = vtkSmartPointer<vtkActor>::New();
  wall->SetMapper(mapper);
  wall->GetProperty()->LightingOff();
  wall->GetProperty()->SetColor(1, 1, 1);
  return wall;
}
double WallEnd(const glm::dvec3& o, const glm::dvec3& d)
{
  const double along = (0.0 - o.z) / d.z;
  const glm::dvec3 p = o + along * d;
  const double edge = std::max(std::abs(p.x), std::abs(p.y));
  return std::abs(edge - 0.6) < 0.03 ? -1.0 : edge < 0.6 ? along : 1e300;
}
}

TEST(TranslucentBodyEffect, OpaqueGeometryInsideEndsThePath)
{
  // an opaque square through the sphere's centre, facing the camera: what is
  // seen of the body is its front half, up to the square (perspective)
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 96);
  Scene scene(mesh);
  scene.Renderer->AddActor(Wall());
  scene.Render();
  const auto result = scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3& d) {
      const double end = WallEnd(o, d);
      return end < 0 ? -1.0 : MeshPath(mesh, o, d, end);
    },
    2e-5);
  EXPECT_GT(result.second, 3500);
}

TEST(TranslucentBodyEffect, FromInsideThePathStartsAtTheNearPlane)
{
  // the camera inside the sphere: every ray leaves it once; the part seen
  // runs from the near plane (CameraModel's ray starts there) to the exit
  vtkSmartPointer<vtkPolyData> mesh = Sphere(2.0, 96);
  Scene scene(mesh);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.3, 0.2, 0.5);
  camera->SetFocalPoint(0.3, 0.2, -1);
  camera->SetClippingRange(0.05, 10);
  scene.Window->Render(); // the clipping range as set
  const auto result = scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3& d) { return MeshPath(mesh, o, d); }, 2e-5);
  EXPECT_EQ(result.second, 64 * 64);
}

TEST(TranslucentBodyEffect, AHollowShellAndNestedBodiesOfTheirOwnSigma)
{
  // one actor: a sphere of radius 1 with a cavity of radius 0.5 (reversed
  // winding): t is the shell's; and an inner body of its own sigma in the
  // cavity: the picture is exp(-sigma1 t1 - sigma2 t2)
  vtkSmartPointer<vtkPolyData> outer = Sphere(1.0, 96), cavity = Sphere(0.5, 96);
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(cavity);
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOn();
  vtkNew<vtkAppendPolyData> append;
  append->AddInputData(outer);
  append->AddInputConnection(reverse->GetOutputPort());
  append->Update();
  vtkSmartPointer<vtkPolyData> shell = append->GetOutput();
  ASSERT_NEAR(SignedVolume(shell), 4.0 / 3 * vtkMath::Pi() * (1 - 0.125), 0.01);
  Scene scene(shell);
  scene.Body->SetSigma(0.8);
  scene.Render();
  scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3& d) { return MeshPath(shell, o, d); }, 2e-5);

  vtkSmartPointer<vtkPolyData> core = Sphere(0.45, 64);
  vtkNew<vtkPolyDataMapper> coreMapper;
  coreMapper->SetInputData(core);
  coreMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> inner;
  inner->SetMapper(coreMapper);
  inner->GetProperty()->LightingOff();
  inner->GetProperty()->SetColor(0, 0, 0);
  inner->ForceTranslucentOn();
  vtkNew<vtkFXTranslucentBodyEffect> innerBody;
  innerBody->SetSigma(3.0);
  vtkFXEffectStack::For(inner)->AddEffect(innerBody);
  scene.Renderer->AddActor(inner);
  scene.Render();
  EXPECT_EQ(scene.Thickness->GetNumberOfMeasuredBodies(), 2);
  const CameraModel camera(scene.Renderer->GetActiveCamera(), 64, 64);
  double worst = 0;
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      glm::dvec3 o, d;
      camera.Ray(x, y, o, d);
      // not within a pixel of the core's silhouette, where its chord is
      // shorter than its facets' sag and rasterizer and ray caster may see a
      // pixel's centre on either side of a grazing facet
      const double along = glm::dot(-o, d);
      if (std::abs(std::sqrt(glm::dot(o, o) - along * along) - 0.45) < 0.01)
      {
        continue;
      }
      const double optical = 0.8 * MeshPath(shell, o, d) + 3.0 * MeshPath(core, o, d);
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      // VTK's translucent blending is in the order drawn: the product of the
      // two transmittances whatever the order
      worst = std::max(worst, std::abs(rgba[0] - std::exp(-optical)));
      EXPECT_NEAR(rgba[0], std::exp(-optical), 2e-5) << "pixel " << x << "," << y;
    }
  }
  std::cout << "worst transmittance difference, nested " << worst << "\n";
}

namespace
{
// A scene whose body is cut by `cutaway` (added before the body) and its CPU
// model: the picture against the kept part's path at every pixel.
struct CutScene : Scene
{
  vtkNew<vtkFXCutawayEffect> Cutaway;
  CutModel Model;

  explicit CutScene(vtkPolyData* mesh, int width = 64, int height = 64)
    : Scene(mesh, width, height)
  {
    vtkFXEffectStack* stack = vtkFXEffectStack::For(this->Actor);
    stack->RemoveAllEffects();
    stack->AddEffect(this->Cutaway);
    stack->AddEffect(this->Body);
  }
  void Plane(const glm::dvec3& n, double w)
  {
    this->Cutaway->AddPlane(n.x, n.y, n.z, w, vtkFXCutawayEffect::WorldSpace);
    this->Model.Plane(n, w);
  }
  void Sphere(const glm::dvec3& c, double r)
  {
    this->Cutaway->AddSphere(c.x, c.y, c.z, r, vtkFXCutawayEffect::WorldSpace);
    this->Model.Sphere(c, r);
  }
  void Box(const glm::dvec3& lo, const glm::dvec3& hi)
  {
    this->Cutaway->AddBox(lo.x, hi.x, lo.y, hi.y, lo.z, hi.z, vtkFXCutawayEffect::WorldSpace);
    this->Model.Box(lo, hi);
  }
  // Compare against the kept path; also counts the pixels where the cut
  // changes the path by more than 0.05 (so that ignoring it would fail).
  std::pair<double, int> CompareKept(double tolerance, int& changed, double end = 1e300)
  {
    changed = 0;
    return this->Compare(
      [&](const glm::dvec3& o, const glm::dvec3& d) {
        const KeptAndWhole path = KeptPath(this->Mesh, this->Model, o, d, end);
        changed += path.Kept >= 0 && path.Whole - path.Kept > 0.05 ? 1 : 0;
        return path.Kept;
      },
      tolerance);
  }
};
}

TEST(TranslucentBodyEffect, ACutBodysThicknessIsTheKeptPartsAtEveryPixel)
{
  // the sphere cut in the ways a cutaway cuts: the near side, the far side
  // (rays enter, or leave, through the cut), a union of a sphere and a box
  // that overlap, and an inverted intersection of two spheres (a lens kept);
  // the two-depth mode too, where the kept part is convex. 1e-4: the GPU's
  // share of each ray in the cut is a float ratio of distances of about 4
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 64);
  struct Case
  {
    const char* Name;
    int Mode;
    std::function<void(CutScene&)> Cut;
  };
  auto nearSide = [](CutScene& s) { s.Plane({ 0.5, 0.3, 0.8 }, 0.2); };
  auto farSide = [](CutScene& s) { s.Plane({ 0.5, 0.3, -0.8 }, 0.1); };
  auto lens = [](CutScene& s) {
    s.Sphere({ 0.5, 0.0, 0.0 }, 1.2);
    s.Sphere({ -0.5, 0.1, 0.0 }, 1.2);
    s.Cutaway->SetCombination(vtkFXCutawayEffect::Intersection);
    s.Cutaway->InvertOn();
    s.Model.Intersection = s.Model.Invert = true;
  };
  const Case cases[] = {
    { "the near side", vtkFXTranslucentBodyEffect::Exact, nearSide },
    { "the far side", vtkFXTranslucentBodyEffect::Exact, farSide },
    { "a sphere and a box", vtkFXTranslucentBodyEffect::Exact,
      [](CutScene& s) {
        s.Sphere({ 0.5, 0.3, 0.6 }, 0.6);
        s.Box({ -0.2, -1.5, -0.2 }, { 0.6, -0.3, 1.5 });
        s.Box({ -1.5, 0.0, -1.5 }, { -0.4, 0.5, 1.5 });
      } },
    { "a lens kept", vtkFXTranslucentBodyEffect::Exact, lens },
    { "the near side, two depths", vtkFXTranslucentBodyEffect::Depth, nearSide },
    { "a lens kept, two depths", vtkFXTranslucentBodyEffect::Depth, lens },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    CutScene scene(mesh);
    scene.Body->SetMode(c.Mode);
    scene.Body->SetSigma(0.7);
    c.Cut(scene);
    scene.Render();
    EXPECT_EQ(scene.Thickness->GetNumberOfMeasuredBodies(), 1);
    int changed = 0;
    const auto result = scene.CompareKept(1e-4, changed);
    EXPECT_GT(result.second, 3000) << "pixels compared";
    EXPECT_GT(changed, 300) << "pixels whose path the cut shortens";
    std::cout << c.Name << ": worst " << result.first << " over " << result.second << " pixels, "
              << changed << " of them cut\n";
  }
}

TEST(TranslucentBodyEffect, ACutPathOpenAtTheOpaqueSceneOrTheNearPlane)
{
  // the ends the resolve adds count what the cutaway keeps too: the path
  // behind an opaque wall through the centre ends at the wall, the path of
  // a camera inside the sphere starts at the near plane
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 96);
    CutScene scene(mesh);
    scene.Plane({ 0.6, 0.0, -0.8 }, 0.1); // the far side, reaching in front of the wall
    scene.Renderer->AddActor(Wall());
    scene.Render();
    int changed = 0, open = 0;
    const auto result = scene.Compare(
      [&](const glm::dvec3& o, const glm::dvec3& d) {
        const double end = WallEnd(o, d);
        if (end < 0)
        {
          return -1.0;
        }
        const KeptAndWhole path = KeptPath(mesh, scene.Model, o, d, end);
        changed += path.Kept >= 0 && path.Whole - path.Kept > 0.05 ? 1 : 0;
        // kept paths whose end at the wall lies in the cut: the resolve's end counts the cut too
        open += path.Kept > 0.05 && end < 1e300 && scene.Model.Removes(o, d, end) ? 1 : 0;
        return path.Kept;
      },
      1e-4);
    EXPECT_GT(result.second, 3500);
    EXPECT_GT(changed, 300);
    EXPECT_GT(open, 150) << "kept paths that end at the wall";
  }
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere(2.0, 96);
    CutScene scene(mesh);
    scene.Sphere({ 0.6, 0.2, -0.6 }, 0.5); // a cavity in front of the eye
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0.3, 0.2, 0.5);
    camera->SetFocalPoint(0.3, 0.2, -1);
    camera->SetClippingRange(0.05, 10);
    scene.Window->Render();
    int changed = 0;
    const auto result = scene.CompareKept(1e-4, changed);
    EXPECT_EQ(result.second, 64 * 64);
    EXPECT_GT(changed, 300) << "rays through the cavity";
  }
}

TEST(TranslucentBodyEffect, TheTorusCutAcrossItsHole)
{
  // non-convex and cut: the torus from the side (parallel projection), a
  // plane through the hole removing the near half of the tube on one side.
  // 2e-4: near the tube's outline the rays graze facets (5e-5 uncut, above),
  // and the cut's share adds the 1e-4 of the sphere's cases
  vtkSmartPointer<vtkPolyData> mesh = Torus(1.0, 0.35, 160);
  CutScene scene(mesh, 96, 48);
  scene.Plane({ 1.0, -0.6, 0.0 }, 0.1);
  scene.ViewTheTorusFromTheSide();
  scene.Body->SetSigma(0.5);
  scene.Render();
  int changed = 0;
  const auto result = scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3& d) {
      // away from where a ray grazes the tube's walls (the facets differ most there)
      const double z = o.z, c = 0.35;
      if (std::abs(std::abs(z) - c) < 0.05)
      {
        return -1.0;
      }
      const KeptAndWhole path = KeptPath(mesh, scene.Model, o, d);
      changed += path.Kept >= 0 && path.Whole - path.Kept > 0.05 ? 1 : 0;
      return path.Kept;
    },
    2e-4);
  EXPECT_GT(result.second, 2500);
  EXPECT_GT(changed, 300);
}

TEST(TranslucentBodyEffect, OnlyABodyWithACutawayCarriesTheCutsShare)
{
  // the cut's share of the ray is in the shader where a cutaway and a body
  // share an actor, and in neither effect's shader alone
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 32);
  CutScene scene(mesh);
  scene.Plane({ 0.5, 0.3, 0.8 }, 0.2);
  ShaderRecorder both(scene.Actor->GetMapper());
  scene.Render();
  bool measured = false;
  for (const std::string& fs : both.Fragments)
  {
    measured = measured ||
      (fs.find("cutFraction(") != std::string::npos &&
        fs.find("vtkfxPathCut") != std::string::npos);
  }
  EXPECT_TRUE(measured);
  vtkFXEffectStack::For(scene.Actor)->RemoveEffect(scene.Body);
  scene.Actor->ForceTranslucentOff();
  ShaderRecorder cutOnly(scene.Actor->GetMapper());
  scene.Render();
  ASSERT_FALSE(cutOnly.Fragments.empty());
  EXPECT_EQ(cutOnly.CountInFS("cutFraction"), 0);
  EXPECT_EQ(cutOnly.CountInFS("vtkfxPath"), 0);
  EXPECT_EQ(cutOnly.CountInFS("vtkfxMeasuring"), 0);
}

TEST(TranslucentBodyEffect, Extremes)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 48);
  {
    // sigma 0: a clear medium, the background everywhere
    Scene scene(mesh);
    scene.Body->SetSigma(0);
    scene.Render();
    for (size_t i = 0; i < scene.Capture->GetRGBA().size(); ++i)
    {
      if (i % 4 != 3) // RGB; the background's alpha is 0
      {
        ASSERT_EQ(scene.Capture->GetRGBA()[i], 1.0f) << "value " << i;
      }
    }
  }
  {
    // a huge sigma: opaque black where the body is, no NaN or Inf
    Scene scene(mesh);
    scene.Body->SetSigma(1e30);
    scene.Render();
    float centre[4], corner[4];
    scene.Capture->GetPixel(32, 32, centre);
    scene.Capture->GetPixel(0, 0, corner);
    EXPECT_EQ(centre[0], 0.0f);
    EXPECT_EQ(corner[0], 1.0f);
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    EXPECT_EQ(scene.Body->GetSigma(), 1e30);
    scene.Body->SetSigma(-1);
    EXPECT_EQ(scene.Body->GetSigma(), 0.0) << "clamped";
  }
  {
    // 1 x 1: the centre ray's chord
    Scene scene(mesh, 1, 1);
    scene.Render();
    const CameraModel camera(scene.Renderer->GetActiveCamera(), 1, 1);
    glm::dvec3 o, d;
    camera.Ray(0, 0, o, d);
    EXPECT_NEAR(scene.ThicknessAt(0, 0), MeshPath(mesh, o, d), 2e-5);
  }
  for (double scale : { 1e-4, 1e4 })
  {
    // tiny and huge bodies: the same picture, t scaled
    vtkSmartPointer<vtkPolyData> scaled = Sphere(scale, 48);
    Scene scene(scaled);
    scene.Body->SetSigma(0.7 / scale);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 4 * scale);
    scene.Render();
    scene.Compare([&](const glm::dvec3& o, const glm::dvec3& d) { return MeshPath(scaled, o, d); },
      2e-5 * scale);
  }
}

TEST(TranslucentBodyEffect, WithoutThePassOneErrorAndTheActorsOwnOpacity)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 32);
  Scene scene(mesh);
  scene.Steps->SetTranslucentPass(scene.Thickness->GetTranslucentPass());
  scene.Actor->GetProperty()->SetOpacity(0.5);
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("translucent-body on vtkOpenGLActor"), std::string::npos)
    << messages.Text();
  EXPECT_NE(messages.Text().find("no vtkFXBodyThicknessPass measured the body"), std::string::npos);
  float centre[4];
  scene.Capture->GetPixel(32, 32, centre);
  // VTK's translucent pass blends each of the two faces at 0.5: 0.25 left
  EXPECT_NEAR(centre[0], 0.25, 1e-3);
}

TEST(TranslucentBodyEffect, AnOpaqueBodyIsNotMeasuredAndSaysSo)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 32);
  Scene scene(mesh);
  scene.Actor->ForceTranslucentOff(); // opacity 1: drawn in VTK's opaque step
  CapturedMessages messages;
  scene.Render();
  EXPECT_EQ(scene.Thickness->GetNumberOfMeasuredBodies(), 0);
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("make the actor translucent"), std::string::npos);
  float centre[4];
  scene.Capture->GetPixel(32, 32, centre);
  EXPECT_EQ(centre[0], 0.0f) << "black and opaque, as VTK draws it";
}

TEST(TranslucentBodyEffect, WaxinessSoftensTheDiffuseTerm)
{
  // a lit sphere, one directional light: the diffuse factor becomes
  // w + (1 - w) max(0, N.L) (the picture minus the waxless one: the added
  // w (1 - max(0, N.L)) kd C); w = 1 lights the dark side as the bright
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 64);
  const double Kd = 0.8;
  const glm::dvec3 Colour(0.9, 0.6, 0.3);
  std::vector<float> plain;
  for (double w : { 0.0, 0.6 })
  {
    Scene scene(mesh);
    scene.Body->SetModeToBook();
    scene.Body->SetWaxiness(w);
    scene.Body->SetTranslucentColor(0, 0, 0); // no backlight: the waxiness alone
    vtkProperty* p = scene.Actor->GetProperty();
    p->LightingOn();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(0);
    p->SetDiffuse(Kd);
    p->SetSpecular(0);
    p->SetOpacity(1);
    scene.Renderer->SetBackground(0, 0, 0);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(1, 1, 1);
    light->SetFocalPoint(0, 0, 0);
    scene.Renderer->AddLight(light);
    scene.Render();
    if (w == 0)
    {
      plain = scene.Capture->GetRGBA();
      continue;
    }
    const CameraModel camera(scene.Renderer->GetActiveCamera(), 64, 64);
    const std::vector<LightModel> lights = ViewLights(scene.Renderer, camera.View);
    int covered = 0;
    ForEachPixel(camera, mesh, glm::dmat4(1.0), 64, 64, scene.Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          return;
        }
        ++covered;
        const glm::dvec3 N = ViewNormal(*hit, glm::dmat4(1.0), camera.View);
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        glm::dvec3 L;
        const double a = lights[0].Towards(P, L);
        const glm::dvec3 added = w * a * (1 - std::max(0.0, glm::dot(N, L))) * Kd * Colour;
        for (int c = 0; c < 3; ++c)
        {
          const double got = rgba[c] - plain[4 * (static_cast<size_t>(y) * 64 + x) + c];
          EXPECT_NEAR(got, added[c], 2e-4) << "pixel " << x << "," << y << " channel " << c;
        }
      });
    EXPECT_GT(covered, 1200);
  }
}

TEST(TranslucentBodyEffect, TheBooksBacklightShinesThroughAtTheSilhouette)
{
  // a light straight behind the sphere: the front is dark but for the book's
  // backlight, translucent colour x max(0, N_back.L) x (1 - |N_back.V|) x
  // (1 - |N_front.V|): zero at the centre, growing towards the rim
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 96);
  Scene scene(mesh);
  const glm::dvec3 Translucent(1.0, 0.5, 0.25);
  scene.Body->SetModeToBook();
  scene.Body->SetTranslucentColor(Translucent.x, Translucent.y, Translucent.z);
  vtkProperty* p = scene.Actor->GetProperty();
  p->LightingOn();
  p->SetAmbient(0);
  p->SetDiffuse(1);
  p->SetSpecular(0);
  p->SetOpacity(1);
  scene.Renderer->SetBackground(0, 0, 0);
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(0, 0, -10); // behind the sphere, towards the camera
  light->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(light);
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), 64, 64);
  const std::vector<LightModel> lights = ViewLights(scene.Renderer, camera.View);
  double brightest = 0, worst = 0;
  int compared = 0;
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      glm::dvec3 o, d;
      camera.Ray(x, y, o, d);
      const std::optional<Hit> front = Intersect(mesh, o, d);
      if (!front)
      {
        continue;
      }
      // the exit point: the farthest crossing (a convex body: the one back face)
      const auto hits = Crossings(mesh, o, d);
      const std::optional<Hit> back = Intersect(mesh, o + (hits.back().first + 1e-9) * d, -d);
      if (!back || hits.size() != 2)
      {
        continue;
      }
      const glm::dvec3 Nf = ViewNormal(*front, glm::dmat4(1.0), camera.View);
      const glm::dvec3 Nb = ViewNormal(*back, glm::dmat4(1.0), camera.View); // outward
      const glm::dvec3 Vf = camera.ToViewer(front->Position), Vb = camera.ToViewer(back->Position);
      const glm::dvec3 Pb(camera.View * glm::dvec4(back->Position, 1.0));
      glm::dvec3 L;
      const double a = lights[0].Towards(Pb, L);
      const glm::dvec3 want = Translucent * a * std::max(0.0, glm::dot(Nb, L)) *
        (1 - std::abs(glm::dot(Nb, Vb))) * (1 - std::abs(glm::dot(Nf, Vf)));
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(rgba[c] - want[c]));
        EXPECT_NEAR(rgba[c], want[c], 3e-3) << "pixel " << x << "," << y << " channel " << c;
      }
      brightest = std::max(brightest, want.x);
      ++compared;
    }
  }
  EXPECT_GT(compared, 1500);
  // at most ~0.075: near the rim the back's N.L falls as its silhouetteness grows
  EXPECT_GT(brightest, 0.05) << "light comes through towards the rim";
  std::cout << "book backlight: worst " << worst << ", brightest " << brightest << "\n";
}

TEST(TranslucentBodyEffect, ParametersAndNames)
{
  vtkNew<vtkFXTranslucentBodyEffect> body;
  EXPECT_STREQ(body->GetEffectName(), "translucent-body");
  EXPECT_EQ(body->GetMode(), vtkFXTranslucentBodyEffect::Exact);
  EXPECT_STREQ(vtkFXTranslucentBodyEffect::GetModeAsString(0), "book");
  EXPECT_STREQ(vtkFXTranslucentBodyEffect::GetModeAsString(1), "depth");
  EXPECT_STREQ(vtkFXTranslucentBodyEffect::GetModeAsString(2), "exact");
  body->SetWaxiness(2);
  EXPECT_EQ(body->GetWaxiness(), 1.0);
  CapturedMessages messages;
  body->SetTranslucentColor(1, -1, 0);
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_NE(messages.Text().find("TranslucentColor"), std::string::npos) << messages.Text();
  std::ostringstream printed;
  body->Print(printed);
  for (const char* name : { "Mode: exact", "Sigma: 1", "Waxiness: 1", "TranslucentColor: 1, 0.8" })
  {
    EXPECT_NE(printed.str().find(name), std::string::npos) << name;
  }
}
