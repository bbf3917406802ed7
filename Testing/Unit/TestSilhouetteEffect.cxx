// vtkFXSilhouetteEffect against its CPU model (GLM, double precision):
// alpha' = min(1, alpha / |V.N|^p) at every covered pixel, in both modes,
// under perspective and parallel projection, with non-uniform scaling, and at
// the extremes. The actor is unlit white over black with back faces culled,
// so a pixel's red channel is alpha' itself (one layer, alpha blending into a
// float framebuffer).
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFrameReport.h"
#include "vtkFXSilhouetteEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDepthPeelingPass.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>
#include <vtkTransform.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>

using namespace vtkfx::test;

namespace
{
// The book's formula, with the extremes resolved as the effect documents.
double ModelAlpha(double alpha, double vDotN, double p, bool normalValid = true)
{
  if (!(alpha > 0))
  {
    return 0;
  }
  alpha = std::min(alpha, 1.0);
  if (!normalValid || p == 0)
  {
    return alpha;
  }
  const double dp = std::pow(std::min(std::abs(vDotN), 1.0), p);
  return dp <= alpha ? 1.0 : alpha / dp;
}

struct Scene : MeshScene
{
  vtkNew<vtkFXSilhouetteEffect> Silhouette;

  Scene(vtkPolyData* mesh, double opacity, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    vtkProperty* property = this->Actor->GetProperty();
    property->SetColor(1, 1, 1);
    property->LightingOff();
    property->SetOpacity(opacity);
    property->BackfaceCullingOn(); // one layer: red = alpha'
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Silhouette);
  }

  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }

  glm::dmat4 Model() { return ToGLM(this->Actor->GetMatrix()); }

  struct Stats
  {
    int Covered = 0, Mismatches = 0;
    double Worst = 0, SumSquares = 0;
    double Rms() const { return Covered ? std::sqrt(SumSquares / Covered) : 0; }
  };

  // Compares every pixel with `expected(hit, view-space normal, V)`.
  Stats Compare(
    const std::function<double(const Hit&, const glm::dvec3&, const glm::dvec3&)>& expected,
    double tolerance, bool expectAll = true, int channel = 0)
  {
    const CameraModel camera(this->Camera(), this->Width, this->Height);
    const glm::dmat4 model = this->Model();
    Stats stats;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          // silhouette-edge pixel centres may be decided differently
          stats.Mismatches += rgba[channel] > 1e-7f ? 1 : 0;
          return;
        }
        const glm::dvec3 n = ViewNormal(*hit, model, camera.View);
        const double want = expected(*hit, n, camera.ToViewer(hit->Position));
        const double error = std::abs(rgba[channel] - want);
        if (expectAll)
        {
          EXPECT_NEAR(rgba[channel], want, tolerance) << "pixel " << x << "," << y;
        }
        stats.Worst = std::max(stats.Worst, error);
        stats.SumSquares += error * error;
        ++stats.Covered;
      });
    EXPECT_LE(stats.Mismatches, 4) << "pixel centres on a silhouette edge";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return stats;
  }
};

vtkSmartPointer<vtkPolyData> Sphere(int resolution, double radius = 0.5)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(radius);
  sphere->Update();
  return sphere->GetOutput();
}

// A unit square at z = 0 facing +z, with every point normal set to `n`.
vtkSmartPointer<vtkPolyData> QuadWithNormals(double nx, double ny, double nz)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  plane->Update();
  auto quad = vtkSmartPointer<vtkPolyData>::New();
  quad->DeepCopy(plane->GetOutput());
  vtkNew<vtkFloatArray> normals;
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
  {
    normals->InsertNextTuple3(nx, ny, nz);
  }
  quad->GetPointData()->SetNormals(normals);
  return quad;
}

const double Tolerance = 1e-4; // float32 interpolation; the target is 1e-3

// The model's nearest hit on a fine tessellated sphere of radius r at the
// origin, untransformed, from the triangles near the ray's hit on the true
// sphere (the mesh lies inside it, within 1e-4 for 300 x 300): every triangle
// of a 179k mesh for every ray is too slow under the sanitizers.
class NearSphereHits
{
public:
  NearSphereHits(vtkPolyData* mesh, double r)
    : Mesh(mesh)
    , Radius(r)
    , Cells(Cell(r) + 1)
  {
    this->Buckets.resize(static_cast<size_t>(this->Cells) * this->Cells * this->Cells);
    vtkIdType npts;
    const vtkIdType* ids;
    for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
    {
      mesh->GetCellPoints(cell, npts, ids);
      double x[3];
      mesh->GetPoint(ids[0], x);
      this->Buckets[this->Bucket(Cell(x[0]), Cell(x[1]), Cell(x[2]))].push_back(cell);
    }
  }

  std::optional<Hit> Intersect(const glm::dvec3& o, const glm::dvec3& d) const
  {
    // |o + t d| = r, the nearest t > 0
    const double a = glm::dot(d, d), b = glm::dot(o, d),
                 c = glm::dot(o, o) - this->Radius * this->Radius;
    const double disc = b * b - a * c;
    if (disc < 0)
    {
      return std::nullopt; // the mesh is inside the sphere: missed too
    }
    const glm::dvec3 p = o + ((-b - std::sqrt(disc)) / a) * d;
    vtkNew<vtkCellArray> near;
    for (int i = -2; i <= 2; ++i)
    {
      for (int j = -2; j <= 2; ++j)
      {
        for (int k = -2; k <= 2; ++k)
        {
          const int x = Cell(p.x) + i, y = Cell(p.y) + j, z = Cell(p.z) + k;
          if (x < 0 || y < 0 || z < 0 || x >= this->Cells || y >= this->Cells || z >= this->Cells)
          {
            continue;
          }
          for (vtkIdType cell : this->Buckets[this->Bucket(x, y, z)])
          {
            vtkIdType npts;
            const vtkIdType* ids;
            this->Mesh->GetCellPoints(cell, npts, ids);
            near->InsertNextCell(npts, ids);
          }
        }
      }
    }
    vtkNew<vtkPolyData> part; // the same points and normals, the triangles near p
    part->SetPoints(this->Mesh->GetPoints());
    part->GetPointData()->ShallowCopy(this->Mesh->GetPointData());
    part->SetPolys(near);
    return vtkfx::test::Intersect(part, o, d);
  }

private:
  // cells of 0.01 (edges of the 300 x 300 sphere are up to 0.012; +-2 cells
  // cover every triangle within 0.02 of p, a ray's hit on the mesh near the
  // rim included)
  static int Cell(double x) { return static_cast<int>(std::floor((x + 0.6) / 0.01)); }
  size_t Bucket(int x, int y, int z) const
  {
    return (static_cast<size_t>(x) * this->Cells + y) * this->Cells + z;
  }
  vtkPolyData* Mesh;
  double Radius;
  int Cells;
  std::vector<std::vector<vtkIdType>> Buckets;
};

