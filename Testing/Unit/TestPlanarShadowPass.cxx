// vtkFXPlanarShadowPass read back as floats against a CPU ray caster: a
// ground pixel is in shadow when the segment from its point to the light
// crosses a caster mesh (double precision, the meshes the GPU draws). Unlit
// white ground, red casters, a black shadow of opacity 0.5: a ground pixel
// reads 1 lit and 0.5 shadowed, never 0.25 where shadows overlap.
#include "vtkFXFloatCapturePass.h"
#include "vtkFXPlanarShadowPass.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkAssembly.h>
#include <vtkCubeSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLight.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkRenderStepsPass.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace vtkfx::test;

namespace
{
struct ShadowScene
{
  int Width, Height;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXPlanarShadowPass> Shadow;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkNew<vtkLight> Light;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkPolyData> Ground;
  std::vector<vtkSmartPointer<vtkPolyData>> Casters;
  // everything placed at Offset + Scale * (the scene's own coordinates)
  glm::dvec3 Offset{ 0.0 };
  double Scale = 1.0;

  ShadowScene(int width, int height, glm::dvec3 offset = glm::dvec3(0.0), double scale = 1.0)
    : Width(width)
    , Height(height)
    , Offset(offset)
    , Scale(scale)
  {
    this->Shadow->SetOpaquePass(this->Steps->GetOpaquePass());
    this->Steps->SetOpaquePass(this->Shadow);
    this->Shadow->SetPlane(0, 0, 1, -offset.z);
    this->Capture->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Capture);
    this->Renderer->AddLight(this->Light);
    this->Window = NewWindow(this->Renderer, width, height);
    vtkNew<vtkPlaneSource> plane; // the ground z = 0, 8 x 8
    plane->SetOrigin(-4, -4, 0);
    plane->SetPoint1(4, -4, 0);
    plane->SetPoint2(-4, 4, 0);
    this->Ground = this->Add(plane, 1, 1, 1);
  }
  ~ShadowScene() { this->Window->Finalize(); }

  glm::dvec3 Place(const glm::dvec3& p) const { return this->Offset + this->Scale * p; }

  vtkSmartPointer<vtkPolyData> Add(vtkPolyDataAlgorithm* source, double r, double g, double b)
  {
    vtkNew<vtkTransform> place;
    place->Translate(this->Offset.x, this->Offset.y, this->Offset.z);
    place->Scale(this->Scale, this->Scale, this->Scale);
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(source->GetOutputPort());
    placed->SetTransform(place);
    placed->Update();
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(placed->GetOutput());
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(r, g, b);
    this->Renderer->AddActor(actor);
    return mesh;
  }

  vtkActor* AddCaster(vtkPolyDataAlgorithm* source)
  {
    this->Casters.push_back(this->Add(source, 1, 0, 0));
    vtkActorCollection* actors = this->Renderer->GetActors();
    return vtkActor::SafeDownCast(actors->GetItemAsObject(actors->GetNumberOfItems() - 1));
  }

