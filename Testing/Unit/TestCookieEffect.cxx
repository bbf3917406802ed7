// vtkFXCookieEffect against a CPU model (GLM, double precision) at every covered pixel: the
// light's frame built here from its position, focal point and the effect's Up (not read from
// the effect), the book's projective lookup q.xy / q.w + 0.5, GL's bilinear read of the map
// (repeating for a directional light, clamped and cut at the edges for a spot), and VTK's
// Phong model with that light's colour times t.rgb * t.a; the refusals and the extremes.
#include "vtkFXCookieEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyDataNormals.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.9, 0.85, 1.0), SpecularColour(1.0, 0.9, 0.7);
const double Ka = 0.1, Kd = 0.8, Ks = 0.4, Shininess = 20;

/// A cookie with colour and alpha that vary smoothly and do not repeat within the tile, so a
/// mirrored, turned or shifted frame shows.
glm::dvec4 CookieTexels(double s, double t)
{
  return { 0.55 + 0.4 * std::cos(2 * M_PI * s), 0.5 + 0.35 * std::sin(2 * M_PI * t + 0.4),
    0.3 + 0.6 * s * t, 0.35 + 0.6 * std::sin(M_PI * s) * (0.4 + 0.6 * t) };
}

/// A 4 x 4 plane in z = 0, finely cut (a spot's cone edge falls inside triangles).
vtkSmartPointer<vtkPolyData> Plane()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2, -2, 0);
  plane->SetPoint1(2, -2, 0);
  plane->SetPoint2(-2, 2, 0);
  plane->SetResolution(16, 16);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(plane->GetOutputPort());
  normals->Update();
  return normals->GetOutput();
}

/// The light's frame, world to light (q = M P), built as the class documents it.
glm::dmat4 Frame(vtkLight* light, const glm::dvec3& upIn, double size)
{
  double p[3], f[3];
  light->GetTransformedPosition(p);
  light->GetTransformedFocalPoint(f);
  const glm::dvec3 P(p[0], p[1], p[2]), F(f[0], f[1], f[2]);
  const glm::dvec3 w = glm::normalize(F - P);
  glm::dvec3 v = upIn - glm::dot(upIn, w) * w;
  if (glm::length(v) <= 1e-6 * glm::length(upIn))
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      glm::dvec3 e(0.0);
      e[axis] = 1;
      v = e - glm::dot(e, w) * w;
      if (glm::length(v) > 1e-6)
      {
        break;
      }
    }
  }
  v = glm::normalize(v);
  const glm::dvec3 u = glm::cross(w, v);
  const bool spot = light->GetPositional() && light->GetConeAngle() < 90;
  const double k = spot ? 1 / (2 * std::tan(glm::radians(light->GetConeAngle()))) : 1 / size;
  const glm::dvec3 o = spot ? P : F;
  glm::dmat4 m(0.0); // columns in GLM: m[column][row]
  for (int c = 0; c < 3; ++c)
  {
    m[c][0] = k * u[c];
    m[c][1] = k * v[c];
    m[c][2] = w[c];
    m[c][3] = spot ? w[c] : 0.0;
  }
  m[3][0] = -k * glm::dot(u, o);
  m[3][1] = -k * glm::dot(v, o);
  m[3][2] = -glm::dot(w, o);
  m[3][3] = spot ? -glm::dot(w, P) : 1.0;
  return m;
}

struct Scene : MeshScene
{
  vtkNew<vtkFXCookieEffect> Effect;
  vtkSmartPointer<vtkImageData> Map = MakeImage(40, 32, VTK_FLOAT, CookieTexels, 4);

  explicit Scene(int width = 96, int height = 80)
    : MeshScene(Plane(), width, height)
  {
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    p->SetSpecularColor(SpecularColour.x, SpecularColour.y, SpecularColour.z);
    this->Effect->SetFilterToLinear();
    this->Effect->SetImage(this->Map);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.4, -3.2, 3.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  vtkLight* AddLight(const glm::dvec3& position, const glm::dvec3& focal, bool positional,
    double cone = 180, const glm::dvec3& colour = glm::dvec3(1.0))
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(position.x, position.y, position.z);
    light->SetFocalPoint(focal.x, focal.y, focal.z);
    light->SetColor(colour.x, colour.y, colour.z);
    light->SetPositional(positional);
    light->SetConeAngle(cone);
    light->SetExponent(1.5);
    this->Renderer->AddLight(light);
    return light;
  }

  void Add(vtkFXCookieEffect* effect = nullptr)
  {
    vtkFXEffectStack::For(this->Actor)->AddEffect(effect ? effect : this->Effect.Get());
  }

