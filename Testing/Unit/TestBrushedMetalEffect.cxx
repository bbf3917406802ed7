// vtkFXBrushedMetalEffect against a CPU model of Ward's anisotropic
// highlights (GLM, double precision) at every covered pixel: the brush
// direction from an axis (through a rotated actor) and from point tangents
// (interpolated as GL does), equal roughnesses reducing to the isotropic
// model whatever the direction, no direction falling back to it, missing
// tangents reported once, and the extremes.
#include "vtkFXBrushedMetalEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkFloatArray.h>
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
const glm::dvec3 Colour(0.6, 0.62, 0.65);
const double Ka = 0.05, Kd = 0.4, Ks = 0.8;

// Ward's model as the class documents it, for one point: the diffuse and
// specular factors of every light.
void AddWard(const std::vector<LightModel>& lights, const glm::dvec3& N, const glm::dvec3& V,
  const glm::dvec3& P, const glm::dvec3& tangent, double ax, double ay, glm::dvec3& d,
  glm::dvec3& s)
{
  glm::dvec3 T = tangent - N * glm::dot(N, tangent);
  // as documented: a part in the tangent plane below a thousandth of the
  // direction is no direction
  const bool brushed = glm::dot(T, T) > 1e-6 * glm::dot(tangent, tangent) && glm::length(T) > 1e-18;
  T = brushed ? glm::normalize(T) : T;
  for (const LightModel& l : lights)
  {
    glm::dvec3 L;
    const double a = l.Towards(P, L);
    const double nl = glm::dot(N, L);
    if (nl <= 0)
    {
      continue;
    }
    d += a * nl * l.Color;
    const double nv = glm::dot(N, V);
    if (nv <= 0)
    {
      continue;
    }
    const glm::dvec3 H = glm::normalize(L + V);
    const double hn = glm::dot(H, N);
    const double e = brushed
      ? std::pow(glm::dot(H, T) / ax, 2) + std::pow(glm::dot(H, glm::cross(N, T)) / ay, 2)
      : std::max(0.0, 1 - hn * hn) / (ax * ay);
    s += a * std::sqrt(nl / nv) * std::exp(-2 * e / (1 + hn)) * l.Color;
  }
}

vtkSmartPointer<vtkPolyData> Sphere(int resolution, bool tangents = false, bool zero = false)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = sphere->GetOutput();
  if (tangents)
  {
    // circles around z (a lathe's direction); zero at the poles
    vtkNew<vtkFloatArray> t;
    t->SetNumberOfComponents(3);
    t->SetName("Tangents");
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double p[3];
      mesh->GetPoint(i, p);
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
      if (zero || r < 1e-9)
      {
        t->InsertNextTuple3(0, 0, 0);
      }
      else
      {
        t->InsertNextTuple3(-p[1] / r, p[0] / r, 0);
      }
    }
    mesh->GetPointData()->SetTangents(t);
  }
  return mesh;
}

struct Scene : MeshScene
{
  vtkNew<vtkFXBrushedMetalEffect> Metal;

  explicit Scene(vtkPolyData* mesh, int width = 80, int height = 64)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Metal);
    vtkNew<vtkLight> key;
    key->SetLightTypeToSceneLight();
    key->SetPosition(1, -2, 2);
    key->SetFocalPoint(0, 0, 0);
    this->Renderer->AddLight(key);
    vtkNew<vtkLight> lamp;
    lamp->SetLightTypeToSceneLight();
    lamp->SetPositional(true);
    lamp->SetConeAngle(180);
    lamp->SetPosition(-1.5, -1, 0.5);
    lamp->SetAttenuationValues(0.5, 0.2, 0.05);
    lamp->SetColor(1, 0.85, 0.7);
    this->Renderer->AddLight(lamp);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.3, -3, 0.8);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  // Every covered pixel against Ward's model with the view-space tangent
  // `tangent(hit, model-view)`.
  double Compare(const std::function<glm::dvec3(const Hit&, const glm::dmat4& modelView)>& tangent,
    double ax, double ay, double tolerance = 1e-4)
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
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        glm::dvec3 d(0.0), s(0.0);
        AddWard(lights, N, V, P, tangent(*hit, camera.View * model), ax, ay, d, s);
        const glm::dvec3 want = Ka * Colour + d * Kd * Colour + s * Ks * Colour;
        ++covered;
        for (int c = 0; c < 3; ++c)
        {
          worst = std::max(worst, std::abs(rgba[c] - want[c]));
          EXPECT_NEAR(rgba[c], want[c], tolerance) << "pixel " << x << "," << y << " channel " << c;
        }
      });
    EXPECT_GT(covered, 1000);
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }
};

// The axis through the model-view matrix.
std::function<glm::dvec3(const Hit&, const glm::dmat4&)> AxisTangent(const glm::dvec3& axis)
{
  return [axis](const Hit&, const glm::dmat4& modelView) { return glm::dmat3(modelView) * axis; };
}

// The point tangents interpolated at the hit, turned by VTK's normal matrix.
std::function<glm::dvec3(const Hit&, const glm::dmat4&)> PointTangent(vtkPolyData* mesh)
{
  return [mesh](const Hit& hit, const glm::dmat4& modelView) {
    vtkDataArray* t = mesh->GetPointData()->GetTangents();
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 3; ++k)
    {
      double v[3];
      t->GetTuple(hit.Ids[k], v);
      sum += hit.Barycentric[k] * glm::dvec3(v[0], v[1], v[2]);
    }
    return glm::transpose(glm::inverse(glm::dmat3(modelView))) * sum;
  };
}
}

