// vtkfx::Headless's process-wide GL backend (private): which library draws
// the headless windows of this process (EGL or OSMesa), the EGL entry points
// loaded at run time, and where GL lookups go (vtkFXGLXProcAddress.cxx).
//
// One backend a process: GLEW (Debian's VTK 9.1) loads its GL pointers once,
// from the first context, so every later window must use the same library.
#ifndef vtkFXHeadlessBackend_h
#define vtkFXHeadlessBackend_h

#include <EGL/egl.h> // the entry points' types

#include <string> // causes

namespace vtkfx
{
namespace headless
{
enum Backend
{
  AutoBackend = 0,
  EGLBackend = 1,
  OSMesaBackend = 2
};

/// "auto", "egl" or "osmesa".
const char* BackendName(int backend);
/// The backend a name gives ("egl", "osmesa"; anything else: AutoBackend).
int BackendFromName(const std::string& name);
/// The backend VTKFX_HEADLESS names (auto when unset or another value).
int BackendFromEnvironment();
/// Whether this build has the OSMesa backend.
bool HasOSMesa();

/// The backend the process draws with, AutoBackend before the first window's context.
int Chosen();
/// Makes `backend` the process's (once), true if it is or already was; else
/// `why` says what stands in the way (another backend already chosen, no
/// libEGL, no OSMesa in this build).
bool Choose(int backend, std::string& why);

/// The EGL entry points, from libEGL.so.1 loaded at run time.
struct EGL
{
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface = nullptr;
  PFNEGLDESTROYSURFACEPROC DestroySurface = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
  PFNEGLGETCURRENTSURFACEPROC GetCurrentSurface = nullptr;
  PFNEGLGETCURRENTDISPLAYPROC GetCurrentDisplay = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
  /// The display all windows share: EGL_NO_DISPLAY until Display() made it.
  EGLDisplay SharedDisplay = EGL_NO_DISPLAY;
  /// Which display it is, for reports ("device 0 (NVIDIA)", "surfaceless").
  std::string DisplayName;
};
/// Loads libEGL.so.1 once; null (and `why`) where it cannot be loaded.
const EGL* LoadEGL(std::string& why);
/// The display the windows draw on, initialized once: a GPU through the
/// device platform where one is listed, else Mesa's surfaceless platform,
/// else the software device; EGL_NO_DISPLAY (and `why`) where none works.
EGLDisplay Display(std::string& why);

/// The chosen backend's GL entry point for `name` (null before a choice).
void* ProcAddress(const char* name);
}
}

#endif
