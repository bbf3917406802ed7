// vtkFXFrameReport: the renderer's accuracy budget and the record of what its
// last frame chose. The choices themselves are tested with each effect that
// makes them (TestSilhouetteEffect.cxx: AutoTakesTheCheapestMethodWithinTheTolerance).
#include "vtkFXEffectStack.h"
#include "vtkFXFrameReport.h"
#include "vtkFXSilhouetteEffect.h"
#include "vtkFXToonEffect.h"
#include "vtkfxTestUtilities.h"

#include <vtkInformation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

using namespace vtkfx::test;

namespace
{
struct TwoActors : MeshScene
{
  vtkNew<vtkActor> Other; // toon: an effect with one method, nothing to choose
  vtkNew<vtkPolyDataMapper> OtherMapper;
  vtkNew<vtkFXSilhouetteEffect> Silhouette;
  vtkNew<vtkFXToonEffect> Toon;

  TwoActors()
    : MeshScene(Sphere(), 64, 64)
  {
    this->Actor->GetProperty()->SetOpacity(0.4);
    vtkFXEffectStack::For(this->Actor)->AddEffect(this->Silhouette);
    this->OtherMapper->SetInputData(this->Mesh);
    this->Other->SetMapper(this->OtherMapper);
    this->Other->SetPosition(0.5, 0, 0);
    vtkFXEffectStack::For(this->Other)->AddEffect(this->Toon);
    this->Renderer->AddActor(this->Other);
    this->Renderer->ResetCamera();
  }

  static vtkSmartPointer<vtkPolyData> Sphere()
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(24);
    sphere->Update();
    return sphere->GetOutput();
  }
};
}

// Each frame lists the choices of that frame: one entry for the actor whose
// effect chose, none for effects with one method, none for an actor not drawn.
TEST(FrameReport, ListsTheChoicesOfTheLastFrame)
{
  TwoActors scene;
  EXPECT_EQ(vtkFXFrameReport::Find(scene.Renderer), nullptr) << "made on first use";
  scene.Render();
  vtkFXFrameReport* report = vtkFXFrameReport::Find(scene.Renderer);
  ASSERT_NE(report, nullptr) << "the stack made the report when the silhouette chose";
  EXPECT_EQ(vtkFXFrameReport::For(scene.Renderer), report) << "one report a renderer";
  ASSERT_EQ(report->GetNumberOfEntries(), 1);
  EXPECT_EQ(report->GetSubjectObject(0), scene.Actor.Get());
  EXPECT_EQ(std::string(report->GetWhat(0)), "silhouette");
  EXPECT_EQ(std::string(report->GetMode(0)), "fragment") << "24 x 24 is coarse";
  EXPECT_EQ(std::string(report->GetReason(0)), "not about a triangle a pixel");
  EXPECT_EQ(report->GetErrorBound(0), 0.0);
  EXPECT_EQ(report->GetToleranceUsed(0), 1.0 / 255.0);
  EXPECT_TRUE(report->GetWithinTolerance(0));
  std::ostringstream subject;
  subject << "vtkOpenGLActor (" << scene.Actor.Get() << ")";
  EXPECT_EQ(std::string(report->GetSubject(0)), subject.str());
  const unsigned long frame = report->GetFrame(); // frames started since it was made

  scene.Silhouette->SetModeToVertex(); // a fixed cheaper method: reported with its bound
  scene.Render();
  EXPECT_EQ(report->GetFrame(), frame + 1);
  ASSERT_EQ(report->GetNumberOfEntries(), 1);
  EXPECT_EQ(std::string(report->GetMode(0)), "vertex");
  EXPECT_EQ(std::string(report->GetReason(0)), "mode=vertex");
  EXPECT_GT(report->GetErrorBound(0), 1.0 / 255.0) << "coarse: far from the exact alpha'";
  EXPECT_FALSE(report->GetWithinTolerance(0));

  scene.Actor->VisibilityOff(); // not drawn: not in the frame's report
  scene.Render();
  EXPECT_EQ(report->GetNumberOfEntries(), 0);
  EXPECT_EQ(report->FindEntry(scene.Actor, "silhouette"), -1);
  // out of range: nothing, never a crash
  EXPECT_EQ(report->GetSubject(0), nullptr);
  EXPECT_EQ(report->GetMode(-1), nullptr);
  EXPECT_EQ(report->GetSubjectObject(3), nullptr);
  EXPECT_EQ(report->GetErrorBound(5), 0.0);
  EXPECT_FALSE(report->GetWithinTolerance(5));
}

