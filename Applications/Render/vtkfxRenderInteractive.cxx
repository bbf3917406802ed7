// vtkfx-render --interactive: the scene in VTK's X window with a trackball
// camera, and keys that switch what vtkfx adds to it.
#include "vtkfxRenderScene.h"

#include "vtkFXEffect.h"
#include "vtkFXFloatCapturePass.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkFXOutlinePass.h"
#include "vtkFXToonEffect.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <ostream>
#include <sstream>

namespace vtkfx
{
namespace
{
// The outline techniques the 'l' key cycles through, for every toon effect.
const char* const OutlineCycle[] = { "normal", "hull", "screen", "none" };

struct InteractiveState
{
  Scene* Built = nullptr;
  vtkRenderWindow* Window = nullptr;
  std::ostream* Log = nullptr;
  vtkNew<vtkTextActor> Keys;                    // the key list (h)
  vtkNew<vtkTextActor> Status;                  // one line: what the last key did
  int Outline = 0;                              // index into OutlineCycle
  vtkSmartPointer<vtkFXOutlinePass> OwnOutline; // made when 'l' reaches "screen"

  // Every effect of the scene, numbered from 1 across actors.
  std::vector<std::pair<std::string, vtkFXEffect*>> NumberedEffects() const
  {
    std::vector<std::pair<std::string, vtkFXEffect*>> all;
    for (size_t a = 0; a < this->Built->Effects.size(); ++a)
    {
      for (size_t e = 0; e < this->Built->Effects[a].size(); ++e)
      {
        all.emplace_back("actor " + std::to_string(a + 1) + " " + this->Built->EffectNames[a][e],
          this->Built->Effects[a][e]);
      }
    }
    return all;
  }

  void Say(const std::string& text)
  {
    this->Status->SetInput(text.c_str());
    *this->Log << "vtkfx-render: " << text << "\n";
  }

  // The pass the renderer draws through: float capture (if any) on top of the
  // outline pass (if on) on top of VTK's render steps.
  void InstallScenePass(vtkFXOutlinePass* outline)
  {
    vtkRenderPass* scene = this->Built->Steps;
    if (outline)
    {
      outline->SetDelegatePass(this->Built->Steps);
      scene = outline;
    }
    if (this->Built->Capture)
    {
      this->Built->Capture->SetDelegatePass(scene);
    }
    else
    {
      this->Built->Renderer->SetPass(scene);
    }
  }

  void ToggleEffect(size_t index)
  {
    const auto all = this->NumberedEffects();
    if (index >= all.size())
    {
      this->Say("no effect " + std::to_string(index + 1) + " (the scene has " +
        std::to_string(all.size()) + ")");
      return;
    }
    vtkFXEffect* effect = all[index].second;
    effect->SetEnabled(!effect->GetEnabled());
    this->Say(all[index].first + (effect->GetEnabled() ? " on" : " off"));
  }

  void CycleOIT()
  {
    vtkFXOrderIndependentPass* oit = this->Built->OIT;
    if (!oit)
    {
      this->Say("no --pass oit in this scene");
      return;
    }
    const int next = oit->GetMethod() == vtkFXOrderIndependentPass::Auto
      ? vtkFXOrderIndependentPass::Additive
      : oit->GetMethod() + 1;
    oit->SetMethod(next);
    this->Say(std::string("oit method ") + vtkFXOrderIndependentPass::GetMethodAsString(next));
  }

  void CycleOutline()
  {
    std::vector<vtkFXToonEffect*> toons;
    for (const auto& named : this->NumberedEffects())
    {
      if (auto* toon = vtkFXToonEffect::SafeDownCast(named.second))
      {
        toons.push_back(toon);
      }
    }
    if (toons.empty())
    {
      this->Say("no toon effect in this scene");
      return;
    }
    this->Outline = (this->Outline + 1) % 4;
    const std::string method = OutlineCycle[this->Outline];
    for (vtkFXToonEffect* toon : toons)
    {
      toon->SetOutlineMethod(method == "normal" ? vtkFXToonEffect::NormalOutline
          : method == "hull"                    ? vtkFXToonEffect::HullOutline
                                                : vtkFXToonEffect::NoOutline);
    }
    vtkFXOutlinePass* outline = nullptr;
    if (method == "screen")
    {
      outline = this->Built->Outline;
      if (!outline)
      {
        // the first toon effect's colour and width, as --effect toon:outline-method=screen
        this->OwnOutline = vtkSmartPointer<vtkFXOutlinePass>::New();
        this->OwnOutline->SetWidth(toons[0]->GetOutlineWidth());
        this->OwnOutline->SetColor(toons[0]->GetOutlineColor());
        outline = this->OwnOutline;
      }
    }
    else if (this->Built->OutlineFromPass)
    {
      outline = this->Built->Outline; // a --pass outline stays
    }
    this->InstallScenePass(outline);
    this->Say("toon outlines: " + method);
  }

  void ResetCamera()
  {
    this->Built->Renderer->ResetCamera();
    this->Say("camera reset");
  }

