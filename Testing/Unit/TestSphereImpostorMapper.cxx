// vtkFXSphereImpostorMapper: every pixel's coverage, window depth and lit
// colour against the analytic spheres (a CPU ray caster in double
// precision), under perspective (where the outline is wider than the
// sphere) and parallel projection; impostors and meshes intersecting; the
// eye inside a sphere, the near plane cutting one, spheres behind the eye;
// radii from arrays, scaled actors, far coordinates; what draws nothing.
#include "vtkFXFloatCapturePass.h"
#include "vtkFXSphereImpostorMapper.h"
#include "vtkFXSphereShadowEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkLight.h>
#include <vtkLookupTable.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderStepsPass.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>

using namespace vtkfx::test;

namespace
{
struct Ball
{
  glm::dvec3 C;
  double R;
};

// The crossing a pixel's ray (from the near plane, unit d) sees: the nearest
// sphere's near crossing in front of the near plane, else its far crossing
// (the inside, when the near plane cuts the sphere), as (t, outward normal
// sign, sphere). `margin`: how close to an outline (in units of the radius)
// a ray counts as undecidable (nullopt and `edge` set).
struct Seen
{
  double T;
  glm::dvec3 Normal; // towards the viewer
  int Index;
};
std::optional<Seen> Cast(const std::vector<Ball>& balls, const glm::dvec3& o, const glm::dvec3& d,
  double far, double margin, bool& edge)
{
  std::optional<Seen> best;
  edge = false;
  for (size_t i = 0; i < balls.size(); ++i)
  {
    const glm::dvec3 oc = o - balls[i].C;
    const double nearest = -glm::dot(oc, d);
    const double miss = glm::length(oc + nearest * d);
    const double r = balls[i].R;
    if (std::abs(miss - r) < margin * r)
    {
      edge = true;
    }
    if (miss >= r)
    {
      continue;
    }
    const double s = std::sqrt(r * r - miss * miss);
    for (double t : { nearest - s, nearest + s })
    {
      if (t >= 0 && t <= far)
      {
        const glm::dvec3 p = o + t * d;
        const glm::dvec3 n = (t == nearest - s ? 1.0 : -1.0) * (p - balls[i].C) / r;
        if (!best || t < best->T)
        {
          best = Seen{ t, n, static_cast<int>(i) };
        }
        break;
      }
    }
  }
  return best;
}

vtkSmartPointer<vtkPolyData> Points(const std::vector<Ball>& balls, bool radii = true)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble(); // far from the origin, float positions would merge
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  for (const Ball& b : balls)
  {
    points->InsertNextPoint(b.C.x, b.C.y, b.C.z);
    radius->InsertNextValue(b.R);
  }
  data->SetPoints(points);
  if (radii)
  {
    data->GetPointData()->AddArray(radius);
  }
  return data;
}

struct ImpostorScene
{
  int Width, Height;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkFXSphereImpostorMapper> Mapper;
  vtkNew<vtkActor> Actor;
  std::vector<Ball> Balls;

  ImpostorScene(const std::vector<Ball>& balls, int width = 96, int height = 80)
    : Width(width)
    , Height(height)
    , Balls(balls)
  {
    this->Capture->SetDelegatePass(this->Steps);
    this->Capture->CaptureDepthOn();
    this->Renderer->SetPass(this->Capture);
    this->Renderer->SetBackground(0, 0, 0);
    this->Mapper->SetInputData(Points(balls));
    this->Mapper->SetRadiusArrayName("radius");
    this->Actor->SetMapper(this->Mapper);
    this->Actor->GetProperty()->LightingOff();
    this->Actor->GetProperty()->SetColor(1, 1, 1);
    this->Renderer->AddActor(this->Actor);
    this->Window = NewWindow(this->Renderer, width, height);
  }
  ~ImpostorScene() { this->Window->Finalize(); }
  ImpostorScene(const ImpostorScene&) = delete;
  void operator=(const ImpostorScene&) = delete;

