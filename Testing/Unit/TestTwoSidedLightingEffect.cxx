// vtkFXTwoSidedLightingEffect against a CPU model of the Phong lighting it
// documents (GLM, double precision), read back as floats at every covered
// pixel: both sides of an open half sphere in their own materials, every kind
// of VTK light, per-pixel and per-vertex modes, scalar colours, a mirrored
// actor, and the extremes (shininess 0 and 1e4, lights behind and grazing,
// zero and NaN normals, non-uniform scaling, tiny and huge coordinates).
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXFrameReport.h"
#include "vtkFXTwoSidedLightingEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCallbackCommand.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkRenderStepsPass.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>
#include <sstream>

using namespace vtkfx::test;

namespace
{
struct Material
{
  glm::dvec3 Ambient, Diffuse, Specular; // each times its coefficient
  double Ka, Kd, Shininess, Opacity;
};

Material MaterialOf(vtkProperty* p)
{
  auto scaled = [](double k, const double* c) { return k * glm::dvec3(c[0], c[1], c[2]); };
  return { scaled(p->GetAmbient(), p->GetAmbientColor()),
    scaled(p->GetDiffuse(), p->GetDiffuseColor()), scaled(p->GetSpecular(), p->GetSpecularColor()),
    p->GetAmbient(), p->GetDiffuse(), p->GetSpecularPower(), p->GetOpacity() };
}

// Half a sphere (theta 0..180 degrees), open: its inside shows its back faces.
vtkSmartPointer<vtkPolyData> HalfSphere(int resolution, double radius = 0.5)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetStartTheta(0);
  sphere->SetEndTheta(180);
  sphere->SetRadius(radius);
  sphere->Update();
  return sphere->GetOutput();
}

struct Scene : MeshScene
{
  vtkNew<vtkFXTwoSidedLightingEffect> TwoSided;
  vtkNew<vtkProperty> Back;

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* front = this->Actor->GetProperty();
    front->SetColor(0.2, 0.45, 0.8);
    front->SetAmbient(0.1);
    front->SetDiffuse(0.7);
    front->SetSpecular(0.3);
    front->SetSpecularPower(20);
    this->Back->SetColor(0.9, 0.5, 0.1);
    this->Back->SetAmbient(0.15);
    this->Back->SetDiffuse(0.6);
    this->Back->SetSpecular(0.25);
    this->Back->SetSpecularColor(1, 0.9, 0.6);
    this->Back->SetSpecularPower(5);
    this->TwoSided->SetBackProperty(this->Back);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->TwoSided);
    // looking into the open half: outside (front) and inside (back) both in view
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.9, -1.6, 1.1);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  glm::dmat4 Model() { return ToGLM(this->Actor->GetMatrix()); }

  std::vector<LightModel> Lights(const CameraModel& camera)
  {
    return ViewLights(this->Renderer, camera.View);
  }

  struct Stats
  {
    int Front = 0, Back = 0, Mismatches = 0;
    double Worst = 0;
  };

  using Colour = std::function<glm::dvec3(const Hit&, bool front, const glm::dvec3& shade)>;

  // Compares every covered pixel with the model. `colour`, if given, turns
  // the hit, its side and the model's lit colour into the expected colour
  // (for per-vertex or scalar models); `expectAll` false only measures.
  Stats Compare(double tolerance, bool expectAll = true,
    const std::function<glm::dvec3(const Hit&, bool, const glm::dvec3&, const glm::dvec3&,
      const glm::dvec3&)>& expected = nullptr)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = this->Model();
    const std::vector<LightModel> lights = this->Lights(camera);
    const Material front = MaterialOf(this->Actor->GetProperty());
    const Material back = MaterialOf(this->Back);
    Stats stats;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          stats.Mismatches += rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0;
          return;
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        // the side: the winding's normal, through the inverse transpose, towards the viewer
        const bool isFront = glm::dot(ToViewNormal(hit->FaceNormal, model, camera.View), V) > 0;
        glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        N = isFront ? N : -N;
        glm::dvec3 want;
        if (expected)
        {
          want = expected(*hit, isFront, N, V, P);
        }
        else
        {
          const Material& m = isFront ? front : back;
          glm::dvec3 dl(0.0), sl(0.0);
          AddLights(lights, N, V, P, m.Shininess, dl, sl);
          want = m.Ambient + dl * m.Diffuse + sl * m.Specular;
        }
        (isFront ? stats.Front : stats.Back)++;
        for (int c = 0; c < 3; ++c)
        {
          const double error = std::abs(rgba[c] - want[c]);
          stats.Worst = std::max(stats.Worst, error);
          if (expectAll)
          {
            EXPECT_NEAR(rgba[c], want[c], tolerance)
              << "pixel " << x << "," << y << " channel " << c << (isFront ? " front" : " back");
          }
        }
      });
    EXPECT_LE(stats.Mismatches, 6) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return stats;
  }
};

