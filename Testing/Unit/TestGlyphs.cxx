// Effects on glyphs (issue 36). vtkGlyph3DMapper draws its glyphs through vtkOpenGLGlyph3DHelper,
// whose vertex shader places each instance by its own matrix (GCMCMatrix) instead of the
// polydata mapper's; vtkGlyph3D makes the same glyphs on the CPU as one mesh. The same effect on
// both must draw the same picture: the CPU glyphs are the model of the instanced ones, and every
// effect's own tests check what it draws on a mesh. vtkPointGaussianMapper's splats have shaders
// of their own, with nothing for an effect to enter: their effects are refused, said once.
#include "vtkFXEffect.h"
#include "vtkFXEffectStack.h"
#include "vtkFXSilhouetteEffect.h"
#include "vtkfxDescriptions.h"
#include "vtkfxTestUtilities.h"

#include <vtkCamera.h>
#include <vtkConeSource.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace vtkfx::test;

namespace
{
constexpr int Size = 96;

/// Cones along a vector field: 5 x 5 points on a saddle, each with the vector (-y, x, +-0.6),
/// so that the cones point every way, half of them up towards the camera, half down, and
/// lengths vary. The cones are open at the base, so that two-sided lighting and cutaway caps
/// have back faces to show. A scalar a point (0 to 1) for the scalar-coloured cases.
vtkSmartPointer<vtkPolyData> Field()
{
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("scalars");
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("vectors");
  vectors->SetNumberOfComponents(3);
  for (int j = 0; j < 5; ++j)
  {
    for (int i = 0; i < 5; ++i)
    {
      const double x = -1.0 + 0.5 * i, y = -1.0 + 0.5 * j;
      points->InsertNextPoint(x, y, 0.25 * x * y);
      vectors->InsertNextTuple3(-y, x, (i + j) % 2 ? 0.6 : -0.6);
      scalars->InsertNextValue((i + 5 * j) / 24.0);
    }
  }
  auto field = vtkSmartPointer<vtkPolyData>::New();
  field->SetPoints(points);
  field->GetPointData()->SetVectors(vectors);
  field->GetPointData()->SetScalars(scalars);
  return field;
}

vtkSmartPointer<vtkPolyData> Cone()
{
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(16);
  cone->SetHeight(1.0);
  cone->SetRadius(0.3);
  cone->CappingOff();
  vtkNew<vtkPolyDataNormals> normals; // smooth sides: the lighting effects' N varies
  normals->SetInputConnection(cone->GetOutputPort());
  normals->SplittingOff();
  normals->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(normals->GetOutput());
  return mesh;
}

constexpr double ScaleFactor = 0.45;

enum class Glyphs
{
  Instanced, ///< vtkGlyph3DMapper
  CPU        ///< vtkGlyph3D's mesh through vtkPolyDataMapper
};

/// The mapper drawing the field's glyphs one way or the other, oriented along and scaled by
/// the vectors alike.
vtkSmartPointer<vtkMapper> GlyphMapper(Glyphs how, bool scalars)
{
  vtkSmartPointer<vtkPolyData> field = Field();
  vtkSmartPointer<vtkPolyData> cone = Cone();
  if (how == Glyphs::Instanced)
  {
    auto mapper = vtkSmartPointer<vtkGlyph3DMapper>::New();
    mapper->SetInputData(field);
    mapper->SetSourceData(cone);
    mapper->SetOrientationArray("vectors");
    mapper->SetOrientationModeToDirection();
    mapper->SetScaleArray("vectors");
    mapper->SetScaleModeToScaleByMagnitude();
    mapper->SetScaleFactor(ScaleFactor);
    mapper->SetScalarVisibility(scalars);
    mapper->SetScalarRange(0, 1);
    return mapper;
  }
  vtkNew<vtkGlyph3D> glyph;
  glyph->SetInputData(field);
  glyph->SetSourceData(cone);
  glyph->SetVectorModeToUseVector();
  glyph->SetScaleModeToScaleByVector();
  glyph->SetScaleFactor(ScaleFactor);
  glyph->OrientOn();
  glyph->SetColorModeToColorByScalar(); // each glyph's points get its point's scalar
  glyph->Update();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(glyph->GetOutput());
  mapper->SetScalarVisibility(scalars);
  mapper->SetScalarRange(0, 1);
  return mapper;
}

/// The parameters of the description's scene for the effect (as the configuration matrix
/// takes them), or `given` where the case names its own.
vtkfx::NamedParameters Parameters(const vtkfx::Description& d, const std::string& given)
{
  if (!given.empty())
  {
    return vtkfx::NamedParameters::Parse(given, "--effect");
  }
  const std::vector<std::string> scene = d.SceneIn(VTKFX_DATA_DIR);
  for (size_t i = 0; i + 1 < scene.size(); ++i)
  {
    const std::string& value = scene[i + 1];
    if (scene[i] == "--effect" && value.compare(0, value.find(':'), d.Name) == 0)
    {
      return vtkfx::NamedParameters::Parse(value, "--effect");
    }
  }
  return vtkfx::NamedParameters{ d.Name, {} };
}

struct Frame
{
  std::vector<float> RGBA;
  int Errors = 0;
  std::string Text;
  size_t NonFinite = 0;
};

struct Case
{
  std::string Effect;
  std::string Parameters; ///< empty: the description's scene's
  bool Scalars = false;   ///< the glyphs coloured by their points' scalars
};

/// One frame of the glyphs drawn `how`, with the case's effect or without (`effect` false),
/// opaque or translucent: the instances at the actor's opacity 0.4 (102/255, exact in their
/// 8-bit colour), the CPU glyphs at 0.16: vtkGlyph3DMapper multiplies the actor's opacity
/// into each instance's colour and VTK's fragment shader multiplies it in again (VTK 9.1 to
/// 9.3: translucent instances draw at the opacity squared).
Frame Draw(Glyphs how, const Case& c, bool effect, bool translucent)
{
  MeshScene scene(vtkNew<vtkPolyData>().Get(), Size, Size);
  scene.Actor->SetMapper(GlyphMapper(how, c.Scalars));
  // colours exact in 8 bits: the instances carry the actor's colour as bytes
  // (vtkOpenGLGlyph3DMapper::Render, VTK 9.1 to 9.3)
  scene.Actor->GetProperty()->SetColor(204 / 255.0, 153 / 255.0, 51 / 255.0);
  scene.Actor->GetProperty()->SetSpecular(0.4);
  scene.Actor->GetProperty()->SetSpecularPower(30);
  const double opacity = 102 / 255.0;
  scene.Actor->GetProperty()->SetOpacity(!translucent ? 1.0
      : how == Glyphs::Instanced                      ? opacity
                                                      : opacity * opacity);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  // fixed, not from the bounds: the two mappers' bounds differ (the instanced ones are padded)
  camera->SetPosition(0.4, -2.2, 2.6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(32);
  camera->SetClippingRange(1.0, 8.0);
  Frame out;
  CapturedMessages messages;
  if (effect)
  {
    const vtkfx::Description& d = vtkfx::FindDescription("--effect", c.Effect);
    vtkSmartPointer<vtkFXEffect> made =
      d.Make(Parameters(d, c.Parameters), scene.Actor->GetProperty());
    const std::string why = made->PrepareActor(scene.Actor);
    if (!why.empty())
    {
      out.Errors = 1;
      out.Text = why;
      return out;
    }
    vtkFXEffectStack::For(scene.Actor)->AddEffect(made);
  }
  scene.Window->Render(); // the camera's clipping range kept: no ResetCameraClippingRange
  out.RGBA = scene.Capture->GetRGBA();
  out.NonFinite = scene.Capture->CountNonFiniteValues();
  out.Errors = messages.Errors();
  out.Text = messages.Text();
  return out;
}

struct Difference
{
  int Covered = 0;  ///< pixels either picture draws (a channel not the background's 0)
  int Beyond = 0;   ///< pixels differing by more than the tolerance in a channel
  double Worst = 0; ///< the largest channel difference
};

Difference Compare(const std::vector<float>& a, const std::vector<float>& b, double tolerance)
{
  Difference d;
  for (size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
  {
    bool covered = false;
    double worst = 0.0;
    for (size_t k = 0; k < 4; ++k)
    {
      covered = covered || a[i + k] != 0.0f || b[i + k] != 0.0f;
      worst = std::max(worst, std::abs(static_cast<double>(a[i + k]) - b[i + k]));
    }
    d.Covered += covered ? 1 : 0;
    d.Beyond += worst > tolerance ? 1 : 0;
    d.Worst = std::max(d.Worst, worst);
  }
  return d;
}

/// Every effect of the descriptions (a new one joins by its description), in the material's
/// colour and in scalar colours, and the variants that take other code paths on glyphs:
/// per-vertex modes, the toon's inverted hull (the stack's geometry shader), the cutaway in
/// world space.
std::vector<Case> Cases()
{
  std::vector<Case> cases;
  for (bool scalars : { false, true })
  {
    for (const vtkfx::Description& d : vtkfx::EffectDescriptions())
    {
      if (d.Make && d.Name != "sphere-shadows") // sphere impostors only (its own tests)
      {
        cases.push_back({ d.Name, "", scalars });
      }
    }
  }
  for (const char* variant :
    { "silhouette:mode=vertex", "two-sided:mode=vertex", "skylight:mode=vertex",
      "toon:outline-method=hull,outline-width=2", "cutaway:plane=0,0,1,0.1,space=world,cap=1,0,0" })
  {
    const std::string v = variant;
    cases.push_back({ v.substr(0, v.find(':')), v, false });
  }
  cases.push_back({ "silhouette", "silhouette:mode=vertex", true }); // the instances' alpha
  return cases;
}

std::string CaseName(const Case& c)
{
  return (c.Parameters.empty() ? c.Effect : c.Parameters) + (c.Scalars ? ", scalar colours" : "");
}

void PrintTo(const Case& c, std::ostream* os) // gtest's name of a case
{
  *os << CaseName(c);
}

class GlyphEffects : public ::testing::TestWithParam<Case>
{
};
}

// Measured (Mesa 22.3 llvmpipe): at most 3.8e-5 between the two in any channel, no pixel
// beyond 1e-4 (the instances' matrices are single precision where vtkGlyph3D's points are
// double).
TEST_P(GlyphEffects, InstancedGlyphsDrawWhatTheSameGlyphsMadeOnTheCPUDraw)
{
  const Case& c = GetParam();
  const std::string name = CaseName(c);
  // opaque where the effect changes the opaque CPU glyphs, else translucent (the silhouette
  // changes opacity alone)
  bool translucent = false;
  Frame model = Draw(Glyphs::CPU, c, true, false);
  if (model.Errors == 0 &&
    Compare(Draw(Glyphs::CPU, c, false, false).RGBA, model.RGBA, 1.0 / 255).Beyond == 0)
  {
    translucent = true;
    model = Draw(Glyphs::CPU, c, true, true);
  }
  const Frame instanced = Draw(Glyphs::Instanced, c, true, translucent);
  if (model.Errors > 0)
  {
    // refused on a mesh (an effect that needs a pass): refused alike on glyphs
    EXPECT_GT(instanced.Errors, 0)
      << name << ": refused on the CPU glyphs (" << model.Text << ") but not on the instances";
    return;
  }
  EXPECT_EQ(instanced.Errors, 0) << name << ": " << instanced.Text;
  EXPECT_EQ(instanced.NonFinite, 0u) << name;
  const Frame plain = Draw(Glyphs::Instanced, c, false, translucent);
  const Frame plainModel = Draw(Glyphs::CPU, c, false, translucent);
  // the premise: VTK draws the plain glyphs alike both ways
  const Difference premise = Compare(plainModel.RGBA, plain.RGBA, 1e-4);
  EXPECT_LE(premise.Beyond, premise.Covered / 200)
    << name << ": plain VTK, worst " << premise.Worst;
  // the effect is drawn on the instances: it changes at least half as many pixels there as
  // on the CPU glyphs (and 3)
  const Difference onModel = Compare(plainModel.RGBA, model.RGBA, 1.0 / 255);
  const Difference shown = Compare(plain.RGBA, instanced.RGBA, 1.0 / 255);
  EXPECT_GE(shown.Beyond, std::max(3, onModel.Beyond / 2))
    << name << ": the instances look as without the effect (" << shown.Beyond << " of "
    << shown.Covered << " pixels changed, " << onModel.Beyond << " on the CPU glyphs)";
  // and drawn as on the CPU glyphs: 1e-4 in a channel; a pixel on an edge may be covered by
  // one and not the other (rounded apart): at most 0.5% of the pixels drawn
  const Difference versus = Compare(model.RGBA, instanced.RGBA, 1e-4);
  EXPECT_LE(versus.Beyond, versus.Covered / 200)
    << name << ": " << versus.Beyond << " of " << versus.Covered
    << " pixels differ from the CPU glyphs' by more than 1e-4 (worst " << versus.Worst << ")";
  std::cout << name << ": " << shown.Beyond << " of " << shown.Covered
            << " pixels changed by the effect (CPU glyphs " << onModel.Beyond
            << "), worst difference from the CPU glyphs " << versus.Worst << "\n";
}

INSTANTIATE_TEST_SUITE_P(Effects, GlyphEffects, ::testing::ValuesIn(Cases()),
  [](const ::testing::TestParamInfo<Case>& info) {
    std::string name = CaseName(info.param);
    for (char& ch : name)
    {
      ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    }
    return name;
  });

TEST(GlyphEffects, PointGaussianSplatsRefuseEffectsOnceNamingTheMapper)
{
  vtkNew<vtkPointGaussianMapper> mapper;
  mapper->SetInputData(Field());
  mapper->SetScaleFactor(0.2);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->ResetCamera();
  auto window = NewWindow(renderer, 48, 48);
  window->Render();
  vtkNew<vtkUnsignedCharArray> before;
  window->GetRGBACharPixelData(0, 0, 47, 47, 0, before);
  CapturedMessages messages;
  vtkNew<vtkFXSilhouetteEffect> silhouette;
  vtkFXEffectStack::For(actor)->AddEffect(silhouette);
  for (int frame = 0; frame < 3; ++frame)
  {
    window->Render();
  }
  EXPECT_EQ(messages.Errors(), 1) << "once, not every frame: " << messages.Text();
  EXPECT_NE(messages.Text().find("vtkPointGaussianMapper"), std::string::npos) << messages.Text();
  EXPECT_NE(messages.Text().find("silhouette"), std::string::npos) << messages.Text();
  vtkNew<vtkUnsignedCharArray> after;
  window->GetRGBACharPixelData(0, 0, 47, 47, 0, after);
  EXPECT_TRUE(
    std::equal(before->GetPointer(0), before->GetPointer(0) + 48 * 48 * 4, after->GetPointer(0)))
    << "the splats are drawn as VTK draws them";
  window->Finalize();
}
