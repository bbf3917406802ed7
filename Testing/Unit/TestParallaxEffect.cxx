// vtkFXParallaxEffect against CPU models (GLM, double precision) at every covered pixel: a
// plane seen from 30 to 80 degrees off its normal, a smooth height field, and a float map whose
// texels hold their own coordinates read by glossy-texture (unlit), so that each pixel shows
// the coordinates the parallax moved it to. Each method against its own model (the book's one
// step, steep parallax's layers, relief mapping's bisections, in double), and each against the
// true hit of the view ray with the height field (a fine march, then bisection): the trade of
// lookups against error, and where the book's step breaks down.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXGlossyTextureEffect.h"
#include "vtkFXNormalMapEffect.h"
#include "vtkFXParallaxEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <iomanip>
#include <iostream>

using namespace vtkfx::test;

namespace
{
const int MapSize = 64;

/// Smooth hills and hollows, two periods each way: heights from 0.15 to 0.85.
glm::dvec3 Hills(double s, double t)
{
  return glm::dvec3(0.5 + 0.35 * std::sin(4 * M_PI * s) * std::sin(4 * M_PI * t));
}

/// A map whose texels hold their own coordinates: read bilinearly, it returns uv exactly
/// (away from the edges, where repeating wraps).
glm::dvec3 Coordinates(double s, double t)
{
  return { s, t, 0.0 };
}

vtkSmartPointer<vtkPolyData> Plane()
{
  vtkNew<vtkPlaneSource> plane; // in z = 0, u = x + 1/2, v = y + 1/2
  plane->SetOrigin(-0.5, -0.5, 0);
  plane->SetPoint1(0.5, -0.5, 0);
  plane->SetPoint2(-0.5, 0.5, 0);
  plane->SetResolution(2, 2);
  plane->Update();
  return plane->GetOutput();
}

struct Scene : MeshScene
{
  vtkNew<vtkFXParallaxEffect> Effect;
  vtkNew<vtkFXGlossyTextureEffect> Reader;
  vtkSmartPointer<vtkImageData> Heights = MakeImage(MapSize, MapSize, VTK_FLOAT, Hills);
  MapModel HeightModel{ Heights, true };

