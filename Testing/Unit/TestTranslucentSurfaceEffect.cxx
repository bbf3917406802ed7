// vtkFXTranslucentSurfaceEffect against a CPU model (GLM, double precision)
// at every covered pixel of an open half sphere whose both sides are in view,
// lit from in front and from behind: VTK's Phong model plus the book's
// diffuse and forward-scattered translucency of every light behind the side
// seen; after vtkFXTwoSidedLightingEffect it adds exactly that to the
// two-sided picture; and the extremes.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXTranslucentSurfaceEffect.h"
#include "vtkFXTwoSidedLightingEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <sstream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.3, 0.6, 0.2);
const double Ka = 0.1, Kd = 0.7, Ks = 0.2, Shininess = 20;
const glm::dvec3 DiffuseTranslucent(0.5, 0.9, 0.3), ForwardTranslucent(1.0, 0.95, 0.6);

vtkSmartPointer<vtkPolyData> HalfSphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetEndTheta(180); // open towards -y: the inside (back faces) shows
  sphere->Update();
  return sphere->GetOutput();
}

// The book's transmitted light of every light behind the side seen.
void AddTranslucency(const std::vector<LightModel>& lights, const glm::dvec3& N,
  const glm::dvec3& V, const glm::dvec3& P, double sharpness, glm::dvec3& dt, glm::dvec3& ft)
{
  for (const LightModel& l : lights)
  {
    glm::dvec3 L;
    const double a = l.Towards(P, L);
    const double nl = glm::dot(N, L);
    if (nl <= 0)
    {
      dt += a * -nl * l.Color;
      ft += a * SpecularFactor(std::max(0.0, -glm::dot(L, V)), sharpness) * l.Color;
    }
  }
}

struct Scene : MeshScene
{
  vtkNew<vtkFXTranslucentSurfaceEffect> Translucent;

  explicit Scene(vtkPolyData* mesh, int width = 80, int height = 64)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    this->Translucent->SetDiffuseTranslucentColor(
      DiffuseTranslucent.x, DiffuseTranslucent.y, DiffuseTranslucent.z);
    this->Translucent->SetForwardTranslucentColor(
      ForwardTranslucent.x, ForwardTranslucent.y, ForwardTranslucent.z);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.9, -1.6, 1.1); // into the open half: outside and inside in view
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  // A key light in front, a directional light and an attenuated positional
  // light behind the shell (for the inside they are the other way round).
  void AddLights()
  {
    vtkNew<vtkLight> key;
    key->SetLightTypeToSceneLight();
    key->SetPosition(1, -2, 2);
    key->SetFocalPoint(0, 0, 0);
    key->SetIntensity(0.5);
    this->Renderer->AddLight(key);
    vtkNew<vtkLight> back;
    back->SetLightTypeToSceneLight();
    back->SetPosition(-0.5, 3, 0.6);
    back->SetFocalPoint(0, 0, 0);
    this->Renderer->AddLight(back);
    vtkNew<vtkLight> lamp;
    lamp->SetLightTypeToSceneLight();
    lamp->SetPositional(true);
    lamp->SetConeAngle(180);
    lamp->SetPosition(0.6, 1.4, -0.8);
    lamp->SetAttenuationValues(0.4, 0.3, 0.1);
    lamp->SetColor(1, 0.7, 0.5);
    this->Renderer->AddLight(lamp);
  }

  // Every covered pixel against `want(N seen, V, P, lights)`.
  double Compare(const std::function<glm::dvec3(const glm::dvec3&, const glm::dvec3&,
                   const glm::dvec3&, const std::vector<LightModel>&)>& want,
    double tolerance = 1e-4, const std::vector<float>* minus = nullptr)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    double worst = 0;
    int covered = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          return;
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        const bool front = glm::dot(ToViewNormal(hit->FaceNormal, model, camera.View), V) > 0;
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View) * (front ? 1.0 : -1.0);
        const glm::dvec3 expected = want(N, V, P, lights);
        ++covered;
        for (int c = 0; c < 3; ++c)
        {
          const double got =
            rgba[c] - (minus ? (*minus)[4 * (static_cast<size_t>(y) * this->Width + x) + c] : 0.0);
          worst = std::max(worst, std::abs(got - expected[c]));
          EXPECT_NEAR(got, expected[c], tolerance) << "pixel " << x << "," << y << " channel " << c;
        }
      });
    EXPECT_GT(covered, 1000);
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }
};
}

namespace
{
// Renders the translucent surface, then every pixel against Phong plus the light coming through;
// the most light that came through a pixel.
double ExpectPhongAndTransmitted(Scene& scene)
{
  vtkFXEffectStack::For(scene.Actor)->AddEffect(scene.Translucent);
  scene.Render();
  double transmitted = 0;
  const double worst = scene.Compare([&](const glm::dvec3& N, const glm::dvec3& V,
                                       const glm::dvec3& P, const std::vector<LightModel>& lights) {
    glm::dvec3 d(0.0), s(0.0), dt(0.0), ft(0.0);
    AddLights(lights, N, V, P, Shininess, d, s);
    AddTranslucency(lights, N, V, P, 10, dt, ft);
    transmitted =
      std::max(transmitted, glm::length(dt * DiffuseTranslucent + ft * ForwardTranslucent));
    return Ka * Colour + d * Kd * Colour + s * Ks * Colour + dt * DiffuseTranslucent +
      ft * ForwardTranslucent;
  });
  std::cout << scene.Renderer->GetLights()->GetNumberOfItems() << " lights: worst " << worst
            << "\n";
  return transmitted;
}
}

