// vtkFXToonEffect against a CPU model of the book's toon shader as the class
// documents it (GLM, double precision), read back as floats at every covered
// pixel: bands, ramp, outlines and highlights with every kind of VTK light,
// scalar colours, a mirrored actor and the extremes (thresholds and
// thicknesses 0 and 1, shininess 0 and 1e4, a light along the view axis and
// one behind the surface, zero and NaN normals); then the inverted hull's
// width in pixels and in world units against the projected geometry.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXLightModel.h"
#include "vtkFXToonEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCallbackCommand.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkRenderStepsPass.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <sstream>

using namespace vtkfx::test;

namespace
{
vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

// The toon parameters as the model reads them.
struct ToonModel
{
  glm::dvec3 Lit, Unlit, Outline;
  double Threshold, LitThickness, UnlitThickness, Shininess;
  glm::dvec4 Specular;
  int Bands;
  std::vector<glm::dvec3> Ramp;
  bool Outlines;

  ToonModel(vtkFXToonEffect* toon, vtkActor* actor)
  {
    auto v3 = [](const double* c) { return glm::dvec3(c[0], c[1], c[2]); };
    this->Lit = toon->GetUseActorColor() ? v3(actor->GetProperty()->GetDiffuseColor())
                                         : v3(toon->GetLitColor());
    this->Unlit = v3(toon->GetUnlitColor());
    this->Outline = v3(toon->GetOutlineColor());
    this->Threshold = toon->GetDiffuseThreshold();
    this->LitThickness = toon->GetLitOutlineThickness();
    this->UnlitThickness = toon->GetUnlitOutlineThickness();
    this->Shininess = toon->GetShininess();
    const double* s = toon->GetSpecularColor();
    this->Specular = glm::dvec4(s[0], s[1], s[2], s[3]);
    this->Bands = toon->GetNumberOfBands();
    for (int i = 0; i < toon->GetNumberOfRampColors(); ++i)
    {
      double c[3];
      toon->GetRampColor(i, c);
      this->Ramp.push_back(v3(c));
    }
    this->Outlines = toon->GetOutlineMethod() == vtkFXToonEffect::NormalOutline;
  }

