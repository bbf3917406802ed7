// The sphere rows of vtkfx-bench (issue 17, book chapter 38 taken to
// spheres): a random cloud of 1k to 1M spheres seen from close up through a
// wide lens (the nearest spheres a few radii from the eye), drawn as VTK
// users draw them: vtkGlyph3D spheres of 8x8, 16x16 and 32x32 facets (as
// many spheres as a frame can take), VTK 9.1's vtkOpenGLSphereMapper (the
// baseline: VTK's own impostors), and vtkFXSphereImpostorMapper; frames
// interleaved with the baseline's. Errors: the picture against a CPU ray
// caster of the true spheres (double precision, each pixel's nearest
// crossing, VTK's headlight diffuse model), in levels and as the share of
// pixels off by more than one level: faceted outlines and normals, clipped
// rims, and wrong depth order at intersections all count.
#include "vtkfxBenchScenes.h"

#include "vtkFXFloatCapturePass.h"
#include "vtkFXSphereImpostorMapper.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib> // VTKFX_BENCH_GLYPH_TRIANGLES
#include <random>

namespace vtkfx
{
namespace bench
{
namespace
{
const double Ambient = 0.2, Diffuse = 0.8;
const double Color[3] = { 1.0, 0.6, 0.3 };

// n spheres in the cube [-1, 1]^3, radii 0.5 to 1.5 times a radius that
// keeps the cloud's coverage about the same at every n
vtkSmartPointer<vtkPolyData> Cloud(int n)
{
  std::mt19937 random(7);
  auto uniform = [&random]() { return random() / 4294967296.0; };
  const double radius = 0.12 * std::cbrt(1000.0 / n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> radii;
  radii->SetName("radius");
  vtkNew<vtkCellArray> vertices; // VTK's mappers take their bounds from the cells
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->InsertNextPoint(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
    radii->InsertNextValue(static_cast<float>(radius * (0.5 + uniform())));
    vertices->InsertNextCell(1, &i);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(vertices);
  cloud->GetPointData()->AddArray(radii);
  return cloud;
}

// The camera: just outside the cloud's face, a 60 degree lens
void Look(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.1, 0.2, 1.6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(60);
  camera->SetClippingRange(0.05, 5);
}
}

std::vector<Case> SphereCases()
{
  std::vector<Case> cases;
  // glyphs up to 1e7 triangles in all, where a frame takes seconds at most on llvmpipe;
  // VTKFX_BENCH_GLYPH_TRIANGLES raises it (the GPU bundle: 1e8, so 1M spheres of 8x8)
  const char* budgetText = std::getenv("VTKFX_BENCH_GLYPH_TRIANGLES");
  const double budget = budgetText && std::atof(budgetText) > 0 ? std::atof(budgetText) : 1e7;
  for (int n : { 1000, 10000, 100000, 1000000 })
  {
    Case vtk;
    vtk.Scene = "spheres (x: sphere count)";
    vtk.Spheres = "vtk";
    vtk.Method = vtk.Baseline = "VTK sphere mapper";
    vtk.Triangles = n;
    vtk.Approximate = n <= 100000; // the CPU reference: minutes beyond
    cases.push_back(vtk);
    Case impostors = vtk;
    impostors.Spheres = "vtkfx";
    impostors.Method = "vtkfx impostors";
    cases.push_back(impostors);
    // glyphs of about 100, 450 and 1900 triangles a sphere, within the budget
    for (int resolution : { 8, 16, 32 })
    {
      if (static_cast<double>(n) * resolution * resolution <= budget)
      {
        Case glyphs = vtk;
        glyphs.Spheres = "glyphs";
        glyphs.Resolution = resolution;
        glyphs.Method =
          "VTK glyphs " + std::to_string(resolution) + "x" + std::to_string(resolution);
        cases.push_back(glyphs);
      }
    }
  }
  return cases;
}

void Bench::AddSphereScene(const Case& c, vtkRenderer* renderer)
{
  auto found = this->SphereClouds.find(c.Triangles);
  if (found == this->SphereClouds.end())
  {
    found = this->SphereClouds.emplace(c.Triangles, Cloud(c.Triangles)).first;
  }
  vtkPolyData* cloud = found->second;
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  if (c.Spheres == "glyphs")
  {
    vtkNew<vtkSphereSource> ball; // radius 0.5, scaled by 2 r
    ball->SetThetaResolution(c.Resolution);
    ball->SetPhiResolution(c.Resolution);
    vtkNew<vtkGlyph3D> glyphs;
    glyphs->SetInputData(cloud);
    glyphs->SetSourceConnection(ball->GetOutputPort());
    glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "radius");
    glyphs->SetScaleModeToScaleByScalar();
    glyphs->SetScaleFactor(2.0);
    glyphs->Update();
    mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(glyphs->GetOutput());
  }
  else if (c.Spheres == "vtk")
  {
    auto spheres = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
    spheres->SetInputData(cloud);
    spheres->SetScaleArray("radius");
    mapper = spheres;
  }
  else
  {
    auto spheres = vtkSmartPointer<vtkFXSphereImpostorMapper>::New();
    spheres->SetInputData(cloud);
    spheres->SetRadiusArrayName("radius");
    mapper = spheres;
  }
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(Color[0], Color[1], Color[2]);
  p->SetAmbient(Ambient);
  p->SetDiffuse(Diffuse);
  p->SetSpecular(0.0);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  Look(renderer);
}

void Bench::MeasureSphereError(Case& c)
{
  vtkNew<vtkRenderer> renderer;
  this->AddSphereScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);

