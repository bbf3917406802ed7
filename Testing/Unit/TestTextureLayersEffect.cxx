// vtkFXTextureLayersEffect against a CPU model (GLM, double precision) at every covered pixel:
// the mesh's texture coordinates interpolated at the point the pixel's ray hits, GL's bilinear
// lookup of both maps (repeating), the day texel lit by VTK's Phong model, and the night texel
// added by 1 - l, l the key light's min(1, a max(0, N.L)) at the pixel or interpolated from the
// vertices; the book's own mix, the key light, the refusals and the extremes.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXTextureLayersEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkLight.h>
#include <vtkPointData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.9, 0.85, 1.0), SpecularColour(1.0, 0.9, 0.7), NightFilter(0.8, 0.9, 1.2);
const double Ka = 0.1, Kd = 0.8, Ks = 0.5, Shininess = 20;

/// The night layer: another smooth map, so that a swapped or shifted layer shows.
glm::dvec3 NightMap(double s, double t)
{
  return { 0.6 + 0.35 * std::sin(2 * M_PI * s + 1.0), 0.4 + 0.3 * std::cos(M_PI * t),
    0.3 + 0.25 * std::sin(4 * M_PI * s) * std::sin(M_PI * t) };
}

struct Scene : MeshScene
{
  vtkNew<vtkFXTextureLayersEffect> Effect;
  vtkSmartPointer<vtkImageData> Day = MakeImage(64, 32, VTK_FLOAT, Smooth);
  vtkSmartPointer<vtkImageData> NightImage = MakeImage(48, 24, VTK_FLOAT, NightMap);

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    vtkProperty* p = this->Actor->GetProperty();
    p->SetColor(Colour.x, Colour.y, Colour.z);
    p->SetAmbient(Ka);
    p->SetDiffuse(Kd);
    p->SetSpecular(Ks);
    p->SetSpecularPower(Shininess);
    p->SetSpecularColor(SpecularColour.x, SpecularColour.y, SpecularColour.z);
    this->Effect->SetFilterToLinear();
    this->Effect->SetDayImage(this->Day);
    this->Effect->SetNightImage(this->NightImage);
    this->Effect->SetNightColor(NightFilter.x, NightFilter.y, NightFilter.z);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(1.4, -1.6, 0.9);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    this->Renderer->ResetCamera();
  }

  /// A light from `position` towards the origin; the terminator crosses the visible side.
  vtkLight* AddLight(
    const glm::dvec3& position, double intensity = 1.0, const glm::dvec3& colour = glm::dvec3(1.0))
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(position.x, position.y, position.z);
    light->SetFocalPoint(0, 0, 0);
    light->SetIntensity(intensity);
    light->SetColor(colour.x, colour.y, colour.z);
    this->Renderer->AddLight(light);
    return light;
  }

  void Add()
  {
    ASSERT_EQ(this->Effect->PrepareActor(this->Actor), "");
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect);
  }

  /// The key light's level at view-space point P of unit normal N (the brightest light).
  static double Level(
    const std::vector<LightModel>& lights, const glm::dvec3& P, const glm::dvec3& N)
  {
    size_t key = 0;
    auto brightness = [](const LightModel& l) { return (l.Color.x + l.Color.y + l.Color.z) / 3; };
    for (size_t i = 1; i < lights.size(); ++i)
    {
      key = brightness(lights[i]) > brightness(lights[key]) ? i : key;
    }
    glm::dvec3 L;
    const double a = lights[key].Towards(P, L);
    return std::min(1.0, a * std::max(0.0, glm::dot(N, L)));
  }

  /// Every covered pixel against the model (the level per pixel, or from the vertices with
  /// `vertex`); the worst channel difference. `book`: the book's formula instead of VTK's
  /// Phong (its one directional light, no ambient or specular, diffuse 1, white).
  double Compare(bool vertex, double tolerance, bool book = false)
  {
    const MapModel day(this->Day, true), night(this->NightImage, true);
    const double* n = this->Effect->GetNightColor();
    const glm::dvec3 Night(n[0], n[1], n[2]);
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    vtkDataArray* tcoords = this->Mesh->GetPointData()->GetTCoords();
    vtkDataArray* normals = this->Mesh->GetPointData()->GetNormals();
    const bool lit = this->Actor->GetProperty()->GetLighting();
    double worst = 0;
    int covered = 0, mismatches = 0, beyond = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit || rgba[3] == 0.0f)
        {
          mismatches += !hit ? (rgba[0] + rgba[1] + rgba[2] > 1e-7f ? 1 : 0) : 1;
          return;
        }
        const glm::dvec2 uv = HitCoordinates(tcoords, hit->Ids, hit->Barycentric);
        const glm::dvec3 D = day.Bilinear(uv), M = night.Bilinear(uv);
        glm::dvec3 want = (Ka + Kd) * Colour * D; // unlit: VTK's ambient + diffuse colour
        if (lit)
        {
          const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
          const glm::dvec3 V = camera.ToViewer(hit->Position);
          const glm::dvec3 N = ViewNormal(*hit, model, camera.View);
          double level = Level(lights, P, N);
          if (vertex)
          {
            level = 0; // the vertices' levels, interpolated (perspective-correct)
            for (int k = 0; k < 3; ++k)
            {
              double n[3], p[3];
              normals->GetTuple(hit->Ids[k], n);
              this->Mesh->GetPoint(hit->Ids[k], p);
              const glm::dvec3 Pk(camera.View * model * glm::dvec4(p[0], p[1], p[2], 1.0));
              const glm::dvec3 Nk =
                glm::normalize(ToViewNormal(glm::dvec3(n[0], n[1], n[2]), model, camera.View));
              level += hit->Barycentric[k] * Level(lights, Pk, Nk);
            }
          }
          if (book)
          {
            // the book: mix(nighttimeColor, daytimeColor, levelOfLighting)
            want = glm::mix(Night * M, lights[0].Color * D, level);
          }
          else
          {
            glm::dvec3 d(0.0), s(0.0);
            AddLights(lights, N, V, P, Shininess, d, s);
            want = (Ka + Kd * d) * Colour * D + Ks * SpecularColour * s + (1 - level) * Night * M;
          }
        }
        ++covered;
        double off = 0;
        for (int c = 0; c < 3; ++c)
        {
          off = std::max(off, std::abs(rgba[c] - want[c]));
        }
        if (off > tolerance)
        {
          ++beyond;
          std::cout << "  pixel " << x << "," << y << " off by " << off << "\n";
          return;
        }
        worst = std::max(worst, off);
      });
    // vtkTexturedSphereSource's pole is a point a column, so the fan's triangles meet along
    // edges across which the coordinates jump: a pixel centre on one takes either side's
    EXPECT_LE(beyond, 2) << "pixels beyond " << tolerance;
    EXPECT_GT(covered, this->Width * this->Height / 8);
    EXPECT_LE(mismatches, 6) << "pixel centres on the rim or an edge may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return worst;
  }
};
}