const double Tolerance = 1e-4; // float32 shading; the target is 1e-3

void AddSpotAndDirectional(vtkRenderer* renderer)
{
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPosition(-1, -2, 3);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetColor(1, 0.95, 0.9);
  sun->SetIntensity(0.7);
  renderer->AddLight(sun);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(1);
  spot->SetPosition(0.4, -0.9, 0.9);
  spot->SetFocalPoint(0, 0, 0);
  spot->SetConeAngle(35);
  spot->SetExponent(3);
  spot->SetAttenuationValues(0.5, 0.3, 0.2);
  spot->SetColor(0.9, 0.9, 1);
  renderer->AddLight(spot);
}
}

TEST(TwoSidedLightingEffect, PixelModeMatchesPhongOnBothSidesWithTheHeadlight)
{
  Scene scene(HalfSphere(48));
  scene.Render();
  const Scene::Stats stats = scene.Compare(Tolerance);
  EXPECT_GT(stats.Front, 200);
  EXPECT_GT(stats.Back, 2000);
  std::cout << "headlight, per pixel: worst " << stats.Worst << " over " << stats.Front
            << " front and " << stats.Back << " back pixels\n";
}

TEST(TwoSidedLightingEffect, PixelModeMatchesWithDirectionalAndSpotLights)
{
  Scene scene(HalfSphere(48));
  AddSpotAndDirectional(scene.Renderer);
  scene.Render();
  const Scene::Stats stats = scene.Compare(Tolerance);
  EXPECT_GT(stats.Front, 200);
  EXPECT_GT(stats.Back, 2000);
  std::cout << "directional + spot, per pixel: worst " << stats.Worst << "\n";
}

TEST(TwoSidedLightingEffect, GeneratesCodeForTheLightsPresentOnly)
{
  Scene scene(HalfSphere(16));
  ShaderRecorder shaders(scene.Mapper);
  auto count = [&](const std::string& call) { return shaders.CountInFS(call); };
  scene.Render();
  EXPECT_EQ(count("vtkfxAddHeadlight(vtkfxNSeen"), 1);
  EXPECT_EQ(count("vtkfxAddLight(vtkfxNSeen"), 0);
  AddSpotAndDirectional(scene.Renderer);
  vtkNew<vtkLight> third;
  third->SetLightTypeToSceneLight();
  scene.Renderer->AddLight(third);
  scene.Render();
  EXPECT_EQ(count("vtkfxAddHeadlight(vtkfxNSeen"), 0);
  // the headlight VTK made for the first render stays, so four lights
  EXPECT_EQ(scene.Renderer->GetLights()->GetNumberOfItems(), 4);
  EXPECT_EQ(count("vtkfxAddLight(vtkfxNSeen"), 4);
}

