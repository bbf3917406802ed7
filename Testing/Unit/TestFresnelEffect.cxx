// vtkFXFresnelEffect against CPU models (GLM, double precision) at every
// covered pixel: VTK's Phong model with each light's highlight weighted by
// the reflectance F(V.H), from Schlick's formula or from the Fresnel
// equations written independently of the shader (Snell's law and the s and
// p amplitude coefficients); the opacity mode; and the extremes (normal
// incidence, grazing, index 1, a huge index, degenerate normals).
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFresnelEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkLight.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <sstream>

using namespace vtkfx::test;

namespace
{
// The reflectance of a dielectric of relative index n >= 1 for unpolarized
// light at cos(incidence) c, from Snell's law and the s and p amplitude
// reflection coefficients.
double FresnelEquations(double c, double n)
{
  c = std::max(0.0, std::min(1.0, c));
  if (n == 1.0)
  {
    return 0.0; // no interface
  }
  const double s = std::sqrt(1 - c * c) / n; // sine of the refracted angle
  const double ct = std::sqrt(1 - s * s);
  const double rs = (c - n * ct) / (c + n * ct);
  const double rp = (n * c - ct) / (n * c + ct);
  return 0.5 * (rs * rs + rp * rp);
}

double Schlick(double c, double n)
{
  const double f0 = std::pow((n - 1) / (n + 1), 2);
  return f0 + (1 - f0) * std::pow(1 - std::max(0.0, std::min(1.0, c)), 5);
}

const glm::dvec3 Colour(0.2, 0.3, 0.5);
const double Ka = 0.1, Kd = 0.6, Ks = 1.0, Shininess = 10;

struct Scene : MeshScene
{
  vtkNew<vtkFXFresnelEffect> Fresnel;

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetSpecularColor(1, 1, 1);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Fresnel);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, -3, 0.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  // Backlights from behind and beside the sphere, the view's rim lit: a
  // directional light and a positional one with attenuation.
  void AddBacklights()
  {
    vtkNew<vtkLight> back;
    back->SetLightTypeToSceneLight();
    back->SetPosition(0.8, 3, 1.0); // behind the sphere, up and to the right
    back->SetFocalPoint(0, 0, 0);
    this->Renderer->AddLight(back);
    vtkNew<vtkLight> point;
    point->SetLightTypeToSceneLight();
    point->SetPositional(true);
    point->SetConeAngle(180);
    point->SetPosition(-1.5, 1.5, -0.5);
    point->SetAttenuationValues(0.5, 0.2, 0.05);
    point->SetColor(1, 0.8, 0.6);
    this->Renderer->AddLight(point);
  }

  // Every covered pixel against the model with reflectance F(c, n). With
  // `bodyOpacity` (the opacity mode, one layer over black): the colour is the
  // body's times its opacity plus the highlight, the alpha 1 - (1 - a)(1 - F(N.V)).
  double Compare(const std::function<double(double c, double n)>& F, double tolerance = 1e-4,
    double bodyOpacity = -1)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    const double n = this->Fresnel->GetRefractiveIndex();
    double worst = 0;
    int covered = 0, mismatches = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          mismatches += rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0;
          return;
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        const bool front = glm::dot(ToViewNormal(hit->FaceNormal, model, camera.View), V) > 0;
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View) * (front ? 1.0 : -1.0);
        glm::dvec3 d(0.0), s(0.0);
        AddLights(lights, N, V, P, Shininess, d, s, [&](const glm::dvec3& L) {
          const glm::dvec3 H = glm::normalize(L + V);
          return F(glm::dot(V, H), n);
        });
        glm::dvec3 want = Ka * Colour + d * Kd * Colour + s * Ks;
        if (bodyOpacity >= 0)
        {
          want = bodyOpacity * (Ka * Colour + d * Kd * Colour) + s * Ks;
          const double alpha = 1 - (1 - bodyOpacity) * (1 - F(glm::dot(N, V), n));
          EXPECT_NEAR(rgba[3], alpha, tolerance) << "pixel " << x << "," << y << " alpha";
        }
        ++covered;
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(rgba[c] - want[c]));
          EXPECT_NEAR(rgba[c], want[c], tolerance) << "pixel " << x << "," << y << " channel " << c;
        }
      });
    EXPECT_GT(covered, 1000);
    EXPECT_LE(mismatches, 6) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }
};

vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}
}