  /// The cookie's factor for `light` at world point X, as the class documents it.
  static glm::dvec3 Factor(
    vtkLight* light, const glm::dvec3& up, double size, const MapModel& map, const glm::dvec3& X)
  {
    const glm::dvec4 q = Frame(light, up, size) * glm::dvec4(X, 1.0);
    const glm::dvec2 uv = glm::dvec2(q.x, q.y) / q.w + 0.5;
    const bool spot = light->GetPositional() && light->GetConeAngle() < 90;
    if (spot && !(q.w > 0 && uv.x >= 0 && uv.y >= 0 && uv.x <= 1 && uv.y <= 1))
    {
      return glm::dvec3(0.0);
    }
    const glm::dvec4 t = map.Bilinear4(uv);
    return glm::dvec3(t) * t.w;
  }

  /// Every covered pixel against the model, each light's colour times `factor(i, X)` (i in
  /// the renderer's switched-on lights); the worst channel difference. `edges`: the pixels
  /// allowed beyond `tolerance` (a spot's cut where float and double disagree on a side).
  double Compare(const std::function<glm::dvec3(size_t, const glm::dvec3&)>& factor,
    double tolerance, int edges = 0)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    double worst = 0;
    int covered = 0, mismatches = 0, beyond = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit || rgba[3] == 0.0f)
        {
          mismatches += !hit ? (rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0) : 1;
          return;
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        std::vector<LightModel> shaped = lights;
        for (size_t i = 0; i < shaped.size(); ++i)
        {
          shaped[i].Color *= factor(i, hit->Position);
        }
        glm::dvec3 d(0.0), s(0.0);
        AddLights(shaped, N, V, P, Shininess, d, s);
        const glm::dvec3 want = (Ka + Kd * d) * Colour + Ks * SpecularColour * s;
        ++covered;
        double off = 0;
        for (int c = 0; c < 3; ++c)
        {
          off = std::max(off, std::abs(rgba[c] - want[c]));
        }
        if (off > tolerance)
        {
          ++beyond;
          if (beyond <= 8)
          {
            std::cout << "  pixel " << x << "," << y << " off by " << off << "\n";
          }
          return;
        }
        worst = std::max(worst, off);
      });
    EXPECT_LE(beyond, edges) << "pixels beyond " << tolerance;
    EXPECT_GT(covered, this->Width * this->Height / 4);
    EXPECT_LE(mismatches, 4) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }

  /// The model with the effect's cookie on `light` (the renderer's switched-on light `index`).
  double CompareCookie(vtkLight* light, size_t index, double tolerance, int edges = 0)
  {
    MapModel map(this->Map, true);
    const bool spot = light->GetPositional() && light->GetConeAngle() < 90;
    map.ClampS = spot;
    map.RepeatT = !spot;
    const double* u = this->Effect->GetUp();
    const glm::dvec3 up(u[0], u[1], u[2]);
    const double size = this->Effect->GetSize();
    return this->Compare(
      [&](size_t i, const glm::dvec3& X) {
        return i == index ? Factor(light, up, size, map, X) : glm::dvec3(1.0);
      },
      tolerance, edges);
  }
};
}

//------------------------------------------------------------------------------
TEST(CookieEffect, DirectionalCookieRepeatsAcrossTheLight)
{
  Scene scene;
  vtkLight* light = scene.AddLight({ 0.6, -0.4, 2.0 }, { 0.1, 0.2, 0 }, false);
  scene.Effect->SetSize(1.3); // the plane holds about three tiles each way
  scene.Effect->SetUp(0.2, 1, 0.1);
  scene.Add();
  scene.Render();
  const double worst = scene.CompareCookie(light, 0, 2e-5);
  std::cout << "directional cookie: worst " << worst << "\n";
}

TEST(CookieEffect, SpotCookieSpansTheConeAndNothingOutside)
{
  Scene scene;
  // a wide spot, so that its square map's edges (inside the cone's circle along u and v) show
  vtkLight* light = scene.AddLight({ 0.3, 0.2, 2.2 }, { 0, 0, 0 }, true, 35);
  scene.AddLight({ -1, -1, 3 }, { 0, 0, 0 }, false, 180, { 0.3, 0.3, 0.3 }); // a dim fill
  scene.Effect->SetLight(light);
  scene.Add();
  scene.Render();
  // the cone's and the map's edges cut through triangles: pixel centres on them may land on
  // either side in float
  const double worst = scene.CompareCookie(light, 0, 2e-5, 12);
  std::cout << "spot cookie: worst " << worst << "\n";
}