  void AddSphere(const glm::dvec3& center, double radius)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(center.x, center.y, center.z);
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(12);
    this->AddCaster(sphere);
  }

  void PointLight(const glm::dvec3& position)
  {
    const glm::dvec3 p = this->Place(position);
    this->Light->SetLightTypeToSceneLight();
    this->Light->SetPositional(true);
    this->Light->SetConeAngle(180);
    this->Light->SetPosition(p.x, p.y, p.z);
    this->Light->SetFocalPoint(this->Offset.x, this->Offset.y, this->Offset.z);
  }

  void DirectionalLight(const glm::dvec3& towards)
  {
    const glm::dvec3 p = this->Offset + towards;
    this->Light->SetLightTypeToSceneLight();
    this->Light->SetPositional(false);
    this->Light->SetPosition(p.x, p.y, p.z);
    this->Light->SetFocalPoint(this->Offset.x, this->Offset.y, this->Offset.z);
  }

  void Render(const glm::dvec3& eye, bool parallel = false)
  {
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    const glm::dvec3 p = this->Place(eye);
    camera->SetPosition(p.x, p.y, p.z);
    camera->SetFocalPoint(this->Offset.x, this->Offset.y, this->Offset.z);
    camera->SetViewUp(0, 0, 1);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(4 * this->Scale);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
  }

  /// What the CPU model says a pixel shows: 0 background, 1 a caster,
  /// 2 lit ground, 3 shadowed ground, 4 a caster within the tolerance of the
  /// plane (it receives the shadow, if any: 1 or 5 are right).
  int Reference(const CameraModel& camera, int x, int y) const
  {
    glm::dvec3 o, d;
    camera.Ray(x, y, o, d);
    auto ground = Intersect(this->Ground, o, d);
    double nearestCaster = 1e300;
    for (const auto& caster : this->Casters)
    {
      if (auto hit = Intersect(caster, o, d))
      {
        nearestCaster = std::min(nearestCaster, glm::length(hit->Position - o));
      }
    }
    if (!ground)
    {
      return nearestCaster < 1e300 ? 1 : 0; // (the ground is 8 x 8: casters stand on it)
    }
    const glm::dvec3 g = ground->Position;
    if (nearestCaster < glm::length(g - o))
    {
      // a caster's surface within the tolerance of the plane is on it
      const glm::dvec3 c = o + nearestCaster * d;
      const double h = std::abs(c.z - this->Offset.z);
      const double* eye = this->Renderer->GetActiveCamera()->GetPosition();
      const double distance = glm::length(c - glm::dvec3(eye[0], eye[1], eye[2]));
      return h <= 2 * this->Shadow->GetTolerance() * distance ? 4 : 1; // (2: depth rounding)
    }
    double position[3], focal[3];
    this->Light->GetTransformedPosition(position);
    this->Light->GetTransformedFocalPoint(focal);
    glm::dvec3 toLight;
    double reach = 1e300;
    if (this->Light->GetPositional())
    {
      toLight = glm::dvec3(position[0], position[1], position[2]) - g;
      reach = glm::length(toLight);
    }
    else
    {
      toLight = glm::dvec3(position[0] - focal[0], position[1] - focal[1], position[2] - focal[2]);
    }
    toLight = glm::normalize(toLight);
    for (const auto& caster : this->Casters)
    {
      bool blocked = false;
      ForEachRayHit(caster, g, toLight, glm::dmat4(1.0),
        [&](double t, double, double, const vtkIdType*, const glm::dvec3&, const glm::dvec3&,
          const glm::dvec3&) { blocked = blocked || t < reach; });
      if (blocked)
      {
        return 3;
      }
    }
    return 2;
  }

  /// What the capture shows, in the same classes, 5 a shadowed caster (-1:
  /// none of them).
  int Seen(int x, int y) const
  {
    float rgba[4];
    this->Capture->GetPixel(x, y, rgba);
    auto near = [&](double r, double g, double b) {
      return std::abs(rgba[0] - r) < 0.01 && std::abs(rgba[1] - g) < 0.01 &&
        std::abs(rgba[2] - b) < 0.01;
    };
    return near(0, 0, 0)    ? 0
      : near(1, 0, 0)       ? 1
      : near(1, 1, 1)       ? 2
      : near(0.5, 0.5, 0.5) ? 3
      : near(0.5, 0, 0)     ? 5
                            : -1;
  }

  struct Comparison
  {
    int Shadowed = 0;    ///< ground pixels the reference shadows
    int Lit = 0;         ///< ground pixels it lights
    int Wrong = 0;       ///< pixels that differ from the reference away from any outline
    int OnOutlines = 0;  ///< differing pixels beside a change of the reference's class
    int Unexplained = 0; ///< pixels of no class (0.25: a double darkening)
  };

  Comparison Compare() const
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    std::vector<int> reference(static_cast<size_t>(this->Width) * this->Height);
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        reference[y * this->Width + x] = this->Reference(camera, x, y);
      }
    }
    Comparison c;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        const int want = reference[y * this->Width + x];
        const int seen = this->Seen(x, y);
        c.Shadowed += want == 3;
        c.Lit += want == 2;
        c.Unexplained += seen < 0;
        if (seen == want || (want == 4 && (seen == 1 || seen == 5)))
        {
          continue; // (4: a caster touching the plane, shadowed or not)
        }
        bool outline = false;
        for (int dy = -1; dy <= 1; ++dy)
        {
          for (int dx = -1; dx <= 1; ++dx)
          {
            const int nx = std::min(std::max(x + dx, 0), this->Width - 1);
            const int ny = std::min(std::max(y + dy, 0), this->Height - 1);
            outline = outline || reference[ny * this->Width + nx] != want;
          }
        }
        (outline ? c.OnOutlines : c.Wrong) += 1;
      }
    }
    return c;
  }
};

// The outline of a shadow is one pixel wide: a pixel centre is on one side
// or the other of an edge the GPU and the CPU place within a fraction of a
// pixel of each other.
void ExpectMatches(const ShadowScene::Comparison& c, int minimumShadowed)
{
  EXPECT_GE(c.Shadowed, minimumShadowed);
  EXPECT_GT(c.Lit, 1000);
  EXPECT_EQ(c.Wrong, 0);
  EXPECT_EQ(c.Unexplained, 0);
  EXPECT_LE(c.OnOutlines, c.Shadowed / 10 + 20);
}
}

