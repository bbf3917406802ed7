// vtkFXAttenuationMapEffect against a CPU model (GLM, double precision) at every covered
// pixel: the distance from the light in view coordinates, GL's bilinear read of the map at
// (d / Range, 1/2) clamped at both ends, times VTK's own attenuation and cone, in VTK's Phong
// model; a map sampled from VTK's 1 / (a + b d + c d^2) against VTK's formula, within the
// error bound of linear interpolation at each resolution; the refusals and the extremes.
#include "vtkFXAttenuationMapEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkLight.h>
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

/// A coloured ramp over distance that is not monotonic, so a reversed or shifted lookup shows.
glm::dvec3 Ramp(double s, double)
{
  return { 1.0 - 0.8 * s, 0.6 + 0.35 * std::cos(3 * s), 0.9 * (1 - s) * (1 - s) + 0.05 };
}

struct Scene : MeshScene
{
  vtkNew<vtkFXAttenuationMapEffect> Effect;
  vtkSmartPointer<vtkImageData> Map = MakeImage(48, 1, VTK_FLOAT, Ramp);
  vtkNew<vtkLight> Light;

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
    this->Effect->SetImage(this->Map);
    this->Effect->SetRange(3.0);
    this->Light->SetLightTypeToSceneLight();
    this->Light->SetPosition(0.4, -0.3, 0.9);
    this->Light->SetFocalPoint(0, 0, 0);
    this->Light->SetPositional(true);
    this->Renderer->AddLight(this->Light);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.4, -3.2, 3.4);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  void Add() { vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect); }

  /// Every covered pixel against the model, the light's colour times `factor(d)` (d its
  /// distance from the light); the worst channel difference.
  double Compare(const std::function<glm::dvec3(double)>& factor, double tolerance)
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
        shaped[0].Color *= factor(glm::length(P - lights[0].Position));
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
    EXPECT_EQ(beyond, 0) << "pixels beyond " << tolerance;
    EXPECT_GT(covered, this->Width * this->Height / 4);
    EXPECT_LE(mismatches, 4) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }

  /// The model with the effect's map (clamped both ways) over its Range.
  double CompareMap(double tolerance)
  {
    MapModel map(this->Map);
    map.ClampS = true;
    const double range = this->Effect->GetRange();
    return this->Compare(
      [&](double d) { return map.Bilinear(glm::dvec2(std::min(1.0, d / range), 0.5)); }, tolerance);
  }
};
}

//------------------------------------------------------------------------------
TEST(AttenuationMapEffect, TheMapOverDistanceAlone)
{
  Scene scene; // the light's own attenuation VTK's default, 1
  scene.Add();
  scene.Render();
  const double worst = scene.CompareMap(2e-5);
  std::cout << "the map alone: worst " << worst << "\n";
}

TEST(AttenuationMapEffect, TimesVTKsAttenuationAndCone)
{
  Scene scene;
  scene.Light->SetAttenuationValues(0.5, 0.3, 0.2);
  scene.Light->SetConeAngle(50);
  scene.Light->SetExponent(2);
  scene.Add();
  scene.Render();
  const double worst = scene.CompareMap(2e-5);
  std::cout << "the map, VTK's attenuation and cone: worst " << worst << "\n";
}

TEST(AttenuationMapEffect, AMapSampledFromVTKsFormulaIsWithinLinearInterpolationsBound)
{
  // VTK's quadratic attenuation as a table of n texels over [0, R], read bilinearly: off the
  // formula by at most h^2 / 8 max|f''| inside (h = R / n), and by the slope times h / 2 in the
  // first and last half texel (clamped)
  const double a = 0.4, b = 0.5, c = 0.8, range = 4;
  auto f = [&](double d) { return 1 / (a + b * d + c * d * d); };
  // f'' = (2 (b + 2 c d)^2 / q - 2 c) / q^2, largest at d = 0 here
  auto f2 = [&](double d) {
    const double q = a + b * d + c * d * d, q1 = b + 2 * c * d;
    return std::abs((2 * q1 * q1 / q - 2 * c) / (q * q));
  };
  std::cout << "texels  worst colour error  bound\n";
  for (const int n : { 16, 64, 256 })
  {
    Scene scene;
    scene.Map =
      MakeImage(n, 1, VTK_FLOAT, [&](double s, double) { return glm::dvec3(f(s * range)); });
    scene.Effect->SetImage(scene.Map);
    scene.Effect->SetRange(range);
    scene.Add();
    scene.Render();
    // against the formula itself (the light's colour and Kd times the factor's error bound)
    // the plane's points are 0.9 from the light or more (its height), never in the clamped
    // half texel: f'' over the texels they read
    const double h = range / n;
    double curvature = 0;
    for (double d = 0.9 - h; d <= range; d += h / 16)
    {
      curvature = std::max(curvature, f2(d));
    }
    const double bound = h * h / 8 * curvature * (Kd + Ks) + 2e-5;
    const double worst = scene.Compare([&](double d) { return glm::dvec3(f(d)); }, bound);
    std::cout << "  " << n << "  " << worst << "  " << bound << "\n";
  }
}

TEST(AttenuationMapEffect, DirectionalLightsAreRefused)
{
  Scene scene;
  scene.Light->SetPositional(false);
  scene.Add();
  CapturedMessages messages;
  scene.Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("attenuation-map on vtkOpenGLActor"), std::string::npos);
  EXPECT_NE(messages.Text().find("an attenuation map needs a positional light"), std::string::npos)
    << messages.Text();
  EXPECT_LE(scene.Compare([](double) { return glm::dvec3(1.0); }, 2e-5), 2e-5)
    << "VTK's lighting, the map left out";
}

TEST(AttenuationMapEffect, ExtremesStayFinite)
{
  // the light on the surface (d = 0), tiny and huge ranges, far and huge coordinates, 1 x 1
  {
    SCOPED_TRACE("the light just over the surface: d below half a texel, the first texel");
    Scene scene(48, 40);
    scene.Light->SetPosition(0.1, 0.1, 0.02);
    scene.Add();
    scene.Render();
    EXPECT_LE(scene.CompareMap(5e-5), 5e-5);
  }
  for (const double range : { 1e-30, 1e30 })
  {
    SCOPED_TRACE(range);
    Scene scene(48, 40);
    scene.Effect->SetRange(range);
    scene.Add();
    scene.Render();
    EXPECT_LE(scene.CompareMap(2e-5), 2e-5) << "range " << range << ": the last or first texel";
  }
  {
    SCOPED_TRACE("a far light");
    Scene scene(48, 40);
    scene.Light->SetPosition(3e5, -2e5, 4e5);
    scene.Effect->SetRange(1e6);
    scene.Add();
    scene.Render();
    EXPECT_LE(scene.CompareMap(1e-4), 1e-4);
  }
  {
    Scene scene(48, 40);
    scene.Map = MakeImage(1, 1, VTK_FLOAT, [](double, double) { return glm::dvec3(0.5, 0.25, 1); });
    scene.Effect->SetImage(scene.Map);
    scene.Add();
    scene.Render();
    EXPECT_LE(scene.CompareMap(2e-5), 2e-5);
  }
}