TEST(BrushedMetalEffect, AnAxisOnARotatedActorMatchesWardsModel)
{
  Scene scene(Sphere(48));
  scene.Actor->RotateX(30);
  scene.Actor->RotateZ(20);
  scene.Metal->SetAxis(0, 0, 2); // model coordinates, not unit
  scene.Render();
  std::cout << "axis: worst " << scene.Compare(AxisTangent({ 0, 0, 1 }), 0.1, 0.5) << "\n";
}

// Book chapter 15 (TestMultipleLights.cxx): Ward's highlight of each of twelve lights of every
// kind (the scene's two and ten more)
TEST(BrushedMetalEffect, TwelveLightsOfEveryKindMatchWardsModel)
{
  Scene scene(Sphere(48));
  AddLightsOfEveryKind(scene.Renderer, 10);
  scene.Metal->SetAxis(0, 0, 1);
  scene.Render();
  std::cout << "12 lights: worst " << scene.Compare(AxisTangent({ 0, 0, 1 }), 0.1, 0.5) << "\n";
}

TEST(BrushedMetalEffect, PointTangentsMatchWardsModel)
{
  auto mesh = Sphere(48, true);
  Scene scene(mesh);
  scene.Metal->SetTangentSourceToPointTangents();
  scene.Metal->SetRoughnessX(0.05);
  scene.Metal->SetRoughnessY(0.4);
  scene.Render();
  std::cout << "tangents: worst " << scene.Compare(PointTangent(mesh), 0.05, 0.4) << "\n";
}

TEST(BrushedMetalEffect, EqualRoughnessesAreIsotropicWhateverTheDirection)
{
  // the same picture for three brush directions, and the isotropic model's
  auto mesh = Sphere(48, true);
  std::vector<std::vector<float>> pictures;
  for (int k = 0; k < 3; ++k)
  {
    Scene scene(mesh);
    scene.Metal->SetRoughnessX(0.3);
    scene.Metal->SetRoughnessY(0.3);
    if (k == 2)
    {
      scene.Metal->SetTangentSourceToPointTangents();
    }
    else
    {
      scene.Metal->SetAxis(k == 0 ? 1 : 0, k == 1 ? 1 : 0, 0);
    }
    scene.Render();
    scene.Compare([](const Hit&, const glm::dmat4&) { return glm::dvec3(0.0); }, 0.3, 0.3);
    pictures.push_back(scene.Capture->GetRGBA());
  }
  for (size_t i = 0; i < pictures[0].size(); ++i)
  {
    ASSERT_NEAR(pictures[0][i], pictures[1][i], 2e-5) << i;
    ASSERT_NEAR(pictures[0][i], pictures[2][i], 2e-5) << i;
  }
}

TEST(BrushedMetalEffect, NoDirectionFallsBackToTheIsotropicModel)
{
  // zero tangents everywhere: isotropic with roughness^2 = ax ay
  auto mesh = Sphere(40, true, true);
  Scene scene(mesh);
  scene.Metal->SetTangentSourceToPointTangents();
  scene.Render();
  scene.Compare([](const Hit&, const glm::dmat4&) { return glm::dvec3(0.0); }, 0.1, 0.5);
}

TEST(BrushedMetalEffect, MissingTangentsAreReportedOnceAndTheAxisIsUsed)
{
  Scene scene(Sphere(40));
  scene.Metal->SetTangentSourceToPointTangents();
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("brushed-metal: TangentSource is the point tangents, but the "
                                 "mesh has no float Tangents array of 3 components"),
    std::string::npos)
    << messages.Text();
  scene.Compare(AxisTangent({ 1, 0, 0 }), 0.1, 0.5);
}

TEST(BrushedMetalEffect, ExtremesStayFinite)
{
  for (const auto& [ax, ay] :
    { std::make_pair(0.001, 0.001), std::make_pair(0.001, 10.0), std::make_pair(10.0, 10.0) })
  {
    Scene scene(Sphere(40));
    scene.Metal->SetRoughnessX(ax);
    scene.Metal->SetRoughnessY(ay);
    scene.Render();
    // at roughness 1e-3 a highlight is a line a fraction of a pixel wide: the
    // model holds but float32 positions decide which pixels catch it
    scene.Compare(AxisTangent({ 1, 0, 0 }), ax, ay, ax < 0.01 ? 0.05 : 1e-4);
  }
  auto mesh = Sphere(24);
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); i += 2)
  {
    normals->SetTuple3(i, i % 4 ? std::numeric_limits<double>::quiet_NaN() : 0.0, 0, 0);
  }
  Scene scene(mesh);
  scene.Render();
  EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
}

TEST(BrushedMetalEffect, BadAxisIsAnErrorAndPrintSelfPrintsEverything)
{
  vtkNew<vtkFXBrushedMetalEffect> metal;
  CapturedMessages messages;
  metal->SetAxis(0, 0, 0);
  metal->SetAxis(std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_EQ(messages.Errors(), 2) << messages.Text();
  EXPECT_NE(
    messages.Text().find("brushed-metal: Axis (0, 0, 0) is not a direction; kept (1, 0, 0)"),
    std::string::npos);
  metal->SetRoughnessX(0); // clamped
  metal->SetTangentSourceToPointTangents();
  vtkNew<vtkActor> actor;
  EXPECT_FALSE(metal->IsIdle(actor));
  actor->GetProperty()->LightingOff();
  EXPECT_TRUE(metal->IsIdle(actor));
  std::ostringstream out;
  metal->Print(out);
  for (const char* line : { "RoughnessX: 0.001", "RoughnessY: 0.5", "TangentSource: tangents",
         "Axis: 1, 0, 0", "Enabled: On" })
  {
    EXPECT_NE(out.str().find(line), std::string::npos) << line << " in\n" << out.str();
  }
}
