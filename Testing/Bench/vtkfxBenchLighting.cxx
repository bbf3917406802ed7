// The lighting rows of vtkfx-bench (book chapters 30 to 33): a sphere of
// radius 0.5 tessellated from 20x20 to 1000x1000, drawn by plain VTK and with
// each mode of an effect, frames interleaved with plain VTK's. The error of
// each row is measured against the effect's model on the true sphere (double
// precision, analytic normals): for skylight the sky's irradiance, for Fresnel
// the exact Fresnel equations, so Schlick's row shows what the approximation
// costs in accuracy beside what it saves in time; for brushed metal Ward's
// model (brushed along z), for translucent surfaces Phong's diffuse term plus
// the book's transmitted light of the backlight; and plain VTK's row the
// error of leaving the effect out. Errors are of the displayed colour (both
// clamped to 1), in levels.
#include "vtkfxBenchScenes.h"

#include "vtkFXBrushedMetalEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFresnelEffect.h"
#include "vtkFXSkylightEffect.h"
#include "vtkFXTranslucentSurfaceEffect.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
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
// skylight: unlit (the book's shader), the sky around the world's z axis
const double SkyColour[3] = { 0.9, 0.85, 0.8 };
const double Upper[3] = { 0.45, 0.65, 1.0 }, Lower[3] = { 0.45, 0.3, 0.1 };
// fresnel: glass (n = 1.5), a front light and a backlight (directions of travel)
const double GlassColour[3] = { 0.15, 0.25, 0.45 };
const double Index = 1.5, Power = 10;
const double LightTravel[2][3] = { { 0.3, 1, -0.5 }, { 0, -1, -0.15 } };
const double LightIntensity[2] = { 0.5, 1.0 }; // no channel saturates: errors stay visible
// brushed metal: brushed along the world's z axis, the same two lights
const double MetalColour[3] = { 0.62, 0.64, 0.68 };
const double MetalDiffuse = 0.35, MetalSpecular = 0.9, RoughnessX = 0.08, RoughnessY = 0.5;
// translucent surfaces: the same two lights, the backlight shining through
const double LeafColour[3] = { 0.3, 0.6, 0.2 };
const double LeafDiffuse = 0.7, Sharpness = 8;
const double DiffuseTranslucent[3] = { 0.4, 0.8, 0.2 }, ForwardTranslucent[3] = { 1, 0.9, 0.5 };

// The Fresnel equations (unpolarized light onto a dielectric of index n), by
// Snell's law and the s and p amplitude coefficients.
double FresnelEquations(double c, double n)
{
  c = std::max(0.0, std::min(1.0, c));
  const double s = std::sqrt(1 - c * c) / n, ct = std::sqrt(1 - s * s);
  const double rs = (c - n * ct) / (c + n * ct), rp = (n * c - ct) / (n * c + ct);
  return 0.5 * (rs * rs + rp * rp);
}

// Rotates world direction w into view coordinates by the camera's view matrix.
void ToView(vtkMatrix4x4* view, const double w[3], double v[3])
{
  for (int r = 0; r < 3; ++r)
  {
    v[r] =
      view->GetElement(r, 0) * w[0] + view->GetElement(r, 1) * w[1] + view->GetElement(r, 2) * w[2];
  }
}
}

std::vector<Case> LightingCases()
{
  std::vector<Case> cases;
  for (const char* lighting : { "skylight", "fresnel", "brushed metal", "translucent surface" })
  {
    for (int resolution : { 20, 100, 300, 1000 })
    {
      Case plain;
      plain.Lighting = lighting;
      plain.Scene = std::string(lighting) + " sphere";
      plain.Method = plain.Baseline =
        plain.Lighting == "skylight" ? "plain VTK unlit" : "plain VTK lit";
      plain.Resolution = resolution;
      plain.Triangles = 2 * resolution * (resolution - 2);
      plain.Approximate = true; // the error of leaving the effect out
      cases.push_back(plain);
      const std::vector<std::string> modes = plain.Lighting == "skylight"
        ? std::vector<std::string>{ "pixel", "vertex", "auto" }
        : plain.Lighting == "fresnel" ? std::vector<std::string>{ "schlick", "exact" }
                                      : std::vector<std::string>{ "" }; // no modes
      for (const std::string& mode : modes)
      {
        Case c = plain;
        c.Effect = mode.empty() ? "on" : mode;
        c.Method = std::string(lighting) + (mode.empty() ? "" : " " + mode);
        c.AutoChoice = plain.Lighting == "skylight" && mode != "auto";
        cases.push_back(c);
      }
      cases.push_back(HarnessCheck(plain));
    }
  }
  return cases;
}

