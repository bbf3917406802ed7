#include "vtkFXOffscreenRenderWindow.h"

#include "vtkCommand.h"                  // WindowFrameEvent
#include "vtkFloatArray.h"               // readback without a context
#include "vtkObjectFactory.h"            // for vtkStandardNewMacro
#include "vtkRenderingOpenGLConfigure.h" // for VTK_OPENGL_HAS_OSMESA (to 9.3) / _EGL
#include "vtkUnsignedCharArray.h"        // readback without a context
#include "vtkfxOpenGL.h" // GLEW (to 9.3) or glad (9.4+) before GL/osmesa.h, or gl.h errors

#include "vtkFXHeadlessBackend.h" // the process's backend, EGL's entry points

#ifdef VTKFX_HEADLESS_HAS_OSMESA
#ifndef GLAPI
#define GLAPI extern // glew.h undefines it; osmesa.h needs it
#endif
#ifndef APIENTRY
// and APIENTRY: Mesa 25's osmesa.h (Debian 13) declares with it; glew.h undefines it, and
// glad (VTK 9.4+) defines GLAPIENTRY only
#define APIENTRY
#endif
#include <GL/osmesa.h> // the context
#endif

#include <dlfcn.h> // dladdr/dlsym for the symbol-order check

#include <algorithm> // std::max
#include <cstdlib>   // std::abs
#include <cstring>   // zero-filled readback
#include <sstream>   // the symbol-order report

vtkStandardNewMacro(vtkFXOffscreenRenderWindow);

namespace
{
// The shared object that defines a symbol in the process's global lookup order.
std::string LibraryDefining(const char* symbol)
{
  void* address = dlsym(RTLD_DEFAULT, symbol);
  Dl_info info;
  if (!address || !dladdr(address, &info) || !info.dli_fname)
  {
    return "(nowhere)";
  }
  return info.dli_fname;
}

// The fix to name when the lookup order is wrong, for programs and scripts.
const char* const OrderFix =
  "Link vtkfx::Headless into the executable (its link options put libOSMesa first), or, "
  "where the process loads VTK's OpenGL library before vtkfxHeadless (a Python script "
  "that imports vtkmodules' rendering first), start it with "
  "LD_PRELOAD=\"libOSMesa.so.8 libvtkfxHeadless.so\". On a display, use VTK's own "
  "window and link vtkfx::Effects alone.";

// Pixels in a rectangle, for the zero-filled readback.
int Pixels(int x, int y, int x2, int y2)
{
  return (std::abs(x2 - x) + 1) * (std::abs(y2 - y) + 1);
}
}

//------------------------------------------------------------------------------
vtkFXOffscreenRenderWindow::vtkFXOffscreenRenderWindow()
{
  this->SetMultiSamples(0); // dual depth peeling on llvmpipe needs it off
  this->OffScreenRenderingOn();
  this->SetWindowName("vtkfx (headless)");
  // the window reports its own context state; no observers are needed
  this->SetIsDirect(1);
  this->SetSupportsOpenGL(1);
#if VTKFX_VTK_GLAD
  // glad (VTK 9.4+) loads every GL entry point VTK calls, GL 1.x included, through the loader
  // a window gives it, when its context is first made current (OpenGLInitContext)
  this->SetOpenGLSymbolLoader(
    [](void*, const char* name) -> VTKOpenGLAPIProc {
      return reinterpret_cast<VTKOpenGLAPIProc>(vtkfx::headless::ProcAddress(name));
    },
    nullptr);
#endif
}