TEST(TwoSidedLightingEffect, SameMaterialOnBothSidesIsVTKsOwnLighting)
{
  // no back material and no BackfaceProperty: the back is the front material
  // with the normal negated, exactly what VTK's shaders draw
  Scene scene(HalfSphere(32));
  AddSpotAndDirectional(scene.Renderer);
  scene.TwoSided->SetBackProperty(nullptr);
  scene.Render();
  std::vector<float> withEffect(scene.Width * scene.Height * 4);
  for (int i = 0; i < scene.Width * scene.Height; ++i)
  {
    scene.Capture->GetPixel(i % scene.Width, i / scene.Width, &withEffect[4 * i]);
  }
  vtkFXEffectStack::Detach(scene.Actor);
  scene.Render();
  double worst = 0;
  for (int i = 0; i < scene.Width * scene.Height; ++i)
  {
    float vtk[4];
    scene.Capture->GetPixel(i % scene.Width, i / scene.Width, vtk);
    for (int c = 0; c < 4; ++c)
    {
      worst = std::max(worst, static_cast<double>(std::abs(vtk[c] - withEffect[4 * i + c])));
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(TwoSidedLightingEffect, BackfacePropertyIsTheDefaultBackMaterial)
{
  Scene scene(HalfSphere(32));
  scene.TwoSided->SetBackProperty(nullptr);
  scene.Actor->SetBackfaceProperty(scene.Back); // the model reads scene.Back
  scene.Render();
  scene.Compare(Tolerance);
}

TEST(TwoSidedLightingEffect, MirroredActorKeepsItsFrontAndBack)
{
  for (const glm::dvec3 scale :
    { glm::dvec3(-1, 1, 1), glm::dvec3(1, -1, -1), glm::dvec3(-2, -1, -0.5) })
  {
    Scene scene(HalfSphere(40));
    scene.Actor->SetScale(scale.x, scale.y, scale.z);
    scene.Render();
    const Scene::Stats stats = scene.Compare(Tolerance);
    // the view of the scaled half sphere differs; both sides in view for the first
    EXPECT_GT(stats.Front + stats.Back, 2000)
      << "scale " << scale.x << "," << scale.y << "," << scale.z;
    if (scale.y > 0)
    {
      EXPECT_GT(stats.Front, 200);
      EXPECT_GT(stats.Back, 2000);
    }
  }
  // VTK 9.1 alone lights a mirrored actor with its normals reversed: far off
  Scene scene(HalfSphere(40));
  scene.Actor->SetScale(-1, 1, 1);
  scene.TwoSided->SetBackProperty(nullptr);
  vtkFXEffectStack::Detach(scene.Actor);
  scene.Back->DeepCopy(scene.Actor->GetProperty()); // the model's back = front
  scene.Render();
  const Scene::Stats vtk = scene.Compare(Tolerance, false);
  EXPECT_GT(vtk.Worst, 0.1) << "VTK 9.1 handles mirroring after all: revisit the docs";
  std::cout << "VTK 9.1's own mirrored actor: worst error " << vtk.Worst << "\n";
}

TEST(TwoSidedLightingEffect, NonUniformScalingUsesTheInverseTranspose)
{
  Scene scene(HalfSphere(40));
  scene.Actor->SetScale(1.6, 0.7, 1.0);
  scene.Actor->RotateZ(25);
  AddSpotAndDirectional(scene.Renderer);
  scene.Render();
  scene.Compare(Tolerance);
}

TEST(TwoSidedLightingEffect, ScalarColoursOnBothSidesFrontOnlyOrTinted)
{
  vtkSmartPointer<vtkPolyData> mesh = HalfSphere(32);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("rgb");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    colours->InsertNextTuple3(std::round(255 * (x[0] + 0.5)), std::round(255 * (x[2] + 0.5)), 64);
  }
  mesh->GetPointData()->SetScalars(colours);
  auto scalarAt = [&](const Hit& hit) {
    glm::dvec3 c(0.0);
    for (int k = 0; k < 3; ++k)
    {
      const double* t = colours->GetTuple3(hit.Ids[k]);
      c += hit.Barycentric[k] * glm::dvec3(t[0], t[1], t[2]) / 255.0;
    }
    return c;
  };
  for (int coloring :
    { vtkFXTwoSidedLightingEffect::ScalarColors, vtkFXTwoSidedLightingEffect::MaterialColors,
      vtkFXTwoSidedLightingEffect::ScalarsTimesMaterial })
  {
    Scene scene(mesh);
    scene.Mapper->ScalarVisibilityOn();
    scene.Mapper->SetColorModeToDirectScalars();
    scene.TwoSided->SetBackColoring(coloring);
    scene.Render();
    const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
    const std::vector<LightModel> lights = scene.Lights(camera);
    const Material front = MaterialOf(scene.Actor->GetProperty());
    const Material back = MaterialOf(scene.Back);
    const Scene::Stats stats = scene.Compare(2e-3 /* 8-bit colours interpolated in float */, true,
      [&](const Hit& hit, bool isFront, const glm::dvec3& N, const glm::dvec3& V,
        const glm::dvec3& P) {
        const Material& m = isFront ? front : back;
        const glm::dvec3 s = scalarAt(hit);
        glm::dvec3 ambient = m.Ka * s, diffuse = m.Kd * s;
        if (!isFront && coloring == vtkFXTwoSidedLightingEffect::MaterialColors)
        {
          ambient = m.Ambient;
          diffuse = m.Diffuse;
        }
        else if (!isFront && coloring == vtkFXTwoSidedLightingEffect::ScalarsTimesMaterial)
        {
          ambient = m.Ambient * s;
          diffuse = m.Diffuse * s;
        }
        glm::dvec3 dl(0.0), sl(0.0);
        AddLights(lights, N, V, P, m.Shininess, dl, sl);
        return ambient + dl * diffuse + sl * m.Specular;
      });
    EXPECT_GT(stats.Back, 300) << vtkFXTwoSidedLightingEffect::GetBackColoringAsString(coloring);
  }
}

TEST(TwoSidedLightingEffect, VertexModeInterpolatesBothSidesPerVertexLighting)
{
  vtkSmartPointer<vtkPolyData> mesh = HalfSphere(12); // coarse: per-vertex differs visibly
  Scene scene(mesh);
  AddSpotAndDirectional(scene.Renderer);
  scene.TwoSided->SetModeToVertex();
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const std::vector<LightModel> lights = scene.Lights(camera);
  const Material front = MaterialOf(scene.Actor->GetProperty());
  const Material back = MaterialOf(scene.Back);
  const glm::dmat4 model = scene.Model();
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  // the book's chapter 12 model: both sides lit at the vertices, interpolated
  const Scene::Stats stats = scene.Compare(Tolerance, true,
    [&](const Hit& hit, bool isFront, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) {
      const Material& m = isFront ? front : back;
      glm::dvec3 dl(0.0), sl(0.0);
      for (int k = 0; k < 3; ++k)
      {
        double x[3], n[3];
        mesh->GetPoint(hit.Ids[k], x);
        normals->GetTuple(hit.Ids[k], n);
        const glm::dvec3 world(model * glm::dvec4(x[0], x[1], x[2], 1.0));
        const glm::dvec3 P(camera.View * glm::dvec4(world, 1.0));
        glm::dvec3 N =
          glm::normalize(ToViewNormal(glm::dvec3(n[0], n[1], n[2]), model, camera.View));
        N = isFront ? N : -N;
        glm::dvec3 d(0.0), s(0.0);
        AddLights(lights, N, camera.ToViewer(world), P, m.Shininess, d, s);
        dl += hit.Barycentric[k] * d;
        sl += hit.Barycentric[k] * s;
      }
      return m.Ambient + dl * m.Diffuse + sl * m.Specular;
    });
  EXPECT_GT(stats.Back, 300);
  // and against the per-pixel model it is measurably coarser
  const Scene::Stats perPixel = scene.Compare(Tolerance, false);
  EXPECT_GT(perPixel.Worst, 0.02);
  std::cout << "vertex mode on 12x12: worst difference from per-pixel " << perPixel.Worst << "\n";
}

// The bound GouraudError gives, against Phong's lighting on the CPU: random
// small triangles near the eye with normals turning up to 0.3 rad, lit by a
// random directional light (behind the surface too, where the highlight
// jumps at N.L = 0) or by the headlight, random materials and shininess 0 to
// 100. Lighting at the vertices and interpolating never differs from
// lighting the point by more than the bound, and the bound is not far above
// what happens.
TEST(TwoSidedLightingEffect, GouraudBoundHolds)
{
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), fraction(0.0, 1.0);
  auto randomUnit = [&]() { return RandomUnit(random); };
  int tight = 0, changed = 0;
  double closest = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const double shininess = std::vector<double>{ 0.0, 0.5, 1.0, 5.0, 20.0, 100.0 }[trial % 6];
    vtkFXTwoSidedLightingEffect::SideTerms side;
    for (int k = 0; k < 3; ++k)
    {
      side.Diffuse[k] = fraction(random);
      side.Specular[k] = fraction(random);
    }
    side.Shininess = shininess;
    LightModel light;
    vtkFXTwoSidedLightingEffect::LightTerms terms;
    light.Headlight = trial % 5 == 0;
    const glm::dvec3 toLight = light.Headlight ? glm::dvec3(0, 0, 1) : randomUnit();
    light.Direction = -toLight;
    light.Color = glm::dvec3(fraction(random), fraction(random), fraction(random));
    for (int k = 0; k < 3; ++k)
    {
      terms.Color[k] = light.Color[k];
      terms.ToLight[k] = toLight[k];
    }
    // a triangle of size up to 0.2 at distance 1 to 3 from the eye at the origin, its
    // normals near the terminator or the highlight half of the time
    const glm::dvec3 centre = randomUnit() * (1.0 + 2.0 * fraction(random));
    const double size = 0.2 * fraction(random);
    const glm::dvec3 V0 = glm::normalize(-centre);
    glm::dvec3 base = randomUnit();
    if (trial % 2)
    {
      base = glm::normalize(glm::cross(toLight, randomUnit()) + 0.2 * unit(random) * toLight);
    }
    else if (trial % 4 == 2)
    {
      base = glm::normalize(toLight + V0 + 0.3 * randomUnit()); // near the half vector
    }
    const double spread = 0.15 * fraction(random);
    glm::dvec3 P[3], N[3], w;
    RandomTriangle(random, centre, size, base, spread, P, N, w);
    // the directions to the eye: a cone about the centroid's holding the vertices'
    const glm::dvec3 axis = glm::normalize(-(P[0] + P[1] + P[2]) / 3.0);
    double coneCos = 1.0;
    for (int i = 0; i < 3; ++i)
    {
      coneCos = std::min(coneCos, glm::dot(axis, glm::normalize(-P[i])));
    }
    const vtkFXShaderCode::DrawScale scale = TriangleScale(P, N);
    const double view[3] = { axis.x, axis.y, axis.z };
    const double bound = vtkFXTwoSidedLightingEffect::GouraudError(scale.NormalTurn, scale.ViewTurn,
      { side }, { terms }, view, std::acos(std::min(1.0, coneCos)));
    const glm::dvec3 kd(side.Diffuse[0], side.Diffuse[1], side.Diffuse[2]);
    const glm::dvec3 ks(side.Specular[0], side.Specular[1], side.Specular[2]);
    auto lit = [&](const glm::dvec3& n, const glm::dvec3& p) {
      glm::dvec3 d(0.0), s(0.0);
      AddLights({ light }, n, glm::normalize(-p), p, shininess, d, s);
      return d * kd + s * ks;
    };
    glm::dvec3 gouraud(0.0), n(0.0), position(0.0);
    for (int i = 0; i < 3; ++i)
    {
      gouraud += w[i] * lit(N[i], P[i]);
      n += w[i] * N[i];
      position += w[i] * P[i];
    }
    const glm::dvec3 phong = lit(glm::normalize(n), position);
    const double change = std::max({ std::abs(gouraud.x - phong.x), std::abs(gouraud.y - phong.y),
      std::abs(gouraud.z - phong.z) });
    ASSERT_LE(change, bound + 1e-12) << "trial " << trial << ": shininess " << shininess;
    if (bound > 0.0 && bound < HUGE_VAL)
    {
      closest = std::max(closest, change / bound);
      tight += change > 0.1 * bound ? 1 : 0;
      changed += change > 0.0 ? 1 : 0;
    }
  }
  std::cout << "Gouraud bound: " << tight << " of " << changed
            << " changes within 10x of it, closest " << closest << " of it\n";
  EXPECT_GT(tight, 100) << "the bound is not far above what happens";
  EXPECT_GT(closest, 0.3);
  // nothing known: no bound; flat faces (tN = 0) under a matte material: exact
  const double axis[3] = { 0, 0, 1 };
  vtkFXTwoSidedLightingEffect::SideTerms matte;
  matte.Diffuse[0] = matte.Diffuse[1] = matte.Diffuse[2] = 0.8;
  EXPECT_EQ(
    vtkFXTwoSidedLightingEffect::GouraudError(3.14, 0.1, { matte }, { {} }, axis, 0.1), HUGE_VAL);
  EXPECT_EQ(vtkFXTwoSidedLightingEffect::GouraudError(0.0, 0.5, { matte }, { {} }, axis, 0.3), 0.0);
}