TEST(PlanarShadowPass, PointLightOverlappingShadowsMatchTheRayCaster)
{
  ShadowScene scene(200, 160);
  scene.AddSphere({ -1.0, 0.0, 1.0 }, 0.6);
  scene.AddSphere({ -0.2, 0.3, 1.3 }, 0.5); // its shadow overlaps the first's
  scene.AddSphere({ 1.5, -1.0, 0.1 }, 0.5); // half under the ground: only the top casts
  scene.PointLight({ 1.0, 1.5, 4.0 });
  scene.Render({ 0.0, -9.0, 7.0 });
  ExpectMatches(scene.Compare(), 1500);
  EXPECT_EQ(scene.Shadow->GetNumberOfCasters(), 4); // the ground too: its own part is clipped
}

TEST(PlanarShadowPass, DirectionalLightUnderParallelProjection)
{
  ShadowScene scene(180, 180);
  scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.7);
  vtkNew<vtkCubeSource> box;
  box->SetBounds(1.0, 1.6, -2.0, -1.0, 0.0, 1.5); // standing on the ground
  scene.AddCaster(box);
  scene.DirectionalLight({ -1.0, 0.5, 2.0 });
  scene.Render({ 2.0, -6.0, 8.0 }, true);
  ExpectMatches(scene.Compare(), 500);
}

TEST(PlanarShadowPass, CasterRisingAboveAPointLightCastsToTheHorizon)
{
  // The light is lower than the pillar's top: the shadow of the part under
  // the light's height runs off the ground, the part above it casts nothing.
  ShadowScene scene(200, 160);
  vtkNew<vtkCubeSource> pillar;
  pillar->SetBounds(-0.3, 0.3, -0.3, 0.3, 0.2, 3.0);
  scene.AddCaster(pillar);
  scene.PointLight({ 0.8, 0.9, 1.2 });
  scene.Render({ 1.0, -9.0, 9.0 });
  ExpectMatches(scene.Compare(), 1500);
}

TEST(PlanarShadowPass, HugeAndTinyCoordinates)
{
  for (const auto& [offset, scale] : { std::pair<glm::dvec3, double>{ { 1e6, -2e6, 5e5 }, 1.0 },
         { { 0.0, 0.0, 0.0 }, 1e-4 }, { { 3e3, 3e3, -1e3 }, 1e3 } })
  {
    SCOPED_TRACE(offset.x + scale);
    ShadowScene scene(160, 120, offset, scale);
    scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.6);
    scene.PointLight({ 1.0, 1.5, 4.0 });
    scene.Render({ 0.0, -9.0, 7.0 });
    ExpectMatches(scene.Compare(), 500);
  }
}

TEST(PlanarShadowPass, NoShadowFromBelowOrWithoutALightAbove)
{
  ShadowScene scene(120, 100);
  scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.6);
  auto count = [&]() {
    int shadowed = 0;
    for (int y = 0; y < scene.Height; ++y)
    {
      for (int x = 0; x < scene.Width; ++x)
      {
        shadowed += scene.Seen(x, y) == 3 || scene.Seen(x, y) == 5 || scene.Seen(x, y) < 0;
      }
    }
    return shadowed;
  };
  scene.PointLight({ 1.0, 1.0, -3.0 }); // under the ground
  scene.Render({ 0.0, -9.0, 7.0 });
  EXPECT_EQ(count(), 0);
  scene.DirectionalLight({ 1.0, 0.0, 0.0 }); // along it
  scene.Render({ 0.0, -9.0, 7.0 });
  EXPECT_EQ(count(), 0);
  scene.PointLight({ 1.0, 1.0, 4.0 }); // above, seen from below: the unlit side
  scene.Render({ 0.0, -9.0, -7.0 });
  EXPECT_EQ(count(), 0);
  scene.Render({ 0.0, -9.0, 7.0 }); // and from above, for contrast
  EXPECT_GT(count(), 300);
  // With no light on, VTK makes its own headlight: the shadow then lies
  // right behind the sphere as seen, a pixel or two of its rim at most.
  scene.Light->SwitchOff();
  scene.Render({ 0.0, -9.0, 7.0 });
  EXPECT_LE(count(), 4);
  EXPECT_EQ(scene.Renderer->GetLights()->GetNumberOfItems(), 2);
}