//------------------------------------------------------------------------------
TEST(TextureLayersEffect, TheBooksMixUnderOneDirectionalLight)
{
  // the book's setup: one directional light (coloured), diffuse 1, no ambient or specular
  Scene scene(TexturedSphere(48));
  vtkProperty* p = scene.Actor->GetProperty();
  p->SetColor(1, 1, 1);
  p->SetAmbient(0);
  p->SetDiffuse(1);
  p->SetSpecular(0);
  scene.AddLight({ 2, 0.5, 0.3 }, 1.0, { 1.0, 0.9, 0.8 })->SetPositional(false);
  scene.Add();
  scene.Render();
  const double worst = scene.Compare(false, 3e-5, true);
  std::cout << "the book's mix: worst " << worst << "\n";
}

TEST(TextureLayersEffect, PixelLevelMatchesPhongOfTheDayMapPlusTheNightMap)
{
  // the key light (the brighter) draws the terminator; the dim one lights the day map only
  Scene scene(TexturedSphere(48));
  scene.AddLight({ -0.5, -2, 1.5 }, 0.35);
  scene.AddLight({ 2, 0.5, 0.3 }, 1.0, { 1.0, 0.95, 0.85 });
  scene.Add();
  scene.Render();
  const double worst = scene.Compare(false, 3e-5);
  std::cout << "per pixel, 2 lights: worst " << worst << "\n";
}