// Mode auto: per vertex on flat faces with split normals under a matte
// material (the bound is 0: Gouraud is Phong there), per pixel once they are
// glossy or the mesh is curved, per vertex again on the curved mesh once the
// tolerance allows Gouraud's bound; each against the CPU model, the pixel
// differences within the bound the frame report gives, and none for a
// positional light, which the bound does not cover.
TEST(TwoSidedLightingEffect, AutoTakesGouraudOnlyWithinTheTolerance)
{
  vtkNew<vtkCubeSource> cubeSource; // split normals: each face flat
  cubeSource->Update();
  Scene cube(cubeSource->GetOutput());
  ShaderRecorder shaders(cube.Mapper);
  cube.TwoSided->SetModeToAuto();
  cube.Actor->GetProperty()->SetSpecular(0.0);
  cube.Back->SetSpecular(0.0);
  cube.Actor->SetOrientation(20, 30, 0);
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPosition(-1, 2, 3);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetIntensity(0.6);
  cube.Renderer->AddLight(sun);
  cube.Renderer->ResetCamera();
  vtkFXFrameReport* report = vtkFXFrameReport::For(cube.Renderer);
  auto entry = [&](vtkActor* actor) { return report->FindEntry(actor, "two-sided"); };
  cube.Render();
  ASSERT_GE(entry(cube.Actor), 0);
  EXPECT_STREQ(report->GetMode(entry(cube.Actor)), "vertex");
  EXPECT_EQ(report->GetErrorBound(entry(cube.Actor)), 0.0);
  EXPECT_NE(shaders.VS.find("diffuse"), std::string::npos);
  const Scene::Stats flat = cube.Compare(Tolerance); // Phong's model: exact on flat faces
  EXPECT_GT(flat.Front, 1000);
  cube.Actor->GetProperty()->SetSpecular(0.3); // a highlight turns across each face
  cube.Render();
  EXPECT_STREQ(report->GetMode(entry(cube.Actor)), "pixel");
  EXPECT_STREQ(report->GetReason(entry(cube.Actor)), "Gouraud's bound is over the tolerance");
  cube.Compare(Tolerance);

  Scene curved(HalfSphere(24));
  curved.TwoSided->SetModeToAuto();
  curved.Actor->GetProperty()->SetSpecular(0.0);
  curved.Back->SetSpecular(0.0);
  vtkFXFrameReport* curvedReport = vtkFXFrameReport::For(curved.Renderer);
  curved.Render();
  const int at = curvedReport->FindEntry(curved.Actor, "two-sided");
  ASSERT_GE(at, 0);
  EXPECT_STREQ(curvedReport->GetMode(at), "pixel");
  curved.Compare(Tolerance);
  curvedReport->SetTolerance(0.25); // Gouraud's bound: the normals turn 0.13 rad a triangle
  curved.Render();
  EXPECT_STREQ(curvedReport->GetMode(at), "vertex");
  const double bound = curvedReport->GetErrorBound(at);
  EXPECT_GT(bound, 1.0 / 255.0);
  EXPECT_LE(bound, 0.25);
  const Scene::Stats gouraud = curved.Compare(bound + Tolerance, true); // Phong's model
  EXPECT_GT(gouraud.Worst, 1e-3) << "Gouraud differs here: the case is not vacuous";
  std::cout << "auto at tolerance 0.25 on 24x24: vertex, worst " << gouraud.Worst
            << " within the bound " << bound << "\n";
  vtkNew<vtkLight> lamp; // positional: no bound
  lamp->SetPositional(1);
  lamp->SetPosition(0.3, -1, 1);
  lamp->SetFocalPoint(0, 0, 0);
  curved.Renderer->AddLight(lamp);
  curved.Render();
  EXPECT_STREQ(curvedReport->GetMode(at), "pixel");
  EXPECT_STREQ(curvedReport->GetReason(at), "no bound (positional lights, or the scale unknown)");
  curved.Compare(Tolerance);
  curvedReport->SetTolerance(1.0);
  curved.Render();
  EXPECT_STREQ(curvedReport->GetMode(at), "pixel") << "a positional light: whatever the tolerance";
}