  void Look(const glm::dvec3& from, const glm::dvec3& at, double angle = 50)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(from.x, from.y, from.z);
    camera->SetFocalPoint(at.x, at.y, at.z);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(angle);
  }

  // f(x, y, o, d, seen, edge) for every pixel: its world ray (from the near
  // plane, unit d) and what it sees of the spheres up to `far` along it.
  void ForEachRay(double far, double margin,
    const std::function<void(
      int, int, const glm::dvec3&, const glm::dvec3&, const std::optional<Seen>&, bool)>& f) const
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        glm::dvec3 o, d;
        camera.Ray(x, y, o, d);
        bool edge;
        const auto seen = Cast(this->Balls, o, d, far, margin, edge);
        f(x, y, o, d, seen, edge);
      }
    }
  }

  // Every pixel against the spheres: coverage (white on black) and window
  // depth within `depthTolerance`, off the outlines; returns the pixels
  // compared and the covered ones among them.
  std::pair<int, int> Compare(double depthTolerance, double margin = 2e-3)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const double* range = this->Renderer->GetActiveCamera()->GetClippingRange();
    int compared = 0, covered = 0;
    // the ray from the near plane to the far plane
    const double far = camera.Parallel ? range[1] - range[0] : 1e300;
    this->ForEachRay(far, margin,
      [&](int x, int y, const glm::dvec3& o, const glm::dvec3& d, const std::optional<Seen>& seen,
        bool edge) {
        if (edge)
        {
          return;
        }
        ++compared;
        float rgba[4];
        this->Capture->GetPixel(x, y, rgba);
        const double depth = this->Capture->GetDepth(x, y);
        if (!seen || camera.WindowDepth(o + seen->T * d) > 1.0)
        {
          EXPECT_EQ(rgba[0], 0.0f) << "pixel " << x << "," << y << ": no sphere";
          EXPECT_EQ(depth, 1.0) << "pixel " << x << "," << y;
          return;
        }
        ++covered;
        EXPECT_EQ(rgba[0], 1.0f) << "pixel " << x << "," << y << ": sphere " << seen->Index;
        EXPECT_NEAR(depth, camera.WindowDepth(o + seen->T * d), depthTolerance)
          << "pixel " << x << "," << y;
      });
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u);
    return { compared, covered };
  }
};
}

TEST(SphereImpostorMapper, OutlineAndDepthAreTheSpheresUnderPerspective)
{
  // a wide view angle and spheres near its edges and near the eye, where
  // the outline is an ellipse well outside a quad of side 2r: a sphere of
  // radius 1 at distance 1.6 subtends asin(1/1.6) = 38.7 degrees, a quad of
  // side 2 only atan(1/1.6) = 32 degrees
  ImpostorScene scene({ { { 0, 0, 0 }, 1.0 }, { { 2.2, 1.3, -1 }, 0.7 },
    { { -2.0, -1.2, 0.5 }, 0.5 }, { { 0.6, -0.4, 2.4 }, 1.0 }, { { -0.8, 1.0, 0.2 }, 0.6 } });
  scene.Look({ 0, 0, 4 }, { 0, 0, 0 }, 70);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  EXPECT_EQ(scene.Mapper->GetNumberOfSpheres(), 5);
  // window depths from a 24-bit depth buffer and float ray casting
  const auto result = scene.Compare(2e-6);
  EXPECT_GT(result.first, 0.97 * 96 * 80) << "pixels compared (off the outlines)";
  EXPECT_GT(result.second, 2500) << "pixels covered";
}

TEST(SphereImpostorMapper, OutlineAndDepthUnderParallelProjection)
{
  ImpostorScene scene(
    { { { 0, 0, 0 }, 1.0 }, { { 1.2, 0.5, -1 }, 0.7 }, { { -1.3, -0.6, 0.5 }, 0.4 } });
  scene.Look({ 0, 0, 5 }, { 0, 0, 0 });
  scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
  scene.Renderer->GetActiveCamera()->SetParallelScale(1.6);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const auto result = scene.Compare(2e-6);
  EXPECT_GT(result.second, 2500);
}

namespace
{
// Every pixel of the spheres against VTK's Phong with the renderer's lights, at the analytic
// crossing with the analytic normal (SetColor sets the ambient, diffuse and specular colours
// alike: the property's colour 0.8, 0.5, 0.3, ambient 0.1, diffuse 0.8, specular 0.4, power 20).
void ExpectPhong(ImpostorScene& scene)
{
  vtkProperty* property = scene.Actor->GetProperty();
  property->LightingOn();
  property->SetColor(0.8, 0.5, 0.3);
  property->SetAmbient(0.1);
  property->SetDiffuse(0.8);
  property->SetSpecular(0.4);
  property->SetSpecularPower(20);
  CapturedMessages messages;
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  EXPECT_EQ(messages.Errors(), 0) << messages.Text();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const auto lights = ViewLights(scene.Renderer, camera.View);
  int compared = 0;
  double worst = 0;
  scene.ForEachRay(1e300, 2e-3,
    [&](int x, int y, const glm::dvec3& o, const glm::dvec3& d, const std::optional<Seen>& seen,
      bool edge) {
      if (edge || !seen)
      {
        return;
      }
      const glm::dvec3 world = o + seen->T * d;
      const glm::dvec3 P(camera.View * glm::dvec4(world, 1.0));
      const glm::dvec3 N = glm::normalize(glm::dmat3(camera.View) * seen->Normal);
      glm::dvec3 diffuse(0.0), specular(0.0);
      AddLights(lights, N, camera.ToViewer(world), P, 20, diffuse, specular);
      const glm::dvec3 c(0.8, 0.5, 0.3);
      const glm::dvec3 want = 0.1 * c + 0.8 * diffuse * c + 0.4 * specular * c;
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(rgba[k] - want[k]));
        EXPECT_NEAR(rgba[k], want[k], 2e-4) << "pixel " << x << "," << y << " channel " << k;
      }
      ++compared;
    });
  EXPECT_GT(compared, 1500);
  std::cout << lights.size() << " lights: worst " << worst << " over " << compared << " pixels\n";
}
}

