// vtkFXGlossyTextureEffect against a CPU model (GLM, double precision) at every covered pixel:
// the mesh's texture coordinates interpolated at the point the pixel's ray hits, GL's bilinear
// lookup (repeating both ways), its RGB the diffuse and ambient colour and its alpha (or
// 1 - alpha) the specular colour's weight in VTK's Phong model; the refusals and the extremes.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXGlossyTextureEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkSphereSource.h>

#include <vtkLight.h>
#include <vtkPointData.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Colour(0.9, 0.85, 1.0), SpecularColour(1.0, 0.9, 0.7);
const double Ka = 0.15, Kd = 0.7, Ks = 0.8, Shininess = 25;

/// RGB smooth, alpha a smooth band: gloss varies across the highlight.
glm::dvec4 Glossy(double s, double t)
{
  return glm::dvec4(Smooth(s, t), 0.5 + 0.45 * std::sin(4 * M_PI * s) * std::cos(M_PI * t));
}

struct Scene : MeshScene
{
  vtkNew<vtkFXGlossyTextureEffect> Effect;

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
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(1.4, -1.6, 0.9);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    this->Renderer->ResetCamera();
    vtkNew<vtkLight> sun; // the highlight on the visible side
    sun->SetLightTypeToSceneLight();
    sun->SetPosition(2, -0.5, 1.5);
    sun->SetFocalPoint(0, 0, 0);
    this->Renderer->AddLight(sun);
  }

  void Add()
  {
    ASSERT_EQ(this->Effect->PrepareActor(this->Actor), "");
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect);
  }

  /// Every covered pixel against the model; the worst channel difference.
  double Compare(const MapModel& map, bool oneMinusAlpha, double tolerance)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    const std::vector<LightModel> lights = ViewLights(this->Renderer, camera.View);
    vtkDataArray* tcoords = this->Mesh->GetPointData()->GetTCoords();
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
        const glm::dvec4 texel = map.Bilinear4(uv);
        const double gloss = oneMinusAlpha ? 1 - texel.a : texel.a;
        // unlit, VTK draws ambient + diffuse colour: (Ka + Kd) C
        glm::dvec3 want = (Ka + Kd) * Colour * glm::dvec3(texel);
        if (lit)
        {
          const glm::dvec3 P(camera.View * glm::dvec4(hit->Position, 1.0));
          const glm::dvec3 V = camera.ToViewer(hit->Position);
          const glm::dvec3 N = ViewNormal(*hit, model, camera.View);
          glm::dvec3 d(0.0), s(0.0);
          AddLights(lights, N, V, P, Shininess, d, s);
          want = (Ka + Kd * d) * Colour * glm::dvec3(texel) + s * Ks * SpecularColour * gloss;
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
TEST(GlossyTextureEffect, AlphaIsTheHighlightsStrengthAndRGBTheDiffuseColour)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Glossy, 4);
  const MapModel map(image, true);
  for (int gloss : { vtkFXGlossyTextureEffect::Alpha, vtkFXGlossyTextureEffect::OneMinusAlpha })
  {
    Scene scene(TexturedSphere(48));
    scene.Effect->SetImage(image);
    scene.Effect->SetGloss(gloss);
    scene.Add();
    scene.Render();
    const double worst = scene.Compare(map, gloss == vtkFXGlossyTextureEffect::OneMinusAlpha, 3e-5);
    std::cout << "gloss=" << vtkFXGlossyTextureEffect::GetGlossAsString(gloss)
              << ", float RGBA map: worst " << worst << "\n";
  }
}

TEST(GlossyTextureEffect, UnlitShowsTheTexelTimesTheColour)
{
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Glossy, 4);
  Scene scene(TexturedSphere(32));
  scene.Actor->GetProperty()->LightingOff();
  scene.Effect->SetImage(image);
  scene.Add();
  scene.Render();
  scene.Compare(MapModel(image, true), false, 2e-5);
}

TEST(GlossyTextureEffect, AnRGBMapIsAllGloss)
{
  // no alpha: alpha 1, the whole highlight (and none with one-minus-alpha)
  vtkSmartPointer<vtkImageData> image = MakeImage(64, 32, VTK_FLOAT, Smooth);
  for (bool inverted : { false, true })
  {
    Scene scene(TexturedSphere(32));
    scene.Effect->SetImage(image);
    scene.Effect->SetGloss(
      inverted ? vtkFXGlossyTextureEffect::OneMinusAlpha : vtkFXGlossyTextureEffect::Alpha);
    scene.Add();
    scene.Render();
    scene.Compare(MapModel(image, true), inverted, 3e-5);
  }
}

TEST(GlossyTextureEffect, CoordinatesBeyondOneRepeat)
{
  // the mesh's coordinates times 3 (a tiled map), as vtkTexture repeats
  vtkSmartPointer<vtkPolyData> mesh = TexturedSphere(32);
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  for (vtkIdType i = 0; i < tcoords->GetNumberOfTuples(); ++i)
  {
    tcoords->SetTuple2(i, 3 * tcoords->GetComponent(i, 0) - 1, 3 * tcoords->GetComponent(i, 1));
  }
  vtkSmartPointer<vtkImageData> image = MakeImage(16, 8, VTK_FLOAT, Glossy, 4);
  Scene scene(mesh);
  scene.Effect->SetImage(image);
  scene.Add();
  scene.Render();
  scene.Compare(MapModel(image, true), false, 3e-5);
}

TEST(GlossyTextureEffect, AMeshWithoutTextureCoordinatesIsRefused)
{
  vtkNew<vtkSphereSource> plain;
  plain->Update();
  Scene scene(plain->GetOutput());
  EXPECT_EQ(scene.Effect->PrepareActor(scene.Actor), "the mesh has no point texture coordinates");
  vtkNew<vtkActor> bare;
  EXPECT_EQ(scene.Effect->PrepareActor(bare), "the actor has no polydata mapper");
}

TEST(GlossyTextureEffect, WithoutAMapItIsIdleAndSaysWhy)
{
  Scene scene(TexturedSphere(24));
  scene.Add();
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 0);
  EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("glossy-texture on vtkOpenGLActor"), std::string::npos);
  EXPECT_NE(
    messages.Text().find("changes nothing: it has no map (map=FILE, or SetImage / SetTexture)"),
    std::string::npos)
    << messages.Text();
}