TEST(TextureLayersEffect, VertexLevelIsTheVertexValuesInterpolated)
{
  // the book's per-vertex level on a coarse mesh: the GPU against the interpolated model, and
  // how far that is from the per-pixel level (the approximation's cost in accuracy)
  for (int resolution : { 8, 16, 48 })
  {
    Scene scene(TexturedSphere(resolution));
    scene.AddLight({ 2, 0.5, 0.3 });
    scene.Effect->SetLevelToVertex();
    scene.Add();
    scene.Render();
    const double worst = scene.Compare(true, 3e-5);
    // the same pixels against the per-pixel model: the error of interpolating the level
    const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
    const std::vector<LightModel> lights = ViewLights(scene.Renderer, camera.View);
    const glm::dmat4 model = ToGLM(scene.Actor->GetMatrix());
    const MapModel night(scene.NightImage, true);
    vtkDataArray* tcoords = scene.Mesh->GetPointData()->GetTCoords();
    vtkDataArray* normals = scene.Mesh->GetPointData()->GetNormals();
    double gap = 0;
    ForEachPixel(camera, scene.Mesh, model, scene.Width, scene.Height, scene.Capture.Get(),
      [&](int, int, const std::optional<Hit>& hit, const float*) {
        if (!hit)
        {
          return;
        }
        const glm::dvec2 uv = HitCoordinates(tcoords, hit->Ids, hit->Barycentric);
        double vertexLevel = 0;
        for (int k = 0; k < 3; ++k)
        {
          double n[3], p[3];
          normals->GetTuple(hit->Ids[k], n);
          scene.Mesh->GetPoint(hit->Ids[k], p);
          vertexLevel += hit->Barycentric[k] *
            Scene::Level(lights, glm::dvec3(camera.View * model * glm::dvec4(p[0], p[1], p[2], 1)),
              glm::normalize(ToViewNormal(glm::dvec3(n[0], n[1], n[2]), model, camera.View)));
        }
        const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
        const double pixelLevel = Scene::Level(lights, P, ViewNormal(*hit, model, camera.View));
        const glm::dvec3 M = NightFilter * night.Bilinear(uv);
        gap = std::max(gap, std::abs(vertexLevel - pixelLevel) * std::max({ M.x, M.y, M.z }));
      });
    std::cout << resolution << " x " << resolution << " per vertex: worst " << worst
              << " against its model, " << gap << " from the per-pixel level\n";
    EXPECT_GT(gap, resolution == 8 ? 0.02 : 0.0) << "a coarse mesh's terminator differs";
  }
}

TEST(TextureLayersEffect, PositionalAndSpotLightsAttenuateTheLevelUpToOne)
{
  // close to a positional light the attenuation exceeds 1: the level stops at 1 (no negative
  // night); a spot's cone ends the day side at its rim
  for (bool spot : { false, true })
  {
    Scene scene(TexturedSphere(48));
    vtkLight* light = scene.AddLight({ 1.0, -0.4, 0.6 });
    light->SetPositional(true);
    light->SetAttenuationValues(0.2, 0.3, 0.1);
    light->SetConeAngle(spot ? 25 : 180);
    light->SetExponent(spot ? 2 : 1);
    scene.Add();
    scene.Render();
    const double worst = scene.Compare(false, 3e-5);
    std::cout << (spot ? "spot" : "positional") << " light: worst " << worst << "\n";
  }
}

