// The toon shading rows of vtkfx-bench: the three outline techniques on a
// smooth sphere, a smooth generated body (a trefoil tube passing in front of
// itself) and a CAD-like part with sharp creases, timed as ratios to plain
// VTK, and their quality against the true edges found geometrically
// (vtkPolyDataSilhouette for the silhouette and border edges, vtkFeatureEdges
// for creases above 40 degrees), visible where the plain depth buffer says
// so, at the same camera.
#include "vtkfxBenchScenes.h"

#include "vtkFXEffectStack.h"
#include "vtkFXOutlinePass.h"
#include "vtkFXToonEffect.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkFeatureEdges.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataSilhouette.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>

namespace vtkfx
{
namespace bench
{
namespace
{
const double OutlineWidth = 2; // pixels, hull and screen
const double CreaseAngle = 40; // degrees: the outline pass's default and the truth's

struct ToonMesh
{
  const char* Name;
  const char* File; // in Data/, or nullptr for a sphere
  int Resolution;
};
const ToonMesh ToonMeshes[] = { { "sphere", nullptr, 142 }, { "sphere", nullptr, 708 },
  { "trefoil tube", "trefoil_tube.vtp", 0 }, { "CAD part", "cad_part.vtp", 0 } };
}

std::vector<Case> ToonCases()
{
  std::vector<Case> cases;
  for (const ToonMesh& mesh : ToonMeshes)
  {
    Case plain;
    plain.Scene = std::string("toon ") + mesh.Name;
    plain.Toon = mesh.File ? mesh.File : "sphere";
    plain.Resolution = 0;
    plain.Triangles = 2 * mesh.Resolution * (mesh.Resolution - 2);
    if (mesh.File)
    {
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName((DataDir() + "/" + mesh.File).c_str());
      reader->Update();
      plain.Triangles = static_cast<int>(reader->GetOutput()->GetNumberOfPolys());
    }
    plain.ToonResolution = mesh.Resolution;
    plain.Method = plain.Baseline = "plain VTK lit";
    cases.push_back(plain);
    for (const char* outline : { "none", "normal", "hull", "screen" })
    {
      Case toon = plain;
      toon.Method = std::string("toon ") + outline;
      toon.Outline = outline;
      toon.Approximate = std::string(outline) != "none"; // the outline's quality
      cases.push_back(toon);
    }
  }
  return cases;
}

vtkPolyData* Bench::ToonMeshFor(const Case& c)
{
  const std::string key = c.Toon + std::to_string(c.ToonResolution);
  vtkSmartPointer<vtkPolyData>& mesh = this->ToonMeshCache[key];
  if (!mesh)
  {
    if (c.Toon == "sphere")
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetThetaResolution(c.ToonResolution);
      sphere->SetPhiResolution(c.ToonResolution);
      sphere->Update();
      mesh = sphere->GetOutput();
    }
    else
    {
      vtkNew<vtkXMLPolyDataReader> reader;
      reader->SetFileName((DataDir() + "/" + c.Toon).c_str());
      reader->Update();
      mesh = reader->GetOutput();
    }
  }
  return mesh;
}

void Bench::AddToonScene(const Case& c, vtkRenderer* renderer)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->ToonMeshFor(c));
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  // white on white: what is not white is outline
  actor->GetProperty()->SetColor(1, 1, 1);
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  if (!c.Outline.empty())
  {
    vtkNew<vtkFXToonEffect> toon;
    toon->SetUnlitColor(1, 1, 1);
    toon->SetSpecularColor(1, 1, 1, 0);
    toon->SetOutlineWidth(OutlineWidth);
    toon->SetOutlineMethod(c.Outline == "normal" ? vtkFXToonEffect::NormalOutline
        : c.Outline == "hull"                    ? vtkFXToonEffect::HullOutline
                                                 : vtkFXToonEffect::NoOutline);
    vtkFXEffectStack::For(actor)->AddEffect(toon);
  }
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Azimuth(30);
  camera->Elevation(25);
  camera->OrthogonalizeViewUp();
  camera->Dolly(1.2);
  renderer->ResetCameraClippingRange();
}

vtkSmartPointer<vtkRenderPass> Bench::ToonPass(const Case& c, vtkRenderPass* steps)
{
  if (c.Outline != "screen")
  {
    return steps;
  }
  auto outline = vtkSmartPointer<vtkFXOutlinePass>::New();
  outline->SetWidth(OutlineWidth);
  outline->SetCreaseAngle(CreaseAngle);
  outline->SetDelegatePass(steps);
  return outline;
}

