// Float readback against CPU reference models (GLM, double precision):
// an unlit constant-coloured quad, and a lit sphere whose Blinn-Phong value
// under VTK's headlight is computed per pixel by casting a ray through the
// pixel centre into the same triangle mesh.
#include "vtkFXFloatCapturePass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderStepsPass.h>
#include <vtkShaderProperty.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

using vtkfx::test::CameraModel;
using vtkfx::test::Hit;
using vtkfx::test::Intersect;
using vtkfx::test::NewWindow;

namespace
{
struct Capture
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXFloatCapturePass> Pass;
  vtkSmartPointer<vtkRenderWindow> Window;

  Capture(int width, int height)
  {
    this->Pass->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Pass);
    this->Window = NewWindow(this->Renderer, width, height);
  }
  ~Capture() { this->Window->Finalize(); }
  glm::dvec4 At(int x, int y)
  {
    float v[4] = { -1, -1, -1, -1 };
    EXPECT_TRUE(this->Pass->GetPixel(x, y, v)) << x << "," << y;
    return glm::dvec4(v[0], v[1], v[2], v[3]);
  }
};

}

TEST(FloatReadback, UnlitQuadIsItsColourExactly)
{
  Capture capture(64, 64);
  vtkNew<vtkPlaneSource> plane; // the unit square at z = 0, facing +z
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> quad;
  quad->SetMapper(mapper);
  // Not multiples of 1/255: an 8-bit readback cannot give these back.
  const glm::dvec3 colour(0.123, 0.4567, 0.789);
  quad->GetProperty()->SetColor(colour.r, colour.g, colour.b);
  quad->GetProperty()->LightingOff();
  quad->GetProperty()->SetOpacity(1.0);
  capture.Renderer->AddActor(quad);
  capture.Renderer->SetBackground(0.0, 0.0, 0.0);
  capture.Window->Render();

  ASSERT_EQ(capture.Pass->GetCaptureWidth(), 64);
  ASSERT_EQ(capture.Pass->GetCaptureHeight(), 64);
  // With lighting off VTK writes ambient + diffuse colour: 0*colour + 1*colour.
  for (const glm::ivec2 p : { glm::ivec2(32, 32), glm::ivec2(20, 40), glm::ivec2(45, 25) })
  {
    const glm::dvec4 v = capture.At(p.x, p.y);
    EXPECT_NEAR(v.r, colour.r, 1e-6);
    EXPECT_NEAR(v.g, colour.g, 1e-6);
    EXPECT_NEAR(v.b, colour.b, 1e-6);
    EXPECT_NEAR(v.a, 1.0, 1e-6);
  }
  // The 8-bit window copy is the same colour, quantised.
  const auto rgba = vtkfx::test::Pixel(capture.Window, 32, 32);
  EXPECT_NEAR(rgba[0], colour.r * 255, 0.51);
  EXPECT_NEAR(rgba[1], colour.g * 255, 0.51);
  EXPECT_NEAR(rgba[2], colour.b * 255, 0.51);
  // The corner is background (the camera frames the quad with a margin).
  const glm::dvec4 corner = capture.At(0, 0);
  EXPECT_NEAR(corner.r, 0.0, 1e-7);
}