// The sampled pixels (every `step` px) of a 0.3-opacity sphere drawn with p = 1, against the
// book's alpha' at the nearest hit on the mesh (`sphere`): each within `tolerance`; `also`
// sees each pixel's ray and hit. Returns the worst difference and, in `checked`, the pixels.
double CompareSampled(Scene& scene, const NearSphereHits& sphere, int step, double tolerance,
  int& checked,
  const std::function<void(int, int, const glm::dvec3&, const glm::dvec3&, const Hit&)>& also =
    nullptr)
{
  const CameraModel camera(scene.Camera(), scene.Width, scene.Height);
  const glm::dmat4 model = scene.Model();
  double worst = 0.0;
  checked = 0;
  for (int y = 3; y < scene.Height; y += step)
  {
    for (int x = 4; x < scene.Width; x += step)
    {
      glm::dvec3 o, d;
      camera.Ray(x, y, o, d);
      const std::optional<Hit> hit = sphere.Intersect(o, d);
      if (hit)
      {
        float rgba[4];
        scene.Capture->GetPixel(x, y, rgba);
        const glm::dvec3 n = ViewNormal(*hit, model, camera.View);
        const double want = ModelAlpha(0.3, glm::dot(camera.ToViewer(hit->Position), n), 1.0);
        EXPECT_NEAR(rgba[0], want, tolerance) << "pixel " << x << "," << y;
        if (also)
        {
          also(x, y, o, d, *hit);
        }
        worst = std::max(worst, std::abs(rgba[0] - want));
        ++checked;
      }
    }
  }
  EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  return worst;
}
}

// Perspective from off the axis, then off-axis projection too (VTK's window centre shears the
// frustum): V from the interpolated view-space position matches the model.
TEST(SilhouetteEffect, FragmentModeMatchesTheModelUnderPerspective)
{
  for (double shear : { 0.0, 1.0 })
  {
    Scene scene(Sphere(48), 0.3);
    scene.Camera()->SetPosition(0.3, 0.4, 2.2); // off the axis: V varies across the sphere
    scene.Camera()->SetWindowCenter(0.3 * shear, -0.2 * shear);
    scene.Render();
    const auto stats =
      scene.Compare([](const Hit&, const glm::dvec3& n,
                      const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), 1.0); },
        Tolerance);
    EXPECT_GT(stats.Covered, shear > 0 ? 1000 : 1500);
    std::cout << "fragment mode, perspective" << (shear > 0 ? ", off-axis" : "") << ": "
              << stats.Covered << " pixels, worst " << stats.Worst << "\n";
  }
}

TEST(SilhouetteEffect, LitShadersReuseVTKsNormalAndPosition)
{
  // Lit, the framebuffer's alpha is alpha' (background alpha 0; blending
  // keeps src alpha + dst alpha (1 - src alpha)), whatever the lit colour.
  for (int mode : { vtkFXSilhouetteEffect::Fragment, vtkFXSilhouetteEffect::Vertex })
  {
    Scene scene(Sphere(mode == vtkFXSilhouetteEffect::Vertex ? 96 : 48), 0.3);
    scene.Actor->GetProperty()->LightingOn();
    scene.Actor->GetProperty()->SetSpecular(0.5);
    scene.Silhouette->SetMode(mode);
    scene.Camera()->SetPosition(0.3, 0.4, 2.2);
    scene.Render();
    scene.Compare([](const Hit&, const glm::dvec3& n,
                    const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), 1.0); },
      mode == vtkFXSilhouetteEffect::Vertex ? 0.05 : Tolerance, // vertex: interpolated at the rim
      true, 3);
  }
}

