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

#include "vtkFXFloatCapturePass.h"
#include "vtkFXPlanarShadowPass.h"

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

#include <cmath>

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
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-Half, -Half, 0);
  plane->SetPoint1(Half, -Half, 0);
  plane->SetPoint2(-Half, Half, 0);
  plane->Update();
  vtkNew<vtkPolyDataMapper> groundMapper;
  groundMapper->SetInputData(plane->GetOutput());
  vtkNew<vtkActor> ground;
  ground->SetMapper(groundMapper);
  ground->GetProperty()->SetColor(0.8, 0.8, 0.8);
  ground->GetProperty()->SetAmbient(0.3);
  ground->GetProperty()->SetDiffuse(0.7);
  renderer->AddActor(ground);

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
      const double ndc[2] = { 2.0 * (x + 0.5) / this->Width - 1,
        2.0 * (y + 0.5) / this->Height - 1 };
      double nearPoint[4] = { ndc[0], ndc[1], -1, 1 }, farPoint[4] = { ndc[0], ndc[1], 1, 1 };
      toWorld->MultiplyPoint(nearPoint, nearPoint);
      toWorld->MultiplyPoint(farPoint, farPoint);
      double o[3], d[3];
      for (int k = 0; k < 3; ++k)
      {
        o[k] = nearPoint[k] / nearPoint[3];
        d[k] = farPoint[k] / farPoint[3] - o[k];
      }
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
}
}
