// vtkfx-viewer's main window: the scene of vtkfx-render's options drawn in a
// QVTKOpenGLNativeWidget (a vtkGenericOpenGLRenderWindow, vtkfx::Effects
// alone), and a panel for every effect and pass with one control a
// parameter, built from the descriptions (vtkfxDescriptions.h).
#ifndef vtkfxViewerWindow_h
#define vtkfxViewerWindow_h

#include "vtkfxRenderOptions.h" // the scene options
#include "vtkfxRenderScene.h"   // Scene

#include <QMainWindow>

#include <map>
#include <string>
#include <vector>

class QLabel;
class QPixmap;
class QToolBox;
class QVTKOpenGLNativeWidget;
class QWidget;
class vtkRenderWindow;

namespace vtkfx
{
struct Description;

class ViewerWindow : public QMainWindow
{
public:
  /// Builds the scene (throws UsageError on bad options) and the panels.
  explicit ViewerWindow(const RenderOptions& options);
  ~ViewerWindow() override;

  /// The window VTK draws in (the widget's vtkGenericOpenGLRenderWindow).
  vtkRenderWindow* GetRenderWindow() const;
  QVTKOpenGLNativeWidget* GetView() const { return this->View; }

  /// Frames drawn so far, and the time of the last one in milliseconds.
  int GetFramesDrawn() const { return this->FramesDrawn; }
  double GetLastFrameMilliseconds() const { return this->LastFrameMs; }

  /// Opens the panel of an effect or pass by name; false if there is none.
  bool SelectPanel(const std::string& name);

  /// The open panel's controls, at the panel's own width and the height its
  /// contents take: the same picture however many panels the window has.
  QPixmap GrabOpenPanel() const;

  /// Shows a fixed text instead of the live frame time (screenshots stay
  /// comparable with a baseline).
  void FreezeFrameTimeReadout(const std::string& text);

  /// Applies the panels' state: rebuilds the selected actor's effects and the
  /// passes, and draws a frame. Returns the problem when a value is invalid.
  std::string Apply();

private:
  // What a panel holds: on or off, and the parameters the user (or the
  // command line) gave; the others keep their defaults.
  struct PanelState
  {
    bool Enabled = false;
    NamedParameters Given;
  };

  void BuildPanels();
  QWidget* BuildPanel(const Description& description, PanelState& state, bool isPass);
  QWidget* BuildControl(const Description& description, const std::string& key, PanelState& state);
  void Changed();

  RenderOptions Options;
  Scene Built;
  QVTKOpenGLNativeWidget* View = nullptr;
  QToolBox* Panels = nullptr;
  QLabel* FrameTime = nullptr;
  QLabel* Problem = nullptr;
  QLabel* Choices = nullptr; // the scene panel's readout of the frame report
  void ShowChoices();
  int Actor = 0;                                               // the actor the effect panels edit
  std::vector<std::map<std::string, PanelState>> EffectStates; // per actor, by effect name
  std::vector<std::vector<std::string>> EffectOrder;           // per actor: composition order
  std::map<std::string, PanelState> PassStates;
  int FramesDrawn = 0;
  double LastFrameMs = 0;
  double FrameStart = 0; // seconds, at the render window's StartEvent
  bool FrameTimeFrozen = false;
  unsigned long FrameObservers[2] = { 0, 0 };
};
}

#endif
