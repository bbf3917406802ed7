// vtkfx-render and vtkfx-render-x: render polydata with vtkfx effects; see --help.
//
// One source, two programs, because the headless window's GL redirection
// (vtkfx::Headless) takes GLX over for the whole process: vtkfx-render links
// vtkfx::Headless and draws through EGL or OSMesa; vtkfx-render-x links
// vtkfx::Effects alone and draws in VTK's X window (--window x,
// --interactive). Each hands a run meant for the other to its twin in the
// same folder, so users call either with the same options.
#include "vtkfxFreedMemory.h" // keep what llvmpipe frees
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#ifdef VTKFX_RENDER_HEADLESS
#include <vtkFXOffscreenRenderWindow.h>
#else
#include <X11/Xlib.h> // is there a display to draw on?
#endif

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <unistd.h>

namespace
{
#ifdef VTKFX_RENDER_HEADLESS
const char* const OwnWindow = "headless";
const char* const Twin = "vtkfx-render-x";
#else
const char* const OwnWindow = "x";
const char* const Twin = "vtkfx-render";
#endif

// Replaces this process with the twin program, same arguments. Returns only
// on failure, with the reason.
std::string ExecTwin(char* argv[])
{
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0)
  {
    return "cannot find this program's folder to start " + std::string(Twin);
  }
  self[n] = '\0';
  std::string path(self);
  path = path.substr(0, path.rfind('/') + 1) + Twin;
  argv[0] = const_cast<char*>(path.c_str());
  execv(path.c_str(), argv);
  return "cannot start " + path + " (" + std::strerror(errno) + ")";
}

// Whether this program draws `window` ("headless", "egl" and "osmesa" are vtkfx-render's).
bool Draws(const std::string& window)
{
  return (window == "x") == (std::string(OwnWindow) == "x");
}

vtkSmartPointer<vtkRenderWindow> NewWindow(const vtkfx::RenderOptions& options)
{
#ifdef VTKFX_RENDER_HEADLESS
  return vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless(
    vtkFXOffscreenRenderWindow::GetBackendFromString(options.Window)));
#else
  (void)options;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw vtkfx::UsageError("--window x and --interactive need an X display: DISPLAY is not set");
  }
  Display* connection = XOpenDisplay(display);
  if (!connection)
  {
    throw vtkfx::UsageError(std::string("cannot open the X display '") + display + "'");
  }
  XCloseDisplay(connection);
  auto window = vtkSmartPointer<vtkRenderWindow>::New(); // vtkXOpenGLRenderWindow
  window->SetMultiSamples(0); // as the headless window: the same pictures, and peeling needs it
  return window;
#endif
}

// --verbose: the window, its backend and the GL that drew.
void SayWhatDrew(vtkRenderWindow* window, std::ostream& out)
{
#ifdef VTKFX_RENDER_HEADLESS
  if (auto* headless = vtkFXOffscreenRenderWindow::SafeDownCast(window))
  {
    out << "vtkfx-render: drew headless through " << headless->GetDisplayDescription() << ": "
        << headless->GetGLVersionString() << "\n";
    return;
  }
#endif
  out << "vtkfx-render: drew in " << window->GetClassName() << "\n";
}
}

int main(int argc, char* argv[])
{
  vtkfx::KeepFreedMemory(); // llvmpipe's frames: vtkfxFreedMemory.h
  try
  {
    const vtkfx::RenderOptions options =
      vtkfx::ParseRenderOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.Help)
    {
      std::cout << vtkfx::RenderUsage();
      return 0;
    }
    if (options.ListEffects)
    {
      std::cout << vtkfx::ListEffects();
      return 0;
    }
    if (!Draws(options.Window))
    {
      throw vtkfx::UsageError(ExecTwin(argv));
    }
    vtkSmartPointer<vtkRenderWindow> window = NewWindow(options);
    const int status = vtkfx::RenderScene(options, std::cerr, window);
    if (options.Verbose)
    {
      SayWhatDrew(window, std::cerr);
    }
    return status;
  }
  catch (const vtkfx::UsageError& error)
  {
    std::cerr << "vtkfx-render: " << error.what() << "\n";
    return 2;
  }
  catch (const std::exception& error) // never a signal: out of memory and the like
  {
    std::cerr << "vtkfx-render: " << error.what() << "\n";
    return 2;
  }
}
