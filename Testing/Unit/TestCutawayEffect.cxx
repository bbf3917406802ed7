// vtkFXCutawayEffect read back as floats against the analytic answer: which
// pixels of a sphere survive planes, spheres and boxes (object and world
// space, on a prop, union, intersection, inverted), which show the front,
// the back or a cap, with depth peeling, mirrored, culled; and the extremes
// (a cutter on a face, tangent, everything and nothing cut, scales 1e-6 and
// 1e6, a singular placement).
#include "vtkFXCutawayEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXPolyDataMapper.h"
#include "vtkfxReferenceModel.h"
#include "vtkfxTestUtilities.h"

#include <vtkCallbackCommand.h>
#include <vtkCubeSource.h>
#include <vtkDualDepthPeelingPass.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkRenderStepsPass.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <functional>
#include <sstream>

using namespace vtkfx::test;

namespace
{
const glm::dvec3 Front(1, 1, 1), Back(1, 0, 0), Cap(0, 0, 1); // unlit colours

// What a pixel shows.
enum class Shows
{
  Nothing,
  Front,
  Back,
  Cap,
  Unsure // too close to a boundary to call
};

// The analytic scene: a sphere (centre, radius in world space) and a cut
// function on world points (> 0: cut away).
struct Model
{
  glm::dvec3 Centre{ 0.0 };
  double Radius = 0.5;
  std::function<double(const glm::dvec3&)> Cut;
  bool Caps = false;
  double Margin = 4e-3; // distance to a boundary that decides nothing (tessellation: 1.5e-4)

  Shows At(const glm::dvec3& o, const glm::dvec3& d) const
  {
    const glm::dvec3 oc = o - this->Centre;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - this->Radius * this->Radius;
    const double disc = b * b - c;
    if (disc < 0)
    {
      return Shows::Nothing;
    }
    if (std::sqrt(disc) < this->Margin * 20)
    {
      return Shows::Unsure; // the rim
    }
    const double t1 = -b - std::sqrt(disc), t2 = -b + std::sqrt(disc);
    const double c1 = this->Cut(o + t1 * d), c2 = this->Cut(o + t2 * d);
    if (std::abs(c1) < this->Margin || std::abs(c2) < this->Margin)
    {
      return Shows::Unsure;
    }
    if (c1 <= 0)
    {
      return Shows::Front;
    }
    if (c2 <= 0)
    {
      return this->Caps ? Shows::Cap : Shows::Back;
    }
    return Shows::Nothing;
  }
};

vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  return sphere->GetOutput();
}

struct Scene : MeshScene
{
  vtkNew<vtkFXCutawayEffect> Cutaway;
  vtkNew<vtkProperty> BackMaterial;

  explicit Scene(double radius = 0.5, int resolution = 128)
    : MeshScene(Sphere(radius, resolution), 96, 96)
  {
    this->Actor->GetProperty()->SetColor(1, 1, 1);
    this->Actor->GetProperty()->LightingOff();
    this->BackMaterial->DeepCopy(this->Actor->GetProperty());
    this->BackMaterial->SetColor(Back.r, Back.g, Back.b);
    this->Cutaway->SetBackProperty(this->BackMaterial);
    this->Cutaway->SetCapColor(Cap.r, Cap.g, Cap.b);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Cutaway);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetPosition(1.2 * radius, 2.4 * radius, 4.4 * radius);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
  }

  static Shows Classify(const float* rgba)
  {
    const glm::dvec3 c(rgba[0], rgba[1], rgba[2]);
    for (const auto& [colour, shows] : { std::make_pair(Front, Shows::Front),
           std::make_pair(Back, Shows::Back), std::make_pair(Cap, Shows::Cap) })
    {
      if (glm::length(c - colour) < 1e-4)
      {
        return shows;
      }
    }
    return glm::length(c) < 1e-6 ? Shows::Nothing : Shows::Unsure;
  }

  // How many pixels show `what`.
  int CountShowing(Shows what) const
  {
    int n = 0;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        float rgba[4];
        this->Capture->GetPixel(x, y, rgba);
        n += Classify(rgba) == what ? 1 : 0;
      }
    }
    return n;
  }

  struct Stats
  {
    int Compared = 0, Mismatches = 0;
    std::map<Shows, int> Count;
  };

  // Every pixel against the model; returns the counts of what the model says.
  Stats Compare(const Model& model, int allowed = 0)
  {
    const CameraModel camera(this->Renderer->GetActiveCamera(), this->Width, this->Height);
    Stats stats;
    for (int y = 0; y < this->Height; ++y)
    {
      for (int x = 0; x < this->Width; ++x)
      {
        glm::dvec3 o, d;
        camera.Ray(x, y, o, d);
        const Shows want = model.At(o, d);
        if (want == Shows::Unsure)
        {
          continue;
        }
        float rgba[4];
        this->Capture->GetPixel(x, y, rgba);
        ++stats.Compared;
        ++stats.Count[want];
        if (Classify(rgba) != want)
        {
          ++stats.Mismatches;
          if (stats.Mismatches <= 5)
          {
            ADD_FAILURE() << "pixel " << x << "," << y << ": expected " << static_cast<int>(want)
                          << ", shows " << static_cast<int>(Classify(rgba)) << " (" << rgba[0]
                          << ", " << rgba[1] << ", " << rgba[2] << ")";
          }
        }
      }
    }
    EXPECT_LE(stats.Mismatches, allowed);
    EXPECT_EQ(this->Capture->CountNonFiniteValues(), 0u);
    return stats;
  }
};

