// vtkFXProjectorPass against CPU models (GLM, double precision): a projector at the viewing
// camera reproduces its image on a plane that fills the view, to GL's bilinear sampling; on a
// lit sphere it adds (or multiplies by) the texel where the ray's hit is in front of the
// projector, inside its frustum (the projector as a GLM camera built here, not read from the
// pass) and on the side facing it, and changes nothing elsewhere; refusals and extremes.
#include "vtkFXFloatCapturePass.h"
#include "vtkFXProjectorPass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"
#include "vtkfxTextureModel.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataNormals.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <iostream>

using namespace vtkfx::test;

namespace
{
/// A smooth image with colour and alpha, so a flipped, shifted or scaled frame shows.
glm::dvec4 Slide(double s, double t)
{
  return { 0.2 + 0.7 * s, 0.3 + 0.6 * t * t, 0.5 + 0.4 * std::sin(2 * M_PI * s) * t,
    0.4 + 0.5 * std::cos(M_PI * (s - t) / 2) };
}

vtkSmartPointer<vtkPolyData> Sphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  sphere->Update();
  return sphere->GetOutput();
}

struct Scene : MeshScene
{
  vtkNew<vtkFXProjectorPass> Projector;
  vtkSmartPointer<vtkImageData> Image = MakeImage(40, 30, VTK_FLOAT, Slide, 4);

  explicit Scene(vtkPolyData* mesh, int width = 96, int height = 72)
    : MeshScene(mesh, width, height)
  {
    this->Projector->SetImage(this->Image);
    this->Projector->SetOpaquePass(this->Steps->GetOpaquePass());
  }
  void Install() { this->Steps->SetOpaquePass(this->Projector); }
  void Remove() { this->Steps->SetOpaquePass(this->Projector->GetOpaquePass()); }

  std::vector<float> Picture()
  {
    this->Render();
    std::vector<float> rgba;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        float p[4];
        this->Capture->GetPixel(x, y, p);
        rgba.insert(rgba.end(), p, p + 4);
      }
    }
    return rgba;
  }

  /// The projector's clip coordinates of a world point, as a GLM camera.
  glm::dvec4 Clip(const glm::dvec3& X) const
  {
    const double* p = this->Projector->GetPosition();
    const double* f = this->Projector->GetFocalPoint();
    const double* u = this->Projector->GetViewUp();
    const int* d = this->Image->GetDimensions();
    const glm::dmat4 view = glm::lookAt(
      glm::dvec3(p[0], p[1], p[2]), glm::dvec3(f[0], f[1], f[2]), glm::dvec3(u[0], u[1], u[2]));
    const glm::dmat4 projection = glm::perspective(
      glm::radians(this->Projector->GetViewAngle()), static_cast<double>(d[0]) / d[1], 1e-3, 1e3);
    return projection * view * glm::dvec4(X, 1.0);
  }

  /// Every pixel of the picture with the pass against the picture without it and the model:
  /// where the hit is lit by the projector, base + t.rgb t.a (Add) or base mix(1, t.rgb, t.a)
  /// (Modulate); elsewhere base. Pixels whose hit faces the projector within `grazing` (the
  /// pass's normal is the depths' facet, the model's the triangle's) or lie on the frustum's
  /// edge are left out, and at most `limb` pixels may differ (on the sphere's limb). Returns the
  /// worst difference of the others; counts the lit pixels.
  double Compare(const std::vector<float>& base, const std::vector<float>& with, int& lit,
    double grazing = 0.05, int limb = 4)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    const glm::dmat4 model = ToGLM(this->Actor->GetMatrix());
    MapModel map(this->Image);
    map.ClampS = true;
    const double* p = this->Projector->GetPosition();
    const glm::dvec3 projector(p[0], p[1], p[2]);
    const bool modulate = this->Projector->GetBlend() == vtkFXProjectorPass::Modulate;
    const double intensity = this->Projector->GetIntensity();
    double worst = 0;
    lit = 0;
    int skipped = 0, beyond = 0;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        glm::dvec3 o, dir;
        camera.Ray(x, y, o, dir);
        const std::optional<Hit> hit = Intersect(this->Mesh, o, dir, model);
        const size_t at = 4 * (static_cast<size_t>(y) * this->Width + x);
        glm::dvec3 want(base[at], base[at + 1], base[at + 2]);
        if (static_cast<bool>(hit) != (base[at + 3] > 0.0f))
        {
          ++skipped; // a pixel centre on the rim, decided otherwise by GL than by the model
          continue;
        }
        if (hit)
        {
          const glm::dvec4 q = this->Clip(hit->Position);
          const glm::dvec2 uv = glm::dvec2(q.x, q.y) / q.w * 0.5 + 0.5;
          glm::dvec3 N = glm::normalize(hit->FaceNormal);
          N = glm::dot(N, -dir) < 0 ? -N : N;
          const double facing = glm::dot(N, glm::normalize(projector - hit->Position));
          const double edge = std::min(std::min(uv.x, 1 - uv.x), std::min(uv.y, 1 - uv.y));
          if (std::abs(facing) < grazing || (q.w > 0 && std::abs(edge) < 0.01))
          {
            ++skipped;
            continue;
          }
          if (q.w > 0 && edge > 0 && facing > 0)
          {
            const glm::dvec4 t = map.Bilinear4(uv);
            const double a = t.w * intensity;
            want = modulate ? want * glm::mix(glm::dvec3(1.0), glm::dvec3(t), std::min(a, 1.0))
                            : want + glm::dvec3(t) * a;
            ++lit;
          }
        }
        double off = 0;
        for (int c = 0; c < 3; ++c)
        {
          off = std::max(off, std::abs(with[at + c] - want[c]));
        }
        if (off > 1e-4)
        {
          if (++beyond <= 6)
          {
            std::cout << "  pixel " << x << "," << y << " off by " << off << "\n";
          }
          continue;
        }
        worst = std::max(worst, off);
      }
    }
    // at the limb the depths' slope is steep and the facing of a pixel there may be decided
    // otherwise than by the triangle's normal
    EXPECT_LE(beyond, limb) << "pixels beyond 1e-4";
    EXPECT_LT(skipped, this->Width * this->Height / 8) << "most pixels are compared";
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u);
    return worst;
  }
};
}