TEST(TwoSidedLightingEffect, ShininessZeroAndHuge)
{
  for (double shininess : { 0.0, 1e4 })
  {
    Scene scene(HalfSphere(32));
    scene.Actor->GetProperty()->SetSpecularPower(shininess);
    scene.Back->SetSpecularPower(shininess);
    AddSpotAndDirectional(scene.Renderer);
    scene.Render();
    scene.Compare(Tolerance);
    scene.TwoSided->SetModeToVertex();
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
}

TEST(TwoSidedLightingEffect, LightExactlyBehindAndGrazing)
{
  // a quad in z = 0 seen from +z; directional lights along -z (from the
  // viewer's side), +z (exactly behind) and along x (grazing)
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(4, 4);
  plane->Update();
  for (const glm::dvec3 towards :
    { glm::dvec3(0, 0, -1), glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0) })
  {
    Scene scene(plane->GetOutput(), 32, 32);
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(-towards.x, -towards.y, -towards.z);
    light->SetFocalPoint(0, 0, 0);
    scene.Renderer->AddLight(light);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 3);
    camera->SetViewUp(0, 1, 0);
    scene.Render();
    const Scene::Stats stats = scene.Compare(Tolerance);
    EXPECT_GT(stats.Front, 100);
    // and from below the back is lit by what lights the back
    camera->SetPosition(0, 0, -3);
    scene.Render();
    EXPECT_GT(scene.Compare(Tolerance).Back, 100);
  }
}