std::function<double(const glm::dvec3&)> PlaneCut(glm::dvec3 n, double d)
{
  return [=](const glm::dvec3& x) { return (glm::dot(n, x) - d) / glm::length(n); };
}
}

TEST(CutawayEffect, PlaneInObjectSpaceShowsFrontAndBack)
{
  Scene scene;
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Render();
  Model model;
  model.Cut = PlaneCut({ 0, 1, 0 }, 0.1);
  Scene::Stats stats = scene.Compare(model);
  EXPECT_GT(stats.Count[Shows::Front], 1000);
  EXPECT_GT(stats.Count[Shows::Back], 500) << "the inside, seen through the cut";
}

TEST(CutawayEffect, ObjectSpaceMovesWithTheActorWorldSpaceDoesNot)
{
  for (const int space : { vtkFXCutawayEffect::ObjectSpace, vtkFXCutawayEffect::WorldSpace })
  {
    Scene scene;
    scene.Cutaway->AddPlane(0, 1, 0, 0.1, space);
    scene.Actor->SetPosition(0.1, -0.15, 0.05);
    scene.Actor->RotateZ(30);
    scene.Render();
    Model model;
    model.Centre = glm::dvec3(0.1, -0.15, 0.05);
    if (space == vtkFXCutawayEffect::WorldSpace)
    {
      model.Cut = PlaneCut({ 0, 1, 0 }, 0.1);
    }
    else
    {
      // y > 0.1 in the actor's frame: the plane turned by 30 degrees and moved
      const glm::dmat4 m = ToGLM(scene.Actor->GetMatrix());
      const glm::dmat4 inv = glm::inverse(m);
      model.Cut = [inv](const glm::dvec3& x) { return (inv * glm::dvec4(x, 1.0)).y - 0.1; };
    }
    SCOPED_TRACE(space);
    Scene::Stats stats = scene.Compare(model);
    EXPECT_GT(stats.Count[Shows::Back], 300);
  }
}

TEST(CutawayEffect, SpheresBoxesUnionIntersectionInvert)
{
  const glm::dvec3 c(0.25, 0.25, 0.3);
  const double r = 0.35;
  auto sphereCut = [=](const glm::dvec3& x) { return r - glm::length(x - c); };
  auto boxCut = [](const glm::dvec3& x) {
    const glm::dvec3 lo(-0.6, 0.0, -0.6), hi(0.0, 0.6, 0.6);
    return std::min({ x.x - lo.x, hi.x - x.x, x.y - lo.y, hi.y - x.y, x.z - lo.z, hi.z - x.z });
  };
  for (const int combination : { vtkFXCutawayEffect::Union, vtkFXCutawayEffect::Intersection })
  {
    for (const bool invert : { false, true })
    {
      Scene scene;
      scene.Cutaway->AddSphere(c.x, c.y, c.z, r);
      scene.Cutaway->AddBox(-0.6, 0.0, 0.0, 0.6, -0.6, 0.6);
      scene.Cutaway->SetCombination(combination);
      scene.Cutaway->SetInvert(invert);
      scene.Render();
      Model model;
      model.Cut = [=](const glm::dvec3& x) {
        const double region = combination == vtkFXCutawayEffect::Union
          ? std::max(sphereCut(x), boxCut(x))
          : std::min(sphereCut(x), boxCut(x));
        return invert ? -region : region;
      };
      SCOPED_TRACE(std::to_string(combination) + (invert ? " inverted" : ""));
      Scene::Stats stats = scene.Compare(model);
      EXPECT_GT(stats.Count[Shows::Front], 100);
    }
  }
}

