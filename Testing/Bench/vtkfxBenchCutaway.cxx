// The cutaway rows of vtkfx-bench: a sphere of 10k to 1M triangles cut by
// the plane y > 0.1 four ways: VTK's clipping plane (vtkMapper::
// AddClippingPlane), vtkfx's discard (vtkFXCutawayEffect), the same with
// caps, and geometric clipping (vtkClipClosedSurface, exact cut faces, CPU
// work each time the cutter moves, timed apart). Each frame time is a ratio to
// the uncut sphere in the same run; the accuracy is the cut edge's mean
// offset in pixels from the analytic circle where the plane meets the sphere.
#include "vtkfxBenchScenes.h"

#include "vtkFXCutawayEffect.h"
#include "vtkFXEffectStack.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkClipClosedSurface.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace vtkfx
{
namespace bench
{
namespace
{
const double CutHeight = 0.1; // the plane y = 0.1 cuts y > 0.1 away
const double SphereRadius = 0.5;

int ResolutionFor(int triangles)
{
  // a sphere of resolution r has 2 r (r - 2) triangles
  return static_cast<int>(std::ceil(1 + std::sqrt(1 + triangles / 2.0)));
}
}

std::vector<Case> CutawayCases()
{
  std::vector<Case> cases;
  for (int triangles : { 10000, 100000, 1000000 })
  {
    Case plain;
    plain.Scene = "cutaway sphere";
    plain.Method = plain.Baseline = "plain VTK (uncut)";
    plain.Triangles = triangles;
    plain.Cut = "none";
    cases.push_back(plain);
    for (const auto& [cut, method] : { std::make_pair("vtk-plane", "VTK clipping plane"),
           std::make_pair("discard", "cutaway discard"),
           std::make_pair("discard-caps", "cutaway discard + caps"),
           std::make_pair("clip-closed", "vtkClipClosedSurface") })
    {
      Case c = plain;
      c.Cut = cut;
      c.Method = method;
      c.Approximate = true; // the cut edge's offset
      cases.push_back(c);
    }
    Case idle = plain;
    idle.Cut = "idle";
    idle.Method = "cutaway cutting nothing (idle)";
    cases.push_back(idle);
    cases.push_back(HarnessCheck(plain));
  }
  return cases;
}

void Bench::AddCutawayScene(const Case& c, vtkRenderer* renderer)
{
  vtkSmartPointer<vtkPolyData>& mesh = this->CutawayMeshes[c.Triangles];
  if (!mesh)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(SphereRadius);
    sphere->SetThetaResolution(ResolutionFor(c.Triangles));
    sphere->SetPhiResolution(ResolutionFor(c.Triangles));
    sphere->Update();
    mesh = sphere->GetOutput();
  }
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(1, 1, 1);
  vtkNew<vtkProperty> back; // the inside, seen through the cut
  back->DeepCopy(actor->GetProperty());
  back->SetColor(1, 0, 0);
  actor->SetBackfaceProperty(back);
  vtkNew<vtkPlane> plane; // VTK keeps the side its normal points to
  plane->SetOrigin(0, CutHeight, 0);
  plane->SetNormal(0, -1, 0);
  if (c.Cut == "clip-closed")
  {
    vtkNew<vtkPlaneCollection> planes;
    planes->AddItem(plane);
    auto clip = vtkSmartPointer<vtkClipClosedSurface>::New();
    clip->SetInputData(mesh);
    clip->SetClippingPlanes(planes);
    clip->SetScalarModeToColors();
    clip->SetBaseColor(1, 1, 1);
    clip->SetClipColor(0, 0, 1); // the cut face
    clip->Update();
    mapper->SetInputConnection(clip->GetOutputPort());
    mapper->SetColorModeToDirectScalars();
    this->ClipFilters[c.Name()] = clip;
  }
  else
  {
    mapper->SetInputData(mesh);
  }
  if (c.Cut == "vtk-plane")
  {
    mapper->AddClippingPlane(plane);
  }
  else if (c.Cut == "idle")
  {
    vtkNew<vtkFXCutawayEffect> cutaway;
    cutaway->AddPlane(0, 1, 0, 10 * SphereRadius); // y > 5: misses the sphere
    vtkFXEffectStack::For(actor)->AddEffect(cutaway);
  }
  else if (c.Cut == "discard" || c.Cut == "discard-caps")
  {
    vtkNew<vtkFXCutawayEffect> cutaway;
    cutaway->AddPlane(0, 1, 0, CutHeight);
    cutaway->SetCapping(c.Cut == "discard-caps");
    cutaway->SetCapColor(0, 0, 1);
    vtkFXEffectStack::For(actor)->AddEffect(cutaway);
  }
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.6, 1.2, 2.2);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
}