TEST(SilhouetteEffect, RealLookingMeshAtSampledPixels)
{
  // Data/jellyfish.vtp: a decimated isosurface with tentacles, not closed-form.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(VTKFX_DATA_DIR "/jellyfish.vtp");
  reader->Update();
  Scene scene(reader->GetOutput(), 0.2, 120, 120);
  scene.Camera()->SetPosition(0, -4, 1.2);
  scene.Camera()->SetFocalPoint(0, 0, -0.5);
  scene.Camera()->SetViewUp(0, 0, 1);
  scene.Renderer->ResetCamera();
  scene.Render();
  const CameraModel camera(scene.Camera(), scene.Width, scene.Height);
  const glm::dmat4 model = scene.Model();
  int checked = 0;
  for (int y = 1; y < scene.Height; y += 3)
  {
    for (int x = 1; x < scene.Width; x += 3)
    {
      glm::dvec3 o, d;
      camera.Ray(x, y, o, d);
      const std::optional<Hit> hit = Intersect(scene.Mesh, o, d, model);
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      if (!hit)
      {
        continue;
      }
      // Behind the nearest front face other front faces may blend in (the
      // tentacles cross the bell): only pixels with a single front layer
      // compare exactly, so count layers along the ray.
      int frontLayers = 0;
      glm::dvec3 from = o;
      for (std::optional<Hit> h = hit; h; h = Intersect(scene.Mesh, from, d, model))
      {
        frontLayers +=
          glm::dot(glm::dmat3(camera.View * model) * h->Normal, glm::dmat3(camera.View) * d) < 0
          ? 1
          : 0;
        from = h->Position + 1e-9 * d;
        if (frontLayers > 1)
        {
          break;
        }
      }
      if (frontLayers != 1)
      {
        continue;
      }
      const glm::dvec3 n = ViewNormal(*hit, model, camera.View);
      EXPECT_NEAR(
        rgba[0], ModelAlpha(0.2, glm::dot(camera.ToViewer(hit->Position), n), 1.0), Tolerance)
        << "pixel " << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 150);
  EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
}

TEST(SilhouetteEffect, ParallelProjectionUsesTheViewDirection)
{
  Scene scene(Sphere(48), 0.25);
  scene.Silhouette->SetExponent(1.5);
  scene.Camera()->ParallelProjectionOn();
  scene.Camera()->SetParallelScale(0.6);
  scene.Camera()->SetPosition(0.0, 0.0, 3.0);
  scene.Render();
  const auto stats = scene.Compare(
    [](const Hit&, const glm::dvec3& n, const glm::dvec3& v) {
      EXPECT_EQ(v, glm::dvec3(0, 0, 1));
      return ModelAlpha(0.25, glm::dot(v, n), 1.5);
    },
    Tolerance);
  EXPECT_GT(stats.Covered, 2000);

  // The direction to the camera position would be a different, wrong model.
  const CameraModel camera(scene.Camera(), scene.Width, scene.Height);
  const glm::dvec3 eye(0.0, 0.0, 3.0);
  auto wrong = [&](const Hit& hit, const glm::dvec3& n, const glm::dvec3&) {
    const glm::dvec3 toEye = glm::normalize(glm::dmat3(camera.View) * (eye - hit.Position));
    return ModelAlpha(0.25, glm::dot(toEye, n), 1.5);
  };
  EXPECT_GT(scene.Compare(wrong, 0, false).Worst, 0.02);
}

TEST(SilhouetteEffect, NormalsUseTheInverseTransposeUnderNonUniformScaling)
{
  Scene scene(Sphere(48), 0.3);
  scene.Actor->SetScale(1.0, 2.2, 0.5); // an ellipsoid
  scene.Actor->RotateZ(30);
  scene.Actor->RotateX(20);
  scene.Renderer->ResetCamera();
  scene.Render();
  const auto stats =
    scene.Compare([](const Hit&, const glm::dvec3& n,
                    const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), 1.0); },
      Tolerance);
  EXPECT_GT(stats.Covered, 600);

  // Transforming normals with the plain model matrix is visibly wrong here.
  const CameraModel camera(scene.Camera(), scene.Width, scene.Height);
  const glm::dmat4 model = scene.Model();
  auto plainModel = [&](const Hit& hit, const glm::dvec3&, const glm::dvec3& v) {
    const glm::dvec3 n = glm::normalize(glm::dmat3(camera.View * model) * hit.Normal);
    return ModelAlpha(0.3, glm::dot(v, n), 1.0);
  };
  EXPECT_GT(scene.Compare(plainModel, 0, false).Worst, 0.05);
}

TEST(SilhouetteEffect, VertexModeInterpolatesPerVertexOpacity)
{
  const auto mesh = Sphere(16);
  Scene scene(mesh, 0.3);
  scene.Silhouette->SetModeToVertex();
  scene.Camera()->SetPosition(0.2, 0.3, 2.0);
  scene.Render();
  const CameraModel camera(scene.Camera(), scene.Width, scene.Height);
  const glm::dmat4 model = scene.Model();
  // alpha' at each vertex from its own normal and view direction, then
  // interpolated with the hit's barycentric weights.
  auto vertexAlpha = [&](vtkIdType id) {
    double p[3], n[3];
    mesh->GetPoint(id, p);
    mesh->GetPointData()->GetNormals()->GetTuple(id, n);
    const glm::dvec3 world(model * glm::dvec4(p[0], p[1], p[2], 1));
    Hit at{ world, glm::dvec3(n[0], n[1], n[2]), glm::dvec3(1, 0, 0) };
    return ModelAlpha(
      0.3, glm::dot(camera.ToViewer(world), ViewNormal(at, model, camera.View)), 1.0);
  };
  double worstAgainstFragment = 0;
  const auto stats = scene.Compare(
    [&](const Hit& hit, const glm::dvec3& n, const glm::dvec3& v) {
      // find the hit's triangle again: the one whose barycentrics reproduce the point
      double closest = 1e300, value = 0;
      for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
      {
        vtkIdType npts;
        const vtkIdType* ids;
        mesh->GetCellPoints(cell, npts, ids);
        glm::dvec3 q(0.0);
        double pts[3][3];
        for (int k = 0; k < 3; ++k)
        {
          mesh->GetPoint(ids[k], pts[k]);
          q +=
            hit.Barycentric[k] * glm::dvec3(model * glm::dvec4(pts[k][0], pts[k][1], pts[k][2], 1));
        }
        const double distance = glm::length(q - hit.Position);
        if (distance < closest)
        {
          closest = distance;
          value = hit.Barycentric[0] * vertexAlpha(ids[0]) +
            hit.Barycentric[1] * vertexAlpha(ids[1]) + hit.Barycentric[2] * vertexAlpha(ids[2]);
        }
      }
      worstAgainstFragment =
        std::max(worstAgainstFragment, std::abs(value - ModelAlpha(0.3, glm::dot(v, n), 1.0)));
      return value;
    },
    Tolerance);
  EXPECT_GT(stats.Covered, 1000);
  // On a 16x16 sphere per-vertex opacity is visibly coarser than per-fragment.
  EXPECT_GT(worstAgainstFragment, 0.05);
  std::cout << "vertex mode on 16x16: worst difference from per-fragment " << worstAgainstFragment
            << "\n";
}

TEST(SilhouetteEffect, ExponentZeroLeavesTheOpacity)
{
  Scene scene(Sphere(32), 0.35);
  scene.Silhouette->SetExponent(0);
  scene.Render();
  scene.Compare([](const Hit&, const glm::dvec3&, const glm::dvec3&) { return 0.35; }, 1e-6);
}