TEST(TwoSidedLightingEffect, ZeroAndNaNNormalsAreLitAsFacingTheViewer)
{
  for (double value : { 0.0, std::numeric_limits<double>::quiet_NaN() })
  {
    vtkNew<vtkPlaneSource> plane;
    plane->SetResolution(4, 4);
    plane->Update();
    auto quad = vtkSmartPointer<vtkPolyData>::New();
    quad->DeepCopy(plane->GetOutput());
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    for (vtkIdType i = 0; i < quad->GetNumberOfPoints(); ++i)
    {
      normals->InsertNextTuple3(value, value, value);
    }
    quad->GetPointData()->SetNormals(normals);
    for (int mode : { vtkFXTwoSidedLightingEffect::Pixel, vtkFXTwoSidedLightingEffect::Vertex })
    {
      Scene scene(quad, 32, 32);
      scene.TwoSided->SetMode(mode);
      AddSpotAndDirectional(scene.Renderer);
      scene.Renderer->GetActiveCamera()->SetPosition(0.3, -0.5, 3);
      scene.Render();
      // per vertex the facing-the-viewer lighting is interpolated: only near the per-pixel one
      const bool perPixel = mode == vtkFXTwoSidedLightingEffect::Pixel;
      const Scene::Stats stats = scene.Compare(Tolerance, perPixel,
        [&](const Hit&, bool isFront, const glm::dvec3&, const glm::dvec3& V, const glm::dvec3& P) {
          const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
          const Material m = MaterialOf(isFront ? scene.Actor->GetProperty() : scene.Back.Get());
          glm::dvec3 dl(0.0), sl(0.0);
          AddLights(scene.Lights(camera), V, V, P, m.Shininess, dl, sl);
          return m.Ambient + dl * m.Diffuse + sl * m.Specular;
        });
      EXPECT_GT(stats.Front, 100) << "normals " << value << " mode " << mode;
      EXPECT_LT(stats.Worst, perPixel ? Tolerance : 0.05);
    }
  }
}

