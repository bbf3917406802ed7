// Every effect and pass through the changes an application's window goes
// through: resizes (to 1x1 and back), multisampling switched on and off, and
// ReleaseGraphicsResources between frames. Each scene is built by the command
// layer (as vtkfx-render and the viewer build theirs). The picture back at the
// first size, without multisampling, equals the first picture exactly;
// multisampling changes only pixels on edges of the first picture; VTK reports
// no error at any step.
#include "vtkFXBodyThicknessPass.h"
#include "vtkfxDescriptions.h"
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"
#include "vtkfxTestUtilities.h"

#include <vtkActor.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

using namespace vtkfx::test;

namespace
{
using Picture = std::vector<unsigned char>;

struct Case
{
  std::string Name;
  std::vector<std::string> Arguments;
  /// Levels a pixel may differ after resources are made again: 1 where
  /// translucent geometry goes through VTK 9.1's default
  /// vtkOrderIndependentTranslucentPass, which differs by 1 in a few pixels
  /// then (plain VTK too: the plain-translucent case).
  int Tolerance = 0;
  /// VTK's own vtkDualDepthPeelingPass: with multisampling it draws wrong
  /// pixels inside surfaces (plain VTK too: plain-depth-peeling), so only its
  /// return to the first picture is checked.
  bool VtkDepthPeeling = false;
};

/// Whether a case's arguments give `option` (--effect, --pass) the effect or pass `name`.
bool Names(const Case& c, const std::string& option, const std::string& name)
{
  for (size_t i = 0; i + 1 < c.Arguments.size(); ++i)
  {
    const std::string& value = c.Arguments[i + 1];
    if (c.Arguments[i] == option && value.compare(0, value.find(':'), name) == 0)
    {
      return true;
    }
  }
  return false;
}

/// The cases above, and for every effect and pass of the descriptions that none of them
/// names, one with its defaults in the description's scene (vtkfx::Description::Scene; a
/// sphere where it has none): a new effect joins without an edit here.
std::vector<Case> WithEveryDescription(std::vector<Case> cases)
{
  for (const auto& kind : { std::make_pair(std::string("--effect"), &vtkfx::EffectDescriptions()),
         std::make_pair(std::string("--pass"), &vtkfx::PassDescriptions()) })
  {
    const std::string& option = kind.first; // not a structured binding: lambdas capture it
    for (const vtkfx::Description& d : *kind.second)
    {
      const bool named = std::any_of(
        cases.begin(), cases.end(), [&](const Case& c) { return Names(c, option, d.Name); });
      if (!named)
      {
        cases.push_back({ d.Name + "-defaults",
          d.Scene.empty() ? std::vector<std::string>{ "--source", "sphere:resolution=32",
                              "--camera-position", "1,1,2", option, d.Name }
                          : d.SceneIn(VTKFX_DATA_DIR) });
      }
    }
  }
  return cases;
}

const std::vector<Case>& Cases()
{
  static const std::vector<Case> cases = {
    { "plain-translucent", { "--source", "sphere:resolution=32", "--opacity", "0.3" }, 1 },
    { "plain-opaque", { "--source", "sphere:resolution=32" } },
    { "silhouette",
      { "--source", "sphere:resolution=32", "--opacity", "0.3", "--effect",
        "silhouette:exponent=2" },
      1 },
    { "silhouette-vertex",
      { "--source", "sphere:resolution=32", "--opacity", "0.3", "--effect",
        "silhouette:mode=vertex" },
      1 },
    { "two-sided",
      { "--source", "mobius:resolution=48", "--effect", "two-sided:back-diffuse=1,0,0",
        "--camera-position", "1,2,3" } },
    { "toon-normal", { "--source", "torus:resolution=48", "--effect", "toon:bands=3" } },
    { "toon-hull",
      { "--source", "torus:resolution=48", "--effect",
        "toon:outline-method=hull,outline-width=3" } },
    { "toon-screen",
      { "--source", "torus:resolution=48", "--effect",
        "toon:outline-method=screen,outline-width=2" } },
    { "cutaway",
      { "--source", "sphere:resolution=32", "--effect", "cutaway:plane=0,0,1,0.1,cap=1,0,0,hatch=4",
        "--camera-position", "1,1,2" } },
    { "skylight",
      { "--source", "sphere:resolution=32", "--effect",
        "skylight:upper=0.4,0.6,1,lower=0.5,0.3,0.1" } },
    { "fresnel",
      { "--source", "sphere:resolution=32", "--specular", "1", "--light",
        "directional:dir=0.3,1,-0.2", "--effect", "fresnel:mode=exact,opacity=1", "--opacity",
        "0.5" },
      1 }, // translucent: through VTK's default OIT (see Tolerance)
    { "brushed-metal",
      { "--source", "sphere:resolution=32", "--specular", "0.8", "--effect",
        "brushed-metal:roughness-x=0.05,roughness-y=0.4,axis=0,0,1" } },
    { "translucent-surface",
      { "--source", "sphere:resolution=32", "--light", "directional:dir=0.3,1,-0.2", "--effect",
        "translucent-surface:diffuse=0.5,0.9,0.3,sharpness=4", "--culling", "front" } },
    { "translucent-body",
      { "--source", "torus:resolution=48", "--effect", "translucent-body:sigma=1.5", "--pass",
        "oit:method=lists" },
      1 },
    { "translucent-body-book",
      { "--source", "sphere:resolution=32", "--light", "directional:dir=0,0,1", "--effect",
        "translucent-body:mode=book,waxiness=0.4" },
      1 }, // drawn in the translucent step: through VTK's default OIT (see Tolerance)
    { "oit-weighted",
      { "--source", "sphere", "--opacity", "0.5", "--source", "plane:size=1.5,center=0,0,-0.3",
        "--opacity", "0.5", "--pass", "oit:method=weighted" } },
    { "oit-lists",
      { "--source", "sphere", "--opacity", "0.5", "--source", "plane:size=1.5,center=0,0,-0.3",
        "--opacity", "0.5", "--pass", "oit:method=lists" } },
    { "oit-peeling",
      { "--source", "sphere", "--opacity", "0.5", "--source", "plane:size=1.5,center=0,0,-0.3",
        "--opacity", "0.5", "--pass", "oit:method=peeling" } },
    { "depth-peeling",
      { "--source", "sphere", "--opacity", "0.5", "--effect", "silhouette", "--source",
        "plane:size=1.5,center=0,0,-0.3", "--opacity", "0.5", "--pass", "depth-peeling" },
      0, true },
    { "plain-depth-peeling",
      { "--source", "sphere", "--opacity", "0.5", "--source", "plane:size=1.5,center=0,0,-0.3",
        "--opacity", "0.5", "--pass", "depth-peeling" },
      0, true },
    { "outline-pass",
      { "--source", "cube:size=1,1,1", "--camera-position", "1,1.5,2", "--pass",
        "outline:width=2,color=1,0,0" } },
  };
  static const std::vector<Case> all = WithEveryDescription(cases);
  return all;
}

/// The window's RGBA8 pixels, bottom row first.
Picture Read(vtkRenderWindow* window, int width, int height)
{
  vtkNew<vtkUnsignedCharArray> rgba;
  window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, rgba);
  const unsigned char* p = rgba->GetPointer(0);
  return Picture(p, p + static_cast<size_t>(width) * height * 4);
}

