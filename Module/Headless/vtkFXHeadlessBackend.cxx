#include "vtkFXHeadlessBackend.h"

#include <EGL/eglext.h> // the device and surfaceless platforms

#ifdef VTKFX_HEADLESS_HAS_OSMESA
#include <GL/osmesa.h> // OSMesaGetProcAddress
#endif

#include <dlfcn.h> // libEGL at run time

#include <cstdlib> // std::getenv
#include <cstring> // std::strstr

namespace vtkfx
{
namespace headless
{
namespace
{
int TheChoice = AutoBackend;

bool Lists(const char* extensions, const char* name)
{
  if (!extensions)
  {
    return false;
  }
  const size_t n = std::strlen(name);
  for (const char* at = std::strstr(extensions, name); at; at = std::strstr(at + 1, name))
  {
    if ((at == extensions || at[-1] == ' ') && (at[n] == ' ' || at[n] == '\0'))
    {
      return true;
    }
  }
  return false;
}

template <class F>
bool Load(void* library, const char* name, F& f)
{
  f = reinterpret_cast<F>(dlsym(library, name));
  return f != nullptr;
}
}

//------------------------------------------------------------------------------
const char* BackendName(int backend)
{
  return backend == EGLBackend ? "egl" : backend == OSMesaBackend ? "osmesa" : "auto";
}

int BackendFromName(const std::string& name)
{
  return name == "egl" ? EGLBackend : name == "osmesa" ? OSMesaBackend : AutoBackend;
}

int BackendFromEnvironment()
{
  const char* value = std::getenv("VTKFX_HEADLESS");
  return value ? BackendFromName(value) : AutoBackend;
}

bool HasOSMesa()
{
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  return true;
#else
  return false;
#endif
}

//------------------------------------------------------------------------------
int Chosen()
{
  return TheChoice;
}

bool Choose(int backend, std::string& why)
{
  if (backend == AutoBackend)
  {
    why = "no backend named";
    return false;
  }
  if (TheChoice != AutoBackend && TheChoice != backend)
  {
    why = std::string("this process already draws headless through ") +
      (TheChoice == EGLBackend ? "EGL" : "OSMesa") +
      " (GL is loaded once a process: every headless window of a process uses the backend "
      "of its first one)";
    return false;
  }
  if (backend == OSMesaBackend && !HasOSMesa())
  {
    why = "this vtkfx was built without OSMesa (Mesa 25.1 and later have none; Debian 12 and "
          "13: apt-get install libosmesa6-dev and rebuild)";
    return false;
  }
  if (backend == EGLBackend && !LoadEGL(why))
  {
    return false;
  }
  TheChoice = backend;
  return true;
}

//------------------------------------------------------------------------------
const EGL* LoadEGL(std::string& why)
{
  static EGL egl;
  static bool tried = false, loaded = false;
  static std::string cause;
  if (!tried)
  {
    tried = true;
    // VTKFX_EGL_LIBRARY: another libEGL (a bundle's own GLVND loader)
    const char* named = std::getenv("VTKFX_EGL_LIBRARY");
    const std::string path = named && *named ? named : "libEGL.so.1";
    void* library = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!library)
    {
      const char* error = dlerror();
      cause = path + " cannot be loaded (" + (error ? error : "?") +
        "; Debian: apt-get install libegl1 libegl-mesa0)";
    }
    else if (!(Load(library, "eglGetProcAddress", egl.GetProcAddress) &&
               Load(library, "eglQueryString", egl.QueryString) &&
               Load(library, "eglInitialize", egl.Initialize) &&
               Load(library, "eglTerminate", egl.Terminate) &&
               Load(library, "eglChooseConfig", egl.ChooseConfig) &&
               Load(library, "eglBindAPI", egl.BindAPI) &&
               Load(library, "eglCreateContext", egl.CreateContext) &&
               Load(library, "eglDestroyContext", egl.DestroyContext) &&
               Load(library, "eglCreatePbufferSurface", egl.CreatePbufferSurface) &&
               Load(library, "eglDestroySurface", egl.DestroySurface) &&
               Load(library, "eglMakeCurrent", egl.MakeCurrent) &&
               Load(library, "eglGetCurrentContext", egl.GetCurrentContext) &&
               Load(library, "eglGetCurrentSurface", egl.GetCurrentSurface) &&
               Load(library, "eglGetCurrentDisplay", egl.GetCurrentDisplay) &&
               Load(library, "eglGetError", egl.GetError)))
    {
      cause = path + " lacks EGL 1.4's entry points";
    }
    else
    {
      loaded = true;
    }
  }
  if (!loaded)
  {
    why = cause;
    return nullptr;
  }
  return &egl;
}

//------------------------------------------------------------------------------
EGLDisplay Display(std::string& why)
{
  static bool tried = false;
  static std::string cause;
  const EGL* egl = LoadEGL(why);
  if (!egl)
  {
    return EGL_NO_DISPLAY;
  }
  auto& shared = const_cast<EGL*>(egl)->SharedDisplay;
  auto& name = const_cast<EGL*>(egl)->DisplayName;
  if (tried)
  {
    why = cause;
    return shared;
  }
  tried = true;
  const char* client = egl->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
    egl->GetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay || !Lists(client, "EGL_EXT_platform_base"))
  {
    cause = "libEGL has no EGL_EXT_platform_base: no display without X can be made";
    why = cause;
    return EGL_NO_DISPLAY;
  }
  auto initialize = [&](EGLDisplay display, const std::string& what) {
    EGLint major = 0, minor = 0;
    if (display != EGL_NO_DISPLAY && egl->Initialize(display, &major, &minor))
    {
      shared = display;
      name = what + ", EGL " + std::to_string(major) + "." + std::to_string(minor);
      return true;
    }
    return false;
  };
  // 1. a GPU: the device platform's first device that is not Mesa's software one
  EGLDeviceEXT software = nullptr;
  auto queryDevices =
    reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl->GetProcAddress("eglQueryDevicesEXT"));
  auto deviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
    egl->GetProcAddress("eglQueryDeviceStringEXT"));
  if (queryDevices && deviceString && Lists(client, "EGL_EXT_platform_device"))
  {
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (queryDevices(16, devices, &count))
    {
      for (EGLint i = 0; i < count; ++i)
      {
        const char* extensions = deviceString(devices[i], EGL_EXTENSIONS);
        if (Lists(extensions, "EGL_MESA_device_software"))
        {
          software = software ? software : devices[i];
          continue;
        }
        if (initialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
              "device " + std::to_string(i)))
        {
          return shared;
        }
      }
    }
  }
  // 2. Mesa's surfaceless platform (llvmpipe, or the GPU Mesa drives)
  if (Lists(client, "EGL_MESA_platform_surfaceless") &&
    initialize(getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
      "surfaceless"))
  {
    return shared;
  }
  // 3. Mesa's software device
  if (software &&
    initialize(getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, software, nullptr), "software device"))
  {
    return shared;
  }
  cause = "EGL lists no GPU device and no surfaceless platform that initializes (EGL client "
          "extensions: " +
    std::string(client ? client : "none") + "; Debian: apt-get install libegl-mesa0)";
  why = cause;
  return EGL_NO_DISPLAY;
}

//------------------------------------------------------------------------------
void* ProcAddress(const char* name)
{
  if (!name || std::strncmp(name, "glX", 3) == 0)
  {
    // no GLX in a headless process: GLVND's eglGetProcAddress makes a GL
    // dispatch stub for any "gl" name, glX ones included, and GLEW's
    // glxewInit called such a stub as glXGetCurrentDisplay. Null makes it
    // return GLEW_ERROR_GLX_VERSION_11_ONLY, which the window accepts (as
    // OSMesaGetProcAddress's null for these names always did).
    return nullptr;
  }
  if (TheChoice == EGLBackend)
  {
    std::string why;
    const EGL* egl = LoadEGL(why);
    return egl ? reinterpret_cast<void*>(egl->GetProcAddress(name)) : nullptr;
  }
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
#else
  return nullptr;
#endif
}
}
}
