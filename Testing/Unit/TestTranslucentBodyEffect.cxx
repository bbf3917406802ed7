// vtkFXTranslucentBodyEffect and vtkFXBodyThicknessPass: the thickness read
// back from the picture (a black unlit body over a white background shows
// exp(-sigma t)) against the analytic chord of a sphere (2 sqrt(R^2 - r^2))
// and of a torus along every pixel's ray, and against every crossing of the
// mesh itself (a CPU ray caster in double precision); the two-depth method
// wrong where a ray leaves and re-enters the torus; opaque geometry inside,
// the camera inside, nested bodies; the book's waxiness and backlight; the
// extremes and the errors.
#include "vtkFXBodyThicknessPass.h"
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

// The path length inside the mesh along the ray from o up to distance `end`:
// every entry/exit pair, a path open at o (o inside) starting there.
double MeshPath(vtkPolyData* mesh, const glm::dvec3& o, const glm::dvec3& d, double end = 1e300)
{
  const auto hits = Crossings(mesh, o, d);
  int inside = !hits.empty() && !hits[0].second ? 1 : 0; // the first crossing leaves: o is in
  double t = 0, entered = 0;
  for (const auto& h : hits)
  {
    if (h.first > end)
    {
      break;
    }
    if (h.second)
    {
      if (inside++ == 0)
      {
        entered = h.first;
      }
    }
    else if (inside > 0 && --inside == 0)
    {
      t += h.first - entered;
    }
  }
  if (inside > 0 && end < 1e300)
  {
    t += end - entered; // open at the end: behind opaque geometry
  }
  return t;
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
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0, -5, 0);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.75);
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

TEST(TranslucentBodyEffect, OpaqueGeometryInsideEndsThePath)
{
  // an opaque square through the sphere's centre, facing the camera: what is
  // seen of the body is its front half, up to the square (perspective)
  vtkSmartPointer<vtkPolyData> mesh = Sphere(1.0, 96);
  Scene scene(mesh);
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.6, -0.6, 0);
  plane->SetPoint1(0.6, -0.6, 0);
  plane->SetPoint2(-0.6, 0.6, 0);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> wall;
  wall->SetMapper(planeMapper);
  wall->GetProperty()->LightingOff();
  wall->GetProperty()->SetColor(1, 1, 1); // white: the picture is exp(-sigma t) there too
  scene.Renderer->AddActor(wall);
  scene.Render();
  const auto result = scene.Compare(
    [&](const glm::dvec3& o, const glm::dvec3& d) {
      // the wall at z = 0 where |x|, |y| < 0.6 (away from its edges)
      const double along = (0.0 - o.z) / d.z;
      const glm::dvec3 p = o + along * d;
      const double edge = std::max(std::abs(p.x), std::abs(p.y));
      if (std::abs(edge - 0.6) < 0.03)
      {
        return -1.0;
      }
      return MeshPath(mesh, o, d, edge < 0.6 ? along : 1e300);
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