void Bench::AddLightingScene(const Case& c, vtkRenderer* renderer)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->SphereMesh(c.Resolution)); // the silhouette rows' spheres
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkProperty* p = actor->GetProperty();
  const bool effect = !c.Effect.empty() && c.Effect != HarnessCheckEffect;
  vtkCamera* camera = renderer->GetActiveCamera();
  if (c.Lighting == "skylight")
  {
    p->SetColor(SkyColour[0], SkyColour[1], SkyColour[2]);
    p->LightingOff();
    if (effect)
    {
      vtkNew<vtkFXSkylightEffect> sky;
      sky->SetUpperColor(Upper);
      sky->SetLowerColor(Lower);
      sky->SetUp(0, 0, 1);
      sky->SetMode(c.Effect == "vertex" ? vtkFXSkylightEffect::Vertex
          : c.Effect == "auto"          ? vtkFXSkylightEffect::Auto
                                        : vtkFXSkylightEffect::Pixel);
      vtkFXEffectStack::For(actor)->AddEffect(sky);
    }
    camera->SetPosition(0, -3, 1.5);
  }
  else
  {
    const bool metal = c.Lighting == "brushed metal", leaf = c.Lighting == "translucent surface";
    const double* colour = metal ? MetalColour : leaf ? LeafColour : GlassColour;
    p->SetColor(colour[0], colour[1], colour[2]);
    p->SetSpecularColor(1, 1, 1);
    p->SetSpecular(metal ? MetalSpecular : leaf ? 0.0 : 1.0);
    p->SetSpecularPower(Power);
    p->SetDiffuse(metal ? MetalDiffuse : leaf ? LeafDiffuse : 1.0);
    for (int k = 0; k < 2; ++k)
    {
      vtkNew<vtkLight> light;
      light->SetLightTypeToSceneLight();
      light->SetPosition(-LightTravel[k][0], -LightTravel[k][1], -LightTravel[k][2]);
      light->SetFocalPoint(0, 0, 0);
      light->SetIntensity(LightIntensity[k]);
      renderer->AddLight(light);
    }
    if (effect && metal)
    {
      vtkNew<vtkFXBrushedMetalEffect> brushed;
      brushed->SetRoughnessX(RoughnessX);
      brushed->SetRoughnessY(RoughnessY);
      brushed->SetAxis(0, 0, 1);
      vtkFXEffectStack::For(actor)->AddEffect(brushed);
    }
    else if (effect && leaf)
    {
      vtkNew<vtkFXTranslucentSurfaceEffect> translucent;
      translucent->SetDiffuseTranslucentColor(DiffuseTranslucent);
      translucent->SetForwardTranslucentColor(ForwardTranslucent);
      translucent->SetSharpness(Sharpness);
      vtkFXEffectStack::For(actor)->AddEffect(translucent);
    }
    else if (effect)
    {
      vtkNew<vtkFXFresnelEffect> fresnel;
      fresnel->SetRefractiveIndex(Index);
      fresnel->SetMode(
        c.Effect == "exact" ? vtkFXFresnelEffect::Exact : vtkFXFresnelEffect::Schlick);
      vtkFXEffectStack::For(actor)->AddEffect(fresnel);
    }
    camera->SetPosition(0, -6, 1);
  }
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 0);
  renderer->ResetCamera();
}