TEST(CutawayEffect, CutterCarriedByAPropFollowsIt)
{
  Scene scene;
  vtkNew<vtkActor> carrier; // the book's cutting sphere: radius 0.5 in its own frame
  carrier->SetPosition(0.3, 0.35, 0.2);
  carrier->SetScale(0.6);
  const int i = scene.Cutaway->AddSphere(0, 0, 0, 0.5);
  scene.Cutaway->SetCutterProp(i, carrier);
  scene.Render();
  Model model;
  model.Cut = [](const glm::dvec3& x) { return 0.3 - glm::length(x - glm::dvec3(0.3, 0.35, 0.2)); };
  scene.Compare(model);
  carrier->SetPosition(-0.3, 0.35, 0.2); // moving the prop moves the cut, no rebuild needed
  scene.Render();
  model.Cut = [](
                const glm::dvec3& x) { return 0.3 - glm::length(x - glm::dvec3(-0.3, 0.35, 0.2)); };
  scene.Compare(model);
}

TEST(CutawayEffect, OrientedBoxThroughItsMatrix)
{
  Scene scene;
  const int i = scene.Cutaway->AddBox(-0.2, 0.2, -0.2, 0.2, -1, 1);
  vtkNew<vtkTransform> place;
  place->Translate(0.1, 0.2, 0);
  place->RotateZ(40);
  scene.Cutaway->SetCutterMatrix(i, place->GetMatrix());
  scene.Render();
  Model model;
  const glm::dmat4 inv = glm::inverse(ToGLM(place->GetMatrix()));
  model.Cut = [inv](const glm::dvec3& x) {
    const glm::dvec3 q(inv * glm::dvec4(x, 1.0));
    return std::min({ q.x + 0.2, 0.2 - q.x, q.y + 0.2, 0.2 - q.y, q.z + 1, 1 - q.z });
  };
  scene.Compare(model);
}

TEST(CutawayEffect, CapsCloseACutSolid)
{
  Scene scene;
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Cutaway->CappingOn();
  scene.Render();
  Model model;
  model.Cut = PlaneCut({ 0, 1, 0 }, 0.1);
  model.Caps = true;
  Scene::Stats stats = scene.Compare(model);
  EXPECT_GT(stats.Count[Shows::Cap], 500);
  EXPECT_EQ(stats.Count[Shows::Back], 0);
}

TEST(CutawayEffect, LitCapsTakeTheCuttersNormal)
{
  Scene scene;
  scene.Actor->GetProperty()->LightingOn();
  scene.Actor->GetProperty()->SetAmbient(0.2);
  scene.Actor->GetProperty()->SetDiffuse(0.7);
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Cutaway->CappingOn();
  scene.Render();
  // VTK's headlight: N.L = N.z, the plane's normal (0, 1, 0) in view space
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  const double nz = std::abs((camera.View * glm::dvec4(0, 1, 0, 0)).z);
  const double want = 0.2 + 0.7 * nz; // times the cap colour (0, 0, 1)
  float rgba[4];
  scene.Capture->GetPixel(48, 52, rgba); // on the cap
  EXPECT_NEAR(rgba[2], want, 1e-4);
  EXPECT_NEAR(rgba[0], 0.0, 1e-6);
}