TEST(TranslucentSurfaceEffect, BothSidesShowTheLightFromBehind)
{
  Scene scene(HalfSphere(40));
  scene.AddLights();
  EXPECT_GT(ExpectPhongAndTransmitted(scene), 0.5) << "the scene has light coming through";
}

// Book chapter 15 (TestMultipleLights.cxx): twelve lights of every kind, each seen through
TEST(TranslucentSurfaceEffect, TwelveLightsOfEveryKindShowThrough)
{
  Scene scene(HalfSphere(40));
  AddLightsOfEveryKind(scene.Renderer, 12);
  EXPECT_GT(ExpectPhongAndTransmitted(scene), 0.05) << "the scene has light coming through";
}

TEST(TranslucentSurfaceEffect, AfterTwoSidedLightingItAddsTheTransmittedLight)
{
  // the two-sided picture alone, then with the translucency after it: the
  // difference is the transmitted light at every pixel
  Scene twoSided(HalfSphere(40)), both(HalfSphere(40));
  for (Scene* s : { &twoSided, &both })
  {
    s->AddLights();
    vtkNew<vtkProperty> back;
    back->SetColor(0.8, 0.5, 0.1);
    vtkNew<vtkFXTwoSidedLightingEffect> sides;
    sides->SetBackProperty(back);
    vtkFXEffectStack::For(s->Actor)->AddEffect(sides);
  }
  both.Translucent->SetSharpness(3);
  vtkFXEffectStack::For(both.Actor)->AddEffect(both.Translucent);
  twoSided.Render();
  both.Render();
  const std::vector<float> alone = twoSided.Capture->GetRGBA();
  both.Compare(
    [&](const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& P,
      const std::vector<LightModel>& lights) {
      glm::dvec3 dt(0.0), ft(0.0);
      AddTranslucency(lights, N, V, P, 3, dt, ft);
      return dt * DiffuseTranslucent + ft * ForwardTranslucent;
    },
    1e-4, &alone);
}

TEST(TranslucentSurfaceEffect, TheHeadlightTransmitsOnlyWhereANormalTurnsAway)
{
  // VTK's headlight is at the viewer: it lights the side seen, and transmits
  // only where an interpolated normal turns away from the viewer (near the
  // silhouette of a coarse mesh); the model holds there too
  Scene scene(HalfSphere(12));
  vtkFXEffectStack::For(scene.Actor)->AddEffect(scene.Translucent);
  scene.Render();
  int transmitting = 0;
  scene.Compare([&](const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& P,
                  const std::vector<LightModel>& lights) {
    glm::dvec3 d(0.0), s(0.0), dt(0.0), ft(0.0);
    AddLights(lights, N, V, P, Shininess, d, s);
    AddTranslucency(lights, N, V, P, 10, dt, ft);
    transmitting += glm::length(dt) > 0 ? 1 : 0;
    return Ka * Colour + d * Kd * Colour + s * Ks * Colour + dt * DiffuseTranslucent +
      ft * ForwardTranslucent;
  });
  std::cout << transmitting << " pixels where the headlight is behind the interpolated normal\n";
}

TEST(TranslucentSurfaceEffect, ExtremesStayFinite)
{
  // sharpness 0 (0^0 = 1: forward scattering over the whole back) and 1e4;
  // zero and NaN normals
  for (double sharpness : { 0.0, 1e4 })
  {
    Scene scene(HalfSphere(32));
    scene.AddLights();
    scene.Translucent->SetSharpness(sharpness);
    vtkFXEffectStack::For(scene.Actor)->AddEffect(scene.Translucent);
    scene.Render();
    scene.Compare([&](const glm::dvec3& N, const glm::dvec3& V, const glm::dvec3& P,
                    const std::vector<LightModel>& lights) {
      glm::dvec3 d(0.0), s(0.0), dt(0.0), ft(0.0);
      AddLights(lights, N, V, P, Shininess, d, s);
      AddTranslucency(lights, N, V, P, sharpness, dt, ft);
      return Ka * Colour + d * Kd * Colour + s * Ks * Colour + dt * DiffuseTranslucent +
        ft * ForwardTranslucent;
    });
  }
  auto mesh = HalfSphere(24);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); i += 2)
  {
    normals->SetTuple3(i, i % 4 ? std::numeric_limits<double>::quiet_NaN() : 0.0, 0, 0);
  }
  Scene scene(mesh);
  scene.AddLights();
  vtkFXEffectStack::For(scene.Actor)->AddEffect(scene.Translucent);
  scene.Render();
  EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
}

TEST(TranslucentSurfaceEffect, IdleUnlitAndBadColoursAreErrors)
{
  vtkNew<vtkActor> actor;
  vtkNew<vtkFXTranslucentSurfaceEffect> translucent;
  EXPECT_FALSE(translucent->IsIdle(actor));
  actor->GetProperty()->LightingOff();
  EXPECT_TRUE(translucent->IsIdle(actor));
  CapturedMessages messages;
  translucent->SetDiffuseTranslucentColor(-1, 0, 0);
  translucent->SetForwardTranslucentColor(0, std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(messages.Errors(), 2) << messages.Text();
  EXPECT_NE(messages.Text().find("translucent-surface: DiffuseTranslucentColor (-1, 0, 0)"),
    std::string::npos)
    << messages.Text();
  EXPECT_EQ(translucent->GetDiffuseTranslucentColor()[0], 1.0);
  translucent->SetSharpness(-3); // clamped
  std::ostringstream out;
  translucent->Print(out);
  for (const char* line : { "DiffuseTranslucentColor: 1, 1, 1", "ForwardTranslucentColor: 1, 1, 1",
         "Sharpness: 0", "Enabled: On" })
  {
    EXPECT_NE(out.str().find(line), std::string::npos) << line << " in\n" << out.str();
  }
}