TEST(SilhouetteEffect, LargeExponentsStayFinite)
{
  for (double p : { 64.0, 10000.0 })
  {
    Scene scene(Sphere(48), 0.3);
    scene.Silhouette->SetExponent(p);
    scene.Render();
    scene.Compare([p](const Hit&, const glm::dvec3& n,
                    const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), p); },
      p > 100 ? 2e-3 : Tolerance); // |V.N|^1e4 amplifies float32's 1e-7 in V.N 1e4 times
  }
}

TEST(SilhouetteEffect, GrazingExactlyGivesFullOpacity)
{
  // Normals perpendicular to the view direction: V.N = 0 exactly.
  Scene scene(QuadWithNormals(1, 0, 0), 0.4);
  scene.Actor->GetProperty()->BackfaceCullingOff();
  scene.Camera()->ParallelProjectionOn();
  scene.Renderer->ResetCamera();
  scene.Render();
  scene.Compare([](const Hit&, const glm::dvec3&, const glm::dvec3&) { return 1.0; }, 1e-6);
}

TEST(SilhouetteEffect, ZeroOpacityStaysZeroEvenAtGrazing)
{
  // 0 / 0 must not become NaN: nothing is drawn at all.
  Scene scene(QuadWithNormals(1, 0, 0), 0.0);
  scene.Actor->GetProperty()->BackfaceCullingOff();
  scene.Camera()->ParallelProjectionOn();
  scene.Renderer->ResetCamera();
  scene.Render();
  scene.Compare([](const Hit&, const glm::dvec3&, const glm::dvec3&) { return 0.0; }, 1e-7);
}

TEST(SilhouetteEffect, FullOpacityStaysOne)
{
  Scene scene(Sphere(32), 1.0);
  scene.Render();
  scene.Compare([](const Hit&, const glm::dvec3&, const glm::dvec3&) { return 1.0; }, 1e-6);
}

TEST(SilhouetteEffect, ZeroAndNaNNormalsLeaveTheOpacity)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double n : { 0.0, nan })
  {
    Scene scene(QuadWithNormals(n, n, n), 0.4);
    scene.Actor->GetProperty()->BackfaceCullingOff();
    scene.Render();
    scene.Compare([](const Hit&, const glm::dvec3&, const glm::dvec3&) { return 0.4; }, 1e-6);
  }
}

TEST(SilhouetteEffect, TinyAndHugeCoordinates)
{
  for (double radius : { 1e-6, 1e6 })
  {
    Scene scene(Sphere(48, radius), 0.3);
    scene.Renderer->ResetCamera();
    scene.Render();
    const auto stats =
      scene.Compare([](const Hit&, const glm::dvec3& n,
                      const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), 1.0); },
        Tolerance);
    EXPECT_GT(stats.Covered, 1000) << "radius " << radius;
  }
}

// Where triangles are smaller than pixels (here about 15 a pixel) the stack
// takes V from the pixel (gl_FragCoord and the projection) instead of
// interpolating the view-space position: the same alpha' within the same
// tolerance, off the axis, off-centre and under parallel projection. A mesh
// of large triangles keeps the position varying.
TEST(SilhouetteEffect, DenseMeshesTakeTheViewVectorFromThePixel)
{
  for (int variant = 0; variant < 3; ++variant)
  {
    Scene scene(Sphere(120), 0.3, 48, 40);
    ShaderRecorder shaders(scene.Mapper);
    scene.Camera()->SetPosition(0.3, 0.4, 2.2);
    if (variant == 1)
    {
      scene.Camera()->SetWindowCenter(0.3, -0.2);
    }
    if (variant == 2)
    {
      scene.Camera()->ParallelProjectionOn();
      scene.Renderer->ResetCamera();
    }
    scene.Render();
    EXPECT_NE(shaders.FS.find("vtkfxPixelRay"), std::string::npos) << "variant " << variant;
    EXPECT_EQ(shaders.FS.find("vtkfxPositionVC"), std::string::npos) << "variant " << variant;
    EXPECT_EQ(shaders.VS.find("vtkfxPositionVC"), std::string::npos) << "variant " << variant;
    const auto stats =
      scene.Compare([](const Hit&, const glm::dvec3& n,
                      const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), 1.0); },
        Tolerance);
    EXPECT_GT(stats.Covered, 400) << "variant " << variant;
    std::cout << "V from the pixel, variant " << variant << ": " << stats.Covered
              << " pixels, worst " << stats.Worst << "\n";
  }
  Scene coarse(Sphere(16), 0.3, 48, 40); // about half a triangle a pixel
  ShaderRecorder shaders(coarse.Mapper);
  coarse.Render();
  EXPECT_EQ(shaders.FS.find("vtkfxPixelRay"), std::string::npos);
  EXPECT_NE(shaders.FS.find("vtkfxPositionVCVSOutput"), std::string::npos);
}

// The application may choose: interpolated on a dense mesh, the pixel on a
// coarse one (same alpha'), and back to automatic on the live actor.
TEST(SilhouetteEffect, ViewVectorSourceCanBeChosen)
{
  Scene dense(Sphere(120), 0.3, 48, 40);
  vtkFXEffectStack::For(dense.Actor)->SetViewVectorSourceToInterpolated();
  ShaderRecorder denseShaders(dense.Mapper);
  dense.Render();
  EXPECT_EQ(denseShaders.FS.find("vtkfxPixelRay"), std::string::npos);
  EXPECT_NE(denseShaders.FS.find("vtkfxPositionVCVSOutput"), std::string::npos);

  Scene coarse(Sphere(16), 0.3, 48, 40);
  vtkFXEffectStack* stack = vtkFXEffectStack::For(coarse.Actor);
  stack->SetViewVectorSourceToPixel();
  ShaderRecorder coarseShaders(coarse.Mapper);
  coarse.Camera()->SetPosition(0.3, 0.4, 2.2);
  coarse.Render();
  EXPECT_NE(coarseShaders.FS.find("vtkfxPixelRay"), std::string::npos);
  const auto stats =
    coarse.Compare([](const Hit&, const glm::dvec3& n,
                     const glm::dvec3& v) { return ModelAlpha(0.3, glm::dot(v, n), 1.0); },
      Tolerance);
  EXPECT_GT(stats.Covered, 400);
  std::ostringstream printed;
  stack->Print(printed);
  EXPECT_NE(printed.str().find("ViewVectorSource: pixel (from the pixel now)"), std::string::npos)
    << printed.str();

  stack->SetViewVectorSourceToAutomatic();
  coarse.Render();
  EXPECT_EQ(coarseShaders.FS.find("vtkfxPixelRay"), std::string::npos);
  EXPECT_NE(coarseShaders.FS.find("vtkfxPositionVCVSOutput"), std::string::npos);
  EXPECT_STREQ(
    vtkFXEffectStack::GetViewVectorSourceAsString(stack->GetViewVectorSource()), "automatic");
}