struct Drawn
{
  vtkfx::Scene Scene;
  vtkSmartPointer<vtkRenderWindow> Window;

  explicit Drawn(const Case& c)
  {
    std::vector<std::string> args = c.Arguments;
    args.insert(args.end(), { "--background", "0.2,0.3,0.4", "--output", "unused.png" });
    std::ostringstream log;
    this->Scene = vtkfx::BuildScene(vtkfx::ParseRenderOptions(args), log);
    this->Window = NewWindow(this->Scene.Renderer, 64, 48);
  }
  ~Drawn() { this->Window->Finalize(); }

  Picture Draw(int width, int height)
  {
    this->Window->SetSize(width, height);
    this->Window->Render();
    return Read(this->Window, width, height);
  }
};

/// Pixels whose colour differs by more than `tolerance` levels.
int Differing(const Picture& a, const Picture& b, int tolerance = 0)
{
  auto off = [tolerance](int x, int y) { return std::abs(x - y) > tolerance; };
  int n = 0;
  for (size_t i = 0; i + 3 < a.size() && i + 3 < b.size(); i += 4)
  {
    n += off(a[i], b[i]) || off(a[i + 1], b[i + 1]) || off(a[i + 2], b[i + 2]);
  }
  return n + static_cast<int>(a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) / 4;
}