  // The colour at a fragment with unit normal N (towards the viewer's side),
  // unit direction to the viewer V and view-space position P. `margin` is
  // the smallest distance of a decision to its threshold: a fragment that
  // close may fall either way in float. `layer` tells which layer shows:
  // the band's number, or -1 for the outline, -2 for a highlight.
  glm::dvec3 Colour(const std::vector<LightModel>& lights, const glm::dvec3& N, const glm::dvec3& V,
    const glm::dvec3& P, double& margin, int& layer) const
  {
    margin = 1e300;
    glm::dvec3 L0(0, 0, 1);
    double a0 = 1, nl = 1, d = 1;
    glm::dvec3 light0(1.0);
    if (!lights.empty())
    {
      // the key light: the brightest (mean of colour times intensity), the first of equals
      size_t key = 0;
      for (size_t i = 1; i < lights.size(); ++i)
      {
        const glm::dvec3& c = lights[i].Color;
        const glm::dvec3& k = lights[key].Color;
        key = c.x + c.y + c.z > k.x + k.y + k.z ? i : key;
      }
      a0 = lights[key].Towards(P, L0);
      nl = std::max(0.0, glm::dot(N, L0));
      d = a0 * nl;
      light0 = lights[key].Color;
    }
    const int bands = this->Ramp.empty() ? this->Bands : static_cast<int>(this->Ramp.size());
    int band = 0;
    if (this->Threshold > 0) // max(0, N.L) is exactly 0 where unlit: d >= 0 holds in float too
    {
      margin = std::min(margin, std::abs(d - this->Threshold));
    }
    if (d >= this->Threshold && bands >= 2)
    {
      if (this->Threshold >= 1)
      {
        band = bands - 1;
      }
      else
      {
        const double t = (std::min(d, 1.0) - this->Threshold) / (1 - this->Threshold) * (bands - 1);
        band = std::min(bands - 1, 1 + static_cast<int>(std::floor(t)));
        if (bands > 2) // the inner band edges, t = 1 ... bands - 2
        {
          const double k = std::min<double>(bands - 2, std::max(1.0, std::round(t)));
          margin = std::min(margin, std::abs(t - k) * (1 - this->Threshold) / (bands - 1));
        }
      }
    }
    glm::dvec3 c = this->Ramp.empty()
      ? glm::mix(this->Unlit, light0 * this->Lit, static_cast<double>(band) / (bands - 1))
      : this->Ramp[band];
    layer = band;
    if (this->Outlines)
    {
      const double thickness = glm::mix(this->UnlitThickness, this->LitThickness, nl);
      margin = std::min(margin, std::abs(glm::dot(V, N) - thickness));
      if (glm::dot(V, N) < thickness)
      {
        c = light0 * this->Outline;
        layer = -1;
      }
    }
    for (const LightModel& l : lights)
    {
      glm::dvec3 L;
      const double a = l.Towards(P, L);
      const double ln = glm::dot(N, L);
      if (!(ln > 0))
      {
        continue;
      }
      margin = std::min(margin, ln);
      const double rv = std::max(0.0, glm::dot(glm::reflect(-L, N), V));
      if (this->Shininess > 0 && a > 0.5)
      {
        margin = std::min(margin, std::abs(rv - std::pow(0.5 / a, 1 / this->Shininess)));
      }
      else
      {
        margin = std::min(margin, std::abs(a - 0.5));
      }
      if (a * SpecularFactor(rv, this->Shininess) > 0.5)
      {
        c = glm::mix(c, l.Color * glm::dvec3(this->Specular), this->Specular.a);
        layer = -2;
      }
    }
    return c;
  }
};

struct Scene : MeshScene
{
  vtkNew<vtkFXToonEffect> Toon;

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 88)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    this->Actor->GetProperty()->SetColor(0.9, 0.55, 0.2);
    this->Toon->SetUnlitColor(0.25, 0.2, 0.4);
    this->Toon->SetOutlineColor(0.05, 0.1, 0.6);
    this->Toon->SetSpecularColor(1, 1, 0.8, 0.75);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Toon);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.3, 0.4, 2.2);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
  }

  struct Stats
  {
    int Covered = 0, Close = 0, Outline = 0, Highlight = 0, Lit = 0, Unlit = 0;
    double Worst = 0;
  };

  // Every covered pixel against the model (pixels within `closeMargin` of a
  // decision are counted, not compared); `normal` maps a hit's view-space
  // normal to the one the shader uses (zero-normal tests).
  Stats Compare(double tolerance = 1e-5, double closeMargin = 1e-4,
    const std::function<glm::dvec3(const glm::dvec3& N, const glm::dvec3& V)>& normal = nullptr)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    std::vector<LightModel> lights;
    if (this->Actor->GetProperty()->GetLighting())
    {
      lights = ViewLights(this->Renderer, camera.View);
    }
    const ToonModel toon(this->Toon, this->Actor);
    Stats stats;
    int rim = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          rim += rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0;
          return;
        }
        ++stats.Covered;
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        glm::dvec3 N = ViewNormal(*hit, model, camera.View);
        if (normal)
        {
          N = normal(N, V);
        }
        double margin;
        int layer;
        const glm::dvec3 want = toon.Colour(lights, N, V, P, margin, layer);
        if (margin < closeMargin)
        {
          ++stats.Close;
          return;
        }
        const int bands = toon.Ramp.empty() ? toon.Bands : static_cast<int>(toon.Ramp.size());
        stats.Outline += layer == -1;
        stats.Highlight += layer == -2;
        stats.Lit += layer == bands - 1;
        stats.Unlit += layer == 0;
        for (int c = 0; c < 3; ++c)
        {
          stats.Worst = std::max(stats.Worst, std::abs(rgba[c] - want[c]));
          EXPECT_NEAR(rgba[c], want[c], tolerance) << "pixel " << x << "," << y << " channel " << c;
        }
      });
    EXPECT_LE(rim, 6) << "pixel centres on the rim may be decided differently";
    EXPECT_LE(stats.Close, stats.Covered / 30) << "too many pixels on a decision boundary";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return stats;
  }
};