  /// The plane seen from `degrees` off its normal, from the -y side.
  explicit Scene(double degrees, int width = 80, int height = 80)
    : MeshScene(Plane(), width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    this->Actor->GetProperty()->LightingOff(); // the colour is the coordinates' texel
    this->Actor->GetProperty()->SetColor(1, 1, 1);
    const double a = glm::radians(degrees);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0, -2.5 * std::sin(a), 2.5 * std::cos(a));
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, degrees < 1 ? 1 : 0, degrees < 1 ? 0 : 1);
    camera->SetViewAngle(20); // the middle of the plane fills the view
    this->Renderer->ResetCameraClippingRange();
    this->Effect->SetImage(this->Heights);
    this->Reader->SetImage(MakeImage(MapSize, MapSize, VTK_FLOAT, Coordinates));
    this->Reader->SetFilterToLinear();
  }

  void Add()
  {
    ASSERT_EQ(this->Effect->PrepareActor(this->Actor), "");
    ASSERT_EQ(this->Reader->PrepareActor(this->Actor), "");
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Effect);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Reader);
  }

  double FieldAt(const glm::dvec2& uv) const
  {
    return this->Effect->GetScale() * (this->HeightModel.Bilinear(uv).x - 0.5);
  }

  /// The method's model at the plane point of coordinates uv0, the ray's coordinates per unit
  /// of height w (as the shader's vtkfxParallax, in double).
  glm::dvec2 Method(const glm::dvec2& uv0, const glm::dvec2& w) const
  {
    const double scale = this->Effect->GetScale();
    const int method = this->Effect->GetMethod();
    if (method == vtkFXParallaxEffect::Book)
    {
      const double m = this->Effect->GetMaxOffset();
      return uv0 + glm::clamp(this->FieldAt(uv0) * w, glm::dvec2(-m), glm::dvec2(m));
    }
    const int steps = this->Effect->GetNumberOfSteps();
    const double dz = scale / steps;
    double z = 0.5 * scale, above = z;
    for (int i = 0; i <= steps; ++i)
    {
      z = 0.5 * scale - i * dz;
      if (z <= this->FieldAt(uv0 + z * w))
      {
        break;
      }
      above = z;
    }
    if (method == vtkFXParallaxEffect::Relief && z < above)
    {
      double below = z;
      for (int k = 0; k < this->Effect->GetNumberOfRefinements(); ++k)
      {
        const double mid = 0.5 * (above + below);
        (mid <= this->FieldAt(uv0 + mid * w) ? below : above) = mid;
      }
      z = 0.5 * (above + below);
    }
    return uv0 + z * w;
  }

  /// The true first hit of the ray with the field: a march of 4000 steps, then bisection.
  glm::dvec2 Truth(const glm::dvec2& uv0, const glm::dvec2& w) const
  {
    const double scale = this->Effect->GetScale();
    const int n = 4000;
    double above = 0.5 * scale, z = above;
    for (int i = 0; i <= n; ++i)
    {
      z = 0.5 * scale - scale * i / n;
      if (z <= this->FieldAt(uv0 + z * w))
      {
        break;
      }
      above = z;
    }
    double below = z;
    for (int k = 0; k < 50 && above > below; ++k)
    {
      const double mid = 0.5 * (above + below);
      (mid <= this->FieldAt(uv0 + mid * w) ? below : above) = mid;
    }
    return uv0 + 0.5 * (above + below) * w;
  }

  struct Errors
  {
    double WorstToModel = 0, TruthRms = 0, TruthWorst = 0; ///< in texels
    int Compared = 0, BeyondModel = 0;
  };

  /// Every pixel whose coordinates (model and drawn) are away from the map's edges.
  Errors Compare(double tolerance)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const double* eye = this->Renderer->GetActiveCamera()->GetPosition();
    Errors e;
    double sum = 0;
    ForEachPixel(camera, this->Mesh, glm::dmat4(1.0), this->Width, this->Height,
      this->Capture.Get(), [&](int, int, const std::optional<Hit>& hit, const float* rgba) {
        if (!hit)
        {
          return;
        }
        const glm::dvec3 P = hit->Position;
        const glm::dvec3 V = glm::normalize(glm::dvec3(eye[0], eye[1], eye[2]) - P);
        const glm::dvec2 uv0(P.x + 0.5, P.y + 0.5);
        const glm::dvec2 w = glm::dvec2(V.x, V.y) / std::max(V.z, 1e-3);
        const glm::dvec2 model = this->Method(uv0, w), truth = this->Truth(uv0, w);
        const glm::dvec2 drawn(rgba[0], rgba[1]);
        const double edge = 1.0 / MapSize;
        auto inside = [edge](const glm::dvec2& uv) {
          return uv.x > edge && uv.x < 1 - edge && uv.y > edge && uv.y < 1 - edge;
        };
        if (!inside(model) || !inside(truth) || !inside(drawn))
        {
          return;
        }
        ++e.Compared;
        const double off = glm::length(drawn - model) * MapSize;
        if (off > tolerance)
        {
          ++e.BeyondModel;
        }
        else
        {
          e.WorstToModel = std::max(e.WorstToModel, off);
        }
        const double toTruth = glm::length(drawn - truth) * MapSize;
        e.TruthWorst = std::max(e.TruthWorst, toTruth);
        sum += toTruth * toTruth;
      });
    e.TruthRms = e.Compared ? std::sqrt(sum / e.Compared) : -1;
    EXPECT_GT(e.Compared, this->Width * this->Height / 8); // the plane's middle, in view
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u) << "no NaN or Inf on screen";
    return e;
  }
};

struct Setting
{
  int Method, Steps, Refine;
  const char* Name;
};
}

//------------------------------------------------------------------------------
TEST(ParallaxEffect, EachMethodMatchesItsModelAndTheTrueHitAsItsLookupsAllow)
{
  // the GPU against each method's double model: a layer decision may flip where the ray
  // passes within float rounding of a layer (a few pixels); then each against the true hit
  const std::vector<Setting> settings = { { vtkFXParallaxEffect::Book, 0, 0, "book" },
    { vtkFXParallaxEffect::Steep, 8, 0, "steep 8" },
    { vtkFXParallaxEffect::Steep, 32, 0, "steep 32" },
    { vtkFXParallaxEffect::Relief, 8, 5, "relief 8+5" },
    { vtkFXParallaxEffect::Relief, 16, 8, "relief 16+8" } };
  std::map<std::string, std::map<double, double>> rms;
  std::cout
    << "| method | lookups | 30 deg RMS / max | 60 deg | 80 deg |  (texels, vs the true hit)\n";
  for (const Setting& s : settings)
  {
    std::ostringstream row;
    row << "| " << s.Name << " | "
        << (s.Method == vtkFXParallaxEffect::Book ? 1 : s.Steps + 1 + s.Refine) << " |";
    for (double degrees : { 30.0, 60.0, 80.0 })
    {
      Scene scene(degrees);
      scene.Effect->SetScale(0.08);
      scene.Effect->SetMethod(s.Method);
      scene.Effect->SetNumberOfSteps(std::max(1, s.Steps));
      scene.Effect->SetNumberOfRefinements(s.Refine);
      scene.Effect->SetMaxOffset(1.0); // the book's clamp is its own test
      scene.Add();
      scene.Render();
      const Scene::Errors e = scene.Compare(0.02);
      EXPECT_LE(e.BeyondModel, e.Compared / 100 + 2)
        << s.Name << " at " << degrees << " degrees: pixels beyond 0.02 texels of the model";
      EXPECT_LT(e.WorstToModel, 0.02);
      rms[s.Name][degrees] = e.TruthRms;
      row << " " << std::setprecision(3) << e.TruthRms << " / " << e.TruthWorst << " |";
    }
    std::cout << row.str() << "\n";
  }
  // the trade: more lookups, closer to the true hit; the book's step breaks down at grazing
  // angles (its error grows with the angle's tangent)
  for (double degrees : { 60.0, 80.0 })
  {
    EXPECT_LT(rms["relief 16+8"][degrees], rms["steep 32"][degrees]);
    EXPECT_LT(rms["steep 32"][degrees], rms["steep 8"][degrees]);
    EXPECT_LT(rms["relief 8+5"][degrees], rms["book"][degrees]);
  }
  EXPECT_GT(rms["book"][80.0], 3 * rms["book"][30.0]);
  EXPECT_LT(rms["relief 16+8"][80.0], 0.25) << "relief mapping holds at grazing angles";
}