TEST(TwoSidedLightingEffect, TinyAndHugeCoordinates)
{
  for (double radius : { 1e-6, 1e6 })
  {
    Scene scene(HalfSphere(32, radius));
    AddSpotAndDirectional(scene.Renderer); // lights near the origin: positional light far or near
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(0.9 * radius * 2, -1.6 * radius * 2, 1.1 * radius * 2);
    scene.Render();
    const Scene::Stats stats =
      scene.Compare(1e-3 /* positions of 1e6 in float: 0.06 ulp spacing */);
    EXPECT_GT(stats.Back, 300) << "radius " << radius;
  }
}

TEST(TwoSidedLightingEffect, LightingOffShowsEachSidesColour)
{
  Scene scene(HalfSphere(32));
  scene.Actor->GetProperty()->LightingOff();
  scene.Render();
  const Material front = MaterialOf(scene.Actor->GetProperty());
  const Material back = MaterialOf(scene.Back);
  scene.Compare(Tolerance, true,
    [&](const Hit&, bool isFront, const glm::dvec3&, const glm::dvec3&, const glm::dvec3&) {
      const Material& m = isFront ? front : back;
      return m.Ambient + m.Diffuse;
    });
}

TEST(TwoSidedLightingEffect, EdgesKeepTheirColour)
{
  Scene scene(HalfSphere(8), 128, 128);
  scene.Actor->GetProperty()->EdgeVisibilityOn();
  scene.Actor->GetProperty()->SetEdgeColor(1, 0, 1);
  scene.Actor->GetProperty()->SetAmbient(1.0); // edges show ambient colour = edge colour
  scene.Render();
  int magenta = 0;
  for (int y = 0; y < scene.Height; ++y)
  {
    for (int x = 0; x < scene.Width; ++x)
    {
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      magenta += (rgba[0] > 0.95f && rgba[1] < 0.05f && rgba[2] > 0.95f) ? 1 : 0;
    }
  }
  EXPECT_GT(magenta, 100);
}

TEST(TwoSidedLightingEffect, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXTwoSidedLightingEffect> effect;
  effect->SetModeToVertex();
  effect->SetBackColoring(vtkFXTwoSidedLightingEffect::ScalarsTimesMaterial);
  std::ostringstream text;
  effect->Print(text);
  EXPECT_NE(text.str().find("Mode: vertex"), std::string::npos);
  EXPECT_NE(text.str().find("BackColoring: tinted"), std::string::npos);
  EXPECT_NE(text.str().find("BackProperty: (none"), std::string::npos);
  EXPECT_NE(text.str().find("Enabled: On"), std::string::npos);
  vtkNew<vtkProperty> back;
  back->SetDiffuseColor(0.25, 0.5, 1);
  back->SetSpecular(0.75);
  back->SetSpecularPower(12);
  effect->SetBackProperty(back);
  text.str("");
  effect->Print(text);
  EXPECT_NE(text.str().find("BackProperty: diffuse 0.25, 0.5, 1; specular 0.75 (colour 1, 1, 1, "
                            "power 12); ambient 0"),
    std::string::npos)
    << text.str();
  EXPECT_STREQ(effect->GetEffectName(), "two-sided");
}