// A projection whose rays do not all meet at the eye (VTK's view shear)
// keeps the position varying, and alpha' stays right.
TEST(SilhouetteEffect, ViewShearKeepsThePositionVarying)
{
  Scene scene(Sphere(120), 0.3, 48, 40);
  ShaderRecorder shaders(scene.Mapper);
  scene.Camera()->SetViewShear(0.2, 0.1, 1.0);
  scene.Render();
  EXPECT_EQ(shaders.FS.find("vtkfxPixelRay"), std::string::npos);
  EXPECT_NE(shaders.FS.find("vtkfxPositionVCVSOutput"), std::string::npos);
}

// The pixel's ray in a renderer that does not start at the window's corner
// (gl_FragCoord counts from the window's): drawn straight into the window
// (the capture pass would draw at its own origin), the same picture as the
// renderer alone in a window of its size, within the 8-bit window's rounding.
TEST(SilhouetteEffect, ViewVectorFromThePixelInAViewport)
{
  auto draw = [](Scene& scene, int x0, int y0) {
    scene.Renderer->SetPass(scene.Steps); // VTK's own translucent step: no framebuffer of its own
    scene.Camera()->SetPosition(0.3, 0.4, 2.2);
    scene.Render();
    vtkNew<vtkFloatArray> rgba;
    scene.Window->GetRGBAPixelData(x0, y0, x0 + 47, y0 + 39, 0, rgba);
    return std::vector<float>(rgba->GetPointer(0), rgba->GetPointer(0) + rgba->GetNumberOfValues());
  };
  Scene alone(Sphere(120), 0.3, 48, 40);
  const std::vector<float> a = draw(alone, 0, 0);
  Scene shifted(Sphere(120), 0.3, 96, 60);
  ShaderRecorder shaders(shifted.Mapper);
  shifted.Renderer->SetViewport(0.5, 1.0 / 3.0, 1.0, 1.0); // 48x40 at (48, 20)
  const std::vector<float> b = draw(shifted, 48, 20);
  EXPECT_NE(shaders.FS.find("vtkfxPixelRay"), std::string::npos);
  ASSERT_EQ(a.size(), b.size());
  int compared = 0;
  double worst = 0;
  for (size_t k = 0; k < a.size(); k += 4)
  {
    if (a[k] > 0.0f || b[k] > 0.0f)
    {
      worst = std::max(worst, static_cast<double>(std::abs(a[k] - b[k])));
      ++compared;
    }
  }
  EXPECT_GT(compared, 400);
  EXPECT_LE(worst, 1.5 / 255.0) << "8-bit window";
}

// The bound CosineInterpolationError gives, against the exact alpha' on the
// CPU: random small triangles near the eye, normals turning up to 0.3 rad,
// opacities and exponents that put V.N near the opaque rim. Interpolating V.N
// never changes alpha' by more than the bound says.
TEST(SilhouetteEffect, CosineInterpolationBoundHolds)
{
  vtkNew<vtkFXSilhouetteEffect> effect;
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Sphere(8));
  actor->SetMapper(mapper);
  std::mt19937 random(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  auto randomUnit = [&]() { return RandomUnit(random); };
  int tight = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const double p = std::vector<double>{ 1.0, 2.0, 10.0 }[trial % 3];
    const double a = std::vector<double>{ 0.05, 0.3, 0.9 }[(trial / 3) % 3];
    effect->SetExponent(p);
    actor->GetProperty()->SetOpacity(a);
    // a triangle of size up to 0.2 at distance 1 to 3 from the eye at the origin
    const glm::dvec3 centre = randomUnit() * (1.0 + 2.0 * fraction(random));
    const double size = 0.2 * fraction(random);
    glm::dvec3 P[3], N[3];
    const glm::dvec3 base = randomUnit();
    const double spread = 0.15 * fraction(random);
    glm::dvec3 w;
    RandomTriangle(random, centre, size, base, spread, P, N, w);
    const vtkFXShaderCode::DrawScale scale = TriangleScale(P, N);
    const double bound = effect->CosineInterpolationError(actor, scale);
    // V.N at the vertices, interpolated; the exact V.N of the renormalised
    // normal and the direction to the eye at the same point
    double interpolated = 0.0;
    glm::dvec3 n(0.0), position(0.0);
    for (int i = 0; i < 3; ++i)
    {
      interpolated += w[i] * glm::dot(N[i], glm::normalize(-P[i]));
      n += w[i] * N[i];
      position += w[i] * P[i];
    }
    const double exact = glm::dot(glm::normalize(n), glm::normalize(-position));
    const double change = std::abs(ModelAlpha(a, interpolated, p) - ModelAlpha(a, exact, p));
    ASSERT_LE(change, bound + 1e-12) << "trial " << trial << ": p " << p << ", a " << a;
    tight += change > 0.1 * bound ? 1 : 0;
  }
  EXPECT_GT(tight, 100) << "the bound is not far above what happens";
  // where nothing is known, or nothing can change
  vtkFXShaderCode::DrawScale unknown;
  EXPECT_EQ(effect->CosineInterpolationError(actor, unknown), HUGE_VAL);
  vtkFXShaderCode::DrawScale fine;
  fine.NormalTurn = fine.ViewTurn = 0.01;
  effect->SetExponent(0.0);
  EXPECT_EQ(effect->CosineInterpolationError(actor, fine), 0.0);
  effect->SetExponent(1.0);
  actor->GetProperty()->SetOpacity(0.0);
  EXPECT_EQ(effect->CosineInterpolationError(actor, fine), 0.0);
}