int MaxDifference(const Picture& a, const Picture& b)
{
  int worst = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
  {
    worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
  }
  return worst;
}

/// Pixels that differ between a and b and are not within one pixel of an
/// edge of a (a pixel whose 3x3 neighbourhood in a is not of one colour).
int DifferingOffEdges(const Picture& a, const Picture& b, int width, int height)
{
  auto same = [&](int x0, int y0, int x1, int y1) {
    const size_t i = 4 * (static_cast<size_t>(y0) * width + x0);
    const size_t j = 4 * (static_cast<size_t>(y1) * width + x1);
    return a[i] == a[j] && a[i + 1] == a[j + 1] && a[i + 2] == a[j + 2];
  };
  int n = 0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const size_t i = 4 * (static_cast<size_t>(y) * width + x);
      if (a[i] == b[i] && a[i + 1] == b[i + 1] && a[i + 2] == b[i + 2])
      {
        continue;
      }
      bool edge = false;
      for (int dy = -2; dy <= 2 && !edge; ++dy)
      {
        for (int dx = -2; dx <= 2 && !edge; ++dx)
        {
          const int u = std::min(width - 1, std::max(0, x + dx));
          const int v = std::min(height - 1, std::max(0, y + dy));
          edge = !same(x, y, u, v);
        }
      }
      n += !edge;
    }
  }
  return n;
}

int NotBackground(const Picture& a)
{
  int n = 0;
  for (size_t i = 0; i < a.size(); i += 4)
  {
    n += a[i] != 51 || a[i + 1] != 77 || a[i + 2] != 102; // 0.2,0.3,0.4
  }
  return n;
}
}

TEST(WindowChanges, EveryEffectAndPassSurvivesResizesAndReleasedResources)
{
  for (const Case& c : Cases())
  {
    CapturedMessages messages;
    Drawn drawn(c);
    const Picture zeroth = drawn.Draw(64, 48);
    const Picture first = drawn.Draw(64, 48);
    EXPECT_EQ(Differing(zeroth, first), 0) << c.Name << ": a second frame";
    EXPECT_GT(NotBackground(first), 200) << c.Name << ": the scene shows";
    for (const std::array<int, 2> size : { std::array<int, 2>{ 1, 1 }, { 131, 67 }, { 2, 300 } })
    {
      const Picture p = drawn.Draw(size[0], size[1]);
      EXPECT_EQ(p.size(), 4u * size[0] * size[1]) << c.Name;
    }
    EXPECT_EQ(Differing(drawn.Draw(64, 48), first), 0) << c.Name << ": back at 64x48";
    // what VTK frees when a renderer is taken out of a window: the passes'
    // and the props' resources (vtkRenderer::ReleaseGraphicsResources)
    drawn.Scene.Renderer->ReleaseGraphicsResources(drawn.Window);
    const Picture released = drawn.Draw(64, 48);
    EXPECT_EQ(Differing(released, first, c.Tolerance), 0)
      << c.Name << ": after the renderer's ReleaseGraphicsResources, by up to "
      << MaxDifference(released, first);
    // the window's context destroyed and made again (a Qt widget moved to
    // another top-level window does this)
    drawn.Window->Finalize();
    EXPECT_EQ(Differing(drawn.Draw(64, 48), first, c.Tolerance), 0)
      << c.Name << ": in a new context";
    EXPECT_EQ(messages.Errors(), 0) << c.Name << ": " << messages.Text();
  }
}

