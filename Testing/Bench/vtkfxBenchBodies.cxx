// The translucent-body rows of vtkfx-bench (book chapter 34): a black, unlit
// body over a white background, seen along parallel rays from the side, so
// that the picture is exp(-sigma t) and t has a closed form: a sphere of
// radius 0.5 (t = 2 sqrt(R^2 - r^2)) and a torus of ring radius 0.5 and tube
// radius 0.2 (rays through its hole cross the tube twice), tessellated
// coarse and fine. Rows: plain VTK at a fixed opacity (what leaving the
// thickness out costs), the book's mode (a fake with no thickness to compare:
// lit from behind, its row is a time only), the two-depth and the exact mode; every row through a vtkFXBodyThicknessPass
// around VTK's default translucency (without a body it only hands on), frames
// interleaved with plain VTK's. Errors: the picture's transmittance against
// exp(-sigma t) of the true shape, in levels, at every pixel either covers.
#include "vtkfxBenchScenes.h"

#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXTranslucentBodyEffect.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricTorus.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <algorithm>
#include <cmath>

namespace vtkfx
{
namespace bench
{
namespace
{
const double Sigma = 2.0;                       // per unit: exp(-2) through the sphere's middle
const double Ring = 0.5, Tube = 0.2;            // the torus, in the xy plane
const double PlainOpacity = 1 - std::exp(-1.0); // plain VTK: one opacity, each of two faces

// The path length along the ray at (x, z) running along y through the
// sphere of radius 0.5 or the torus, both at the origin.
double TrueThickness(const std::string& body, double x, double z)
{
  if (body == "sphere")
  {
    const double r2 = x * x + z * z;
    return r2 < 0.25 ? 2 * std::sqrt(0.25 - r2) : 0.0;
  }
  if (std::abs(z) >= Tube)
  {
    return 0.0;
  }
  const double s = std::sqrt(Tube * Tube - z * z), outer = Ring + s, inner = Ring - s;
  if (std::abs(x) >= outer)
  {
    return 0.0;
  }
  const double all = 2 * std::sqrt(outer * outer - x * x);
  return std::abs(x) < inner ? all - 2 * std::sqrt(inner * inner - x * x) : all;
}
}

std::vector<Case> BodyCases()
{
  std::vector<Case> cases;
  for (const char* body : { "sphere", "torus" })
  {
    for (int resolution : { 32, 256 })
    {
      Case plain;
      plain.Body = body;
      plain.Scene = std::string("translucent body, ") + body;
      plain.Method = plain.Baseline = "plain VTK translucent";
      plain.Resolution = resolution;
      plain.Triangles = 2 * resolution * resolution;
      plain.Approximate = true; // the error of leaving the thickness out
      cases.push_back(plain);
      for (const char* mode : { "book", "depth", "exact" })
      {
        Case c = plain;
        c.Effect = mode;
        c.Method = std::string("translucent-body ") + mode;
        c.Approximate = std::string(mode) != "book"; // the book's has no thickness
        cases.push_back(c);
      }
      cases.push_back(HarnessCheck(plain));
    }
  }
  return cases;
}

void Bench::AddBodyScene(const Case& c, vtkRenderer* renderer)
{
  vtkNew<vtkPolyDataMapper> mapper;
  if (c.Body == "sphere")
  {
    mapper->SetInputData(this->SphereMesh(c.Resolution));
  }
  else
  {
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(Ring);
    torus->SetCrossSectionRadius(Tube);
    vtkNew<vtkParametricFunctionSource> source;
    source->SetParametricFunction(torus);
    source->SetUResolution(c.Resolution);
    source->SetVResolution(c.Resolution);
    source->Update();
    mapper->SetInputData(source->GetOutput());
  }
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  p->SetColor(0, 0, 0);
  p->LightingOff();
  const bool effect = !c.Effect.empty() && c.Effect != HarnessCheckEffect;
  if (effect)
  {
    vtkNew<vtkFXTranslucentBodyEffect> translucent;
    translucent->SetSigma(Sigma);
    translucent->SetMode(c.Effect == "book" ? vtkFXTranslucentBodyEffect::Book
        : c.Effect == "depth"               ? vtkFXTranslucentBodyEffect::Depth
                                            : vtkFXTranslucentBodyEffect::Exact);
    vtkFXEffectStack::For(actor)->AddEffect(translucent);
    actor->ForceTranslucentOn();
    if (c.Effect == "book")
    {
      // lit, or the book's mode is idle: a light from behind, the book's case
      p->LightingOn();
      p->SetColor(0.9, 0.8, 0.7);
      vtkNew<vtkLight> back;
      back->SetLightTypeToSceneLight();
      back->SetPosition(0.3, 3, 0.5);
      back->SetFocalPoint(0, 0, 0);
      renderer->AddLight(back);
    }
  }
  else
  {
    p->SetOpacity(PlainOpacity);
  }
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0, -3, 0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetParallelScale(0.75);
  renderer->ResetCameraClippingRange();
}

void Bench::MeasureBodyError(Case& c)
{
  vtkNew<vtkRenderer> renderer;
  this->AddBodyScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkRenderPass> translucent = this->BodyPass(steps->GetTranslucentPass());
  steps->SetTranslucentPass(translucent);
  vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);
  double sum = 0, worst = 0;
  int covered = 0;
  for (int y = 0; y < this->Height; ++y)
  {
    for (int x = 0; x < this->Width; ++x)
    {
      renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.0);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      const double t = TrueThickness(c.Body, w[0] / w[3], w[2] / w[3]);
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      if (t <= 0 && rgba[0] >= 1.0f)
      {
        continue; // neither the true body nor the mesh
      }
      const double error = std::abs(static_cast<double>(rgba[0]) - std::exp(-Sigma * t));
      sum += error * error;
      worst = std::max(worst, error);
      ++covered;
    }
  }
  c.ErrorRms = covered ? std::sqrt(sum / covered) * 255.0 : -1;
  c.ErrorMax = worst * 255.0;
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}
}
}