namespace
{
void WritePNG(const std::vector<unsigned char>& rgba, int size, const std::string& path)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(size, size, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  std::copy(rgba.begin(), rgba.end(), static_cast<unsigned char*>(image->GetScalarPointer()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}

std::string FileName(const std::string& text)
{
  std::string name;
  for (char ch : text)
  {
    name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  }
  return name;
}
}

void Bench::MeasureToonQuality(Case& c)
{
  const int size = c.Size;
  // The true edges, at the camera of the plain rendering.
  Case plain = c;
  plain.Method = "truth";
  plain.Outline.clear();
  vtkRenderer* renderer = this->RendererFor(plain);
  this->Window->GetRenderers()->RemoveAllItems();
  this->Window->AddRenderer(renderer);
  this->Window->SetSize(size, size);
  this->Window->Render();
  std::vector<float> depth(static_cast<size_t>(size) * size);
  this->Window->GetZbufferData(0, 0, size - 1, size - 1, depth.data());

  vtkNew<vtkCleanPolyData> clean; // the topology without split normals' duplicate points
  clean->SetInputData(this->ToonMeshFor(c));
  vtkNew<vtkPolyDataSilhouette> silhouette;
  silhouette->SetInputConnection(clean->GetOutputPort());
  silhouette->SetCamera(renderer->GetActiveCamera());
  silhouette->SetDirectionToCameraOrigin();
  silhouette->BorderEdgesOn();
  silhouette->SetEnableFeatureAngle(0);
  silhouette->Update();
  vtkNew<vtkFeatureEdges> creases;
  creases->SetInputConnection(clean->GetOutputPort());
  creases->FeatureEdgesOn();
  creases->SetFeatureAngle(CreaseAngle);
  creases->BoundaryEdgesOff(); // the silhouette filter has them
  creases->NonManifoldEdgesOff();
  creases->ManifoldEdgesOff();
  creases->Update();

  std::vector<unsigned char> truth(depth.size(), 0);
  auto depthAt = [&](int x, int y) {
    x = std::clamp(x, 0, size - 1);
    y = std::clamp(y, 0, size - 1);
    return depth[static_cast<size_t>(y) * size + x];
  };
  for (vtkPolyData* edges : { silhouette->GetOutput(), creases->GetOutput() })
  {
    vtkIdType n;
    const vtkIdType* ids;
    vtkCellArray* lines = edges->GetLines();
    for (lines->InitTraversal(); lines->GetNextCell(n, ids);)
    {
      for (vtkIdType k = 0; k + 1 < n; ++k)
      {
        double a[3], b[3], da[3], db[3];
        edges->GetPoint(ids[k], a);
        edges->GetPoint(ids[k + 1], b);
        renderer->SetWorldPoint(a[0], a[1], a[2], 1);
        renderer->WorldToDisplay();
        renderer->GetDisplayPoint(da);
        renderer->SetWorldPoint(b[0], b[1], b[2], 1);
        renderer->WorldToDisplay();
        renderer->GetDisplayPoint(db);
        const int steps = 1 + static_cast<int>(2 * std::hypot(db[0] - da[0], db[1] - da[1]));
        for (int s = 0; s <= steps; ++s)
        {
          const double t = static_cast<double>(s) / steps;
          const double x = da[0] + t * (db[0] - da[0]), y = da[1] + t * (db[1] - da[1]);
          const double z = da[2] + t * (db[2] - da[2]);
          const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
          if (px < 0 || py < 0 || px >= size || py >= size)
          {
            continue;
          }
          // visible unless every surface around is in front of it
          float farthest = 0;
          for (int dy = -1; dy <= 1; ++dy)
          {
            for (int dx = -1; dx <= 1; ++dx)
            {
              farthest = std::max(farthest, depthAt(px + dx, py + dy));
            }
          }
          if (z <= farthest + 2e-4)
          {
            truth[static_cast<size_t>(py) * size + px] = 1;
          }
        }
      }
    }
  }
  renderer->ReleaseGraphicsResources(this->Window);
  this->Renderers.erase(plain.Name());

  // The technique's outline pixels: darker than half.
  const std::vector<unsigned char> image = this->Capture(c);
  std::vector<unsigned char> outline(depth.size(), 0);
  for (size_t p = 0; p < outline.size(); ++p)
  {
    outline[p] = image[4 * p] + image[4 * p + 1] + image[4 * p + 2] < 3 * 128 ? 1 : 0;
  }
  auto near = [&](const std::vector<unsigned char>& mask, int x, int y, double radius) {
    const int r = static_cast<int>(std::ceil(radius));
    for (int dy = -r; dy <= r; ++dy)
    {
      for (int dx = -r; dx <= r; ++dx)
      {
        const int qx = x + dx, qy = y + dy;
        if (dx * dx + dy * dy <= radius * radius && qx >= 0 && qy >= 0 && qx < size && qy < size &&
          mask[static_cast<size_t>(qy) * size + qx])
        {
          return true;
        }
      }
    }
    return false;
  };
  size_t edgePixels = 0, covered = 0, outlinePixels = 0, spurious = 0;
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      const size_t p = static_cast<size_t>(y) * size + x;
      if (truth[p])
      {
        ++edgePixels;
        covered += near(outline, x, y, 1.5) ? 1 : 0;
      }
      if (outline[p])
      {
        ++outlinePixels;
        spurious += near(truth, x, y, OutlineWidth / 2 + 1.5) ? 0 : 1;
      }
    }
  }
  c.EdgeCoverage = edgePixels ? 100.0 * covered / edgePixels : -1;
  c.EdgeSpurious = outlinePixels ? 100.0 * spurious / outlinePixels : 0;
  if (!this->PictureDirectory.empty())
  {
    const std::string stem = this->PictureDirectory + "/outline_" + FileName(c.Scene) + "_" +
      std::to_string(c.ActualTriangles);
    WritePNG(image, size, stem + "_" + FileName(c.Outline) + ".png");
    std::vector<unsigned char> truthImage(image.size(), 255);
    for (size_t p = 0; p < truth.size(); ++p)
    {
      if (truth[p])
      {
        truthImage[4 * p] = truthImage[4 * p + 1] = truthImage[4 * p + 2] = 0;
      }
    }
    WritePNG(truthImage, size, stem + "_truth.png");
  }
  this->Renderers[c.Name()]->ReleaseGraphicsResources(this->Window);
  this->Renderers.erase(c.Name());
}
}
}