TEST(PlanarShadowPass, EdgesShownCastTheSameShadow)
{
  // a geometry shader (VTK's edges) between the projection and the mask
  ShadowScene scene(160, 120);
  scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.6);
  scene.PointLight({ 1.0, 1.5, 4.0 });
  scene.Render({ 0.0, -9.0, 7.0 });
  const ShadowScene::Comparison plain = scene.Compare();
  vtkActorCollection* actors = scene.Renderer->GetActors();
  auto* sphere = vtkActor::SafeDownCast(actors->GetItemAsObject(1));
  sphere->GetProperty()->EdgeVisibilityOn();
  sphere->GetProperty()->SetEdgeColor(1, 0, 0);
  scene.Render({ 0.0, -9.0, 7.0 });
  const ShadowScene::Comparison edged = scene.Compare();
  ExpectMatches(edged, 500);
  EXPECT_EQ(edged.Shadowed, plain.Shadowed);
}

TEST(PlanarShadowPass, AssemblyPartsAndGlyphsCastAsTheirMeshDoes)
{
  // the same sphere as an actor, as a part of a vtkAssembly and as the one instance of a
  // vtkGlyph3DMapper (at the origin, unscaled, unturned): each casts the ray caster's shadow
  // (they cast none before, without a word)
  for (const char* how : { "actor", "assembly part", "glyph" })
  {
    const std::string kind = how;
    ShadowScene scene(160, 120);
    scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.6);
    scene.PointLight({ 1.0, 1.5, 4.0 });
    vtkActorCollection* actors = scene.Renderer->GetActors();
    vtkSmartPointer<vtkActor> sphere = vtkActor::SafeDownCast(actors->GetItemAsObject(1));
    vtkNew<vtkAssembly> assembly;
    if (kind == "assembly part")
    {
      scene.Renderer->RemoveActor(sphere);
      assembly->AddPart(sphere);
      scene.Renderer->AddActor(assembly);
    }
    else if (kind == "glyph")
    {
      vtkNew<vtkPoints> origin;
      origin->InsertNextPoint(0, 0, 0);
      vtkNew<vtkPolyData> point;
      point->SetPoints(origin);
      vtkNew<vtkGlyph3DMapper> glyphs;
      glyphs->SetInputData(point);
      glyphs->SetSourceData(scene.Casters.back());
      glyphs->OrientOff();
      glyphs->ScalingOff();
      glyphs->ScalarVisibilityOff();
      sphere->SetMapper(glyphs);
    }
    CapturedMessages messages;
    scene.Render({ 0.0, -9.0, 7.0 });
    ExpectMatches(scene.Compare(), 500);
    EXPECT_EQ(scene.Shadow->GetNumberOfCasters(), 2) << kind; // the ground and the sphere
    EXPECT_EQ(messages.Errors() + messages.Warnings(), 0) << kind << ": " << messages.Text();
  }
}

TEST(PlanarShadowPass, ExtremeViewports)
{
  {
    ShadowScene scene(1, 1);
    scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.6);
    scene.PointLight({ 0.0, 0.0, 4.0 });
    scene.Render({ 0.0, -0.01, 9.0 }); // straight down: the pixel sees the sphere
    EXPECT_EQ(scene.Seen(0, 0), 1);
  }
  {
    ShadowScene scene(4096, 4096);
    scene.AddSphere({ 0.0, 0.0, 1.0 }, 0.6);
    scene.PointLight({ 0.0, 0.0, 4.0 });
    scene.Render({ 0.0, -9.0, 7.0 });
    const CameraModel camera(scene.Renderer->GetActiveCamera(), 4096, 4096);
    int checked = 0;
    for (int y = 0; y < 4096; y += 97)
    {
      for (int x = 0; x < 4096; x += 97)
      {
        const int want = scene.Reference(camera, x, y);
        const int seen = scene.Seen(x, y);
        // one pixel of 4096 beside an outline may fall either way
        if (want == 3 || want == 2)
        {
          ++checked;
          EXPECT_EQ(seen, want) << x << ", " << y;
        }
      }
    }
    EXPECT_GT(checked, 300);
  }
}

TEST(PlanarShadowPass, RefusesPlanesThatAreNot)
{
  vtkNew<vtkFXPlanarShadowPass> pass;
  pass->SetPlane(0, 0, 1, 2);
  for (const auto& plane : std::vector<std::array<double, 4>>{
         { 0, 0, 0, 1 }, { std::nan(""), 0, 1, 0 }, { 0, 1, 0, INFINITY } })
  {
    CapturedMessages messages;
    pass->SetPlane(plane.data());
    EXPECT_EQ(messages.Errors(), 1);
    EXPECT_NE(messages.Text().find("Plane"), std::string::npos) << messages.Text();
    EXPECT_EQ(pass->GetPlane()[3], 2.0);
    EXPECT_EQ(pass->GetPlane()[2], 1.0);
  }
}