// The JSON vtkfx-render --report writes: every field of every entry, an
// unknown bound as null.
TEST(FrameReport, JSONHasEveryEntry)
{
  vtkNew<vtkFXFrameReport> report;
  vtkNew<vtkActor> actor;
  EXPECT_EQ(report->ToJSON(), "{\"tolerance\": 0.00392156863, \"frame\": 0, \"entries\": []}\n");
  report->Record(actor, "silhouette", "vertex", "a \"quoted\" reason", HUGE_VAL, 0.5);
  report->Record(actor, "two-sided", "pixel", "exact", 0.0, 0.5);
  report->Record(actor, "silhouette", "fragment", "again", 0.0, 0.5); // replaces the first
  ASSERT_EQ(report->GetNumberOfEntries(), 2);
  std::ostringstream subject;
  subject << "vtkOpenGLActor (" << actor.Get() << ")";
  const std::string json = report->ToJSON();
  EXPECT_EQ(json,
    "{\"tolerance\": 0.00392156863, \"frame\": 0, \"entries\": [\n"
    "  {\"subject\": \"" +
      subject.str() +
      "\", \"what\": \"silhouette\", \"mode\": \"fragment\", \"reason\": \"again\", "
      "\"bound\": 0, \"tolerance\": 0.5, \"within\": true},\n"
      "  {\"subject\": \"" +
      subject.str() +
      "\", \"what\": \"two-sided\", \"mode\": \"pixel\", \"reason\": \"exact\", "
      "\"bound\": 0, \"tolerance\": 0.5, \"within\": true}\n]}\n");
  report->Record(actor, "silhouette", "vertex", "a \"quoted\"\treason", HUGE_VAL, 0.5);
  EXPECT_NE(report->ToJSON().find("\"reason\": \"a \\\"quoted\\\"\\u0009reason\", \"bound\": "
                                  "null, \"tolerance\": 0.5, \"within\": false"),
    std::string::npos)
    << report->ToJSON();
  report->StartFrame();
  EXPECT_EQ(report->GetNumberOfEntries(), 0);
  EXPECT_EQ(report->GetFrame(), 1u);
}

// A tolerance outside [0, 1] is refused by name and the earlier one kept; the
// stack's accepts negative values (the renderer's).
TEST(FrameReport, BadTolerancesAreRefusedByName)
{
  vtkNew<vtkFXFrameReport> report;
  vtkNew<vtkActor> actor;
  vtkFXEffectStack* stack = vtkFXEffectStack::For(actor);
  report->SetTolerance(0.25);
  {
    CapturedMessages messages;
    report->SetTolerance(-0.1);
    report->SetTolerance(std::numeric_limits<double>::quiet_NaN());
    report->SetTolerance(1.5);
    stack->SetTolerance(2.0);
    stack->SetTolerance(std::numeric_limits<double>::quiet_NaN());
    EXPECT_EQ(messages.Errors(), 5);
    EXPECT_NE(messages.Text().find("tolerance: -0.1 is not a colour difference in [0, 1]; it "
                                   "stays 0.25"),
      std::string::npos)
      << messages.Text();
    EXPECT_NE(messages.Text().find("tolerance: nan is not a colour difference"), std::string::npos);
    EXPECT_NE(messages.Text().find("tolerance: 2 is not a colour difference in [0, 1] (or "
                                   "negative: the renderer's); it stays -1"),
      std::string::npos);
  }
  EXPECT_EQ(report->GetTolerance(), 0.25);
  EXPECT_EQ(stack->GetTolerance(), -1.0);
  stack->SetTolerance(-7.0); // any negative value: the renderer's
  EXPECT_EQ(stack->GetTolerance(), -1.0);
  stack->SetTolerance(0.0);
  EXPECT_EQ(stack->GetTolerance(), 0.0);
  EXPECT_EQ(vtkFXFrameReport::ToleranceFor(nullptr), 1.0 / 255.0);
  EXPECT_EQ(vtkFXFrameReport::For(nullptr), nullptr);
}

// The report lives and dies with its renderer's information, and a report
// whose renderer is gone is harmless.
TEST(FrameReport, LivesWithItsRenderer)
{
  vtkSmartPointer<vtkFXFrameReport> kept;
  {
    vtkNew<vtkRenderer> renderer;
    kept = vtkFXFrameReport::For(renderer);
    kept->SetTolerance(0.5);
    EXPECT_EQ(vtkFXFrameReport::ToleranceFor(renderer), 0.5);
    EXPECT_EQ(renderer->GetInformation()->Get(vtkFXFrameReport::ReportKey()), kept.Get());
  }
  kept->StartFrame(); // its renderer is gone
  EXPECT_EQ(kept->GetFrame(), 1u);
}

TEST(FrameReport, PrintSelfReportsEveryParameter)
{
  vtkNew<vtkFXFrameReport> report;
  vtkNew<vtkActor> actor;
  report->SetTolerance(0.125);
  report->Record(actor, "silhouette", "vertex", "mode=vertex", 0.0625, 0.125);
  std::ostringstream out;
  report->Print(out);
  EXPECT_NE(out.str().find("Tolerance: 0.125"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("Frame: 0"), std::string::npos);
  EXPECT_NE(out.str().find("Entries: 1"), std::string::npos);
  EXPECT_NE(out.str().find("silhouette: vertex (mode=vertex), bound 0.0625"), std::string::npos);
  std::ostringstream stack;
  vtkFXEffectStack::For(actor)->Print(stack);
  EXPECT_NE(stack.str().find("Tolerance: -1 (the renderer's)"), std::string::npos) << stack.str();
}
