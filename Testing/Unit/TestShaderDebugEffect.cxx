// vtkFXShaderDebugEffect against a CPU model of what each quantity is, not of
// the effect's code: the world normal of the mesh at the pixel's ray hit (GLM,
// double precision, normals interpolated as GL interpolates a varying), the
// world position over the actor's bounds, the direction from the hit to the
// eye, the interpolated texture coordinates, the window depth of the hit and
// which side of the mesh the ray meets. Rotated, translated and mirrored
// actors, both sides of an open surface, perspective and parallel cameras,
// and the extremes.
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXShaderDebugEffect.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>
#include <vtkTransform.h>

#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <limits>
#include <sstream>

using namespace vtkfx::test;

namespace
{
const double Tolerance = 1e-4; // float shaders against the double model

vtkSmartPointer<vtkPolyData> Sphere(int resolution, double radius = 0.5, bool open = false)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->SetRadius(radius);
  if (open)
  {
    sphere->SetStartTheta(0);
    sphere->SetEndTheta(180); // open towards -y: the inside (back faces) shows
  }
  sphere->Update();
  return sphere->GetOutput();
}

glm::dvec3 Signed(const glm::dvec3& v)
{
  return 0.5 * (v + glm::dvec3(1.0));
}

struct Scene : MeshScene
{
  vtkNew<vtkFXShaderDebugEffect> Debug;

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 80)
    : MeshScene(mesh, width, height)
  {
    this->Mapper->ScalarVisibilityOff();
    this->Actor->GetProperty()->SetColor(0.3, 0.3, 0.3); // replaced by the quantity
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Debug);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(0.9, -1.6, 1.1);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
  }

  /// A rotation, a translation and a non-uniform scale (a mirror with mirror true).
  void Transform(bool mirror = false)
  {
    vtkNew<vtkTransform> t;
    t->Translate(0.1, -0.05, 0.08);
    t->RotateX(25);
    t->RotateZ(-40);
    t->Scale(mirror ? -1.2 : 1.2, 0.9, 1.0);
    this->Actor->SetUserTransform(t);
  }

  struct Stats
  {
    int Front = 0, Back = 0;
    double Worst = 0;
  };

  /// Every covered pixel against `want(hit, camera, model, front)`; the
  /// model and the picture agree on which pixels are covered but on the rim.
  Stats Compare(
    const std::function<glm::dvec3(const Hit&, const CameraModel&, const glm::dmat4&, bool)>& want,
    double tolerance = Tolerance)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    Stats stats;
    int mismatches = 0;
    ForEachPixel(camera, this->Mesh, model, this->Width, this->Height, this->Capture.Get(),
      [&](int x, int y, const std::optional<Hit>& hit, const float* rgba) {
        const bool covered = rgba[3] > 0.5f; // opaque actors; the background's alpha is 0
        if (!hit || !covered)
        {
          mismatches += hit || covered ? 1 : 0;
          return;
        }
        const glm::dvec3 V = camera.ToViewer(hit->Position);
        const bool front = glm::dot(ToViewNormal(hit->FaceNormal, model, camera.View), V) > 0;
        const glm::dvec3 expected = want(*hit, camera, model, front);
        (front ? stats.Front : stats.Back)++;
        for (int c = 0; c < 3; ++c)
        {
          stats.Worst = std::max(stats.Worst, std::abs(rgba[c] - expected[c]));
          EXPECT_NEAR(rgba[c], expected[c], tolerance)
            << "pixel " << x << "," << y << " channel " << c << (front ? " front" : " back");
        }
      });
    EXPECT_LE(mismatches, 6) << "pixel centres on the rim may be decided differently";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0U) << "no NaN or Inf on screen";
    return stats;
  }
};

/// The world normal of the mesh at a hit, unit: the interpolated point normal
/// (or the face normal of the winding) through the inverse transpose of the
/// actor's matrix.
glm::dvec3 WorldNormal(const glm::dvec3& modelNormal, const glm::dmat4& model)
{
  return glm::normalize(glm::transpose(glm::inverse(glm::dmat3(model))) * modelNormal);
}

/// The eye in world coordinates.
glm::dvec3 Eye(const CameraModel& camera)
{
  return glm::dvec3(glm::inverse(camera.View) * glm::dvec4(0, 0, 0, 1));
}
}