//------------------------------------------------------------------------------
vtkFXOffscreenRenderWindow::~vtkFXOffscreenRenderWindow()
{
  this->Finalize();
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkFXOffscreenRenderWindow::NewHeadless(int backend)
{
  // VTK 9.1 to 9.3 built with OSMesa or EGL: VTK's own window (vtkfx's would need its GL
  // lookup redirection, which breaks VTK's). From 9.4 vtkfx's window needs no redirection, so
  // it is vtkfx's everywhere: the same backends, choice and messages on every VTK.
#if !VTKFX_VTK_GLAD && (defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL))
  (void)backend; // VTK's own window has its own backend
  vtkRenderWindow* window = vtkRenderWindow::New();
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  return window;
#else
  auto* window = vtkFXOffscreenRenderWindow::New();
  window->SetBackend(backend);
  return window;
#endif
}

//------------------------------------------------------------------------------
const char* vtkFXOffscreenRenderWindow::GetBackendAsString(int backend)
{
  return vtkfx::headless::BackendName(backend);
}

int vtkFXOffscreenRenderWindow::GetBackendFromString(const std::string& name)
{
  return vtkfx::headless::BackendFromName(name);
}

bool vtkFXOffscreenRenderWindow::HasOSMesa()
{
  return vtkfx::headless::HasOSMesa();
}

int vtkFXOffscreenRenderWindow::GetProcessBackend()
{
  return vtkfx::headless::Chosen();
}

void vtkFXOffscreenRenderWindow::SetBackend(int backend)
{
  backend = backend == EGL || backend == OSMesa ? backend : Auto;
  if (backend != this->Backend)
  {
    if (this->Context)
    {
      vtkErrorMacro(<< "SetBackend(" << GetBackendAsString(backend)
                    << "): the window already draws through "
                    << GetBackendAsString(this->BackendInUse) << "; Finalize it first");
      return;
    }
    this->Backend = backend;
    this->Modified();
  }
}

std::string vtkFXOffscreenRenderWindow::GetDisplayDescription()
{
  if (this->BackendInUse == EGL)
  {
    std::string why;
    const vtkfx::headless::EGL* egl = vtkfx::headless::LoadEGL(why);
    return egl ? "EGL, " + egl->DisplayName : "EGL";
  }
  if (this->BackendInUse == OSMesa && !this->AutoFallback.empty())
  {
    return "OSMesa (auto: EGL refused: " + this->AutoFallback + ")";
  }
  return this->BackendInUse == OSMesa ? "OSMesa" : "";
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::CheckSymbolOrder(std::string& why)
{
#if VTKFX_VTK_GLAD
  // glad (VTK 9.4+) calls GL through the pointers the window's loader gave it: no GL name is
  // linked, so there is no order to check
  why.clear();
  return true;
#else
  std::ostringstream report;
  const std::string clearLib = LibraryDefining("glClear");
  if (vtkfx::headless::HasOSMesa() && clearLib.find("OSMesa") == std::string::npos)
  {
    report << "glClear resolves in " << clearLib << ", not libOSMesa. ";
  }
  const std::string procLib = LibraryDefining("glXGetProcAddressARB");
  if (procLib.find("vtkfxHeadless") == std::string::npos)
  {
    report << "glXGetProcAddressARB resolves in " << procLib << ", not libvtkfxHeadless. ";
  }
  if (report.tellp() > 0)
  {
    report << OrderFix;
  }
  why = report.str();
  return why.empty();
#endif
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::CreateContext()
{
  if (!this->SymbolOrderChecked)
  {
    this->SymbolOrderChecked = true;
    std::string why;
    if (!vtkFXOffscreenRenderWindow::CheckSymbolOrder(why))
    {
      this->ReportGLFailure("GL calls will not reach the headless context: " + why);
      return false;
    }
  }
  // the backend: the one asked for, else VTKFX_HEADLESS's, else the process's,
  // else EGL where a context can be made, else OSMesa
  int backend = this->Backend != Auto ? this->Backend : vtkfx::headless::BackendFromEnvironment();
  backend = backend != Auto ? backend : vtkfx::headless::Chosen();
  std::string why;
  if (backend == Auto)
  {
    if (vtkfx::headless::Display(why) != EGL_NO_DISPLAY && this->CreateEGLContext(false) &&
      vtkfx::headless::Choose(EGL, why))
    {
      this->AutoFallback.clear();
      return true;
    }
    this->DestroyContext(); // EGL could not: OSMesa, where this build has it
    if (this->AutoFallback.empty())
    {
      this->AutoFallback = why;
    }
    if (!vtkfx::headless::HasOSMesa())
    {
      this->ReportGLFailure(
        "no headless context: EGL: " + why + "; and this vtkfx was built without OSMesa");
      return false;
    }
    backend = OSMesa;
  }
  if (!vtkfx::headless::Choose(backend, why))
  {
    this->ReportGLFailure(std::string("the headless backend ") + GetBackendAsString(backend) +
      " cannot be used: " + why);
    return false;
  }
  return backend == EGL ? this->CreateEGLContext(true) : this->CreateOSMesaContext();
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::CreateOSMesaContext()
{
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS,
    8, OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
    OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  this->Context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!this->Context)
  {
    this->ReportGLFailure("OSMesaCreateContextAttribs failed to make a 3.2 core context "
                          "(Mesa's libOSMesa 22 or later gives 4.5 core with llvmpipe)");
    return false;
  }
  this->BackendInUse = OSMesa;
  this->SetWindowName("vtkfx (OSMesa)");
  return this->BindBuffer();
#else
  this->ReportGLFailure("this vtkfx was built without OSMesa");
  return false;
#endif
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::CreateEGLContext(bool report)
{
  std::string why;
  const vtkfx::headless::EGL* egl = vtkfx::headless::LoadEGL(why);
  EGLDisplay display = egl ? vtkfx::headless::Display(why) : EGL_NO_DISPLAY;
  auto fail = [&](const std::string& cause) {
    if (report)
    {
      this->ReportGLFailure("EGL: " + cause);
    }
    this->AutoFallback = cause; // under auto: why OSMesa drew (GetDisplayDescription)
    return false;
  };
  if (display == EGL_NO_DISPLAY)
  {
    return fail(why);
  }
  const EGLint configAttributes[] = { EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
    EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
    EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!egl->ChooseConfig(display, configAttributes, &config, 1, &configs) || configs < 1)
  {
    return fail("no RGBA8 configuration with a 24-bit depth and 8-bit stencil pbuffer");
  }
  if (!egl->BindAPI(EGL_OPENGL_API))
  {
    return fail("the display cannot bind desktop OpenGL (eglBindAPI)");
  }
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  EGLContext context = egl->CreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT)
  {
    std::ostringstream cause;
    cause << "eglCreateContext failed to make a 3.2 core context (error 0x" << std::hex
          << egl->GetError() << ")";
    return fail(cause.str());
  }
  this->Context = context;
  this->EGLConfiguration = config;
  this->BackendInUse = EGL;
  this->SetWindowName("vtkfx (EGL)");
  if (!this->BindBuffer())
  {
    return false;
  }
#if !VTKFX_VTK_GLAD
  // VTK 9.1 to 9.3's GL 1.x calls (glGetString, glClear, ...) are linked directly: with
  // libOSMesa first they reach an EGL context only where both share Mesa's dispatch (Mesa 22,
  // Debian 12), not in Mesa 25 (Debian 13), where libOSMesa keeps its own. (With glad, 9.4+,
  // every call goes through eglGetProcAddress's pointers, and glGetString is not loaded yet.)
  if (vtkfx::headless::HasOSMesa() && !glGetString(GL_VERSION))
  {
    this->DestroyContext();
    this->BackendInUse = Auto;
    return fail("GL calls reach libOSMesa, not this EGL context (this Mesa's OSMesa and EGL "
                "do not share their GL dispatch): use OSMesa here, or build vtkfx with "
                "-DVTKFX_USE_OSMESA=OFF for EGL");
  }
#endif
  return true;
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::BindBuffer()
{
  const int width = std::max(1, this->Size[0]);
  const int height = std::max(1, this->Size[1]);
  if (this->BackendInUse == EGL)
  {
    std::string why;
    const vtkfx::headless::EGL* egl = vtkfx::headless::LoadEGL(why);
    EGLDisplay display = egl->SharedDisplay;
    if (!this->Surface || width != this->BufferSize[0] || height != this->BufferSize[1])
    {
      // a pbuffer of the window's size: drawn into as OSMesa's buffer is
      if (this->Surface)
      {
        if (egl->GetCurrentSurface(EGL_DRAW) == this->Surface)
        {
          egl->MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        }
        egl->DestroySurface(display, this->Surface);
        this->Surface = nullptr;
      }
      const EGLint attributes[] = { EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE };
      this->Surface = egl->CreatePbufferSurface(display, this->EGLConfiguration, attributes);
      if (!this->Surface)
      {
        this->ReportGLFailure("eglCreatePbufferSurface failed for a " + std::to_string(width) +
          "x" + std::to_string(height) + " buffer");
        return false;
      }
      this->BufferSize[0] = width;
      this->BufferSize[1] = height;
    }
    if (!egl->MakeCurrent(display, this->Surface, this->Surface, this->Context))
    {
      this->ReportGLFailure("eglMakeCurrent failed");
      return false;
    }
    return true;
  }
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  if (width != this->BufferSize[0] || height != this->BufferSize[1])
  {
    this->Buffer.assign(static_cast<size_t>(width) * height * 4, 0);
    this->BufferSize[0] = width;
    this->BufferSize[1] = height;
  }
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(this->Context), this->Buffer.data(),
        GL_UNSIGNED_BYTE, width, height))
  {
    this->ReportGLFailure("OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" +
      std::to_string(height) + " buffer");
    return false;
  }
  OSMesaPixelStore(OSMESA_Y_UP, 1); // GL's convention, as VTK reads it
  return true;
#else
  return false;
#endif
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::DestroyContext()
{
  if (this->Context && this->BackendInUse == EGL)
  {
    std::string why;
    const vtkfx::headless::EGL* egl = vtkfx::headless::LoadEGL(why);
    EGLDisplay display = egl->SharedDisplay;
    if (egl->GetCurrentContext() == this->Context)
    {
      egl->MakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (this->Surface)
    {
      egl->DestroySurface(display, this->Surface);
    }
    egl->DestroyContext(display, this->Context);
  }
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  else if (this->Context)
  {
    OSMesaDestroyContext(static_cast<OSMesaContext>(this->Context));
  }
#endif
  this->Context = nullptr;
  this->Surface = nullptr;
  this->Buffer.clear();
  this->Buffer.shrink_to_fit();
  this->BufferSize[0] = this->BufferSize[1] = 0;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::ReportGLFailure(const std::string& cause)
{
  if (!this->GLFailed)
  {
    vtkErrorMacro(<< cause);
    this->GLFailureReason = cause;
  }
  this->GLFailed = true;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::Initialize()
{
  if (this->Context || this->GLFailed)
  {
    return;
  }
  if (!this->CreateContext())
  {
    this->DestroyContext();
    return;
  }
  // OSMesa draws into a single-buffered default framebuffer, an EGL pbuffer
  // into its back buffer: the one GL draws to by default, for every buffer VTK names.
  const unsigned int buffer = this->BackendInUse == EGL ? GL_BACK : GL_FRONT_LEFT;
  this->SetFrontLeftBuffer(buffer);
  this->SetFrontRightBuffer(buffer);
  this->SetBackLeftBuffer(buffer);
  this->SetBackRightBuffer(buffer);
  // GL first: VTK 9.1's OpenGLInit goes on to set GL state even when GLEW
  // failed, through null function pointers.
  this->OpenGLInitContext();
  if (this->GLFailed || !this->Initialized)
  {
    return;
  }
  this->OpenGLInit();
  this->Mapped = 1;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
#if VTKFX_VTK_GLAD
  // VTK 9.4+: glad through the loader the constructor gave (gladLoadGLUserPtr). 9.7 leaves
  // Initialized true below GL 3.2 with a warning only, hence the version test.
  this->Superclass::OpenGLInitContext();
  if (!this->Initialized || !GLAD_GL_VERSION_3_2)
  {
    this->Initialized = false;
    const char* loaded =
      glGetString ? reinterpret_cast<const char*>(glGetString(GL_VERSION)) : nullptr;
    this->ReportGLFailure(std::string("glad could not load OpenGL 3.2 through ") +
      (this->BackendInUse == EGL ? "EGL" : "OSMesa") +
      " (GL_VERSION: " + (loaded ? loaded : "none") + ")");
    return;
  }
#else
  const GLenum result = glewInit();
  // 3 and 4 come from glxewInit, after every GL entry point has been loaded.
  const bool glLoaded = result == GLEW_OK || result == GLEW_ERROR_GLX_VERSION_11_ONLY ||
    result == GLEW_ERROR_NO_GLX_DISPLAY;
  if (!glLoaded || !GLEW_VERSION_3_2)
  {
    std::ostringstream cause;
    cause << "GLEW could not load OpenGL 3.2 through "
          << (this->BackendInUse == EGL ? "EGL" : "OSMesa") << " (glewInit returned " << result
          << ": " << reinterpret_cast<const char*>(glewGetErrorString(result)) << "). " << OrderFix;
    this->ReportGLFailure(cause.str());
    return;
  }
  this->Initialized = true;
  this->GlewInitValid = true; // VTK 9.1 to 9.3 (gone in 9.4)
#endif
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  this->GLVersion = std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
  // errors left by the loading first: glGetError below must be this query's
  // own (a stale one made VTK take the widest hardware line as 1 px)
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
  {
  }
  GLfloat range[2] = { 1.0f, 1.0f };
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  this->MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? range[1] : 1.0f;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::Finalize()
{
  if (this->Context)
  {
    this->MakeCurrent();
    if (this->Initialized)
    {
      this->ReleaseGraphicsResources(this); // needs the GL VTK loaded
    }
    this->DestroyContext();
  }
  this->Initialized = false;
#if !VTKFX_VTK_GLAD
  this->GlewInitValid = false; // VTK 9.1 to 9.3 (gone in 9.4)
#endif
  this->Mapped = 0;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::MakeCurrent()
{
  if (!this->Context)
  {
    return;
  }
  const bool sameContext = this->CurrentContext() == this->Context;
  const bool sameSize = this->BufferSize[0] == std::max(1, this->Size[0]) &&
    this->BufferSize[1] == std::max(1, this->Size[1]);
  if (!sameContext || !sameSize)
  {
    this->BindBuffer();
  }
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::IsCurrent()
{
  return this->Context && this->CurrentContext() == this->Context;
}

//------------------------------------------------------------------------------
int vtkFXOffscreenRenderWindow::SupportsOpenGL()
{
  return 1;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkFXOffscreenRenderWindow::IsDirect()
{
  return 1;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::Render()
{
  this->Initialize();
  if (!this->Context || !this->Initialized || this->GLFailed)
  {
    this->GLFailed = true;
    return; // the error was reported once, when the context was made
  }
  this->MakeCurrent();
  // vtkGenericOpenGLRenderWindow::Render saves and restores an embedding
  // application's GL state; this window owns its context, so skip to VTK's.
  this->vtkOpenGLRenderWindow::Render(); // NOLINT(bugprone-parent-virtual-call): on purpose
}

//------------------------------------------------------------------------------
// Readback: VTK's versions bind framebuffers through vtkOpenGLState, which
// does not exist without a working context.
unsigned char* vtkFXOffscreenRenderWindow::GetPixelData(
  int x, int y, int x2, int y2, int front, int right)
{
  if (this->CanRead())
  {
    return this->Superclass::GetPixelData(x, y, x2, y2, front, right);
  }
  const size_t n = static_cast<size_t>(Pixels(x, y, x2, y2)) * 3;
  auto* data = new unsigned char[n];
  std::memset(data, 0, n);
  return data;
}

int vtkFXOffscreenRenderWindow::GetPixelData(
  int x, int y, int x2, int y2, int front, vtkUnsignedCharArray* data, int right)
{
  if (this->CanRead())
  {
    return this->Superclass::GetPixelData(x, y, x2, y2, front, data, right);
  }
  data->SetNumberOfComponents(3);
  data->SetNumberOfTuples(Pixels(x, y, x2, y2));
  data->Fill(0);
  return 0;
}

float* vtkFXOffscreenRenderWindow::GetRGBAPixelData(
  int x, int y, int x2, int y2, int front, int right)
{
  if (this->CanRead())
  {
    return this->Superclass::GetRGBAPixelData(x, y, x2, y2, front, right);
  }
  const size_t n = static_cast<size_t>(Pixels(x, y, x2, y2)) * 4;
  auto* data = new float[n];
  std::fill(data, data + n, 0.0f);
  return data;
}

int vtkFXOffscreenRenderWindow::GetRGBAPixelData(
  int x, int y, int x2, int y2, int front, vtkFloatArray* data, int right)
{
  if (this->CanRead())
  {
    return this->Superclass::GetRGBAPixelData(x, y, x2, y2, front, data, right);
  }
  data->SetNumberOfComponents(4);
  data->SetNumberOfTuples(Pixels(x, y, x2, y2));
  data->Fill(0);
  return 0;
}

unsigned char* vtkFXOffscreenRenderWindow::GetRGBACharPixelData(
  int x, int y, int x2, int y2, int front, int right)
{
  if (this->CanRead())
  {
    return this->Superclass::GetRGBACharPixelData(x, y, x2, y2, front, right);
  }
  const size_t n = static_cast<size_t>(Pixels(x, y, x2, y2)) * 4;
  auto* data = new unsigned char[n];
  std::memset(data, 0, n);
  return data;
}

int vtkFXOffscreenRenderWindow::GetRGBACharPixelData(
  int x, int y, int x2, int y2, int front, vtkUnsignedCharArray* data, int right)
{
  if (this->CanRead())
  {
    return this->Superclass::GetRGBACharPixelData(x, y, x2, y2, front, data, right);
  }
  data->SetNumberOfComponents(4);
  data->SetNumberOfTuples(Pixels(x, y, x2, y2));
  data->Fill(0);
  return 0;
}

float* vtkFXOffscreenRenderWindow::GetZbufferData(int x1, int y1, int x2, int y2)
{
  if (this->CanRead())
  {
    return this->Superclass::GetZbufferData(x1, y1, x2, y2);
  }
  const size_t n = static_cast<size_t>(Pixels(x1, y1, x2, y2));
  auto* z = new float[n];
  std::fill(z, z + n, 0.0f);
  return z;
}

int vtkFXOffscreenRenderWindow::GetZbufferData(int x1, int y1, int x2, int y2, float* z)
{
  if (this->CanRead())
  {
    return this->Superclass::GetZbufferData(x1, y1, x2, y2, z);
  }
  std::fill(z, z + Pixels(x1, y1, x2, y2), 0.0f);
  return 0;
}

int vtkFXOffscreenRenderWindow::GetZbufferData(
  int x1, int y1, int x2, int y2, vtkFloatArray* buffer)
{
  if (this->CanRead())
  {
    return this->Superclass::GetZbufferData(x1, y1, x2, y2, buffer);
  }
  buffer->SetNumberOfComponents(1);
  buffer->SetNumberOfTuples(Pixels(x1, y1, x2, y2));
  buffer->Fill(0);
  return 0;
}

//------------------------------------------------------------------------------
void* vtkFXOffscreenRenderWindow::CurrentContext() const
{
  if (this->BackendInUse == EGL)
  {
    std::string why;
    const vtkfx::headless::EGL* egl = vtkfx::headless::LoadEGL(why);
    return egl ? egl->GetCurrentContext() : nullptr;
  }
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  return this->BackendInUse == OSMesa ? OSMesaGetCurrentContext() : nullptr;
#else
  return nullptr;
#endif
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::PushContext()
{
  Current previous{ this->CurrentContext(), nullptr, 0, 0 };
  if (previous.Context && this->BackendInUse == EGL)
  {
    std::string why;
    previous.Buffer = vtkfx::headless::LoadEGL(why)->GetCurrentSurface(EGL_DRAW);
  }
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  else if (previous.Context)
  {
    GLint format = 0;
    OSMesaGetColorBuffer(static_cast<OSMesaContext>(previous.Context), &previous.Width,
      &previous.Height, &format, &previous.Buffer);
  }
#endif
  this->ContextStack.push_back(previous);
  this->MakeCurrent();
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::PopContext()
{
  if (this->ContextStack.empty())
  {
    return;
  }
  const Current previous = this->ContextStack.back();
  this->ContextStack.pop_back();
  if (!previous.Context || previous.Context == this->CurrentContext())
  {
    return;
  }
  if (this->BackendInUse == EGL)
  {
    std::string why;
    const vtkfx::headless::EGL* egl = vtkfx::headless::LoadEGL(why);
    egl->MakeCurrent(egl->SharedDisplay, previous.Buffer, previous.Buffer, previous.Context);
    return;
  }
#ifdef VTKFX_HEADLESS_HAS_OSMESA
  OSMesaMakeCurrent(static_cast<OSMesaContext>(previous.Context), previous.Buffer, GL_UNSIGNED_BYTE,
    previous.Width, previous.Height);
  OSMesaPixelStore(OSMESA_Y_UP, 1);
#endif
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::Frame()
{
  // Nothing to swap: VTK's readback reads its own framebuffers.
  this->InvokeEvent(vtkCommand::WindowFrameEvent, nullptr);
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::SetSize(int width, int height)
{
  if (width == this->Size[0] && height == this->Size[1])
  {
    return;
  }
  this->Superclass::SetSize(width, height);
  if (this->Context && this->IsCurrent())
  {
    this->BindBuffer();
  }
}

//------------------------------------------------------------------------------
std::string vtkFXOffscreenRenderWindow::GetGLVersionString()
{
  return this->GLVersion;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << GetBackendAsString(this->Backend) << "\n";
  os << indent << "BackendInUse: "
     << (this->BackendInUse == Auto ? "(none yet)" : GetBackendAsString(this->BackendInUse))
     << "\n";
  os << indent << "HasContext: " << (this->Context ? "yes" : "no") << "\n";
  os << indent << "GLFailed: " << (this->GLFailed ? "yes" : "no") << "\n";
  os << indent << "BufferSize: " << this->BufferSize[0] << "x" << this->BufferSize[1] << "\n";
}
