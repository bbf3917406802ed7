// vtkFXOutlinePass read back as floats: where its lines fall against the
// projected geometry (a sphere's silhouette, a cube's creases, a steeply
// slanted plane that must give none), their width in pixels (0, 1, 4, 50),
// viewport offsets, and the extreme viewports.
#include "vtkFXFloatCapturePass.h"
#include "vtkFXOutlinePass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCubeSource.h>
#include <vtkPlaneSource.h>
#include <vtkRenderStepsPass.h>

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include <sstream>

using namespace vtkfx::test;

namespace
{
// White unlit actors on black; the outline red, so that a pixel's coverage
// is r - g whether the line lies over the background or over an actor.
struct OutlineScene
{
  int Width, Height;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXOutlinePass> Outline;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkSmartPointer<vtkRenderWindow> Window;

  OutlineScene(int width, int height, double outlineWidth)
    : Width(width)
    , Height(height)
  {
    this->Outline->SetDelegatePass(this->Steps);
    this->Outline->SetWidth(outlineWidth);
    this->Outline->SetColor(1, 0, 0);
    this->Capture->SetDelegatePass(this->Outline);
    this->Renderer->SetPass(this->Capture);
    this->Window = NewWindow(this->Renderer, width, height);
  }
  ~OutlineScene() { this->Window->Finalize(); }

  vtkActor* Add(vtkPolyDataAlgorithm* source)
  {
    source->Update();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(source->GetOutput());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(1, 1, 1);
    this->Renderer->AddActor(actor);
    return actor;
  }

  void Render(const glm::dvec3& position)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(position.x, position.y, position.z);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
  }

  double Coverage(int x, int y) const
  {
    float rgba[4];
    this->Capture->GetPixel(x, y, rgba);
    return rgba[0] - rgba[1];
  }

  // The largest coverage within `radius` pixels of window point p.
  double CoverageNear(const glm::dvec2& p, int radius = 1) const
  {
    double best = 0;
    for (int y = static_cast<int>(p.y) - radius; y <= static_cast<int>(p.y) + radius; ++y)
    {
      for (int x = static_cast<int>(p.x) - radius; x <= static_cast<int>(p.x) + radius; ++x)
      {
        if (x >= 0 && y >= 0 && x < this->Width && y < this->Height)
        {
          best = std::max(best, this->Coverage(x, y));
        }
      }
    }
    return best;
  }

  glm::dvec2 Project(const glm::dvec3& world) const
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dvec3 w = glm::project(world, camera.View, camera.Projection, camera.Viewport);
    return { w.x, w.y };
  }
};

vtkNew<vtkSphereSource> SphereSource(int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  return sphere;
}
}