TEST(CookieEffect, TheKeyLightByDefaultAndALightByItsIndex)
{
  Scene scene;
  scene.AddLight({ -1, 0.5, 3 }, { 0, 0, 0 }, false, 180, { 0.4, 0.4, 0.4 });
  vtkLight* key = scene.AddLight({ 0.5, -0.5, 2 }, { 0, 0, 0 }, false);
  scene.Add(); // LightIndex -1: the brighter, the second
  scene.Render();
  EXPECT_LE(scene.CompareCookie(key, 1, 2e-5), 2e-5);
  scene.Effect->SetLightIndex(0);
  scene.Render();
  vtkLight* first = static_cast<vtkLight*>(scene.Renderer->GetLights()->GetItemAsObject(0));
  EXPECT_LE(scene.CompareCookie(first, 0, 2e-5), 2e-5);
}

TEST(CookieEffect, TwoCookiesOnTwoLightsBothTakeEffect)
{
  Scene scene;
  vtkLight* a = scene.AddLight({ 0.6, -0.4, 2.0 }, { 0, 0, 0 }, false, 180, { 0.7, 0.6, 0.5 });
  vtkLight* b = scene.AddLight({ -0.3, 0.4, 2.5 }, { 0, 0, 0 }, true, 40, { 0.5, 0.6, 0.7 });
  vtkNew<vtkFXCookieEffect> second;
  second->SetFilterToLinear();
  vtkSmartPointer<vtkImageData> other = MakeImage(16, 24, VTK_FLOAT,
    [](double s, double t) { return glm::dvec3(0.3 + 0.7 * t, 0.9 - 0.5 * s, 0.6); });
  second->SetImage(other);
  scene.Effect->SetLight(a);
  scene.Effect->SetSize(0.9);
  second->SetLight(b);
  scene.Add();
  scene.Add(second);
  scene.Render();
  MapModel mapA(scene.Map, true), mapB(other, false);
  mapB.ClampS = true;
  const glm::dvec3 up(0, 1, 0);
  const double worst = scene.Compare(
    [&](size_t i, const glm::dvec3& X) {
      return i == 0 ? Scene::Factor(a, up, 0.9, mapA, X) : Scene::Factor(b, up, 1.0, mapB, X);
    },
    2e-5, 12);
  std::cout << "two cookies: worst " << worst << "\n";
}

TEST(CookieEffect, TheFrameIsTheModelsFrame)
{
  vtkNew<vtkFXCookieEffect> effect;
  vtkNew<vtkLight> light;
  light->SetPosition(1, 2, 3);
  light->SetFocalPoint(-0.5, 0.25, 0);
  vtkNew<vtkMatrix4x4> frame;
  for (const bool spot : { false, true })
  {
    light->SetPositional(spot);
    light->SetConeAngle(spot ? 25 : 180);
    effect->SetSize(2.5);
    ASSERT_TRUE(effect->GetLightFrame(light, frame));
    const glm::dmat4 want = Frame(light, glm::dvec3(0, 1, 0), 2.5), got = ToGLM(frame);
    for (int c = 0; c < 4; ++c)
    {
      for (int r = 0; r < 4; ++r)
      {
        EXPECT_NEAR(got[c][r], want[c][r], 1e-12) << "spot " << spot << " at " << r << "," << c;
      }
    }
  }
  // the map's orientation, seen from the light: straight down with +y up, +u is +x
  light->SetPositional(false);
  light->SetPosition(0, 0, 5);
  light->SetFocalPoint(0, 0, 0);
  effect->SetSize(2);
  ASSERT_TRUE(effect->GetLightFrame(light, frame));
  const double X[4] = { 0.5, -0.25, 0, 1 };
  double q[4];
  frame->MultiplyPoint(X, q);
  EXPECT_NEAR(q[0] / q[3] + 0.5, 0.75, 1e-12);
  EXPECT_NEAR(q[1] / q[3] + 0.5, 0.375, 1e-12);
  // Up along the light: the first axis across it
  effect->SetUp(0, 0, 1);
  ASSERT_TRUE(effect->GetLightFrame(light, frame));
  EXPECT_NEAR(frame->GetElement(1, 0), 0.5, 1e-12) << "v = +x / size";
}