TEST(ParallaxEffect, TheBooksOffsetIsClampedToMaxOffset)
{
  Scene scene(70.0);
  scene.Effect->SetScale(0.2);
  scene.Effect->SetMethodToBook();
  scene.Effect->SetMaxOffset(0.01);
  scene.Add();
  scene.Render();
  const Scene::Errors e = scene.Compare(0.02);
  EXPECT_LE(e.BeyondModel, e.Compared / 100 + 2);
}

TEST(ParallaxEffect, ScaleZeroLeavesTheCoordinates)
{
  Scene scene(50.0);
  scene.Effect->SetScale(0);
  scene.Add();
  scene.Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  double worst = 0;
  ForEachPixel(camera, scene.Mesh, glm::dmat4(1.0), scene.Width, scene.Height, scene.Capture.Get(),
    [&](int, int, const std::optional<Hit>& hit, const float* rgba) {
      if (hit && hit->Position.x > -0.48 && hit->Position.x < 0.48 && hit->Position.y > -0.48 &&
        hit->Position.y < 0.48)
      {
        worst = std::max(worst,
          glm::length(glm::dvec2(rgba[0], rgba[1]) -
            glm::dvec2(hit->Position.x + 0.5, hit->Position.y + 0.5)));
      }
    });
  EXPECT_LT(worst, 2e-5);
}

TEST(ParallaxEffect, ExtremesStayFinite)
{
  // grazing (89.5 degrees), huge scale, one step, tiny and huge coordinates, a 1 x 1 viewport
  for (double degrees : { 0.0, 89.5 })
  {
    for (double scale : { 1e-6, 1.0, 1e6 })
    {
      for (int method :
        { vtkFXParallaxEffect::Book, vtkFXParallaxEffect::Steep, vtkFXParallaxEffect::Relief })
      {
        Scene scene(degrees, 32, 32);
        scene.Actor->SetScale(scale);
        scene.Effect->SetScale(scale);
        scene.Effect->SetMethod(method);
        scene.Effect->SetNumberOfSteps(1);
        scene.Renderer->ResetCamera();
        scene.Add();
        scene.Render();
        EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u)
          << degrees << " degrees, scale " << scale << ", method " << method;
      }
    }
  }
  Scene one(40.0, 1, 1);
  one.Add();
  one.Render();
  EXPECT_EQ(one.Capture->CountNonFiniteValues(), 0u);
}

TEST(ParallaxEffect, WithoutAReaderItIsIdleAndSaysWhy)
{
  Scene scene(40.0);
  ASSERT_EQ(scene.Effect->PrepareActor(scene.Actor), "");
  vtkFXEffectStack::For(scene.Actor)->AddEffect(scene.Effect);
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("parallax on vtkOpenGLActor"), std::string::npos);
  EXPECT_NE(messages.Text().find("changes nothing: no effect of the actor reads the texture "
                                 "coordinates it moves"),
    std::string::npos)
    << messages.Text();
  // a normal map reads them: no longer idle
  vtkNew<vtkFXNormalMapEffect> bumps;
  bumps->SetImage(scene.Heights);
  vtkFXEffectStack::For(scene.Actor)->AddEffect(bumps);
  scene.Actor->GetProperty()->LightingOn();
  EXPECT_FALSE(scene.Effect->IsIdle(scene.Actor)) << scene.Effect->GetIdleReason(scene.Actor);
  scene.Effect->SetImage(nullptr);
  EXPECT_EQ(scene.Effect->GetIdleReason(scene.Actor),
    "it has no height (height=FILE, or SetHeightImage / SetHeightTexture)");
}

TEST(ParallaxEffect, AMeshWithoutTextureCoordinatesIsRefused)
{
  vtkNew<vtkSphereSource> plain;
  plain->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(plain->GetOutput());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkFXParallaxEffect> effect;
  EXPECT_EQ(effect->PrepareActor(actor), "the mesh has no point texture coordinates");
}