void Bench::MeasureLightingError(Case& c)
{
  vtkNew<vtkRenderer> renderer;
  this->AddLightingScene(c, renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkSmartPointer<vtkFXFloatCapturePass> capture = this->RenderToFloat(renderer, steps);

  vtkCamera* camera = renderer->GetActiveCamera();
  const double* eye = camera->GetPosition();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  double lights[2][3]; // unit directions to the lights, view space
  for (int k = 0; k < 2; ++k)
  {
    const double towards[3] = { -LightTravel[k][0], -LightTravel[k][1], -LightTravel[k][2] };
    ToView(view, towards, lights[k]);
    vtkMath::Normalize(lights[k]);
  }
  double sum = 0, worst = 0;
  int covered = 0;
  for (int y = 0; y < this->Height; ++y)
  {
    for (int x = 0; x < this->Width; ++x)
    {
      renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.0);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      double d[3] = { w[0] / w[3] - eye[0], w[1] / w[3] - eye[1], w[2] / w[3] - eye[2] };
      vtkMath::Normalize(d);
      const double b = vtkMath::Dot(eye, d), cc = vtkMath::Dot(eye, eye) - 0.25;
      const double disc = b * b - cc;
      float rgba[4];
      capture->GetPixel(x, y, rgba);
      if (disc < 0 || rgba[0] + rgba[1] + rgba[2] <= 0.0f)
      {
        continue; // off the true sphere, or off the mesh (its rim lies inside)
      }
      const double t = -b - std::sqrt(disc);
      const double nw[3] = { 2 * (eye[0] + t * d[0]), 2 * (eye[1] + t * d[1]),
        2 * (eye[2] + t * d[2]) }; // outward, unit
      double want[3];
      if (c.Lighting == "skylight")
      {
        const double wUp = 0.5 * (1 + nw[2]); // the sky's irradiance fraction, up = z
        for (int k = 0; k < 3; ++k)
        {
          const double sky = wUp * Upper[k] + (1 - wUp) * Lower[k];
          want[k] = SkyColour[k] * sky;
        }
      }
      else if (c.Lighting == "brushed metal" || c.Lighting == "translucent surface")
      {
        const bool metal = c.Lighting == "brushed metal";
        double N[3], V[3], Z[3];
        ToView(view, nw, N);
        const double minusD[3] = { -d[0], -d[1], -d[2] }, z[3] = { 0, 0, 1 };
        ToView(view, minusD, V);
        ToView(view, z, Z);
        // the brush direction: z's part in the tangent plane (none at the poles)
        double T[3], B[3];
        const double nz = vtkMath::Dot(N, Z);
        for (int i = 0; i < 3; ++i)
        {
          T[i] = Z[i] - nz * N[i];
        }
        const bool brushed = vtkMath::Dot(T, T) > 1e-6 && vtkMath::Normalize(T) > 0;
        vtkMath::Cross(N, T, B);
        double diffuse = 0, specular = 0, dt = 0, ft = 0;
        for (int k = 0; k < 2; ++k)
        {
          const double* L = lights[k];
          const double nl = vtkMath::Dot(N, L), nv = vtkMath::Dot(N, V);
          if (nl > 0)
          {
            diffuse += LightIntensity[k] * nl;
            double H[3] = { L[0] + V[0], L[1] + V[1], L[2] + V[2] };
            vtkMath::Normalize(H);
            const double hn = vtkMath::Dot(H, N);
            const double e = brushed ? std::pow(vtkMath::Dot(H, T) / RoughnessX, 2) +
                std::pow(vtkMath::Dot(H, B) / RoughnessY, 2)
                                     : std::max(0.0, 1 - hn * hn) / (RoughnessX * RoughnessY);
            if (metal && nv > 0)
            {
              specular += LightIntensity[k] * std::sqrt(nl / nv) * std::exp(-2 * e / (1 + hn));
            }
          }
          else
          {
            // a light behind the surface: the book's transmitted light
            dt += LightIntensity[k] * -nl;
            ft += LightIntensity[k] * std::pow(std::max(0.0, -vtkMath::Dot(L, V)), Sharpness);
          }
        }
        for (int k = 0; k < 3; ++k)
        {
          want[k] = metal ? diffuse * MetalDiffuse * MetalColour[k] + MetalSpecular * specular
                          : diffuse * LeafDiffuse * LeafColour[k] + dt * DiffuseTranslucent[k] +
              ft * ForwardTranslucent[k];
        }
      }
      else
      {
        double N[3], V[3];
        ToView(view, nw, N);
        const double minusD[3] = { -d[0], -d[1], -d[2] };
        ToView(view, minusD, V);
        double diffuse = 0, specular = 0;
        for (int k = 0; k < 2; ++k)
        {
          const double* L = lights[k];
          const double nl = vtkMath::Dot(N, L);
          if (nl <= 0)
          {
            continue;
          }
          double R[3], H[3] = { L[0] + V[0], L[1] + V[1], L[2] + V[2] };
          for (int i = 0; i < 3; ++i)
          {
            R[i] = 2 * nl * N[i] - L[i]; // reflect(-L, N)
          }
          vtkMath::Normalize(H);
          diffuse += LightIntensity[k] * nl;
          const double phong = std::pow(std::max(0.0, vtkMath::Dot(R, V)), Power);
          // every row against the exact equations (plain VTK's: the error of no F)
          specular += LightIntensity[k] * phong * FresnelEquations(vtkMath::Dot(V, H), Index);
        }
        for (int k = 0; k < 3; ++k)
        {
          want[k] = diffuse * GlassColour[k] + specular;
        }
      }
      for (int k = 0; k < 3; ++k)
      {
        const double error =
          std::abs(std::min(1.0, static_cast<double>(rgba[k])) - std::min(1.0, want[k]));
        sum += error * error;
        worst = std::max(worst, error);
      }
      ++covered;
    }
  }
  c.ErrorRms = covered ? std::sqrt(sum / (3 * covered)) * 255.0 : -1;
  c.ErrorMax = worst * 255.0;
  renderer->ReleaseGraphicsResources(this->Window);
  this->Window->GetRenderers()->RemoveAllItems();
}
}
}