// The bound VertexInterpolationError gives (Vertex mode, and Auto where it
// takes it), against the exact alpha' on the CPU: random small triangles near
// the eye as above; alpha' at the vertices, interpolated, never differs from
// the exact alpha' at the same point by more than the bound, and the bound is
// not far above what happens.
TEST(SilhouetteEffect, VertexInterpolationBoundHolds)
{
  vtkNew<vtkFXSilhouetteEffect> effect;
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Sphere(8));
  actor->SetMapper(mapper);
  std::mt19937 random(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  auto randomUnit = [&]() { return RandomUnit(random); };
  int tight = 0, changed = 0;
  double closest = 0.0; // the largest change / bound seen
  for (int trial = 0; trial < 20000; ++trial)
  {
    const double p = std::vector<double>{ 1.0, 2.0, 10.0 }[trial % 3];
    const double a = std::vector<double>{ 0.05, 0.3, 0.9 }[(trial / 3) % 3];
    effect->SetExponent(p);
    actor->GetProperty()->SetOpacity(a);
    const glm::dvec3 centre = randomUnit() * (1.0 + 2.0 * fraction(random));
    const double size = 0.2 * fraction(random);
    glm::dvec3 P[3], N[3];
    // normals near the direction where alpha' reaches 1, where it is steepest
    const glm::dvec3 toEye = glm::normalize(-centre);
    const glm::dvec3 across = glm::normalize(glm::cross(toEye, randomUnit()));
    const double rim = std::acos(std::pow(a, 1.0 / p)) + 0.3 * unit(random);
    const glm::dvec3 base = std::cos(rim) * toEye + std::sin(rim) * across;
    const double spread = 0.15 * fraction(random);
    glm::dvec3 w;
    RandomTriangle(random, centre, size, base, spread, P, N, w);
    const vtkFXShaderCode::DrawScale scale = TriangleScale(P, N);
    const double bound = effect->VertexInterpolationError(actor, scale);
    double interpolated = 0.0;
    glm::dvec3 n(0.0), position(0.0);
    for (int i = 0; i < 3; ++i)
    {
      interpolated += w[i] * ModelAlpha(a, glm::dot(N[i], glm::normalize(-P[i])), p);
      n += w[i] * N[i];
      position += w[i] * P[i];
    }
    const double exact = ModelAlpha(a, glm::dot(glm::normalize(n), glm::normalize(-position)), p);
    const double change = std::abs(interpolated - exact);
    ASSERT_LE(change, bound + 1e-12) << "trial " << trial << ": p " << p << ", a " << a;
    if (bound < HUGE_VAL && bound > 0.0)
    {
      closest = std::max(closest, change / bound);
      tight += change > 0.1 * bound ? 1 : 0;
      changed += change > 0.0 ? 1 : 0;
    }
  }
  std::cout << "vertex bound: " << tight << " of " << changed
            << " changes within 10x of it, closest " << closest << " of it\n";
  EXPECT_GT(tight, 100) << "the bound is not far above what happens";
  EXPECT_GT(closest, 0.3);
  vtkFXShaderCode::DrawScale unknown; // nothing known: no bound
  EXPECT_EQ(effect->VertexInterpolationError(actor, unknown), HUGE_VAL);
  vtkFXShaderCode::DrawScale fine;
  fine.NormalTurn = fine.ViewTurn = 0.01;
  actor->GetProperty()->SetOpacity(1.0); // opaque stays opaque
  EXPECT_EQ(effect->VertexInterpolationError(actor, fine), 0.0);
  actor->GetProperty()->SetOpacity(0.0); // and transparent transparent
  EXPECT_EQ(effect->VertexInterpolationError(actor, fine), 0.0);
  actor->GetProperty()->SetOpacity(0.3);
  effect->SetExponent(0.0);
  EXPECT_EQ(effect->VertexInterpolationError(actor, fine), 0.0);
  effect->SetExponent(1e4); // a huge exponent: the bound is 1 - a, finite
  EXPECT_NEAR(effect->VertexInterpolationError(actor, fine), 0.7, 1e-12);
}