TEST(CutawayEffect, OpenMeshGetsNoCapsAndNestedSolidsShowTheirOwn)
{
  {
    Scene scene;
    vtkNew<vtkSphereSource> half; // open: no caps, its back faces show
    half->SetThetaResolution(128);
    half->SetPhiResolution(128);
    half->SetEndPhi(120);
    vtkPolyDataMapper::SafeDownCast(scene.Actor->GetMapper())
      ->SetInputConnection(half->GetOutputPort());
    scene.Cutaway->AddPlane(0, 1, 0, 0.1);
    scene.Cutaway->CappingOn();
    scene.Render();
    EXPECT_EQ(scene.CountShowing(Shows::Cap), 0);
    EXPECT_FALSE(vtkFXCutawayEffect::IsClosed(half->GetOutput()));
  }
  {
    Scene scene;                // an inner solid inside the outer one, both cut and capped
    vtkNew<vtkCubeSource> cube; // 24 points: closed once they are merged
    cube->Update();
    EXPECT_TRUE(vtkFXCutawayEffect::IsClosed(cube->GetOutput()));
    auto inner = NewSphereActor(64, 1, 1, 1);
    vtkNew<vtkSphereSource> small;
    small->SetRadius(0.25);
    small->SetThetaResolution(64);
    small->SetPhiResolution(64);
    vtkPolyDataMapper::SafeDownCast(inner->GetMapper())->SetInputConnection(small->GetOutputPort());
    inner->GetProperty()->LightingOff();
    vtkNew<vtkFXCutawayEffect> innerCut;
    innerCut->AddPlane(0, 1, 0, 0.1);
    innerCut->CappingOn();
    innerCut->SetCapColor(0, 1, 0);
    vtkFXEffectStack::For(inner)->AddEffect(innerCut);
    scene.Renderer->AddActor(inner);
    scene.Cutaway->AddPlane(0, 1, 0, 0.1);
    scene.Cutaway->CappingOn();
    scene.Render();
    // the ray to the centre of the cut disc enters both solids there: the inner cap shows
    const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
    const glm::dvec3 w =
      glm::project(glm::dvec3(0, 0.1, 0), camera.View, camera.Projection, camera.Viewport);
    float rgba[4];
    scene.Capture->GetPixel(static_cast<int>(w.x), static_cast<int>(w.y), rgba);
    EXPECT_NEAR(rgba[1], 1.0, 1e-5) << "the inner solid's (green) cap";
    EXPECT_NEAR(rgba[2], 0.0, 1e-5);
  }
}

TEST(CutawayEffect, DepthPeelingStagesSeeTheCut)
{
  // A translucent sphere whose near half is cut away, in front of a
  // translucent green plane, through dual depth peeling with ONE peel: that
  // peel takes the nearest and the farthest layer. If the cut half reached
  // the depth-initialisation stage (VTK's clipping code comes after its
  // return), it would be the nearest layer and the sphere's far inside would
  // be lost; with the discard first, the layers are the inside and the plane.
  Scene scene;
  scene.Actor->GetProperty()->SetOpacity(0.5);
  scene.BackMaterial->SetOpacity(0.5);
  scene.Cutaway->AddPlane(0, 0, 1, 0.0, vtkFXCutawayEffect::WorldSpace); // the near half goes
  vtkNew<vtkPlaneSource> wall;
  wall->SetOrigin(-2, -2, -0.8);
  wall->SetPoint1(2, -2, -0.8);
  wall->SetPoint2(-2, 2, -0.8);
  vtkNew<vtkPolyDataMapper> wallMapper;
  wallMapper->SetInputConnection(wall->GetOutputPort());
  vtkNew<vtkActor> wallActor;
  wallActor->SetMapper(wallMapper);
  wallActor->GetProperty()->LightingOff();
  wallActor->GetProperty()->SetColor(0, 1, 0);
  wallActor->GetProperty()->SetOpacity(0.5);
  scene.Renderer->AddActor(wallActor);
  vtkNew<vtkDualDepthPeelingPass> peeling;
  peeling->SetTranslucentPass(scene.Steps->GetTranslucentPass());
  peeling->SetMaximumNumberOfPeels(1);
  peeling->SetOcclusionRatio(0.0);
  scene.Steps->SetTranslucentPass(peeling);
  scene.Renderer->GetActiveCamera()->SetPosition(0, 0, 3);
  ShaderRecorder shaders(scene.Actor->GetMapper()); // every stage's fragment shader
  scene.Render();
  // the depth-initialisation stage returns early: the cut comes before
  int returning = 0;
  for (const std::string& fs : shaders.Fragments)
  {
    const size_t back = fs.find("return;");
    if (back != std::string::npos)
    {
      ++returning;
      ASSERT_NE(fs.find("region > 0.0"), std::string::npos);
      EXPECT_LT(fs.find("region > 0.0"), back) << "the cut comes after the early return:\n" << fs;
    }
  }
  EXPECT_GT(returning, 0) << "no depth-initialisation stage seen";
  // red 0.5 over green 0.5 over black
  float rgba[4];
  scene.Capture->GetPixel(48, 48, rgba);
  EXPECT_NEAR(rgba[0], 0.5, 2e-3) << "the sphere's far inside, nothing of the cut half";
  EXPECT_NEAR(rgba[1], 0.25, 2e-3) << "the plane behind it";
}