//------------------------------------------------------------------------------
TEST(ProjectorPass, AtTheCameraItReproducesTheImageOnAPlaneThatFillsTheView)
{
  vtkNew<vtkPlaneSource> plane; // much larger than the view
  plane->SetOrigin(-10, -10, 0);
  plane->SetPoint1(10, -10, 0);
  plane->SetPoint2(-10, 10, 0);
  plane->Update();
  Scene scene(plane->GetOutput(), 80, 60);       // the image's aspect, 4:3
  scene.Actor->GetProperty()->SetColor(0, 0, 0); // black: the picture is the image alone
  scene.Actor->GetProperty()->SetAmbient(0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.3, -0.2, 4);
  camera->SetFocalPoint(0.3, -0.2, 0);
  camera->SetViewUp(0.2, 1, 0);
  camera->SetViewAngle(35);
  scene.Projector->SetPosition(camera->GetPosition());
  scene.Projector->SetFocalPoint(camera->GetFocalPoint());
  scene.Projector->SetViewUp(camera->GetViewUp());
  scene.Projector->SetViewAngle(35);
  scene.Install();
  const std::vector<float> with = scene.Picture();
  MapModel map(scene.Image);
  map.ClampS = true;
  double worst = 0;
  for (int y = 0; y < scene.Height; ++y)
  {
    for (int x = 0; x < scene.Width; ++x)
    {
      // the pixel's centre is the image's point at the same place: bilinear there
      const glm::dvec4 t =
        map.Bilinear4(glm::dvec2((x + 0.5) / scene.Width, (y + 0.5) / scene.Height));
      const size_t at = 4 * (static_cast<size_t>(y) * scene.Width + x);
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(with[at + c] - t[c] * t.w));
      }
    }
  }
  std::cout << "the image on the plane that fills the view: worst " << worst << "\n";
  EXPECT_LE(worst, 2e-5);
}