void AddSceneLights(vtkRenderer* renderer)
{
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->SetPosition(-1, 1.5, 2);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetColor(1, 0.95, 0.9);
  renderer->AddLight(sun);
  vtkNew<vtkLight> spot;
  spot->SetLightTypeToSceneLight();
  spot->SetPositional(1);
  spot->SetPosition(0.9, -0.5, 1.2);
  spot->SetFocalPoint(0, 0, 0);
  spot->SetConeAngle(30);
  spot->SetExponent(2);
  spot->SetAttenuationValues(0.4, 0.2, 0.1);
  spot->SetColor(0.8, 0.9, 1);
  renderer->AddLight(spot);
  vtkNew<vtkLight> lamp;
  lamp->SetLightTypeToSceneLight();
  lamp->SetPositional(1);
  lamp->SetPosition(0.2, 1.2, 0.6);
  lamp->SetConeAngle(180);
  lamp->SetColor(1, 0.8, 0.8);
  renderer->AddLight(lamp);
}

// The fragment shader of the actor's next build.
std::string FragmentShader(Scene& scene)
{
  ShaderRecorder shaders(scene.Mapper);
  scene.Render();
  return shaders.FS;
}
}

TEST(ToonEffect, TheBooksShaderWithTheHeadlight)
{
  Scene scene(Sphere(48));
  scene.Render();
  const Scene::Stats stats = scene.Compare();
  EXPECT_GT(stats.Covered, 2000);
  EXPECT_GT(stats.Outline, 150) << "the outline ring";
  EXPECT_GT(stats.Lit, 1000);
  EXPECT_GT(stats.Highlight, 20) << "the headlight's highlight";
  std::cout << "headlight: worst " << stats.Worst << " over " << stats.Covered << " pixels ("
            << stats.Close << " on a boundary)\n";
}

TEST(ToonEffect, BandsOutlinesAndOneHighlightPerLight)
{
  Scene scene(Sphere(48));
  AddSceneLights(scene.Renderer);
  scene.Toon->SetNumberOfBands(4);
  scene.Toon->SetDiffuseThreshold(0.2);
  scene.Render();
  const Scene::Stats stats = scene.Compare();
  EXPECT_GT(stats.Unlit, 100) << "band 0 where the first light does not reach";
  EXPECT_GT(stats.Lit, 50);
  EXPECT_GT(stats.Outline, 150);
  std::cout << "directional + spot + point, 4 bands: worst " << stats.Worst << "\n";
}

// Book chapter 15 (TestMultipleLights.cxx): twelve lights of every kind, past the first
// two-digit light name; the key light picks the bands, each light adds its highlight.
TEST(ToonEffect, TwelveLightsOfEveryKind)
{
  Scene scene(Sphere(48));
  AddLightsOfEveryKind(scene.Renderer, 12);
  scene.Render();
  const Scene::Stats stats = scene.Compare();
  EXPECT_GT(stats.Covered, 2000);
  EXPECT_GT(stats.Lit, 100);
  std::cout << "12 lights: worst " << stats.Worst << " over " << stats.Covered << " pixels\n";
}