TEST(SphereImpostorMapper, LitAsVTKLightsTheSphere)
{
  // VTK's Phong under a headlight and a directional light
  ImpostorScene scene({ { { 0, 0, 0 }, 1.0 }, { { 1.1, 0.6, 0.8 }, 0.5 } });
  scene.Look({ 0, 0, 4.5 }, { 0, 0, 0 }, 45);
  vtkNew<vtkLight> key;
  key->SetLightTypeToSceneLight();
  key->SetPosition(2, 3, 4);
  key->SetFocalPoint(0, 0, 0);
  key->PositionalOff();
  key->SetIntensity(0.7);
  scene.Renderer->AddLight(key);
  vtkNew<vtkLight> head;
  head->SetLightTypeToHeadlight();
  head->SetIntensity(0.5);
  scene.Renderer->AddLight(head);
  ExpectPhong(scene);
}

// Book chapter 15 (TestMultipleLights.cxx): receiving sphere shadows, the spheres shadow each of
// many lights, not the first 8 or 10. One sphere, its own caster: it never shadows its lit
// side, so every light reaches it as VTK's Phong says, through the shadowed code.
TEST(SphereImpostorMapper, ShadowsReachEveryLightOfMany)
{
  ImpostorScene scene({ { { 0, 0, 0 }, 1.0 } });
  scene.Look({ 0.5, -0.8, 4.5 }, { 0, 0, 0 }, 40);
  AddLightsOfEveryKind(scene.Renderer, 12);
  vtkNew<vtkFXSphereShadowEffect> shadows;
  shadows->AddCaster(scene.Actor);
  scene.Mapper->SetShadows(shadows);
  ShaderRecorder shaders(scene.Mapper);
  ExpectPhong(scene);
  // each light's colour times its visibility, lightColor11 included
  EXPECT_GE(shaders.CountInFS("vtkfxSphereShadowVisibility(11, vertexVC.xyz) * lightColor11)"), 1);
  EXPECT_EQ(shaders.CountInFS("lightColor1)0"), 0);
}

TEST(SphereImpostorMapper, ImpostorsAndMeshesIntersectExactly)
{
  // a white sphere through a red square (a mesh) facing the camera: each
  // pixel shows whichever is nearer along its ray
  ImpostorScene scene({ { { 0, 0, 0 }, 1.0 } });
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.5, -1.5, 0.9); // tilted: nearer than the sphere on the left
  plane->SetPoint1(1.5, -1.5, -0.9);
  plane->SetPoint2(-1.5, 1.5, 0.9);
  vtkNew<vtkPolyDataMapper> planeMapper;
  planeMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> wall;
  wall->SetMapper(planeMapper);
  wall->GetProperty()->LightingOff();
  wall->GetProperty()->SetColor(1, 0, 0);
  scene.Renderer->AddActor(wall);
  scene.Look({ 0, 0, 4 }, { 0, 0, 0 }, 45);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const glm::dvec3 n = glm::normalize(glm::cross(glm::dvec3(3, 0, -1.8), glm::dvec3(0, 3, 0)));
  int sphere = 0, square = 0;
  scene.ForEachRay(1e300, 2e-3,
    [&](int x, int y, const glm::dvec3& o, const glm::dvec3& d, const std::optional<Seen>& seen,
      bool edge) {
      const double tPlane =
        glm::dot(glm::dvec3(0, 0, 0) - o, n) / glm::dot(d, n); // the square's centre
      const glm::dvec3 q = o + tPlane * d;
      const bool onSquare = std::abs(q.x) < 1.5 && std::abs(q.y) < 1.5;
      if (edge || std::abs(std::abs(q.x) - 1.5) < 0.02 || std::abs(std::abs(q.y) - 1.5) < 0.02 ||
        (seen && onSquare && std::abs(seen->T - tPlane) < 1e-4))
      {
        return; // an outline, the square's edge, or where they meet
      }
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      const bool sphereNearer = seen && (!onSquare || seen->T < tPlane);
      const float want[2] = { sphereNearer || onSquare ? 1.0f : 0.0f, sphereNearer ? 1.0f : 0.0f };
      EXPECT_EQ(rgba[0], want[0]) << "pixel " << x << "," << y;
      EXPECT_EQ(rgba[1], want[1]) << "pixel " << x << "," << y;
      sphere += sphereNearer && onSquare ? 1 : 0;
      square += !sphereNearer && onSquare && seen ? 1 : 0;
    });
  EXPECT_GT(sphere, 300) << "the sphere in front of the square";
  EXPECT_GT(square, 20) << "the square in front of the sphere (near its left rim)";
}