TEST(TextureLayersEffect, UnlitShowsTheDayMapAlone)
{
  Scene scene(TexturedSphere(32));
  scene.Actor->GetProperty()->LightingOff();
  scene.AddLight({ 2, 0.5, 0.3 });
  scene.Add();
  scene.Render();
  scene.Compare(false, 2e-5);
}

TEST(TextureLayersEffect, TheHeadlightShowsTheNightOnlyAtTheLimb)
{
  Scene scene(TexturedSphere(48)); // VTK's headlight: the renderer's default light
  scene.Add();
  scene.Render();
  scene.Compare(false, 3e-5);
}

TEST(TextureLayersEffect, NightColourExtremes)
{
  // 0: the day side alone; 1e6: far beyond 1, finite; negative and NaN: an error, taken as 0
  for (double c : { 0.0, 1e6 })
  {
    Scene scene(TexturedSphere(32));
    scene.AddLight({ 2, 0.5, 0.3 });
    scene.Effect->SetNightColor(c, c, c);
    scene.Add();
    scene.Render();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    if (c == 0)
    {
      scene.Compare(false, 3e-5);
    }
  }
  vtkNew<vtkFXTextureLayersEffect> effect;
  CapturedMessages messages;
  effect->SetNightColor(-1, 0.5, std::nan(""));
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_NE(messages.Text().find("texture-layers: NightColor -1, 0.5, nan has a component below 0"),
    std::string::npos)
    << messages.Text();
  EXPECT_EQ(effect->GetNightColor()[0], 0.0);
  EXPECT_EQ(effect->GetNightColor()[1], 0.5);
  EXPECT_EQ(effect->GetNightColor()[2], 0.0);
}

TEST(TextureLayersEffect, TinyAndHugeCoordinatesAndAOnePixelViewport)
{
  for (double scale : { 1e-6, 1e6 })
  {
    Scene scene(TexturedSphere(32));
    scene.Actor->SetScale(scale);
    scene.AddLight({ 2, 0.5, 0.3 });
    scene.Add();
    scene.Renderer->ResetCamera();
    scene.Render();
    const double worst = scene.Compare(false, 5e-5);
    std::cout << "scale " << scale << ": worst " << worst << "\n";
  }
  Scene one(TexturedSphere(16), 1, 1);
  one.Add();
  one.Render();
  EXPECT_EQ(one.Capture->CountNonFiniteValues(), 0u);
}

TEST(TextureLayersEffect, IdleUntilBothMapsAreSetAndSaysWhichIsMissing)
{
  Scene scene(TexturedSphere(24));
  scene.Effect->SetNightImage(nullptr);
  scene.Add();
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 0);
  EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("texture-layers on vtkOpenGLActor"), std::string::npos);
  EXPECT_NE(messages.Text().find(
              "changes nothing: it has no night (night=FILE, or SetNightImage / SetNightTexture)"),
    std::string::npos)
    << messages.Text();
  // the keys the descriptions and Python use
  EXPECT_TRUE(scene.Effect->SetImageParameter("night", scene.NightImage));
  EXPECT_EQ(scene.Effect->GetNightImage(), scene.NightImage.Get());
  EXPECT_TRUE(scene.Effect->SetImageParameter("day", scene.Day));
  EXPECT_FALSE(scene.Effect->SetImageParameter("map", scene.Day));
  EXPECT_FALSE(scene.Effect->IsIdle(scene.Actor));
  scene.Effect->SetDayImage(nullptr);
  EXPECT_EQ(scene.Effect->GetIdleReason(scene.Actor),
    "it has no day (day=FILE, or SetDayImage / SetDayTexture)");
}

TEST(TextureLayersEffect, AMeshWithoutTextureCoordinatesIsRefused)
{
  vtkNew<vtkSphereSource> plain;
  plain->Update();
  Scene scene(plain->GetOutput());
  EXPECT_EQ(scene.Effect->PrepareActor(scene.Actor), "the mesh has no point texture coordinates");
}