// ParaView's default lights: VTK's light kit lists a headlight at a third of the key light's
// intensity first. The key light picks the bands, as with one light: the lit band is lit by it.
TEST(ToonEffect, TheKeyLightOfALightKitPicksTheBands)
{
  Scene scene(Sphere(48));
  vtkNew<vtkLightKit> kit;
  kit->AddLightsToRenderer(scene.Renderer);
  ASSERT_GT(scene.Renderer->GetLights()->GetNumberOfItems(), 1);
  EXPECT_EQ(vtkFXLightModel::KeyLight(scene.Renderer), 1) << "the key light, after the headlight";
  scene.Render();
  const Scene::Stats stats = scene.Compare();
  EXPECT_GT(stats.Lit, 1000);
  EXPECT_GT(stats.Unlit, 100) << "band 0 where the key light (from above, aside) does not reach";
  std::cout << "light kit: worst " << stats.Worst << " over " << stats.Covered << " pixels\n";
}

TEST(ToonEffect, RampGivesEachBandItsColour)
{
  Scene scene(Sphere(48));
  AddSceneLights(scene.Renderer);
  scene.Toon->AddRampColor(0.1, 0.1, 0.3);
  scene.Toon->AddRampColor(0.4, 0.2, 0.2);
  scene.Toon->AddRampColor(0.9, 0.6, 0.3);
  scene.Render();
  scene.Compare();
  EXPECT_NE(FragmentShader(scene).find("ramp[3]"), std::string::npos);
}

TEST(ToonEffect, LightingOffCountsEverythingAsLit)
{
  Scene scene(Sphere(40));
  scene.Actor->GetProperty()->LightingOff();
  scene.Render();
  const Scene::Stats stats = scene.Compare();
  EXPECT_GT(stats.Outline, 20) << "outlines with the lit thickness";
  EXPECT_EQ(stats.Highlight, 0);
}

TEST(ToonEffect, ThresholdsThicknessesAndShininessAtTheirExtremes)
{
  struct Case
  {
    double Threshold, Lit, Unlit, Shininess;
  };
  for (const Case& c :
    { Case{ 0, 0, 0, 0 }, Case{ 1, 1, 1, 1e4 }, Case{ 0, 1, 0, 1 }, Case{ 1, 0, 1, 0 } })
  {
    Scene scene(Sphere(40));
    AddSceneLights(scene.Renderer);
    scene.Toon->SetDiffuseThreshold(c.Threshold);
    scene.Toon->SetLitOutlineThickness(c.Lit);
    scene.Toon->SetUnlitOutlineThickness(c.Unlit);
    scene.Toon->SetShininess(c.Shininess);
    scene.Render();
    SCOPED_TRACE(c.Threshold);
    const Scene::Stats stats = scene.Compare();
    if (c.Lit == 1 && c.Unlit == 1)
    {
      // V.N < 1 nearly everywhere: outline but for the highlights
      EXPECT_GT(stats.Outline + stats.Close, stats.Covered * 9 / 10);
    }
  }
}

TEST(ToonEffect, LightAlongTheViewAxisAndBehindTheSurface)
{
  {
    Scene scene(Sphere(40));
    vtkNew<vtkLight> along; // exactly along the view axis, from the camera
    along->SetLightTypeToSceneLight();
    along->SetPosition(0.3, 0.4, 2.2);
    along->SetFocalPoint(0, 0, 0);
    scene.Renderer->AddLight(along);
    scene.Render();
    EXPECT_GT(scene.Compare().Highlight, 10);
  }
  {
    Scene scene(Sphere(40));
    vtkNew<vtkLight> behind; // from behind the sphere: nothing facing the viewer is lit
    behind->SetLightTypeToSceneLight();
    behind->SetPosition(-0.3, -0.4, -2.2);
    behind->SetFocalPoint(0, 0, 0);
    scene.Renderer->AddLight(behind);
    scene.Render();
    const Scene::Stats stats = scene.Compare();
    EXPECT_EQ(stats.Highlight, 0);
    EXPECT_GT(stats.Unlit, stats.Covered / 2);
  }
}