TEST(WindowChanges, MultisamplingOnAndOffChangesOnlyEdges)
{
  for (const Case& c : Cases())
  {
    CapturedMessages messages;
    Drawn drawn(c);
    drawn.Window->SetMultiSamples(0);
    const Picture first = drawn.Draw(64, 48);
    drawn.Window->SetMultiSamples(4);
    const Picture multisampled = drawn.Draw(64, 48);
    // a pass that cannot draw into a multisampled framebuffer (the projector) says so, and
    // the picture is the scene's without it there
    const bool refused = messages.Text().find("is multisampled") != std::string::npos;
    if (!c.VtkDepthPeeling && !refused)
    {
      EXPECT_EQ(DifferingOffEdges(first, multisampled, 64, 48), 0) << c.Name << ": 4 samples";
    }
    if (std::string(c.Name) == "plain-opaque") // the window does multisample
    {
      EXPECT_GT(Differing(first, multisampled), 0) << c.Name << ": multisampling took effect";
    }
    if (std::string(c.Name) == "oit-peeling")
    {
      EXPECT_NE(messages.Text().find("drawing with per-pixel lists while the window has 4 samples"),
        std::string::npos)
        << messages.Text();
    }
    drawn.Window->SetMultiSamples(0);
    EXPECT_EQ(Differing(drawn.Draw(64, 48), first), 0) << c.Name << ": multisampling off again";
    EXPECT_EQ(messages.Errors(), 0) << c.Name << ": " << messages.Text();
    if (std::string(c.Name) == "oit-peeling")
    {
      EXPECT_NE(messages.Text().find("drawing with per-pixel lists while the window has 4 samples"),
        std::string::npos)
        << messages.Text();
    }
  }
}

TEST(WindowChanges, EveryEffectInTwoWindowsAndTwoRenderers)
{
  // The scene's actors also in a second renderer (VTK's default passes) of a
  // second window, its own GL context, drawn in turn: each window keeps its
  // own picture, also after the second window and its renderer are gone.
  for (const Case& c : Cases())
  {
    CapturedMessages messages;
    Drawn drawn(c);
    const Picture first = drawn.Draw(64, 48);
    vtkNew<vtkRenderer> other;
    other->SetBackground(0.2, 0.3, 0.4);
    for (vtkActor* actor : drawn.Scene.Actors)
    {
      other->AddActor(actor);
    }
    other->SetActiveCamera(drawn.Scene.Renderer->GetActiveCamera());
    // an effect on one of the scene's lights needs that light where it draws (an attenuation
    // map refuses the second renderer's headlight, which has no distance)
    const std::string name = c.Name;
    if (name.rfind("attenuation-map", 0) == 0 || name.rfind("cookie", 0) == 0)
    {
      vtkLightCollection* lights = drawn.Scene.Renderer->GetLights();
      for (int i = 0; i < lights->GetNumberOfItems(); ++i)
      {
        other->AddLight(vtkLight::SafeDownCast(lights->GetItemAsObject(i)));
      }
    }
    // a translucent body is measured in every renderer that draws it
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkFXBodyThicknessPass> thickness;
    if (std::string(c.Name).rfind("translucent-body", 0) == 0)
    {
      thickness->SetTranslucentPass(steps->GetTranslucentPass());
      steps->SetTranslucentPass(thickness);
      other->SetPass(steps);
    }
    auto window = NewWindow(other, 64, 48);
    auto draw = [&](vtkRenderWindow* w) {
      w->Render();
      return Read(w, 64, 48);
    };
    const Picture second = draw(window);
    EXPECT_GT(NotBackground(second), 200) << c.Name << ": the second window shows the actors";
    for (int round = 0; round < 2; ++round)
    {
      EXPECT_EQ(Differing(drawn.Draw(64, 48), first, c.Tolerance), 0) << c.Name << ": first window";
      EXPECT_EQ(Differing(draw(window), second, c.Tolerance), 0) << c.Name << ": second window";
    }
    for (vtkActor* actor : drawn.Scene.Actors)
    {
      other->RemoveActor(actor);
    }
    window->Finalize();
    EXPECT_EQ(Differing(drawn.Draw(64, 48), first, c.Tolerance), 0)
      << c.Name << ": after the second window went";
    EXPECT_EQ(messages.Errors(), 0) << c.Name << ": " << messages.Text();
  }
}