TEST(ShaderDebugEffect, ASphereFacingTheCameraShowsItsNormalAtTheCentre)
{
  // the example: seen along -z, the centre's normal is +z: (0.5, 0.5, 1)
  Scene scene(Sphere(64), 65, 65);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 3);
  camera->SetViewUp(0, 1, 0);
  scene.Render();
  float rgba[4];
  scene.Capture->GetPixel(32, 32, rgba);
  EXPECT_NEAR(rgba[0], 0.5, 2e-3);
  EXPECT_NEAR(rgba[1], 0.5, 2e-3);
  EXPECT_NEAR(rgba[2], 1.0, 1e-4);
  EXPECT_NEAR(rgba[3], 1.0, 1e-7) << "the actor's opacity";
}

TEST(ShaderDebugEffect, NormalIsTheWorldNormalOnBothSidesOfATransformedMesh)
{
  // the outward normal on the outside and on the inside (VTK's flip undone)
  Scene scene(Sphere(48, 0.5, true));
  scene.Transform();
  scene.Render();
  const auto stats = scene.Compare([](const Hit& hit, const CameraModel&, const glm::dmat4& model,
                                     bool) { return Signed(WorldNormal(hit.Normal, model)); });
  EXPECT_GT(stats.Front, 300);
  EXPECT_GT(stats.Back, 300) << "the inside shows";
  std::cout << "normal: worst " << stats.Worst << " over " << stats.Front << " front and "
            << stats.Back << " back pixels\n";
}

TEST(ShaderDebugEffect, FlatShadingShowsTheWindingNormalAlsoMirrored)
{
  for (bool mirror : { false, true })
  {
    Scene scene(Sphere(10, 0.5, true));
    scene.Actor->GetProperty()->SetInterpolationToFlat();
    scene.Transform(mirror);
    scene.Render();
    const auto stats =
      scene.Compare([](const Hit& hit, const CameraModel&, const glm::dmat4& model, bool) {
        return Signed(WorldNormal(hit.FaceNormal, model));
      });
    EXPECT_GT(stats.Front + stats.Back, 1000) << mirror;
    EXPECT_GT(stats.Back, 100) << mirror;
  }
}

TEST(ShaderDebugEffect, AMeshWithoutNormalsShowsItsFaceNormals)
{
  auto mesh = Sphere(12, 0.5, true);
  mesh->GetPointData()->SetNormals(nullptr);
  Scene scene(mesh);
  scene.Transform(true);
  scene.Render();
  scene.Compare([](const Hit& hit, const CameraModel&, const glm::dmat4& model, bool) {
    return Signed(WorldNormal(hit.FaceNormal, model));
  });
}

TEST(ShaderDebugEffect, PositionSpansTheActorsBounds)
{
  Scene scene(Sphere(48));
  scene.Transform();
  scene.Debug->SetShowToPosition();
  scene.Render();
  const double* b = scene.Actor->GetBounds();
  const glm::dvec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
  const auto stats = scene.Compare([&](const Hit& hit, const CameraModel&, const glm::dmat4&,
                                     bool) { return (hit.Position - lo) / (hi - lo); },
    5e-4); // on the rim a grazing ray's hit moves along the ray between facets (measured 1.6e-4)
  EXPECT_GT(stats.Front, 1000);
  std::cout << "position: worst " << stats.Worst << "\n";
}

TEST(ShaderDebugEffect, PositionIsOneHalfAlongAFlatAxis)
{
  vtkNew<vtkPlaneSource> plane; // z = 0.25 everywhere: flat bounds in z
  plane->SetOrigin(-0.5, -0.4, 0.25);
  plane->SetPoint1(0.5, -0.4, 0.25);
  plane->SetPoint2(-0.5, 0.4, 0.25);
  plane->Update();
  Scene scene(plane->GetOutput());
  scene.Debug->SetShowToPosition();
  scene.Renderer->GetActiveCamera()->SetPosition(0.3, -0.4, 2);
  scene.Render();
  const auto stats = scene.Compare([](const Hit& hit, const CameraModel&, const glm::dmat4&, bool) {
    return glm::dvec3((hit.Position.x + 0.5) / 1.0, (hit.Position.y + 0.4) / 0.8, 0.5);
  });
  EXPECT_GT(stats.Front, 1000);
}

TEST(ShaderDebugEffect, ViewIsTheWorldDirectionToTheEye)
{
  {
    Scene scene(Sphere(48));
    scene.Transform();
    scene.Debug->SetShowToView();
    scene.Render();
    scene.Compare([](const Hit& hit, const CameraModel& camera, const glm::dmat4&, bool) {
      return Signed(glm::normalize(Eye(camera) - hit.Position));
    });
  }
  {
    // parallel projection: one direction, the reverse of the direction of projection
    Scene scene(Sphere(48));
    scene.Debug->SetShowToView();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.6);
    scene.Render();
    const double* d = camera->GetDirectionOfProjection();
    const glm::dvec3 towards = -glm::dvec3(d[0], d[1], d[2]);
    scene.Compare(
      [&](const Hit&, const CameraModel&, const glm::dmat4&, bool) { return Signed(towards); });
  }
}