void Bench::TimeCutterMoves(Case& c)
{
  auto found = this->ClipFilters.find(c.Name());
  if (found == this->ClipFilters.end())
  {
    return;
  }
  vtkClipClosedSurface* clip = found->second;
  auto* plane = vtkPlane::SafeDownCast(clip->GetClippingPlanes()->GetItem(0));
  std::vector<double> times;
  for (int k = 0; k < 5; ++k)
  {
    // the cutter moves, the surface is clipped again
    plane->SetOrigin(0, CutHeight + 1e-3 * ((k % 2) ? 1 : -1), 0);
    const auto start = std::chrono::steady_clock::now();
    clip->Update();
    times.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  plane->SetOrigin(0, CutHeight, 0);
  clip->Update();
  std::sort(times.begin(), times.end());
  c.UpdateMilliseconds = times[times.size() / 2];
}

void Bench::MeasureCutawayError(Case& c)
{
  const std::vector<unsigned char> image = this->Capture(c);
  vtkRenderer* renderer = this->Renderers[c.Name()];
  vtkCamera* camera = renderer->GetActiveCamera();
  const int size = c.Size;
  // the analytic picture: does the ray through a pixel centre see the
  // sphere's outside (kept: y <= 0.1 where it first meets the sphere)?
  double p[3];
  camera->GetPosition(p);
  auto front = [&](int x, int y, bool& nearCut) {
    renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.5);
    renderer->DisplayToWorld();
    const double* w = renderer->GetWorldPoint();
    double d[3] = { w[0] / w[3] - p[0], w[1] / w[3] - p[1], w[2] / w[3] - p[2] };
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& v : d)
    {
      v /= l;
    }
    const double b = p[0] * d[0] + p[1] * d[1] + p[2] * d[2];
    const double cc = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - SphereRadius * SphereRadius;
    const double disc = b * b - cc;
    nearCut = false;
    if (disc < 0)
    {
      return false;
    }
    const double t = -b - std::sqrt(disc);
    const double hitY = p[1] + t * d[1];
    nearCut = std::abs(hitY - CutHeight) < 0.05 && std::sqrt(disc) > 0.02; // off the rim
    return hitY <= CutHeight;
  };
  std::vector<signed char> want(static_cast<size_t>(size) * size);
  std::vector<unsigned char> nearCut(want.size());
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      bool close;
      want[static_cast<size_t>(y) * size + x] = front(x, y, close) ? 1 : 0;
      nearCut[static_cast<size_t>(y) * size + x] = close ? 1 : 0;
    }
  }
  size_t mismatches = 0, edge = 0;
  for (int y = 1; y + 1 < size; ++y)
  {
    for (int x = 1; x + 1 < size; ++x)
    {
      const size_t i = static_cast<size_t>(y) * size + x;
      if (!nearCut[i])
      {
        continue;
      }
      const unsigned char* rgb = &image[4 * i];
      const bool white = rgb[0] > 230 && rgb[1] > 230 && rgb[2] > 230;
      mismatches += white != (want[i] == 1) ? 1 : 0;
      // the analytic cut edge: kept outside next to something else
      edge += want[i] == 1 && (!want[i - 1] || !want[i + 1] || !want[i - size] || !want[i + size])
        ? 1
        : 0;
    }
  }
  c.EdgeOffset = edge ? static_cast<double>(mismatches) / edge : -1;
  renderer->ReleaseGraphicsResources(this->Window);
  this->Renderers.erase(c.Name());
}
}
}