TEST(SphereImpostorMapper, FromInsideAndThroughTheNearPlane)
{
  // the eye inside the big sphere sees its inside everywhere (the far
  // crossing); the near plane cuts the small one, whose inside shows there;
  // a sphere behind the eye draws nothing
  ImpostorScene scene(
    { { { 0, 0, 0 }, 3.0 }, { { 0.3, 0.1, 1.05 }, 0.2 }, { { 0, 0, 3.5 }, 0.3 } });
  scene.Look({ 0, 0, 1 }, { 0, 0, -1 }, 60);
  scene.Renderer->GetActiveCamera()->SetClippingRange(0.1, 10);
  scene.Window->Render();
  const auto result = scene.Compare(2e-6);
  EXPECT_EQ(result.second, result.first) << "every pixel shows a sphere";
  EXPECT_GT(result.first, 0.95 * 96 * 80);
}

TEST(SphereImpostorMapper, WhatDrawsNothingAndTheExtremes)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // radius 0, negative, NaN and infinite; a NaN and an infinite centre: none
  // draws, the one good sphere does
  std::vector<Ball> balls = { { { 0, 0, 0 }, 0.8 }, { { 1, 0, 0 }, 0.0 }, { { -1, 0, 0 }, -1.0 },
    { { 0, 1, 0 }, nan }, { { 0, -1, 0 }, inf }, { { nan, 0, 0 }, 0.5 }, { { inf, 0, 0 }, 0.5 } };
  ImpostorScene scene(balls);
  scene.Balls.resize(1); // the CPU model sees the good one only
  scene.Look({ 0, 0, 4 }, { 0, 0, 0 }, 45);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  EXPECT_EQ(scene.Mapper->GetNumberOfSpheres(), 1);
  const auto result = scene.Compare(2e-6);
  EXPECT_GT(result.second, 500);
  // tiny and huge spheres far from the origin (VTK's shift and scale of the
  // positions), each seen as large on screen
  for (double size : { 1e-4, 1e4 })
  {
    SCOPED_TRACE(size);
    const glm::dvec3 far(1e6, -2e6, 3e5);
    ImpostorScene s(
      { { far, size }, { far + glm::dvec3(1.2 * size, 0.4 * size, -size), 0.6 * size } });
    s.Look(far + glm::dvec3(0, 0, 4 * size), far, 45);
    s.Renderer->ResetCameraClippingRange();
    s.Window->Render();
    // 1e-5 (measured 3e-6): the positions reach the shader as floats relative to the data's
    // centre, and the depth of a sphere 4 radii away spans a few 1e-2
    const auto r = s.Compare(1e-5, 5e-3);
    EXPECT_GT(r.second, 1000) << "pixels covered";
  }
  // 1 x 1: the one pixel through the centre
  ImpostorScene one({ { { 0, 0, 0 }, 1.0 } }, 1, 1);
  one.Look({ 0, 0, 4 }, { 0, 0, 0 });
  one.Renderer->ResetCameraClippingRange();
  one.Window->Render();
  const auto r1 = one.Compare(2e-6);
  EXPECT_EQ(r1.second, 1);
}