TEST(ShaderDebugEffect, TextureCoordinatesAreTheMeshsWithAndWithoutATexture)
{
  vtkNew<vtkTexturedSphereSource> source;
  source->SetThetaResolution(32);
  source->SetPhiResolution(16);
  source->SetRadius(0.5);
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  ASSERT_TRUE(tcoords);
  EXPECT_EQ(tcoords->GetName(), nullptr) << "VTK 9.1's source leaves them unnamed: no matter";
  for (bool texture : { false, true })
  {
    Scene scene(mesh);
    scene.Transform();
    scene.Debug->SetShowToTextureCoordinates();
    if (texture)
    {
      // VTK's own texture coordinates in the shader too
      vtkNew<vtkImageData> image;
      image->SetDimensions(2, 2, 1);
      image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
      vtkNew<vtkTexture> t;
      t->SetInputData(image);
      scene.Actor->SetTexture(t);
    }
    EXPECT_EQ(scene.Debug->PrepareActor(scene.Actor), "");
    EXPECT_NE(
      mesh->GetPointData()->GetArray(vtkFXShaderDebugEffect::GetTextureCoordinatesArray()), nullptr)
      << "the copy the effect's attribute reads";
    CapturedMessages messages;
    scene.Render();
    const auto stats =
      scene.Compare([&](const Hit& hit, const CameraModel&, const glm::dmat4&, bool) {
        glm::dvec2 uv(0.0);
        for (int k = 0; k < 3; ++k)
        {
          uv += hit.Barycentric[k] *
            glm::dvec2(tcoords->GetComponent(hit.Ids[k], 0), tcoords->GetComponent(hit.Ids[k], 1));
        }
        return glm::dvec3(uv, 0.0);
      });
    EXPECT_GT(stats.Front, 1000) << texture;
    EXPECT_EQ(messages.Errors(), 0) << messages.Text();
  }
}

TEST(ShaderDebugEffect, MissingTextureCoordinatesAreRefusedOrReportedOnce)
{
  Scene scene(Sphere(16)); // no texture coordinates
  scene.Debug->SetShowToTextureCoordinates();
  EXPECT_EQ(scene.Debug->PrepareActor(scene.Actor),
    "show=texcoord: the mesh has no point texture coordinates");
  vtkNew<vtkActor> bare;
  EXPECT_EQ(scene.Debug->PrepareActor(bare), "show=texcoord: the actor has no polydata mapper");
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(empty);
  vtkNew<vtkActor> other;
  other->SetMapper(mapper);
  EXPECT_EQ(
    scene.Debug->PrepareActor(other), "show=texcoord: the mesh has no point texture coordinates");
  // added without PrepareActor: drawn black, one error naming the effect
  CapturedMessages messages;
  scene.Render();
  scene.Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find("shader-debug: show=texcoord: the actor's mesh has no point "
                                 "texture coordinates; drawn black"),
    std::string::npos)
    << messages.Text();
  scene.Compare(
    [](const Hit&, const CameraModel&, const glm::dmat4&, bool) { return glm::dvec3(0.0); });
}

TEST(ShaderDebugEffect, DepthIsTheWindowDepth)
{
  Scene scene(Sphere(48));
  scene.Transform();
  scene.Debug->SetShowToDepth();
  scene.Render();
  scene.Compare([](const Hit& hit, const CameraModel& camera, const glm::dmat4&,
                  bool) { return glm::dvec3(camera.WindowDepth(hit.Position)); },
    2e-5);
}

TEST(ShaderDebugEffect, SideIsGreenInFrontAndRedBehindWhateverTheTransform)
{
  for (bool mirror : { false, true })
  {
    Scene scene(Sphere(24, 0.5, true));
    scene.Transform(mirror);
    scene.Debug->SetShowToSide();
    scene.Render();
    const auto stats =
      scene.Compare([](const Hit&, const CameraModel&, const glm::dmat4&,
                      bool front) { return front ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0); },
        1e-7);
    EXPECT_GT(stats.Front, 300) << mirror;
    EXPECT_GT(stats.Back, 300) << mirror;
  }
}