  // the spheres in view coordinates, binned by the screen tiles their
  // bounding boxes' projections touch (all tiles where a box reaches the eye)
  vtkPolyData* cloud = this->SphereClouds[c.Triangles];
  vtkDataArray* radii = cloud->GetPointData()->GetArray("radius");
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  const double tanHalf = std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle()));
  const double aspect = static_cast<double>(this->Width) / this->Height;
  const int tile = 16, tilesX = (this->Width + tile - 1) / tile,
            tilesY = (this->Height + tile - 1) / tile;
  std::vector<std::vector<int>> bins(static_cast<size_t>(tilesX) * tilesY);
  std::vector<std::array<double, 4>> balls(cloud->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double w[4] = { 0, 0, 0, 1 }, v[4];
    cloud->GetPoint(i, w);
    view->MultiplyPoint(w, v);
    const double r = radii->GetComponent(i, 0);
    balls[i] = { v[0], v[1], v[2], r };
    int x0 = 0, x1 = tilesX - 1, y0 = 0, y1 = tilesY - 1;
    if (v[2] + r < -1e-9) // wholly in front of the eye: the box's projection
    {
      double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
      for (int k = 0; k < 8; ++k)
      {
        const double p[3] = { v[0] + (k & 1 ? r : -r), v[1] + (k & 2 ? r : -r),
          v[2] + (k & 4 ? r : -r) };
        const double sx = p[0] / (-p[2] * tanHalf * aspect), sy = p[1] / (-p[2] * tanHalf);
        lo[0] = std::min(lo[0], sx);
        hi[0] = std::max(hi[0], sx);
        lo[1] = std::min(lo[1], sy);
        hi[1] = std::max(hi[1], sy);
      }
      auto toTile = [&](double ndc, int size, int tiles) {
        return std::max(0, std::min(tiles - 1, static_cast<int>((0.5 * ndc + 0.5) * size) / tile));
      };
      if (hi[0] < -1 || lo[0] > 1 || hi[1] < -1 || lo[1] > 1)
      {
        continue; // off screen
      }
      x0 = toTile(lo[0], this->Width, tilesX);
      x1 = toTile(hi[0], this->Width, tilesX);
      y0 = toTile(lo[1], this->Height, tilesY);
      y1 = toTile(hi[1], this->Height, tilesY);
    }
    else if (v[2] - r > 0)
    {
      continue; // behind the eye
    }
    for (int ty = y0; ty <= y1; ++ty)
    {
      for (int tx = x0; tx <= x1; ++tx)
      {
        bins[static_cast<size_t>(ty) * tilesX + tx].push_back(static_cast<int>(i));
      }
    }
  }
  const double* range = camera->GetClippingRange();
  double sum = 0, worst = 0;
  int over = 0, pixels = 0;
  for (int y = 0; y < this->Height; ++y)
  {
    for (int x = 0; x < this->Width; ++x)
    {
      // the pixel's ray from the eye, view coordinates
      double d[3] = { (2.0 * (x + 0.5) / this->Width - 1) * tanHalf * aspect,
        (2.0 * (y + 0.5) / this->Height - 1) * tanHalf, -1.0 };
      vtkMath::Normalize(d);
      double best = 1e300, nz = 0;
      for (int i : bins[static_cast<size_t>(y / tile) * tilesX + x / tile])
      {
        const auto& b = balls[i];
        const double along = b[0] * d[0] + b[1] * d[1] + b[2] * d[2];
        const double off2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] - along * along;
        if (off2 >= b[3] * b[3])
        {
          continue;
        }
        const double s = std::sqrt(b[3] * b[3] - off2);
        for (double t : { along - s, along + s })
        {
          // seen between the near and far planes (depth along -z)
          const double z = -t * d[2];
          if (z >= range[0] && z <= range[1])
          {
            if (t < best)
            {
              best = t;
              // the normal towards the viewer: outward at the near crossing
              const double sign = t == along - s ? 1.0 : -1.0;
              nz = sign * (t * d[2] - b[2]) / b[3];
            }
            break;
          }
        }
      }
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      for (int k = 0; k < 3; ++k)
      {
        const double want = best < 1e300 ? Color[k] * (Ambient + Diffuse * std::max(0.0, nz)) : 0.0;
        const double error = std::abs(static_cast<double>(rgba[k]) - want);
        sum += error * error;
        worst = std::max(worst, error);
      }
      bool off = false;
      for (int k = 0; k < 3; ++k)
      {
        const double want = best < 1e300 ? Color[k] * (Ambient + Diffuse * std::max(0.0, nz)) : 0.0;
        off = off || std::abs(static_cast<double>(rgba[k]) - want) * 255.0 > 1.0;
      }
      over += off ? 1 : 0;
      ++pixels;
    }
  }
  c.ErrorRms = std::sqrt(sum / (3.0 * pixels)) * 255.0;
  c.ErrorMax = worst * 255.0;
  c.PercentOver = 100.0 * over / pixels;
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}
}
}