TEST(SphereImpostorMapper, RadiiFromArraysScalesAndTransforms)
{
  // a three-component radius array (as vtkPDBReader's) gives its first
  // component; RadiusScale multiplies it; the actor's scale scales the radii
  // (by the cube root of its determinant) and its translation moves them
  std::vector<Ball> balls = { { { 0, 0, 0 }, 0.5 }, { { 1.0, 0.3, 0 }, 0.25 } };
  ImpostorScene scene(balls);
  vtkNew<vtkFloatArray> radius3;
  radius3->SetName("r3");
  radius3->SetNumberOfComponents(3);
  radius3->InsertNextTuple3(0.5, 9, 9);
  radius3->InsertNextTuple3(0.25, 9, 9);
  vtkPolyData::SafeDownCast(scene.Mapper->GetInput())->GetPointData()->AddArray(radius3);
  scene.Mapper->SetRadiusArrayName("r3");
  scene.Mapper->SetRadiusScale(2.0);
  scene.Actor->SetScale(0.5, 0.5, 4.0); // determinant 1: radii unchanged...
  scene.Actor->SetPosition(0.2, -0.1, 0);
  // ...centres scaled: (0.2, -0.1, 0) and (0.7, 0.05, 0), radii 1 and 0.5
  scene.Balls = { { { 0.2, -0.1, 0 }, 1.0 }, { { 0.7, 0.05, 0 }, 0.5 } };
  scene.Look({ 0, 0, 5 }, { 0, 0, 0 }, 45);
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  const auto result = scene.Compare(2e-6);
  EXPECT_GT(result.second, 1000);
  // a missing array: one error naming it, Radius for all
  CapturedMessages messages;
  scene.Mapper->SetRadiusArrayName("nowhere");
  scene.Mapper->SetRadius(0.3);
  scene.Window->Render();
  scene.Window->Render();
  EXPECT_EQ(messages.Errors(), 1);
  EXPECT_NE(messages.Text().find("no point array \"nowhere\""), std::string::npos)
    << messages.Text();
  scene.Balls = { { { 0.2, -0.1, 0 }, 0.3 }, { { 0.7, 0.05, 0 }, 0.3 } };
  scene.Compare(2e-6);
}

TEST(SphereImpostorMapper, BoundsHoldTheSpheres)
{
  vtkNew<vtkFXSphereImpostorMapper> mapper;
  mapper->SetInputData(Points({ { { 0, 0, 0 }, 0.5 }, { { 2, 1, -1 }, 1.5 } }));
  mapper->SetRadiusArrayName("radius");
  double b[6];
  mapper->GetBounds(b);
  const double want[6] = { -0.5, 3.5, -0.5, 2.5, -2.5, 0.5 };
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_DOUBLE_EQ(b[k], want[k]) << k;
  }
  std::ostringstream printed;
  mapper->Print(printed);
  EXPECT_NE(printed.str().find("RadiusArrayName: radius"), std::string::npos);
  EXPECT_NE(printed.str().find("RadiusScale: 1"), std::string::npos);
}

TEST(SphereImpostorMapper, ScalarsThroughALookupTableEvenWithInterpolationBeforeMapping)
{
  // Each sphere its point's colour from the lookup table, with VTK's texture
  // colouring asked for (ParaView asks for it by default): it used to crash.
  ImpostorScene scene({ { { -0.8, 0, 0 }, 0.6 }, { { 0.8, 0, 0 }, 0.6 } });
  scene.Look({ 0, 0, 5 }, { 0, 0, 0 }, 45);
  vtkPolyData* points = vtkPolyData::SafeDownCast(scene.Mapper->GetInputDataObject(0, 0));
  vtkNew<vtkDoubleArray> values;
  values->SetName("value");
  values->InsertNextValue(0.2);
  values->InsertNextValue(0.9);
  points->GetPointData()->SetScalars(values);
  vtkNew<vtkLookupTable> table;
  table->SetTableRange(0, 1);
  table->Build();
  scene.Mapper->SetLookupTable(table);
  scene.Mapper->SetScalarRange(0, 1);
  scene.Mapper->ScalarVisibilityOn();
  scene.Mapper->InterpolateScalarsBeforeMappingOn();
  scene.Renderer->ResetCameraClippingRange();
  scene.Window->Render();
  int compared = 0;
  scene.ForEachRay(1e300, 2e-2,
    [&](int x, int y, const glm::dvec3&, const glm::dvec3&, const std::optional<Seen>& seen,
      bool edge) {
      if (edge || !seen)
      {
        return;
      }
      double want[3];
      table->GetColor(values->GetValue(seen->Index), want);
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      for (int k = 0; k < 3; ++k)
      {
        // the table's 8-bit colours
        EXPECT_NEAR(rgba[k], want[k], 1.0 / 255 + 1e-4) << "pixel " << x << "," << y;
      }
      ++compared;
    });
  EXPECT_GT(compared, 600); // both spheres: about 410 pixels each
}
