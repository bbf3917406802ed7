// vtkfx-render --interactive: the keys, driven through the interactor's own
// event path (InteractiveSession::Press) in VTK's X window on the suite's Xvfb.
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"
#include "vtkfxTestUtilities.h"

#include "vtkFXEffect.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkFXOutlinePass.h"
#include "vtkFXToonEffect.h"

#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{
using namespace vtkfx;

// A red sphere of radius 0.5 filling a 200x200 window under parallel
// projection (100 px radius), lit by VTK's headlight, with a toon effect
// (lit red, no highlight) and vtkfx's OIT pass.
struct InteractiveScene
{
  RenderOptions Options = ParseRenderOptions({ "--source", "sphere:resolution=96", "--color",
    "1,0,0", "--effect", "toon:lit=1,0,0,specular=1,1,1,0,threshold=0.1", "--pass", "oit",
    "--parallel-scale", "0.5", "--size", "200,200", "--interactive" });
  std::ostringstream Log;
  Scene Built = BuildScene(this->Options, this->Log);
  vtkSmartPointer<vtkRenderWindow> Window = test::NewWindow();
  InteractiveScene()
  {
    this->Window->AddRenderer(this->Built.Renderer);
    this->Window->SetSize(200, 200);
  }
  ~InteractiveScene() { this->Window->Finalize(); }
};

// Red at pixel (x, 100) after a render.
int RedAt(vtkRenderWindow* window, int x)
{
  window->Render();
  return test::Pixel(window, x, 100)[0];
}
}

TEST(Interactive, DigitSwitchesAnEffectOffAndOn)
{
  InteractiveScene scene;
  InteractiveSession session(scene.Built, scene.Window, scene.Log);
  // Half way to the rim (pixel centre 49.5 px of 100 from the middle) the
  // sphere's normal makes N.L = sqrt(1 - 0.495^2) with the headlight.
  const double nl = std::sqrt(1 - 0.495 * 0.495);
  EXPECT_EQ(RedAt(scene.Window, 149), 255) << "toon: the lit band is flat red";
  session.Press('1');
  EXPECT_FALSE(scene.Built.Effects[0][0]->GetEnabled());
  EXPECT_EQ(session.GetStatus(), "actor 1 toon off");
  // VTK's own Phong (diffuse 1, ambient 0, no specular): 255 N.L, within
  // the tessellation's 2 levels
  EXPECT_NEAR(RedAt(scene.Window, 149), 255 * nl, 2.0);
  session.Press('1');
  EXPECT_TRUE(scene.Built.Effects[0][0]->GetEnabled());
  EXPECT_EQ(RedAt(scene.Window, 149), 255);
  session.Press('7');
  EXPECT_EQ(session.GetStatus(), "no effect 7 (the scene has 1)");
}

TEST(Interactive, OutlineKeyCyclesTheTechniques)
{
  InteractiveScene scene;
  InteractiveSession session(scene.Built, scene.Window, scene.Log);
  auto* toon = vtkFXToonEffect::SafeDownCast(scene.Built.Effects[0][0]);
  ASSERT_NE(toon, nullptr);
  const int rim = 199; // the sphere's outermost column: V.N ~ 0, the book's outline is black
  EXPECT_EQ(RedAt(scene.Window, rim), 0);
  session.Press('l');
  EXPECT_EQ(session.GetStatus(), "toon outlines: hull");
  EXPECT_EQ(toon->GetOutlineMethod(), vtkFXToonEffect::HullOutline);
  session.Press('l');
  EXPECT_EQ(session.GetStatus(), "toon outlines: screen");
  EXPECT_EQ(toon->GetOutlineMethod(), vtkFXToonEffect::NoOutline);
  EXPECT_TRUE(vtkFXOutlinePass::SafeDownCast(scene.Built.Renderer->GetPass()) != nullptr)
    << "the screen outlines are the outline pass on the renderer";
  session.Press('l');
  EXPECT_EQ(session.GetStatus(), "toon outlines: none");
  EXPECT_TRUE(vtkFXOutlinePass::SafeDownCast(scene.Built.Renderer->GetPass()) == nullptr);
  // Without outlines the outermost column is lit or unlit red, not black.
  EXPECT_GT(RedAt(scene.Window, rim - 3), 100);
  session.Press('l');
  EXPECT_EQ(toon->GetOutlineMethod(), vtkFXToonEffect::NormalOutline);
}

TEST(Interactive, OITKeyCyclesTheMethodsAndHShowsTheKeys)
{
  InteractiveScene scene;
  InteractiveSession session(scene.Built, scene.Window, scene.Log);
  ASSERT_NE(scene.Built.OIT, nullptr);
  EXPECT_EQ(scene.Built.OIT->GetMethod(), vtkFXOrderIndependentPass::Weighted);
  session.Press('o');
  EXPECT_EQ(scene.Built.OIT->GetMethod(), vtkFXOrderIndependentPass::Peeling);
  EXPECT_EQ(session.GetStatus(), "oit method peeling");
  session.Press('o');
  session.Press('o');
  EXPECT_EQ(scene.Built.OIT->GetMethod(), vtkFXOrderIndependentPass::Auto);
  EXPECT_EQ(session.GetStatus(), "oit method auto");
  session.Press('o');
  EXPECT_EQ(scene.Built.OIT->GetMethod(), vtkFXOrderIndependentPass::Additive) << "wraps around";
  EXPECT_FALSE(session.GetKeysShown());
  session.Press('h');
  EXPECT_TRUE(session.GetKeysShown());
  session.Press('r');
  EXPECT_EQ(session.GetStatus(), "camera reset");
  EXPECT_NE(InteractiveKeys(scene.Built).find("1  actor 1 toon on/off"), std::string::npos);
}
