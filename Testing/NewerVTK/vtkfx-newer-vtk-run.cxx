// vtkfx-newer-vtk-run: every effect of the descriptions, at its defaults, on a lit translucent
// sphere in the window another VTK gives (VTK 9.4+: vtkRenderWindow::New() off screen, EGL
// without a display). Says for each effect whether its code entered VTK's shaders and changed
// the picture; exits 1 if VTK or vtkfx reported an error (the stack's "cannot read" when
// ReadVTKShaders meets shader text it was not written for, a merged shader that fails to
// compile), 0 otherwise. Documentation/platforms.md#newer-vtk; built by
// Testing/NewerVTK/compile.sh VTK_DIR WORK run, against a VTK whose libraries are built.
#include "vtkfxDescriptions.h"
#include "vtkfxParameters.h"

#include "vtkFXBodyThicknessPass.h"
#include "vtkFXEffect.h"
#include "vtkFXEffectStack.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersion.h>

#include <iostream>
#include <string>
#include <vector>

namespace
{
// Keeps VTK's errors and warnings (counted) instead of printing them.
class Messages : public vtkOutputWindow
{
public:
  static Messages* New();
  vtkTypeMacro(Messages, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    const bool error = this->GetCurrentMessageType() == MESSAGE_TYPE_ERROR;
    this->Errors += error ? 1 : 0;
    if (error && this->First.empty())
    {
      this->First = text ? text : "";
    }
  }
  int Errors = 0;
  std::string First;
};
vtkStandardNewMacro(Messages);

// The picture of the sphere with the effect `description` (null: none) in `window`, as RGB
// bytes. The renderer draws with VTK's render steps, the bodies measured in the translucent
// step, as vtkfx-render installs them (a translucent body needs its thickness pass).
std::vector<unsigned char> Draw(
  vtkRenderWindow* window, const vtkfx::Description* description, std::string& why)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.8, 0.6, 0.3);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetOpacity(0.6);
  if (description)
  {
    vtkSmartPointer<vtkFXEffect> effect =
      description->Make(vtkfx::NamedParameters{}, actor->GetProperty());
    why = effect->PrepareActor(actor);
    vtkFXEffectStack::For(actor)->AddEffect(effect);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.1, 0.2, 0.3);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXBodyThicknessPass> thickness;
  thickness->SetTranslucentPass(steps->GetTranslucentPass());
  steps->SetTranslucentPass(thickness);
  renderer->SetPass(steps);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, 95, 95, 0, pixels);
  renderer->ReleaseGraphicsResources(window);
  window->RemoveRenderer(renderer);
  return std::vector<unsigned char>(
    pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
}
}

int main()
{
  vtkNew<Messages> messages;
  vtkOutputWindow::SetInstance(messages);
  std::cout << "vtkfx-newer-vtk-run: VTK " << vtkVersion::GetVTKVersion() << "\n";
  vtkNew<vtkRenderWindow> window; // one for all: VTK 9.1 to 9.3's X window aborts on a second
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(96, 96);
  std::string why;
  const std::vector<unsigned char> plain = Draw(window, nullptr, why);
  std::cout << "  the window: " << window->GetClassName() << "\n";
  int errors = messages->Errors;
  for (const vtkfx::Description& description : vtkfx::EffectDescriptions())
  {
    const int before = messages->Errors;
    messages->First.clear();
    const std::vector<unsigned char> drawn = Draw(window, &description, why);
    int changed = 0;
    for (size_t i = 0; i + 2 < drawn.size() && drawn.size() == plain.size(); i += 3)
    {
      changed +=
        (drawn[i] != plain[i] || drawn[i + 1] != plain[i + 1] || drawn[i + 2] != plain[i + 2]) ? 1
                                                                                               : 0;
    }
    std::cout << "  " << description.Name << ": ";
    if (messages->Errors > before)
    {
      std::cout << "ERROR: " << messages->First.substr(0, messages->First.find('\n')) << "\n";
    }
    else
    {
      std::cout << changed << " of " << plain.size() / 3 << " pixels changed"
                << (why.empty() ? "" : " (" + why + ")") << "\n";
    }
  }
  window->Finalize();
  errors = messages->Errors;
  std::cout << "vtkfx-newer-vtk-run: " << errors << " error(s)\n";
  return errors == 0 ? 0 : 1;
}