TEST(FresnelEffect, TheReferenceEquationsAtTheirKnownValues)
{
  // head-on ((n - 1) / (n + 1))^2, grazing 1, no interface 0, and Brewster's
  // angle (tan = n): the p reflectance vanishes, F is half the s reflectance
  for (double n : { 1.33, 1.5, 2.4 })
  {
    EXPECT_NEAR(FresnelEquations(1.0, n), std::pow((n - 1) / (n + 1), 2), 1e-12) << n;
    EXPECT_NEAR(FresnelEquations(0.0, n), 1.0, 1e-12) << n;
    const double brewster = std::cos(std::atan(n));
    const double s = std::sqrt(1 - brewster * brewster) / n, ct = std::sqrt(1 - s * s);
    const double rs = (brewster - n * ct) / (brewster + n * ct);
    EXPECT_NEAR(FresnelEquations(brewster, n), 0.5 * rs * rs, 1e-12) << n;
  }
  EXPECT_EQ(FresnelEquations(0.3, 1.0), 0.0);
  // Schlick's error over the angle range, for the docs' table
  for (double n : { 1.0, 1.33, 1.5, 2.0, 2.4 })
  {
    double worst = 0, at = 0;
    for (int k = 0; k <= 1000; ++k)
    {
      const double c = k / 1000.0, e = std::abs(Schlick(c, n) - FresnelEquations(c, n));
      if (e > worst)
      {
        worst = e, at = std::acos(c) * 180 / glm::pi<double>();
      }
    }
    std::cout << "n = " << n << ": Schlick's largest error " << worst << " at " << at
              << " degrees\n";
  }
}

TEST(FresnelEffect, SchlickModeMatchesPhongWithSchlicksReflectance)
{
  Scene scene(Sphere(40));
  scene.AddBacklights();
  scene.Render();
  std::cout << "schlick: worst " << scene.Compare(Schlick) << "\n";
}

// Book chapter 15 (TestMultipleLights.cxx): each of twelve lights of every kind weighted by
// its own Fresnel factor
TEST(FresnelEffect, SchlickModeWithTwelveLightsOfEveryKind)
{
  Scene scene(Sphere(40));
  AddLightsOfEveryKind(scene.Renderer, 12);
  scene.Render();
  std::cout << "schlick, 12 lights: worst " << scene.Compare(Schlick) << "\n";
}

TEST(FresnelEffect, ExactModeMatchesTheFresnelEquations)
{
  for (double n : { 1.33, 1.5, 2.4 })
  {
    Scene scene(Sphere(40));
    scene.AddBacklights();
    scene.Fresnel->SetModeToExact();
    scene.Fresnel->SetRefractiveIndex(n);
    scene.Render();
    std::cout << "exact, n = " << n << ": worst " << scene.Compare(FresnelEquations) << "\n";
  }
}

TEST(FresnelEffect, TheModesDifferWhereSchlickIsOff)
{
  // Schlick against the exact equations on the same backlit sphere at n =
  // 2.4 (diamond), where the approximation is furthest off mid-range.
  Scene schlick(Sphere(40)), exact(Sphere(40));
  for (Scene* s : { &schlick, &exact })
  {
    s->AddBacklights();
    s->Fresnel->SetRefractiveIndex(2.4);
  }
  exact.Fresnel->SetModeToExact();
  schlick.Render();
  exact.Render();
  double largest = 0;
  for (size_t i = 0; i < schlick.Capture->GetRGBA().size(); ++i)
  {
    largest = std::max(largest,
      static_cast<double>(std::abs(schlick.Capture->GetRGBA()[i] - exact.Capture->GetRGBA()[i])));
  }
  EXPECT_GT(largest, 1e-3) << "the modes draw different highlights";
}

TEST(FresnelEffect, NormalIncidenceUnderTheHeadlightGivesTheHeadOnReflectance)
{
  // VTK's headlight and a parallel view: V = L = H, F = f0 everywhere, so each
  // highlight is f0 times VTK's.
  for (int mode : { vtkFXFresnelEffect::Schlick, vtkFXFresnelEffect::Exact })
  {
    Scene scene(Sphere(48));
    scene.Fresnel->SetMode(mode);
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.Render();
    const double worst =
      scene.Compare([](double, double n) { return std::pow((n - 1) / (n + 1), 2); });
    EXPECT_LT(worst, 1e-4) << mode;
  }
}

TEST(FresnelEffect, IndexOneReflectsNothingExactlyAndSchlickStillDoes)
{
  Scene exact(Sphere(48)), schlick(Sphere(48));
  for (Scene* s : { &exact, &schlick })
  {
    s->AddBacklights();
    s->Fresnel->SetRefractiveIndex(1.0);
  }
  exact.Fresnel->SetModeToExact();
  exact.Render();
  schlick.Render();
  exact.Compare([](double, double) { return 0.0; }); // no highlight at all
  schlick.Compare(Schlick);                          // (1 - V.H)^5: Schlick's known error at n = 1
}