TEST(ToonEffect, ZeroAndNaNNormalsFaceTheViewer)
{
  for (const float bad : { 0.0f, std::numeric_limits<float>::quiet_NaN() })
  {
    vtkSmartPointer<vtkPolyData> mesh = Sphere(32);
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(mesh->GetNumberOfPoints());
    normals->Fill(bad);
    mesh->GetPointData()->SetNormals(normals);
    Scene scene(mesh);
    AddSceneLights(scene.Renderer);
    scene.Render();
    // the model: N = V (no outline: V.N = 1 is never below a thickness <= 1)
    scene.Compare(1e-5, 1e-4, [](const glm::dvec3&, const glm::dvec3& V) { return V; });
  }
}

TEST(ToonEffect, ScalarColoursMultiplyTheBands)
{
  vtkSmartPointer<vtkPolyData> mesh = Sphere(32);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    colours->InsertNextTuple3(255, 128, 64); // one colour: the interpolation is exact
  }
  mesh->GetPointData()->SetScalars(colours);
  Scene scene(mesh);
  scene.Mapper->ScalarVisibilityOn();
  scene.Mapper->SetColorModeToDirectScalars();
  scene.Toon->SetSpecularColor(1, 1, 1, 0); // highlights off: the scalars everywhere
  scene.Toon->SetOutlineColor(0, 0, 0);
  scene.Toon->SetLitColor(1, 1, 1);
  scene.Render();
  // the model's lit colour is the scalar (times white), its unlit the unlit times the scalar
  const glm::dvec3 s(1.0, 128 / 255.0, 64 / 255.0);
  scene.Toon->SetLitColor(s.r, s.g, s.b);
  const double* u = scene.Toon->GetUnlitColor();
  scene.Toon->SetUnlitColor(u[0] * s.r, u[1] * s.g, u[2] * s.b);
  scene.Compare(2e-3 /* 8-bit scalars */);
}

TEST(ToonEffect, MirroredActorIsShadedByItsOutwardNormals)
{
  Scene scene(Sphere(40));
  AddSceneLights(scene.Renderer);
  scene.Actor->SetScale(-1, 1, 1);
  scene.Render();
  const Scene::Stats stats = scene.Compare();
  EXPECT_GT(stats.Lit, 100);
}

TEST(ToonEffect, GeneratesOnlyWhatTheSceneNeeds)
{
  Scene scene(Sphere(16));
  const std::string headlight = FragmentShader(scene);
  EXPECT_NE(headlight.find("toon shading"), std::string::npos);
  EXPECT_EQ(headlight.find("vtkfxLightVector("), headlight.rfind("vtkfxLightVector("))
    << "declared, never called";
  EXPECT_EQ(headlight.find("ramp"), std::string::npos);
  EXPECT_EQ(headlight.find("vtkfxCopy"), std::string::npos) << "no hull";
  AddSceneLights(scene.Renderer);
  const std::string three = FragmentShader(scene);
  // VTK's automatic headlight stays in the list: four lights
  EXPECT_NE(three.find("lightColor3 * "), std::string::npos) << "a highlight per light";
  EXPECT_EQ(three.find("lightColor4"), std::string::npos);
  scene.Toon->SetOutlineMethod(vtkFXToonEffect::NoOutline);
  EXPECT_EQ(FragmentShader(scene).find("Thickness"), std::string::npos);
}

TEST(ToonEffect, UniformChangesCompileNothing)
{
  Scene scene(Sphere(16));
  ShaderRecorder shaders(scene.Mapper);
  scene.Render();
  const std::string first = shaders.FS;
  const size_t programs = shaders.Programs.size();
  scene.Toon->SetNumberOfBands(5);
  scene.Toon->SetShininess(50);
  scene.Toon->SetUnlitColor(0, 0, 0);
  scene.Toon->SetOutlineWidth(7);
  scene.Render();
  EXPECT_EQ(shaders.Programs.size(), programs) << "the same program: uniforms only";
  EXPECT_EQ(shaders.FS, first);
  scene.Toon->SetOutlineMethod(vtkFXToonEffect::NoOutline);
  scene.Render();
  EXPECT_NE(shaders.FS, first) << "a mode change rebuilds";
}