// Mode auto on a mesh of about one triangle a pixel (a sphere of 300 x 300 in
// 400 x 400 pixels): alpha' per vertex is taken only where the accuracy budget
// allows its bound (0.067 here), V.N per vertex (bound 1e-4) under the default
// budget, N and V per fragment at tolerance 0; each against the CPU model
// within what the frame report says, and a tolerance changed between frames
// changes the choice at the next frame.
TEST(SilhouetteEffect, AutoTakesTheCheapestMethodWithinTheTolerance)
{
  Scene scene(Sphere(300), 0.3, 400, 400);
  ShaderRecorder shaders(scene.Mapper);
  scene.Silhouette->SetModeToAuto();
  scene.Camera()->SetPosition(0.3, 0.4, 2.2);
  vtkFXFrameReport* report = vtkFXFrameReport::For(scene.Renderer);
  auto chosen = [&]() {
    const int entry = report->FindEntry(scene.Actor, "silhouette");
    EXPECT_GE(entry, 0) << "the frame reports the silhouette's choice";
    return entry < 0 ? std::string() : std::string(report->GetMode(entry));
  };
  auto bound = [&]() {
    return report->GetErrorBound(report->FindEntry(scene.Actor, "silhouette"));
  };
  // sampled pixels against the book's alpha' from the exact N and V (every
  // pixel against 179k triangles is too slow); returns the worst difference
  const NearSphereHits sphere(scene.Mesh, 0.5);
  auto compare = [&](double tolerance) {
    int checked = 0;
    const double worst = CompareSampled(scene, sphere, 5, tolerance, checked);
    EXPECT_GT(checked, 1000);
    return worst;
  };

  scene.Render(); // the default budget, 1/255
  EXPECT_EQ(report->GetTolerance(), 1.0 / 255.0);
  EXPECT_EQ(chosen(), "fragment, V.N per vertex");
  EXPECT_NE(shaders.FS.find("cosineVSOutput"), std::string::npos);
  EXPECT_LE(bound(), 1.0 / 255.0);
  EXPECT_TRUE(report->GetWithinTolerance(report->FindEntry(scene.Actor, "silhouette")));
  compare(1.0 / 255.0);

  report->SetTolerance(0.1); // alpha' per vertex is now within the budget: at the next frame
  scene.Render();
  EXPECT_EQ(chosen(), "vertex");
  EXPECT_NE(shaders.FS.find("alphaVSOutput"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);
  const double vertexBound = bound();
  EXPECT_GT(vertexBound, 1.0 / 255.0);
  EXPECT_LE(vertexBound, 0.1);
  const double perVertex = compare(vertexBound + 1e-4);
  EXPECT_GT(perVertex, 1e-3) << "alpha' per vertex differs: the case is not vacuous";
  std::cout << "auto at tolerance 0.1: vertex, worst " << perVertex << " within the bound "
            << vertexBound << "\n";

  report->SetTolerance(0.0); // every exact method
  scene.Render();
  EXPECT_EQ(chosen(), "fragment");
  EXPECT_NE(shaders.FS.find("vtkfxNormalVC"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("alphaVSOutput"), std::string::npos);
  EXPECT_EQ(bound(), 0.0);
  compare(Tolerance);

  // the stack's own tolerance replaces the renderer's for its actor
  vtkFXEffectStack::For(scene.Actor)->SetTolerance(0.1);
  scene.Render();
  EXPECT_EQ(chosen(), "vertex");
  vtkFXEffectStack::For(scene.Actor)->SetTolerance(-1.0);
  scene.Render();
  EXPECT_EQ(chosen(), "fragment");
  // and the effect's own CosineTolerance replaces both
  scene.Silhouette->SetCosineTolerance(0.1);
  scene.Render();
  EXPECT_EQ(chosen(), "vertex");
  scene.Silhouette->SetModeToFragment(); // fragment never takes alpha' per vertex
  scene.Render();
  EXPECT_EQ(chosen(), "fragment, V.N per vertex");
}

// A mesh of about one triangle a pixel with normals turning little within
// each (a sphere of 300 x 300, 179k triangles, in 400 x 400 pixels): V.N is
// interpolated (one varying, no normal or position per fragment), and alpha'
// stays within the target of the CPU model at sampled pixels. An exponent
// whose bound exceeds the tolerance, a tolerance of 0, a transform that is
// not a similarity, lighting, scalar colours and lines keep N and V per
// fragment.
TEST(SilhouetteEffect, FineMeshesInterpolateTheCosine)
{
  Scene scene(Sphere(300), 0.3, 400, 400);
  ShaderRecorder shaders(scene.Mapper);
  scene.Camera()->SetPosition(0.3, 0.4, 2.2);
  // the budget of 1e-3 of the model at every pixel, less a margin for float rounding
  vtkFXFrameReport::For(scene.Renderer)->SetTolerance(9e-4);
  scene.Render();
  EXPECT_NE(shaders.FS.find("cosineVSOutput"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("vtkfxNormalVC"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("vtkfxPositionVC"), std::string::npos);
  EXPECT_EQ(shaders.FS.find("vtkfxPixelRay"), std::string::npos);
  // sampled pixels, within the target
  const glm::dmat4 model = scene.Model();
  const NearSphereHits sphere(scene.Mesh, 0.5);
  int checked = 0;
  const double worst = CompareSampled(scene, sphere, 7, 1e-3, checked,
    [&](int x, int y, const glm::dvec3& o, const glm::dvec3& d, const Hit& hit) {
      if (x == 200 && y % 4 == 0)
      {
        // the fast search finds what the search of every triangle finds
        const std::optional<Hit> found = Intersect(scene.Mesh, o, d, model);
        EXPECT_TRUE(found.has_value());
        if (found)
        {
          EXPECT_EQ(found->Position, hit.Position);
        }
      }
    });
  EXPECT_GT(checked, 400);
  std::cout << "V.N interpolated: " << checked << " pixels, worst " << worst << "\n";

  scene.Silhouette->SetExponent(4.0); // the bound grows with p: past the tolerance
  scene.Render();
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);
  EXPECT_NE(shaders.FS.find("vtkfxNormalVC"), std::string::npos);

  scene.Silhouette->SetExponent(1.0);
  scene.Render();
  EXPECT_NE(shaders.FS.find("cosineVSOutput"), std::string::npos) << "back once p allows it";
  scene.Silhouette->SetCosineTolerance(0.0);
  scene.Render();
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);

  scene.Silhouette->SetCosineTolerance(1.0);
  scene.Actor->SetScale(1.0, 1.0, 1.5); // angles between normals change: no bound
  scene.Render();
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);
  scene.Actor->SetScale(1.2); // a similarity: the bound holds again
  scene.Render();
  EXPECT_NE(shaders.FS.find("cosineVSOutput"), std::string::npos);
  scene.Actor->GetProperty()->LightingOn(); // VTK interpolates N and the position anyway
  scene.Render();
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);
  scene.Actor->GetProperty()->LightingOff();
  vtkNew<vtkFloatArray> scalars; // their alpha is not the actor's opacity: no bound
  scalars->SetNumberOfTuples(scene.Mesh->GetNumberOfPoints());
  scalars->Fill(0.5);
  scene.Mesh->GetPointData()->SetScalars(scalars);
  scene.Render();
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);
  scene.Mesh->GetPointData()->SetScalars(nullptr);
  scene.Render();
  EXPECT_NE(shaders.FS.find("cosineVSOutput"), std::string::npos);
  vtkNew<vtkCellArray> lines; // drawn with the effect, normals bounded by no triangle
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  scene.Mesh->SetLines(lines);
  scene.Mesh->Modified();
  scene.Render();
  EXPECT_EQ(shaders.FS.find("cosineVSOutput"), std::string::npos);
}

