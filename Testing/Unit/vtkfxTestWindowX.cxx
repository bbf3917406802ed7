// The unit tests' window in vtkfx-unit-tests-x: VTK's own (vtkXOpenGLRenderWindow on the
// suite's Xvfb), without multisampling as the headless one (vtkfxTestUtilities.h).
#include "vtkfxTestUtilities.h"

namespace vtkfx
{
namespace test
{
vtkSmartPointer<vtkRenderWindow> NewWindow()
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetMultiSamples(0);
  return window;
}

bool WindowIsX()
{
  return true;
}
}
}