TEST(CutawayEffect, ScalarColouredActorKeepsItsScalarsOutsideTheInsideItsOwn)
{
  Scene scene;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(128);
  sphere->SetPhiResolution(128);
  sphere->Update();
  vtkNew<vtkUnsignedCharArray> colours; // one colour: white, as the model's front
  colours->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < sphere->GetOutput()->GetNumberOfPoints(); ++i)
  {
    colours->InsertNextTuple3(255, 255, 255);
  }
  sphere->GetOutput()->GetPointData()->SetScalars(colours);
  auto* mapper = vtkPolyDataMapper::SafeDownCast(scene.Actor->GetMapper());
  mapper->SetInputData(sphere->GetOutput());
  mapper->ScalarVisibilityOn();
  mapper->SetColorModeToDirectScalars();
  scene.Actor->GetProperty()->SetColor(0.2, 0.2, 0.2); // not shown: the scalars are
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Render();
  Model model;
  model.Cut = PlaneCut({ 0, 1, 0 }, 0.1);
  Scene::Stats stats = scene.Compare(model);
  EXPECT_GT(stats.Count[Shows::Back], 500) << "the inside in the back material (red)";
  EXPECT_EQ(scene.Cutaway->GetBackColoring(), vtkFXSideMaterials::MaterialColors);
}

TEST(CutawayEffect, OneActorInTwoRenderersIsCutForEachCamera)
{
  // the same cut actor in two viewports with their own cameras, and each
  // viewport against the actor alone in a window of its own
  Scene scene;
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  const glm::dvec3 eyes[2] = { { 0.6, 1.2, 2.2 }, { -1.8, 1.0, -1.2 } };
  vtkNew<vtkRenderer> views[2];
  auto window = NewWindow(views[0], 192, 96);
  window->AddRenderer(views[1]);
  for (int v = 0; v < 2; ++v)
  {
    views[v]->SetViewport(v * 0.5, 0, (v + 1) * 0.5, 1);
    views[v]->AddActor(scene.Actor);
    views[v]->GetActiveCamera()->SetPosition(eyes[v].x, eyes[v].y, eyes[v].z);
    views[v]->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    views[v]->ResetCameraClippingRange();
  }
  window->Render();
  for (int v = 0; v < 2; ++v)
  {
    vtkNew<vtkRenderer> alone;
    alone->AddActor(scene.Actor);
    alone->GetActiveCamera()->SetPosition(eyes[v].x, eyes[v].y, eyes[v].z);
    alone->GetActiveCamera()->SetFocalPoint(0, 0, 0);
    alone->ResetCameraClippingRange();
    auto single = NewWindow(alone, 96, 96);
    single->Render();
    int differ = 0;
    for (int y = 0; y < 96; ++y)
    {
      for (int x = 0; x < 96; ++x)
      {
        differ += Pixel(window, 96 * v + x, y) != Pixel(single, x, y) ? 1 : 0;
      }
    }
    EXPECT_LE(differ, 2) << "viewport " << v;
    single->Finalize();
    alone->RemoveActor(scene.Actor);
  }
  window->Finalize();
}