  void ToggleKeys() { this->Keys->SetVisibility(!this->Keys->GetVisibility()); }
};

// Trackball camera, with vtkfx's keys taking precedence over VTK's own
// (VTK's '3' toggles stereo; here digits switch effects).
class InteractiveStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static InteractiveStyle* New();
  vtkTypeMacro(InteractiveStyle, vtkInteractorStyleTrackballCamera);
  InteractiveState* State = nullptr;

  void OnChar() override
  {
    const char key = this->Interactor->GetKeyCode();
    if (key >= '1' && key <= '9')
    {
      this->State->ToggleEffect(static_cast<size_t>(key - '1'));
    }
    else if (key == 'o')
    {
      this->State->CycleOIT();
    }
    else if (key == 'l')
    {
      this->State->CycleOutline();
    }
    else if (key == 'r')
    {
      this->State->ResetCamera();
    }
    else if (key == 'h')
    {
      this->State->ToggleKeys();
    }
    else if (key == 'q' || key == 'e')
    {
      this->Superclass::OnChar(); // VTK's exit
      return;
    }
    else
    {
      return; // VTK's other keys (wireframe, stereo, pick, ...) would change the scene
    }
    this->Interactor->Render();
  }
};
vtkStandardNewMacro(InteractiveStyle);
}

//------------------------------------------------------------------------------
std::string InteractiveKeys(const Scene& scene)
{
  std::ostringstream keys;
  keys << "keys:\n";
  int n = 0;
  for (size_t a = 0; a < scene.EffectNames.size(); ++a)
  {
    for (const std::string& name : scene.EffectNames[a])
    {
      if (++n <= 9)
      {
        keys << "  " << n << "  actor " << (a + 1) << " " << name << " on/off\n";
      }
    }
  }
  keys << "  o  next OIT method (--pass oit)\n"
          "  l  next toon outline: normal, hull, screen, none\n"
          "  r  reset the camera\n"
          "  h  show/hide this list\n"
          "  q  quit (writes --output files, if given)\n"
          "  mouse: left rotate, middle pan, right/wheel zoom";
  return keys.str();
}

//------------------------------------------------------------------------------
struct InteractiveSession::Internals
{
  InteractiveState State;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<InteractiveStyle> Style;
};

InteractiveSession::InteractiveSession(Scene& scene, vtkRenderWindow* window, std::ostream& log)
  : I(new Internals)
{
  InteractiveState& state = this->I->State;
  state.Built = &scene;
  state.Window = window;
  state.Log = &log;
  for (const auto& named : state.NumberedEffects())
  {
    if (auto* toon = vtkFXToonEffect::SafeDownCast(named.second))
    {
      const int method = toon->GetOutlineMethod();
      state.Outline = method == vtkFXToonEffect::HullOutline ? 1
        : method == vtkFXToonEffect::NoOutline               ? (scene.Outline ? 2 : 3)
                                                             : 0;
      break;
    }
  }

  state.Keys->SetInput(InteractiveKeys(scene).c_str());
  state.Keys->GetTextProperty()->SetFontSize(14);
  state.Keys->GetTextProperty()->SetColor(1, 1, 0.6);
  state.Keys->GetTextProperty()->SetBackgroundColor(0, 0, 0);
  state.Keys->GetTextProperty()->SetBackgroundOpacity(0.6);
  state.Keys->GetTextProperty()->SetVerticalJustificationToTop();
  state.Keys->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  state.Keys->SetPosition(0.02, 0.98);
  state.Keys->VisibilityOff();
  state.Status->SetInput("h: keys");
  state.Status->GetTextProperty()->SetFontSize(14);
  state.Status->GetTextProperty()->SetColor(1, 1, 0.6);
  state.Status->SetPosition(8, 8);
  scene.Renderer->AddViewProp(state.Keys);
  scene.Renderer->AddViewProp(state.Status);

  this->I->Style->State = &state;
  this->I->Interactor->SetInteractorStyle(this->I->Style);
  this->I->Interactor->SetRenderWindow(window);
  window->SetWindowName("vtkfx-render");
  this->I->Interactor->Initialize();
}

InteractiveSession::~InteractiveSession()
{
  // The outputs show the scene, not the overlay.
  this->I->State.Built->Renderer->RemoveViewProp(this->I->State.Keys);
  this->I->State.Built->Renderer->RemoveViewProp(this->I->State.Status);
}

void InteractiveSession::Press(char key)
{
  this->I->Interactor->SetKeyEventInformation(0, 0, key, 1, nullptr);
  this->I->Interactor->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
  this->I->Interactor->InvokeEvent(vtkCommand::CharEvent, nullptr);
}

void InteractiveSession::Run()
{
  this->I->State.Window->Render();
  this->I->Interactor->Start();
}

std::string InteractiveSession::GetStatus() const
{
  return this->I->State.Status->GetInput() ? this->I->State.Status->GetInput() : "";
}

bool InteractiveSession::GetKeysShown() const
{
  return this->I->State.Keys->GetVisibility() != 0;
}

//------------------------------------------------------------------------------
void RunInteractive(Scene& scene, vtkRenderWindow* window, std::ostream& log)
{
  InteractiveSession session(scene, window, log);
  session.Run();
}
}