TEST(ShaderDebugEffect, ShadersCarryOnlyTheQuantityShown)
{
  const char* const marks[] = { "// shader-debug: normal", "// shader-debug: position",
    "// shader-debug: view", "// shader-debug: texcoord", "// shader-debug: depth",
    "// shader-debug: side" };
  vtkNew<vtkTexturedSphereSource> source;
  source->Update();
  for (int show = vtkFXShaderDebugEffect::Normal; show <= vtkFXShaderDebugEffect::Side; ++show)
  {
    Scene scene(source->GetOutput(), 16, 16);
    scene.Debug->SetShow(show);
    ASSERT_EQ(scene.Debug->PrepareActor(scene.Actor), "");
    ShaderRecorder shaders(scene.Mapper);
    scene.Render();
    for (int other = 0; other <= vtkFXShaderDebugEffect::Side; ++other)
    {
      EXPECT_EQ(shaders.CountInFS(marks[other]), other == show ? 1 : 0)
        << vtkFXShaderDebugEffect::GetShowAsString(show) << " and " << marks[other];
    }
    const bool tcoords = show == vtkFXShaderDebugEffect::TextureCoordinates;
    EXPECT_EQ(shaders.VS.find("vtkfxDebugTCoordMC") != std::string::npos, tcoords);
    EXPECT_EQ(shaders.CountInFS("vtkfxDebugDirection("),
      show == vtkFXShaderDebugEffect::Normal || show == vtkFXShaderDebugEffect::View ? 2 : 0)
      << "the function and its call";
  }
}

TEST(ShaderDebugEffect, ExtremesStayFinite)
{
  // zero and NaN normals: black, which no unit normal gives
  for (double bad : { 0.0, std::numeric_limits<double>::quiet_NaN() })
  {
    auto mesh = Sphere(24);
    vtkDataArray* normals = mesh->GetPointData()->GetNormals();
    for (vtkIdType i = 0; i < normals->GetNumberOfTuples(); ++i)
    {
      normals->SetTuple3(i, bad, 0, 0);
    }
    Scene scene(mesh);
    scene.Render();
    scene.Compare(
      [](const Hit&, const CameraModel&, const glm::dmat4&, bool) { return glm::dvec3(0.0); },
      1e-7);
  }
  // tiny and huge spheres, far from the origin: the position still spans the bounds
  for (double radius : { 1e-6, 1e6 })
  {
    Scene scene(Sphere(32, radius));
    vtkNew<vtkTransform> t;
    t->Translate(3 * radius, -2 * radius, radius);
    scene.Actor->SetUserTransform(t);
    scene.Debug->SetShowToPosition();
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetFocalPoint(3 * radius, -2 * radius, radius);
    camera->SetPosition((3 + 1.8) * radius, (-2 - 3.2) * radius, (1 + 2.2) * radius);
    scene.Render();
    const double* b = scene.Actor->GetBounds();
    const glm::dvec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
    scene.Compare([&](const Hit& hit, const CameraModel&, const glm::dmat4&,
                    bool) { return (hit.Position - lo) / (hi - lo); },
      2e-3); // float positions at 1e6 and 1e-6 from the eye
  }
  // 1x1 and 4096x4096 viewports, every quantity
  for (int size : { 1, 4096 })
  {
    Scene scene(Sphere(32), size, size);
    for (int show = vtkFXShaderDebugEffect::Normal; show <= vtkFXShaderDebugEffect::Side; ++show)
    {
      if (show == vtkFXShaderDebugEffect::TextureCoordinates)
      {
        continue; // a sphere has none (the test above)
      }
      scene.Debug->SetShow(show);
      scene.Render();
      EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0U) << size << " " << show;
      float rgba[4];
      scene.Capture->GetPixel(size / 2, size / 2, rgba);
      EXPECT_GT(rgba[0] + rgba[1] + rgba[2], 0.1f) << "the centre is covered: " << size;
    }
  }
}

TEST(ShaderDebugEffect, ParametersAndPrintSelf)
{
  vtkNew<vtkFXShaderDebugEffect> debug;
  EXPECT_EQ(debug->GetShow(), vtkFXShaderDebugEffect::Normal);
  debug->SetShow(99); // clamped, as VTK's clamp macros do
  EXPECT_EQ(debug->GetShow(), vtkFXShaderDebugEffect::Side);
  debug->SetShow(-3);
  EXPECT_EQ(debug->GetShow(), vtkFXShaderDebugEffect::Normal);
  const vtkMTimeType code = debug->GetCodeMTime();
  debug->SetShowToDepth();
  EXPECT_GT(debug->GetCodeMTime(), code) << "a new quantity is new code";
  std::ostringstream out;
  debug->Print(out);
  for (const char* line : { "Show: depth", "Enabled: On" })
  {
    EXPECT_NE(out.str().find(line), std::string::npos) << line << " in\n" << out.str();
  }
  EXPECT_STREQ(vtkFXShaderDebugEffect::GetShowAsString(vtkFXShaderDebugEffect::TextureCoordinates),
    "texcoord");
}