TEST(SilhouetteEffect, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXSilhouetteEffect> effect;
  effect->SetExponent(2.5);
  effect->SetModeToVertex();
  effect->SetCosineTolerance(2e-4);
  std::ostringstream out;
  effect->Print(out);
  EXPECT_NE(out.str().find("Exponent: 2.5"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("Mode: vertex"), std::string::npos);
  EXPECT_NE(out.str().find("CosineTolerance: 0.0002"), std::string::npos);
  EXPECT_NE(out.str().find("Enabled: On"), std::string::npos);
  effect->SetExponent(-3); // clamped to [0, 10000]
  EXPECT_EQ(effect->GetExponent(), 0.0);
  effect->SetExponent(1e9);
  EXPECT_EQ(effect->GetExponent(), 10000.0);
}

// Issue 36: scalar-coloured translucent actors under the renderer's own translucency, as
// applications switch it on (vtkRenderer::UseDepthPeeling: PyVista's enable_depth_peeling,
// vedo's use_depth_peeling, ParaView's translucency), against the model. One layer: a quad
// turned 60 degrees from a parallel view, drawn unlit, so V.N = cos 60 everywhere and the
// pixel is alpha' c + (1 - alpha') background with alpha' = min(1, alpha / |V.N|^p). In 8
// bits: a pass of one's own (the float capture) would replace the renderer's depth peeling.
TEST(SilhouetteEffect, ScalarColoursUnderTheRenderersDepthPeelingMatchTheModel)
{
  const double c[3] = { 0.8, 0.4, 0.2 }, bg[3] = { 0.1, 0.2, 0.3 };
  struct Colouring
  {
    const char* Name;
    double Alpha; // the actor's alpha before the effect
    std::function<void(vtkPolyData*, vtkPolyDataMapper*, vtkActor*)> Apply;
  };
  auto direct = [](int components, bool cells) {
    return [components, cells](vtkPolyData* quad, vtkPolyDataMapper* mapper, vtkActor*) {
      const vtkIdType n = cells ? quad->GetNumberOfCells() : quad->GetNumberOfPoints();
      vtkNew<vtkUnsignedCharArray> rgba;
      rgba->SetNumberOfComponents(components);
      for (vtkIdType i = 0; i < n; ++i)
      {
        const unsigned char v[4] = { 204, 102, 51, 77 }; // c, and alpha 0.302
        rgba->InsertNextTypedTuple(v);
      }
      (cells ? static_cast<vtkDataSetAttributes*>(quad->GetCellData()) : quad->GetPointData())
        ->SetScalars(rgba);
      mapper->SetColorModeToDirectScalars();
    };
  };
  const std::vector<Colouring> colourings = {
    { "uniform", 0.3,
      [&](vtkPolyData*, vtkPolyDataMapper* mapper, vtkActor* actor) {
        mapper->ScalarVisibilityOff();
        actor->GetProperty()->SetColor(c[0], c[1], c[2]);
      } },
    { "point RGB", 0.3, direct(3, false) },
    { "cell RGB", 0.3, direct(3, true) },
    { "point RGBA (alpha from the scalars)", 77.0 / 255.0, direct(4, false) },
    { "cell RGBA (alpha from the scalars)", 77.0 / 255.0, direct(4, true) },
    { "a lookup table", 0.3,
      [](vtkPolyData* quad, vtkPolyDataMapper* mapper, vtkActor*) {
        vtkNew<vtkFloatArray> values;
        for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
        {
          values->InsertNextValue(0.5f);
        }
        quad->GetPointData()->SetScalars(values);
        vtkNew<vtkLookupTable> table;
        table->SetNumberOfTableValues(1);
        table->SetTableValue(0, 0.8, 0.4, 0.2, 1.0);
        table->SetTableRange(0, 1);
        mapper->SetLookupTable(table);
        mapper->UseLookupTableScalarRangeOn();
      } },
  };
  for (const char* translucency : { "VTK's default OIT", "UseDepthPeeling",
         "UseDepthPeeling, occlusion ratio 0.1", "vtkDepthPeelingPass (single-layer)" })
  {
    for (const Colouring& colouring : colourings)
    {
      vtkNew<vtkPlaneSource> plane;
      plane->Update();
      vtkNew<vtkPolyData> quad;
      quad->DeepCopy(plane->GetOutput());
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(quad);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->RotateY(60);
      actor->GetProperty()->LightingOff();
      colouring.Apply(quad, mapper, actor);
      if (colouring.Alpha == 0.3)
      {
        actor->GetProperty()->SetOpacity(0.3);
      }
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(bg[0], bg[1], bg[2]);
      renderer->AddActor(actor);
      const std::string mode = translucency;
      if (mode.rfind("UseDepthPeeling", 0) == 0)
      {
        renderer->SetUseDepthPeeling(1);
        renderer->SetOcclusionRatio(mode.find("0.1") != std::string::npos ? 0.1 : 0.0);
      }
      vtkNew<vtkRenderStepsPass> steps;
      vtkNew<vtkDepthPeelingPass> single;
      if (mode.rfind("vtkDepthPeelingPass", 0) == 0)
      {
        single->SetTranslucentPass(steps->GetTranslucentPass());
        steps->SetTranslucentPass(single);
        renderer->SetPass(steps);
      }
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->ParallelProjectionOn();
      camera->SetParallelScale(0.6);
      camera->SetPosition(0, 0, 3);
      camera->SetFocalPoint(0, 0, 0);
      renderer->ResetCameraClippingRange(-1, 1, -1, 1, -1, 1);
      auto window = NewWindow(renderer, 96, 96);
      CapturedMessages messages;
      vtkNew<vtkFXSilhouetteEffect> silhouette;
      silhouette->SetExponent(1.5);
      vtkFXEffectStack::For(actor)->AddEffect(silhouette);
      window->Render();
      const double a = std::min(1.0, colouring.Alpha / std::pow(0.5, 1.5));
      const auto p = Pixel(window, 48, 48);
      for (int k = 0; k < 3; ++k)
      {
        const double want = 255.0 * (a * c[k] + (1.0 - a) * bg[k]);
        EXPECT_NEAR(p[k], want, 2.0)
          << translucency << ", " << colouring.Name << ", channel " << k << " (alpha' " << a << ")";
      }
      EXPECT_EQ(messages.Errors(), 0) << messages.Text();
      window->Finalize();
    }
  }
}