namespace
{
// Pixels of `colour` on the row through the image's centre, left of the
// centre and right of it.
std::pair<int, int> RowCount(
  vtkFXFloatCapturePass* capture, int width, int height, glm::dvec3 colour)
{
  int left = 0, right = 0;
  for (int x = 0; x < width; ++x)
  {
    float rgba[4];
    capture->GetPixel(x, height / 2, rgba);
    if (glm::length(glm::dvec3(rgba[0], rgba[1], rgba[2]) - colour) < 0.05)
    {
      (x < width / 2 ? left : right)++;
    }
  }
  return { left, right };
}

// The silhouette radius in pixels of a sphere of radius r at the focal
// point, seen by the scene's camera.
double SilhouetteRadius(vtkCamera* camera, int height, double r)
{
  const double distance = camera->GetDistance();
  const double angle = std::asin(r / distance);
  return std::tan(angle) / std::tan(glm::radians(camera->GetViewAngle() / 2)) * height / 2;
}

struct HullScene : Scene
{
  explicit HullScene(int size = 200)
    : Scene(Sphere(64), size, size)
  {
    this->Toon->SetLitColor(1, 1, 1);
    this->Toon->SetUnlitColor(1, 1, 1);
    this->Toon->SetSpecularColor(0, 0, 0, 0);
    this->Toon->SetOutlineColor(1, 0, 0);
    this->Toon->SetOutlineMethodToHull();
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, 0, 3);
  }
};
}