TEST(CutawayEffect, OnTheVtkfxMapperAsOnTheActor)
{
  // vtkFXPolyDataMapper hands the effects its renderer itself
  Scene scene;
  vtkFXEffectStack::Detach(scene.Actor);
  vtkNew<vtkFXPolyDataMapper> mapper;
  mapper->SetInputConnection(scene.Mapper->GetInputConnection(0, 0));
  mapper->GetEffects()->AddEffect(scene.Cutaway);
  scene.Actor->SetMapper(mapper);
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Cutaway->CappingOn();
  scene.Render();
  Model model;
  model.Cut = PlaneCut({ 0, 1, 0 }, 0.1);
  model.Caps = true;
  EXPECT_GT(scene.Compare(model).Count[Shows::Cap], 500);
}

TEST(CutawayEffect, MirroredActorKeepsItsOutsideFront)
{
  Scene scene;
  scene.Actor->SetScale(-1, 1, 1);
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Render();
  Model model;
  model.Cut = PlaneCut({ 0, 1, 0 }, 0.1);
  Scene::Stats stats = scene.Compare(model);
  EXPECT_GT(stats.Count[Shows::Front], 1000);
}

TEST(CutawayEffect, CullingByTheMeshsSides)
{
  Scene scene;
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Cutaway->SetCulling(vtkFXCutawayEffect::BackCulling);
  scene.Render();
  Model model;
  const auto cut = PlaneCut({ 0, 1, 0 }, 0.1);
  model.Cut = cut;
  // back faces culled: where the model shows the back, nothing
  const CameraModel camera(scene.Renderer->GetActiveCamera(), scene.Width, scene.Height);
  int backs = 0;
  for (int y = 0; y < scene.Height; ++y)
  {
    for (int x = 0; x < scene.Width; ++x)
    {
      glm::dvec3 o, d;
      camera.Ray(x, y, o, d);
      const Shows want = model.At(o, d);
      float rgba[4];
      scene.Capture->GetPixel(x, y, rgba);
      if (want == Shows::Back)
      {
        ++backs;
        EXPECT_EQ(Scene::Classify(rgba), Shows::Nothing);
      }
      else if (want == Shows::Front)
      {
        EXPECT_EQ(Scene::Classify(rgba), Shows::Front);
      }
    }
  }
  EXPECT_GT(backs, 500);
  scene.Cutaway->SetCulling(vtkFXCutawayEffect::FrontCulling);
  scene.Render();
  float rgba[4];
  scene.Capture->GetPixel(48, 30, rgba); // the lower outside, seen from above: culled
  EXPECT_NE(Scene::Classify(rgba), Shows::Front);
}

TEST(CutawayEffect, CutterOnAFaceTangentEverythingNothing)
{
  {
    Scene scene; // a cube's +x face lies on the plane x = 0.5: it stays, whole, every time
    vtkNew<vtkCubeSource> cube;
    vtkPolyDataMapper::SafeDownCast(scene.Actor->GetMapper())
      ->SetInputConnection(cube->GetOutputPort());
    scene.Cutaway->AddPlane(1, 0, 0, 0.5);
    scene.Cutaway->CappingOn();
    scene.Renderer->GetActiveCamera()->SetPosition(3, 0, 0);
    scene.Render();
    const std::vector<float> first = scene.Capture->GetRGBA();
    EXPECT_GT(scene.CountShowing(Shows::Front), 1000);
    EXPECT_EQ(scene.CountShowing(Shows::Cap), 0);
    scene.Render();
    EXPECT_EQ(scene.Capture->GetRGBA(), first) << "deterministic";
  }
  {
    Scene scene; // a tangent sphere cuts nothing visible
    scene.Cutaway->AddSphere(0, 0, 1.0, 0.5);
    scene.Render();
    Model model;
    model.Cut = [](const glm::dvec3& x) { return 0.5 - glm::length(x - glm::dvec3(0, 0, 1)); };
    scene.Compare(model);
  }
  {
    Scene scene; // everything cut: nothing drawn, no error
    scene.Cutaway->AddPlane(0, 1, 0, -10);
    CapturedMessages messages;
    scene.Render();
    EXPECT_EQ(messages.Errors(), 0);
    for (float v : scene.Capture->GetRGBA())
    {
      ASSERT_EQ(v, 0.0f);
    }
  }
  {
    Scene scene; // nothing cut: the plain sphere
    scene.Cutaway->AddPlane(0, 1, 0, 10);
    scene.Render();
    Model model;
    model.Cut = PlaneCut({ 0, 1, 0 }, 10);
    EXPECT_EQ(scene.Compare(model).Count[Shows::Back], 0);
  }
}