TEST(FloatReadback, LitSphereMatchesBlinnPhongUnderTheHeadlight)
{
  const int width = 96, height = 80;
  Capture capture(width, height);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  sphere->Update();
  vtkPolyData* mesh = sphere->GetOutput();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  const glm::dvec3 colour(0.8, 0.3, 0.2), specularColour(1.0, 1.0, 1.0);
  const double ka = 0.1, kd = 0.7, ks = 0.4, power = 20.0;
  vtkProperty* property = actor->GetProperty();
  property->SetColor(colour.r, colour.g, colour.b); // ambient and diffuse colour
  property->SetAmbient(ka);
  property->SetDiffuse(kd);
  property->SetSpecular(ks);
  property->SetSpecularColor(specularColour.r, specularColour.g, specularColour.b);
  property->SetSpecularPower(power);
  capture.Renderer->AddActor(actor);
  vtkNew<vtkLight> headlight; // white, intensity 0.9, along the view direction
  headlight->SetLightTypeToHeadlight();
  headlight->SetIntensity(0.9);
  capture.Renderer->AddLight(headlight);
  vtkCamera* camera = capture.Renderer->GetActiveCamera();
  camera->SetPosition(0.4, 0.3, 2.5); // off-axis, so the view is not symmetric
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  capture.Renderer->ResetCameraClippingRange();
  capture.Window->Render();

  const CameraModel model(camera, width, height);
  const glm::dmat3 toView(model.View);
  const glm::dvec3 light = 0.9 * glm::dvec3(1.0); // colour times intensity
  int checked = 0, grazing = 0, coverageMismatches = 0;
  double worst = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      glm::dvec3 origin, direction;
      model.Ray(x, y, origin, direction);
      const std::optional<Hit> hit = Intersect(mesh, origin, direction);
      const glm::dvec4 gpu = capture.At(x, y);
      if (!hit)
      {
        // Coverage is decided at the pixel centre on both sides, so this is
        // background, except where a centre lies on a silhouette edge and the
        // rasteriser's tie-breaking differs from the double-precision ray test.
        coverageMismatches += gpu.r + gpu.g + gpu.b > 1e-7 ? 1 : 0;
        continue;
      }
      // Headlight: L = V = H = +z in view space.
      const glm::dvec3 n = glm::normalize(toView * glm::normalize(hit->Normal));
      const double nDotL = std::max(0.0, n.z);
      const glm::dvec3 expected = ka * colour + kd * nDotL * colour * light +
        ks * std::pow(nDotL, power) * specularColour * light;
      for (int c = 0; c < 3; ++c)
      {
        // float32 interpolation of positions and normals on llvmpipe
        EXPECT_NEAR(gpu[c], expected[c], 2e-5) << "pixel " << x << "," << y << " channel " << c;
        worst = std::max(worst, std::abs(gpu[c] - expected[c]));
      }
      EXPECT_NEAR(gpu.a, 1.0, 1e-6);
      EXPECT_NEAR(capture.Pass->GetDepth(x, y), model.WindowDepth(hit->Position), 1e-5);
      ++checked;
      grazing += nDotL < 0.3 ? 1 : 0; // the silhouette is at N.L ~ r/d = 0.2
    }
  }
  EXPECT_LE(coverageMismatches, 3) << "of " << width * height << " pixels";
  EXPECT_GT(checked, 1500) << "the sphere should cover many pixels";
  EXPECT_GT(grazing, 20) << "the silhouette pixels are at grazing angles";
  RecordProperty("WorstChannelError", std::to_string(worst));
  std::cout << "checked " << checked << " pixels (" << grazing
            << " at grazing angles), worst channel error " << worst << "\n";
}

TEST(FloatReadback, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXFloatCapturePass> pass;
  std::ostringstream on;
  pass->Print(on);
  EXPECT_NE(on.str().find("CaptureDepth: On"), std::string::npos) << on.str();
  EXPECT_NE(on.str().find("CaptureSize: 0x0"), std::string::npos) << on.str();
  pass->CaptureDepthOff();
  std::ostringstream off;
  pass->Print(off);
  EXPECT_NE(off.str().find("CaptureDepth: Off"), std::string::npos);
}

TEST(FloatReadback, DepthCanBeLeftOut)
{
  Capture capture(8, 8);
  capture.Pass->CaptureDepthOff();
  capture.Window->Render();
  EXPECT_EQ(capture.Pass->GetCaptureWidth(), 8);
  EXPECT_TRUE(capture.Pass->GetDepthValues().empty());
  EXPECT_EQ(capture.Pass->GetDepth(1, 1), -1.0f);
  float rgba[4];
  EXPECT_FALSE(capture.Pass->GetPixel(8, 0, rgba)) << "outside the capture";
}

TEST(FloatReadback, NonFiniteValuesAreCounted)
{
  Capture capture(16, 16);
  vtkNew<vtkPlaneSource> plane;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> quad;
  quad->SetMapper(mapper);
  quad->GetProperty()->LightingOff();
  capture.Renderer->AddActor(quad);
  capture.Window->Render();
  EXPECT_EQ(capture.Pass->CountNonFiniteValues(), 0u);

  // A shader that divides by zero at run time: red 0/0 (NaN), green 1/0 (Inf).
  quad->GetShaderProperty()->AddFragmentShaderReplacement("//VTK::Light::Impl", false,
    "//VTK::Light::Impl\n  float zero = opacityUniform - opacityUniform;\n"
    "  gl_FragData[0].rg = vec2(zero / zero, 1.0 / zero);\n",
    false);
  capture.Window->Render();
  const glm::dvec4 centre = capture.At(8, 8);
  EXPECT_TRUE(std::isnan(centre.r));
  EXPECT_TRUE(std::isinf(centre.g));
  const size_t covered = capture.Pass->CountNonFiniteValues();
  EXPECT_GT(covered, 2u * 20u) << "two non-finite channels on every covered pixel";
  EXPECT_EQ(covered % 2, 0u);
}
