// Book chapter 15 (Multiple Lights): vtkfx's effects light with every one of VTK's lights, as
// VTK's Phong does, for the headlight alone and for 2, 8, 12 and 64 scene lights of every kind
// (directional, point and spot), against the CPU model of VTK's Phong (vtkfxReferenceModel.h's
// AddLights, GLM, double) in float readback, and the generated code holds one term per light.
// 12 is past the first two-digit light (lightColor10), where a name's prefix could be taken for
// another's. VTK 9.1 declares any number of lights; the limits (the GL implementation's uniform
// storage, vtkFXSphereShadowEffect's 8 shadowed lights) are in Documentation/effects/lights.md.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXSphereImpostorMapper.h"
#include "vtkFXSphereShadowEffect.h"
#include "vtkFXTwoSidedLightingEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace vtkfx::test;

namespace
{
struct Scene : MeshScene
{
  std::vector<vtkSmartPointer<vtkObject>> Held; // what effects hold weakly (casters)

  explicit Scene(vtkPolyData* mesh)
    : MeshScene(mesh, 88, 72)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(0.7, 0.55, 0.4);
    p->SetAmbient(0.1);
    p->SetDiffuse(0.8);
    p->SetSpecular(0.3);
    p->SetSpecularPower(15);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.6, -1.9, 1.6);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  /// Every covered pixel against VTK's Phong with the renderer's lights (front faces only:
  /// the meshes here show no back); the worst error.
  double ComparePhong(double tolerance)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    vtkProperty* p = this->Actor->GetProperty();
    const double* c = p->GetColor();
    const glm::dvec3 colour(c[0], c[1], c[2]);
    double worst = 0;
    int covered = 0, rim = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          rim += rgba[3] > 0.5f ? 1 : 0;
          return;
        }
        ++covered;
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        glm::dvec3 d(0.0), s(0.0);
        AddLights(lights, N, camera.ToViewer(hit->Position), P, p->GetSpecularPower(), d, s);
        // SetColor sets the ambient, diffuse and specular colours alike
        const glm::dvec3 want =
          colour * (p->GetAmbient() + p->GetDiffuse() * d + p->GetSpecular() * s);
        for (int k = 0; k < 3; ++k)
        {
          worst = std::max(worst, std::abs(rgba[k] - want[k]));
          EXPECT_NEAR(rgba[k], want[k], tolerance) << "pixel " << x << "," << y << " channel " << k;
        }
      });
    EXPECT_GT(covered, 1000);
    EXPECT_LE(rim, 6) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u);
    return worst;
  }
};

vtkSmartPointer<vtkPolyData> Ground()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-0.8, -0.8, 0);
  plane->SetPoint1(0.8, -0.8, 0);
  plane->SetPoint2(-0.8, 0.8, 0);
  plane->SetResolution(8, 8);
  plane->Update();
  return plane->GetOutput();
}

vtkSmartPointer<vtkPolyData> Ball()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  sphere->SetRadius(0.6);
  sphere->Update();
  return sphere->GetOutput();
}

// An effect that lights, set up on the scene so that it draws VTK's Phong (the model); and
// whether it lights through vtkFXLightModel (one vtkfxAddHeadlight or vtkfxAddLight call a light
// on the seen normal in its fragment shader) or leaves VTK's code.
struct Case
{
  const char* Name;
  std::function<vtkSmartPointer<vtkPolyData>()> Mesh;
  std::function<void(Scene&)> Setup;
  bool LightModel;
};

const Case Cases[] = {
  { "VTK's own Phong (the model's check)", Ball, [](Scene&) {}, false },
  // the back material is the front's by default, and a closed ball shows no back
  { "two-sided lighting, per pixel", Ball,
    [](Scene& s) {
      vtkNew<vtkFXTwoSidedLightingEffect> e;
      e->SetModeToPixel();
      vtkFXEffectStack::For(s.Actor)->AddEffect(e);
    },
    true },
  // the one caster far off the ground, in no light's way: every light unshadowed
  { "sphere shadows, nothing in the way", Ground,
    [](Scene& s) {
      vtkNew<vtkPoints> points;
      points->InsertNextPoint(40, 40, -5);
      vtkNew<vtkFloatArray> radii;
      radii->SetName("radius");
      radii->InsertNextValue(0.3f);
      vtkNew<vtkCellArray> verts;
      const vtkIdType id = 0;
      verts->InsertNextCell(1, &id);
      vtkNew<vtkPolyData> far;
      far->SetPoints(points);
      far->SetVerts(verts);
      far->GetPointData()->AddArray(radii);
      vtkNew<vtkFXSphereImpostorMapper> spheres;
      spheres->SetInputData(far);
      spheres->SetRadiusArrayName("radius");
      vtkNew<vtkActor> caster; // not drawn: a caster only
      caster->SetMapper(spheres);
      s.Held.emplace_back(caster.Get());
      vtkNew<vtkFXSphereShadowEffect> e;
      e->AddCaster(caster);
      vtkFXEffectStack::For(s.Actor)->AddEffect(e);
    },
    true },
};
}

class MultipleLights : public ::testing::TestWithParam<int>
{
};

TEST_P(MultipleLights, EveryEffectThatLightsSumsEveryLightAsVTKsPhong)
{
  const int n = GetParam();
  for (const Case& c : Cases)
  {
    SCOPED_TRACE(std::string(c.Name) + ", " + std::to_string(n) + " lights");
    CapturedMessages messages;
    Scene scene(c.Mesh());
    AddLightsOfEveryKind(scene.Renderer, n);
    c.Setup(scene);
    ShaderRecorder shaders(scene.Mapper);
    scene.Render();
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
    ASSERT_EQ(scene.Renderer->GetLights()->GetNumberOfItems(), n);
    const double worst = scene.ComparePhong(2e-5); // float32 sums: at most 5e-6 here
    if (c.LightModel)
    {
      EXPECT_EQ(shaders.CountInFS("vtkfxAddHeadlight(vtkfxNSeen") +
          shaders.CountInFS("vtkfxAddLight(vtkfxNSeen"),
        n)
        << "one term a light";
    }
    std::cout << c.Name << ", " << n << " lights: worst " << worst << "\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Counts, MultipleLights, ::testing::Values(1, 2, 8, 12, 64),
  [](const auto& info) { return std::to_string(info.param) + "_lights"; });
