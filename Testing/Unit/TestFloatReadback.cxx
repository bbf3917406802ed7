// Float readback against CPU reference models (GLM, double precision):
// an unlit constant-coloured quad, and a lit sphere whose Blinn-Phong value
// under VTK's headlight is computed per pixel by casting a ray through the
// pixel centre into the same triangle mesh.
#include "vtkFXFloatCapturePass.h"
#include "vtkfxTestUtilities.h"

#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderStepsPass.h>
#include <vtkShaderProperty.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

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

// The camera as the scene defines it: view and projection built by GLM from
// the camera's position, focal point, view-up, view angle and clipping range.
struct CameraModel
{
  glm::dmat4 View, Projection;
  glm::dvec4 Viewport;

  CameraModel(vtkCamera* camera, int width, int height)
  {
    const double* p = camera->GetPosition();
    const double* f = camera->GetFocalPoint();
    const double* u = camera->GetViewUp();
    const double* range = camera->GetClippingRange();
    this->View = glm::lookAt(glm::dvec3(p[0], p[1], p[2]), glm::dvec3(f[0], f[1], f[2]),
      glm::dvec3(u[0], u[1], u[2]));
    this->Projection = glm::perspective(glm::radians(camera->GetViewAngle()),
      static_cast<double>(width) / height, range[0], range[1]);
    this->Viewport = glm::dvec4(0, 0, width, height);
  }

  // World-space ray through the centre of pixel (x, y).
  void Ray(int x, int y, glm::dvec3& origin, glm::dvec3& direction) const
  {
    const glm::dvec3 nearPoint = glm::unProject(
      glm::dvec3(x + 0.5, y + 0.5, 0.0), this->View, this->Projection, this->Viewport);
    const glm::dvec3 farPoint = glm::unProject(
      glm::dvec3(x + 0.5, y + 0.5, 1.0), this->View, this->Projection, this->Viewport);
    origin = nearPoint;
    direction = glm::normalize(farPoint - nearPoint);
  }

  double WindowDepth(const glm::dvec3& world) const
  {
    const glm::dvec4 clip = this->Projection * this->View * glm::dvec4(world, 1.0);
    return 0.5 * clip.z / clip.w + 0.5;
  }
};

struct Hit
{
  glm::dvec3 Position, Normal; // normal interpolated from the vertex normals, normalized
};

// Nearest ray-triangle hit (Moller-Trumbore), with the vertex normals
// interpolated barycentrically: what GL's perspective-correct interpolation
// computes for a varying.
std::optional<Hit> Intersect(vtkPolyData* mesh, const glm::dvec3& o, const glm::dvec3& d)
{
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  double best = 1e300;
  std::optional<Hit> hit;
  vtkIdType npts;
  const vtkIdType* ids;
  auto point = [&](vtkIdType id) {
    double x[3];
    mesh->GetPoint(id, x);
    return glm::dvec3(x[0], x[1], x[2]);
  };
  auto normal = [&](vtkIdType id) {
    double n[3];
    normals->GetTuple(id, n);
    return glm::dvec3(n[0], n[1], n[2]);
  };
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    mesh->GetCellPoints(cell, npts, ids);
    for (vtkIdType k = 1; k + 1 < npts; ++k) // fan, as the mapper triangulates
    {
      const glm::dvec3 a = point(ids[0]), b = point(ids[k]), c = point(ids[k + 1]);
      const glm::dvec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
      const double det = glm::dot(e1, pv);
      if (std::abs(det) < 1e-15)
      {
        continue;
      }
      const glm::dvec3 tv = o - a;
      const double u = glm::dot(tv, pv) / det;
      const glm::dvec3 qv = glm::cross(tv, e1);
      const double v = glm::dot(d, qv) / det;
      const double t = glm::dot(e2, qv) / det;
      if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= best)
      {
        continue;
      }
      best = t;
      const glm::dvec3 n =
        (1 - u - v) * normal(ids[0]) + u * normal(ids[k]) + v * normal(ids[k + 1]);
      hit = Hit{ o + t * d, glm::normalize(n) };
    }
  }
  return hit;
}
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
      const glm::dvec3 n = glm::normalize(toView * hit->Normal);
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
  std::cout << "checked " << checked << " pixels (" << grazing << " at grazing angles), worst channel error " << worst << "\n";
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