TEST(CookieEffect, RefusalsLeaveVTKsLighting)
{
  Scene scene;
  vtkLight* light = scene.AddLight({ 0.3, 0.2, 2.2 }, { 0, 0, 0 }, true, 180); // a point light
  scene.Effect->SetLight(light);
  scene.Add();
  {
    CapturedMessages messages;
    scene.Render();
    EXPECT_EQ(messages.Errors(), 1) << messages.Text();
    EXPECT_NE(messages.Text().find("cookie on vtkOpenGLActor"), std::string::npos)
      << messages.Text();
    EXPECT_NE(
      messages.Text().find("a cookie needs a directional or a spot light"), std::string::npos)
      << messages.Text();
    scene.Render();
    EXPECT_EQ(messages.Errors(), 1) << "said once";
  }
  auto none = [](size_t, const glm::dvec3&) { return glm::dvec3(1.0); };
  EXPECT_LE(scene.Compare(none, 2e-5), 2e-5) << "VTK's lighting, the cookie left out";
  // a light index past the renderer's lights
  scene.Effect->SetLight(nullptr);
  scene.Effect->SetLightIndex(3);
  {
    CapturedMessages messages;
    scene.Render();
    EXPECT_NE(
      messages.Text().find("LightIndex 3 is past the renderer's 1 lights"), std::string::npos)
      << messages.Text();
  }
  // a spot, switched off: a warning
  light->SetConeAngle(30);
  scene.Effect->SetLight(light);
  scene.AddLight({ -1, -1, 3 }, { 0, 0, 0 }, false);
  light->SwitchOff();
  {
    CapturedMessages messages;
    scene.Render();
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
    EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
    EXPECT_NE(messages.Text().find("its light is switched off"), std::string::npos);
  }
  EXPECT_LE(scene.Compare(none, 2e-5), 2e-5);
  // bad Up: an error naming the parameter, the value kept
  {
    CapturedMessages messages;
    scene.Effect->SetUp(0, 0, 0);
    scene.Effect->SetUp(std::nan(""), 1, 0);
    EXPECT_EQ(messages.Errors(), 2);
    EXPECT_NE(messages.Text().find("cookie: up must be a finite direction"), std::string::npos);
    EXPECT_EQ(scene.Effect->GetUp()[1], 1.0);
  }
}

TEST(CookieEffect, IdleWhenUnlitOrWithoutAMap)
{
  Scene scene;
  scene.AddLight({ 0.6, -0.4, 2.0 }, { 0, 0, 0 }, false);
  EXPECT_FALSE(scene.Effect->IsIdle(scene.Actor));
  scene.Actor->GetProperty()->LightingOff();
  EXPECT_NE(scene.Effect->GetIdleReason(scene.Actor).find("lighting is off"), std::string::npos);
  scene.Actor->GetProperty()->LightingOn();
  vtkNew<vtkFXCookieEffect> empty;
  EXPECT_NE(empty->GetIdleReason(scene.Actor).find("it has no map"), std::string::npos)
    << empty->GetIdleReason(scene.Actor);
}

TEST(CookieEffect, ExtremesStayFinite)
{
  // tiny and huge tiles, a needle and a nearly flat spot, a grazing light, a 1 x 1 map
  for (const double size : { 1e-6, 1e6 })
  {
    Scene scene(48, 40);
    vtkLight* light = scene.AddLight({ 0.6, -0.4, 2.0 }, { 0, 0, 0 }, false);
    scene.Effect->SetSize(size);
    scene.Add();
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u) << "size " << size;
    if (size > 1)
    {
      EXPECT_LE(scene.CompareCookie(light, 0, 2e-5), 2e-5) << "one texel over the plane";
    }
  }
  for (const double cone : { 0.5, 89.9 })
  {
    Scene scene(48, 40);
    vtkLight* light = scene.AddLight({ 0.3, 0.2, 2.2 }, { 0, 0, 0 }, true, cone);
    scene.Add();
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u) << "cone " << cone;
    scene.CompareCookie(light, 0, 2e-5, cone < 1 ? 12 : 40); // the cut's edge pixels
  }
  {
    Scene scene(48, 40);
    vtkLight* light = scene.AddLight({ 5, 0, 1e-4 }, { 0, 0, 0 }, false); // grazing
    scene.Add();
    scene.Render();
    EXPECT_LE(scene.CompareCookie(light, 0, 5e-5), 5e-5);
  }
  {
    Scene scene(48, 40);
    scene.Map = MakeImage(
      1, 1, VTK_FLOAT, [](double, double) { return glm::dvec4(0.5, 0.25, 1.0, 0.8); }, 4);
    scene.Effect->SetImage(scene.Map);
    vtkLight* light = scene.AddLight({ 0.6, -0.4, 2.0 }, { 0, 0, 0 }, false);
    scene.Add();
    scene.Render();
    EXPECT_LE(scene.CompareCookie(light, 0, 2e-5), 2e-5) << "one colour: 0.4, 0.2, 0.8";
  }
}