TEST(ToonEffect, HullIsTheWidthInPixelsOutsideTheSilhouette)
{
  for (const double width : { 1.0, 5.0, 50.0 })
  {
    const int size = width > 10 ? 400 : 200; // the ring inside the image
    HullScene scene(size);
    scene.Toon->SetOutlineWidth(width);
    scene.Render();
    const auto ring = RowCount(scene.Capture, size, size, { 1, 0, 0 });
    EXPECT_NEAR(ring.first, width, 1.0) << "width " << width;
    EXPECT_NEAR(ring.second, width, 1.0) << "width " << width;
    const auto white = RowCount(scene.Capture, size, size, { 1, 1, 1 });
    const double r = SilhouetteRadius(scene.Renderer->GetActiveCamera(), size, 0.5);
    EXPECT_NEAR(white.first + white.second, 2 * r, 2.0) << "the sphere is untouched inside";
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
}

TEST(ToonEffect, HullInWorldUnitsIsTheSphereOfTheRadiusPlusTheWidth)
{
  HullScene scene;
  scene.Toon->SetOutlineWidth(0.05);
  scene.Toon->OutlineWidthInWorldUnitsOn();
  scene.Render();
  const auto ring = RowCount(scene.Capture, 200, 200, { 1, 0, 0 });
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  const double expected = SilhouetteRadius(camera, 200, 0.55) - SilhouetteRadius(camera, 200, 0.5);
  EXPECT_NEAR(ring.first, expected, 1.5);
  EXPECT_NEAR(ring.second, expected, 1.5);
  std::cout << "world-unit hull: " << ring.first << " and " << ring.second << " pixels, expected "
            << expected << "\n";
}

TEST(ToonEffect, HullOfWidthZeroOrWithoutNormalsDrawsNothing)
{
  HullScene zero;
  zero.Toon->SetOutlineWidth(0);
  zero.Render();
  EXPECT_EQ(RowCount(zero.Capture, 200, 200, { 1, 0, 0 }), std::make_pair(0, 0));

  vtkSmartPointer<vtkPolyData> mesh = Sphere(32);
  mesh->GetPointData()->SetNormals(nullptr);
  Scene bare(mesh, 100, 100);
  bare.Toon->SetOutlineMethodToHull();
  bare.Toon->SetOutlineColor(1, 0, 0);
  CapturedMessages messages;
  bare.Render();
  EXPECT_NE(messages.Text().find("hull outline needs"), std::string::npos) << messages.Text();
  EXPECT_EQ(messages.Errors(), 0);
  EXPECT_EQ(RowCount(bare.Capture, 100, 100, { 1, 0, 0 }), std::make_pair(0, 0));
}

TEST(ToonEffect, OpenMeshWithoutNormals)
{
  // half a sphere, open (boundary edges), no normals: the face normal lights
  // it; every covered pixel is one of the layers' colours, nothing else
  vtkNew<vtkSphereSource> half;
  half->SetThetaResolution(32);
  half->SetPhiResolution(32);
  half->SetEndPhi(110);
  half->Update();
  vtkSmartPointer<vtkPolyData> mesh = half->GetOutput();
  mesh->GetPointData()->SetNormals(nullptr);
  for (const int method : { vtkFXToonEffect::NormalOutline, vtkFXToonEffect::HullOutline })
  {
    Scene scene(mesh);
    AddSceneLights(scene.Renderer);
    scene.Toon->SetOutlineMethod(method);
    scene.Toon->SetSpecularColor(1, 1, 1, 1); // highlights replace: a fifth colour, white
    CapturedMessages messages;
    scene.Render();
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    const double* lit = scene.Actor->GetProperty()->GetDiffuseColor();
    const double* unlit = scene.Toon->GetUnlitColor();
    const double* outline = scene.Toon->GetOutlineColor();
    int covered = 0, other = 0;
    for (int y = 0; y < scene.Height; ++y)
    {
      for (int x = 0; x < scene.Width; ++x)
      {
        float rgba[4];
        scene.Capture->GetPixel(x, y, rgba);
        if (rgba[3] == 0.0f)
        {
          continue; // the background
        }
        ++covered;
        // the first light's colour scales the lit colour and the outline
        const glm::dvec3 c(rgba[0], rgba[1], rgba[2]);
        bool known = glm::length(c - glm::dvec3(unlit[0], unlit[1], unlit[2])) < 1e-5;
        for (const glm::dvec3& light : { glm::dvec3(1.0), glm::dvec3(1, 0.95, 0.9) })
        {
          known = known || glm::length(c - light * glm::dvec3(lit[0], lit[1], lit[2])) < 1e-5 ||
            glm::length(c - light * glm::dvec3(outline[0], outline[1], outline[2])) < 1e-5;
        }
        known = known ||
          (c.r > 0.75 && c.g > 0.75 && c.b > 0.75); // a highlight, lit by one of the lights
        other += known ? 0 : 1;
      }
    }
    EXPECT_GT(covered, 1000);
    EXPECT_EQ(other, 0) << "method " << method;
  }
}

TEST(ToonEffect, ExtremeViewports)
{
  for (const int size : { 1, 4096 })
  {
    Scene scene(Sphere(32), size, size);
    scene.Toon->SetOutlineMethodToHull();
    scene.Toon->SetOutlineWidth(50);
    CapturedMessages messages;
    scene.Render();
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
}

TEST(ToonEffect, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXToonEffect> toon;
  toon->AddRampColor(0.1, 0.2, 0.3);
  toon->SetOutlineMethodToHull();
  std::ostringstream text;
  toon->Print(text);
  for (const char* line : { "LitColor: 1, 1, 1", "UseActorColor: On", "UnlitColor: 0.5, 0.5, 0.5",
         "DiffuseThreshold: 0.1", "NumberOfBands: 2", "RampColors: 1", "RampColor: 0.1, 0.2, 0.3",
         "OutlineColor: 0, 0, 0", "LitOutlineThickness: 0.1", "UnlitOutlineThickness: 0.4",
         "SpecularColor: 1, 1, 1, 1", "Shininess: 10", "OutlineMethod: hull", "OutlineWidth: 2",
         "OutlineWidthInWorldUnits: Off", "Enabled: On" })
  {
    EXPECT_NE(text.str().find(line), std::string::npos) << line << " in\n" << text.str();
  }
}