TEST(ProjectorPass, AddsTheImageWhereTheSphereFacesTheProjectorAndNowhereElse)
{
  Scene scene(Sphere());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(1.2, -2.6, 1.0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  // from the side and above, a narrow frustum: its edges, the terminator and the back all
  // cross the visible side
  scene.Projector->SetPosition(2.5, -0.5, 1.5);
  scene.Projector->SetFocalPoint(0.1, 0.1, 0);
  scene.Projector->SetViewUp(0, 0, 1);
  scene.Projector->SetViewAngle(14);
  const std::vector<float> base = scene.Picture();
  scene.Install();
  const std::vector<float> with = scene.Picture();
  int lit = 0;
  const double worst = scene.Compare(base, with, lit);
  std::cout << "added on the sphere: worst " << worst << ", " << lit << " pixels lit\n";
  EXPECT_LE(worst, 2e-5);
  EXPECT_GT(lit, 300);
}

TEST(ProjectorPass, ModulateMultipliesThePicture)
{
  Scene scene(Sphere());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0.5, -2.8, 0.6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  scene.Projector->SetPosition(-0.4, -2.5, 1.2);
  scene.Projector->SetFocalPoint(0, 0, 0);
  scene.Projector->SetViewUp(0, 0, 1);
  scene.Projector->SetViewAngle(20);
  scene.Projector->SetBlendToModulate();
  scene.Projector->SetIntensity(0.8);
  const std::vector<float> base = scene.Picture();
  scene.Install();
  const std::vector<float> with = scene.Picture();
  int lit = 0;
  const double worst = scene.Compare(base, with, lit);
  std::cout << "modulated: worst " << worst << ", " << lit << " pixels\n";
  EXPECT_LE(worst, 2e-5);
  EXPECT_GT(lit, 300);
}

TEST(ProjectorPass, NothingBehindTheProjector)
{
  Scene scene(Sphere());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, -3, 0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  // between the camera and the sphere, facing the camera: the sphere is behind it
  scene.Projector->SetPosition(0, -1.5, 0);
  scene.Projector->SetFocalPoint(0, -3, 0);
  scene.Projector->SetViewUp(0, 0, 1);
  scene.Projector->SetViewAngle(90);
  const std::vector<float> base = scene.Picture();
  scene.Install();
  EXPECT_EQ(scene.Picture(), base) << "the book's w > 0: nothing behind the projector";
}

TEST(ProjectorPass, RefusalsSayWhyAndDrawThePictureAlone)
{
  Scene scene(Sphere(), 48, 40);
  const std::vector<float> base = scene.Picture();
  scene.Install();
  {
    CapturedMessages messages;
    scene.Projector->SetFocalPoint(scene.Projector->GetPosition());
    EXPECT_EQ(scene.Picture(), base);
    EXPECT_EQ(messages.Errors(), 1) << messages.Text();
    EXPECT_NE(messages.Text().find("projector: its position and focal point are the same point"),
      std::string::npos)
      << messages.Text();
    scene.Picture();
    EXPECT_EQ(messages.Errors(), 1) << "said once";
  }
  {
    CapturedMessages messages;
    scene.Projector->SetFocalPoint(0, 0, 0);
    scene.Projector->SetViewUp(0, 0, 1); // along the direction
    EXPECT_EQ(scene.Picture(), base);
    EXPECT_NE(messages.Text().find("its view-up is along its direction"), std::string::npos);
  }
  {
    CapturedMessages messages;
    scene.Projector->SetViewUp(0, 1, 0);
    scene.Projector->SetImage(nullptr);
    EXPECT_EQ(scene.Picture(), base);
    EXPECT_EQ(messages.Warnings(), 1) << messages.Text();
    EXPECT_NE(messages.Text().find("it has no usable image"), std::string::npos);
  }
  scene.Projector->SetImage(scene.Image);
  scene.Projector->SetIntensity(0);
  EXPECT_EQ(scene.Picture(), base) << "intensity 0 adds nothing";
}

TEST(ProjectorPass, ExtremesStayFinite)
{
  // a 1 x 1 image, the narrowest and widest frusta, a huge intensity, a 1 x 1 viewport, a far
  // scene
  for (const double angle : { 1e-3, 179.0 })
  {
    Scene scene(Sphere(), 48, 40);
    scene.Projector->SetViewAngle(angle);
    scene.Install();
    scene.Picture();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u) << angle;
  }
  {
    Scene scene(Sphere(), 48, 40);
    scene.Image = MakeImage(
      1, 1, VTK_FLOAT, [](double, double) { return glm::dvec4(0.5, 0.25, 1.0, 0.8); }, 4);
    scene.Projector->SetImage(scene.Image);
    scene.Projector->SetPosition(0, 0, 3);
    scene.Projector->SetIntensity(1e6);
    const std::vector<float> base = scene.Picture();
    scene.Install();
    const std::vector<float> with = scene.Picture();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
    EXPECT_NE(with, base);
  }
  {
    Scene scene(Sphere(), 1, 1);
    scene.Projector->SetPosition(0, 0, 3);
    scene.Install();
    scene.Picture();
    EXPECT_EQ(scene.Capture->CountNonFiniteValues(), 0u);
  }
  {
    Scene scene(Sphere(), 48, 40);
    scene.Actor->SetPosition(1e5, -2e5, 3e5);
    scene.Renderer->ResetCamera();
    scene.Projector->SetPosition(1e5, -2e5, 3e5 + 3);
    scene.Projector->SetFocalPoint(1e5, -2e5, 3e5);
    const std::vector<float> base = scene.Picture();
    scene.Install();
    int lit = 0;
    const std::vector<float> with = scene.Picture();
    EXPECT_LE(scene.Compare(base, with, lit, 0.1), 1e-3) << "far from the origin";
    EXPECT_GT(lit, 100);
  }
}