TEST(CutawayEffect, TinyAndHugeScales)
{
  for (const double scale : { 1e-6, 1e6 })
  {
    Scene scene(0.5 * scale);
    scene.Cutaway->AddPlane(0, 1, 0, 0.1 * scale);
    scene.Cutaway->AddSphere(-0.2 * scale, 0, 0.3 * scale, 0.25 * scale);
    scene.Cutaway->CappingOn();
    scene.Render();
    Model model;
    model.Radius = 0.5 * scale;
    model.Margin = 4e-3 * scale;
    model.Caps = true;
    model.Cut = [scale](const glm::dvec3& x) {
      return std::max(
        x.y - 0.1 * scale, 0.25 * scale - glm::length(x - scale * glm::dvec3(-0.2, 0, 0.3)));
    };
    SCOPED_TRACE(scale);
    Scene::Stats stats = scene.Compare(model);
    EXPECT_GT(stats.Count[Shows::Cap], 300);
  }
}

TEST(CutawayEffect, SingularPlacementIsReportedAndTheActorDrawnUncut)
{
  Scene scene;
  const int i = scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  vtkNew<vtkMatrix4x4> flat;
  flat->SetElement(1, 1, 0.0); // no y extent
  scene.Cutaway->SetCutterMatrix(i, flat);
  CapturedMessages messages;
  scene.Render();
  EXPECT_NE(
    messages.Text().find("cutter 0 (plane) is placed by a singular matrix"), std::string::npos)
    << messages.Text();
  EXPECT_NE(messages.Text().find("drawn uncut"), std::string::npos);
  Model model;
  model.Cut = [](const glm::dvec3&) { return -1.0; };
  scene.Compare(model);
}

TEST(CutawayEffect, GeneratesTheCuttersInUseOnly)
{
  Scene scene;
  scene.Cutaway->AddPlane(0, 1, 0, 0.1);
  scene.Cutaway->AddPlane(1, 0, 0, 0.2);
  scene.Cutaway->AddSphere(0, 0, 0, 0.2);
  ShaderRecorder shaders(scene.Actor->GetMapper());
  scene.Render();
  const std::string& fs = shaders.FS;
  auto count = [&](const std::string& text) { return shaders.CountInFS(text); };
  EXPECT_EQ(count("= vtkfxCutPlane("), 2);
  EXPECT_EQ(count("= vtkfxCutSphere("), 1);
  EXPECT_EQ(count("= vtkfxCutBox("), 0);
  EXPECT_EQ(count("cutaway cap"), 0) << "no caps asked for";
  // the discard comes before VTK's depth-peeling hook (left in the code as a comment)
  const size_t discard = fs.find("region > 0.0"),
               peeling = fs.find("//VTK::DepthPeeling::PreColor");
  ASSERT_NE(discard, std::string::npos);
  ASSERT_NE(peeling, std::string::npos);
  EXPECT_LT(discard, peeling);
}

TEST(CutawayEffect, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXCutawayEffect> cutaway;
  cutaway->AddPlane(0, 1, 0, 0.25);
  cutaway->AddSphere(1, 2, 3, 0.5, vtkFXCutawayEffect::WorldSpace);
  cutaway->SetCombination(vtkFXCutawayEffect::Intersection);
  cutaway->SetCulling(vtkFXCutawayEffect::FrontCulling);
  std::ostringstream text;
  cutaway->Print(text);
  for (const char* line : { "Cutters: 2", "0: plane (0, 1, 0, 0.25) in object space",
         "1: sphere (1, 2, 3, 0.5) in world space", "Combination: intersection", "Invert: Off",
         "Culling: front", "BackProperty: (none)", "BackColoring: material", "Capping: Off",
         "CapColor: 0.9, 0.75, 0.3", "CapHatching: 0", "Enabled: On" })
  {
    EXPECT_NE(text.str().find(line), std::string::npos) << line << " in\n" << text.str();
  }
}