TEST(FresnelEffect, AHugeIndexAndDegenerateNormalsStayFinite)
{
  {
    Scene scene(Sphere(48));
    scene.AddBacklights();
    scene.Fresnel->SetModeToExact();
    scene.Fresnel->SetRefractiveIndex(100); // F close to 1 everywhere
    scene.Render();
    scene.Compare(FresnelEquations);
  }
  auto mesh = Sphere(24);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); i += 2)
  {
    normals->SetTuple3(i, i % 4 ? std::numeric_limits<double>::quiet_NaN() : 0.0, 0, 0);
  }
  for (int mode : { vtkFXFresnelEffect::Schlick, vtkFXFresnelEffect::Exact })
  {
    Scene scene(mesh);
    scene.AddBacklights();
    scene.Fresnel->SetMode(mode);
    scene.Fresnel->AffectsOpacityOn();
    scene.Actor->GetProperty()->SetOpacity(0.4);
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u) << mode;
  }
}

TEST(FresnelEffect, OpacityGrowsWithTheReflectanceAtTheViewAngle)
{
  // unlit white over black, back faces culled: alpha is alpha', red the body
  // seen through its own opacity (an unlit surface reflects no light)
  for (int mode : { vtkFXFresnelEffect::Schlick, vtkFXFresnelEffect::Exact })
  {
    Scene scene(Sphere(40));
    vtkProperty* p = scene.Actor->GetProperty();
    p->SetColor(1, 1, 1);
    p->SetAmbient(0);
    p->SetDiffuse(1);
    p->LightingOff();
    p->SetOpacity(0.3);
    p->BackfaceCullingOn();
    scene.Fresnel->SetMode(mode);
    scene.Fresnel->AffectsOpacityOn();
    scene.Render();
    const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
    const glm::dmat4 model = ToGLM(scene.Actor->GetMatrix());
    auto F = mode == vtkFXFresnelEffect::Exact ? FresnelEquations : Schlick;
    int covered = 0;
    double rim = 0;
    ForEachPixel(camera, scene.Mesh, model, scene.Width, scene.Height, scene.Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          return;
        }
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        const double alpha =
          1 - (1 - 0.3) * (1 - F(glm::dot(N, camera.ToViewer(hit->Position)), 1.5));
        EXPECT_NEAR(rgba[3], alpha, 1e-4) << x << "," << y;
        EXPECT_NEAR(rgba[0], 0.3, 1e-4) << x << "," << y;
        rim = std::max(rim, static_cast<double>(rgba[3]));
        ++covered;
      });
    EXPECT_GT(covered, 1000);
    EXPECT_GT(rim, 0.6) << "grazing views are nearly opaque";
  }
}

TEST(FresnelEffect, InTheOpacityModeTheHighlightIsNotAttenuated)
{
  // a translucent backlit sphere, one layer: body x opacity + highlight, and
  // alpha' from F(N.V), for both modes
  for (int mode : { vtkFXFresnelEffect::Schlick, vtkFXFresnelEffect::Exact })
  {
    Scene scene(Sphere(40));
    scene.AddBacklights();
    scene.Actor->GetProperty()->SetOpacity(0.3);
    scene.Actor->GetProperty()->BackfaceCullingOn();
    scene.Fresnel->SetMode(mode);
    scene.Fresnel->AffectsOpacityOn();
    scene.Render();
    scene.Compare(mode == vtkFXFresnelEffect::Exact ? FresnelEquations : Schlick, 1e-4, 0.3);
  }
}

TEST(FresnelEffect, IdleWithoutLightingOrSpecularUnlessItChangesOpacity)
{
  vtkNew<vtkActor> actor;
  vtkNew<vtkFXFresnelEffect> fresnel;
  actor->GetProperty()->SetSpecular(0.5);
  EXPECT_FALSE(fresnel->IsIdle(actor)) << "lit with specular: active";
  actor->GetProperty()->SetSpecular(0.0);
  EXPECT_TRUE(fresnel->IsIdle(actor));
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->LightingOff();
  EXPECT_TRUE(fresnel->IsIdle(actor));
  fresnel->AffectsOpacityOn();
  EXPECT_FALSE(fresnel->IsIdle(actor));
  fresnel->SetRefractiveIndex(0.5); // clamped
  fresnel->SetModeToExact();
  std::ostringstream out;
  fresnel->Print(out);
  for (const char* line :
    { "Mode: exact", "RefractiveIndex: 1", "AffectsOpacity: On", "Enabled: On" })
  {
    EXPECT_NE(out.str().find(line), std::string::npos) << line << " in\n" << out.str();
  }
}
