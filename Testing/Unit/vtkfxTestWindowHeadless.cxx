// The unit tests' window in vtkfx-unit-tests: vtkfx's headless window (vtkfxTestUtilities.h).
#include "vtkfxTestUtilities.h"

#include "vtkFXOffscreenRenderWindow.h"

namespace vtkfx
{
namespace test
{
vtkSmartPointer<vtkRenderWindow> NewWindow()
{
  return vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
}

bool WindowIsX()
{
  return false;
}
}
}