TEST(OutlinePass, SphereSilhouetteGetsALineOfTheWidth)
{
  for (const double width : { 1.0, 4.0 })
  {
    OutlineScene scene(200, 200, width);
    auto sphere = SphereSource(96);
    scene.Add(sphere);
    scene.Render({ 0, 0, 3 });
    const double r = scene.Project({ 0.5 / std::cos(std::asin(0.5 / 3)), 0, 0 }).x - 100;
    // the line's coverage across the left silhouette sums to its width and
    // is centred on the outermost sphere pixel
    double sum = 0, moment = 0, inside = 0;
    for (int x = 0; x < 100; ++x)
    {
      const double c = scene.Coverage(x, 100);
      sum += c;
      moment += c * (x + 0.5);
      if (x + 0.5 > 100 - r + width + 2)
      {
        inside += c;
      }
    }
    EXPECT_NEAR(sum, width, 1.0) << "width " << width;
    EXPECT_NEAR(moment / sum, 100 - r + 0.5, 1.5) << "width " << width;
    EXPECT_EQ(inside, 0.0) << "a smooth sphere has no creases at 40 degrees";
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
}

TEST(OutlinePass, SurvivesResizesOneByOneAndReleasedResources)
{
  // The line across the middle row's left silhouette sums to the width at
  // every size; back at the first size the coverage is what it was.
  CapturedMessages messages;
  OutlineScene scene(200, 200, 3.0);
  auto sphere = SphereSource(96);
  scene.Add(sphere);
  auto rowSum = [&scene]() {
    const int w = scene.Capture->GetCaptureWidth(), h = scene.Capture->GetCaptureHeight();
    double sum = 0;
    for (int x = 0; x < w / 2; ++x)
    {
      float rgba[4];
      scene.Capture->GetPixel(x, h / 2, rgba);
      sum += rgba[0] - rgba[1];
    }
    return sum;
  };
  scene.Render({ 0, 0, 3 });
  const std::vector<float> first = scene.Capture->GetRGBA();
  EXPECT_NEAR(rowSum(), 3.0, 1.0);
  for (const std::array<int, 2> size : { std::array<int, 2>{ 97, 61 }, { 1, 1 }, { 200, 200 } })
  {
    scene.Width = size[0];
    scene.Height = size[1];
    scene.Window->SetSize(size[0], size[1]);
    scene.Render({ 0, 0, 3 });
    EXPECT_EQ(scene.Capture->GetCaptureWidth(), size[0]);
    if (size[0] > 1)
    {
      EXPECT_NEAR(rowSum(), 3.0, 1.0) << size[0] << "x" << size[1];
    }
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
  EXPECT_EQ(scene.Capture->GetRGBA(), first) << "the same picture back at 200x200";
  scene.Outline->ReleaseGraphicsResources(scene.Window);
  scene.Render({ 0, 0, 3 });
  EXPECT_EQ(scene.Capture->GetRGBA(), first) << "after ReleaseGraphicsResources";
  EXPECT_EQ(messages.Errors(), 0) << messages.Text();
}

TEST(OutlinePass, SteeplySlantedPlaneHasNoEdgeInside)
{
  OutlineScene scene(160, 160, 2);
  vtkNew<vtkPlaneSource> plane; // 10 x 10 in z = 0, seen at 85 degrees from its normal
  plane->SetOrigin(-5, -5, 0);
  plane->SetPoint1(5, -5, 0);
  plane->SetPoint2(-5, 5, 0);
  scene.Add(plane);
  scene.Render({ 0, -3, 3 * std::tan(glm::radians(5.0)) });
  // the far edge (y = 5) is the only boundary in view: nothing below it
  const double far = scene.Project({ 0, 5, 0 }).y;
  ASSERT_GT(far, 10);
  double below = 0;
  for (int y = 0; y < far - 4; ++y)
  {
    for (int x = 0; x < 160; ++x)
    {
      below += scene.Coverage(x, y);
    }
  }
  EXPECT_EQ(below, 0.0) << "a plane is affine in 1/distance: no depth edges however slanted";
}

TEST(OutlinePass, CubeCreasesAndSilhouetteButNotItsFaces)
{
  for (const double crease : { 40.0, 180.0 })
  {
    OutlineScene scene(200, 200, 3);
    vtkNew<vtkCubeSource> cube;
    scene.Add(cube);
    scene.Outline->SetCreaseAngle(crease);
    scene.Render({ 2.2, 1.7, 2.6 });
    // the three visible creases meet at the corner nearest the camera
    const glm::dvec3 corner(0.5, 0.5, 0.5);
    for (const glm::dvec3& other :
      { glm::dvec3(-0.5, 0.5, 0.5), glm::dvec3(0.5, -0.5, 0.5), glm::dvec3(0.5, 0.5, -0.5) })
    {
      const double c = scene.CoverageNear(scene.Project(0.5 * (corner + other)));
      if (crease < 180)
      {
        EXPECT_GT(c, 0.9) << "crease towards " << other.x << "," << other.y << "," << other.z;
      }
      else
      {
        EXPECT_EQ(c, 0.0) << "creases are off at 180 degrees";
      }
    }
    // face centres are plain, the silhouette (the far corners' edges) is drawn
    for (const glm::dvec3& face :
      { glm::dvec3(0.5, 0, 0), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 0, 0.5) })
    {
      EXPECT_EQ(scene.CoverageNear(scene.Project(face), 3), 0.0);
    }
    EXPECT_GT(scene.CoverageNear(scene.Project({ -0.5, 0.5, -0.5 }), 2), 0.9);
    EXPECT_GT(scene.CoverageNear(scene.Project({ 0.5, -0.5, -0.5 }), 2), 0.9);
  }
}

TEST(OutlinePass, WidthZeroIsTheDelegateAlone)
{
  OutlineScene with(64, 64, 0);
  auto sphere = SphereSource(32);
  with.Add(sphere);
  with.Render({ 0.2, 0.3, 2.5 });
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXFloatCapturePass> capture;
  capture->SetDelegatePass(steps);
  renderer->SetPass(capture);
  renderer->AddActor(with.Renderer->GetActors()->GetLastActor());
  renderer->SetActiveCamera(with.Renderer->GetActiveCamera());
  auto window = NewWindow(renderer, 64, 64);
  window->Render();
  EXPECT_EQ(with.Capture->GetRGBA(), capture->GetRGBA());
  window->Finalize();
}

TEST(OutlinePass, RespectsTheRenderersViewport)
{
  // drawn into the window, and into a framebuffer pass's own framebuffer
  for (const bool direct : { true, false })
  {
    OutlineScene scene(200, 100, 2);
    if (direct)
    {
      scene.Renderer->SetPass(scene.Outline);
    }
    scene.Renderer->SetViewport(0.5, 0, 1, 1); // the right half
    auto sphere = SphereSource(64);
    scene.Add(sphere);
    scene.Render({ 0, 0, 3 });
    double left = 0, right = 0;
    for (int x = 0; x < 200; ++x)
    {
      const std::array<int, 4> p = Pixel(scene.Window, x, 50);
      (x < 100 ? left : right) += (p[0] - p[1]) / 255.0;
    }
    EXPECT_EQ(left, 0.0) << (direct ? "direct" : "in a framebuffer pass");
    // both sides of the silhouette, 2 pixels each, one more where the rim
    // of this small sphere turns away within a pixel
    EXPECT_GE(right, 3.5) << (direct ? "direct" : "in a framebuffer pass");
    EXPECT_LE(right, 6.5) << (direct ? "direct" : "in a framebuffer pass");
  }
}

TEST(OutlinePass, WideLinesAndExtremeViewports)
{
  {
    OutlineScene scene(400, 400, 50);
    auto sphere = SphereSource(64);
    scene.Add(sphere);
    scene.Render({ 0, 0, 4 });
    double sum = 0;
    for (int x = 0; x < 200; ++x)
    {
      sum += scene.Coverage(x, 200);
    }
    EXPECT_NEAR(sum, 50, 2.0);
  }
  for (const int size : { 1, 4096 })
  {
    OutlineScene scene(size, size, 256);
    auto sphere = SphereSource(32);
    scene.Add(sphere);
    CapturedMessages messages;
    scene.Render({ 0, 0, 3 });
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
}

TEST(OutlinePass, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXOutlinePass> pass;
  pass->SetColor(0.1, 0.2, 0.3);
  std::ostringstream text;
  pass->Print(text);
  for (const char* line :
    { "Width: 2", "Color: 0.1, 0.2, 0.3", "Opacity: 1", "DepthThreshold: 0.02", "CreaseAngle: 40" })
  {
    EXPECT_NE(text.str().find(line), std::string::npos) << line << " in\n" << text.str();
  }
}
