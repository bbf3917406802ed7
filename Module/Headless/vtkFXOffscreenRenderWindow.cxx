#include "vtkFXOffscreenRenderWindow.h"

#include "vtkCommand.h"                  // WindowFrameEvent
#include "vtkFloatArray.h"               // readback without a context
#include "vtkObjectFactory.h"            // for vtkStandardNewMacro
#include "vtkRenderingOpenGLConfigure.h" // for VTK_OPENGL_HAS_OSMESA / _EGL
#include "vtkUnsignedCharArray.h"        // readback without a context
#include "vtk_glew.h"                    // GLEW before GL/osmesa.h, or gl.h errors

#ifndef GLAPI
#define GLAPI extern // glew.h undefines it; osmesa.h needs it
#endif
#include <GL/osmesa.h> // the context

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
  this->SetWindowName("vtkfx (OSMesa)");
  // the window reports its own context state; no observers are needed
  this->SetIsDirect(1);
  this->SetSupportsOpenGL(1);
}

//------------------------------------------------------------------------------
vtkFXOffscreenRenderWindow::~vtkFXOffscreenRenderWindow()
{
  this->Finalize();
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkFXOffscreenRenderWindow::NewHeadless()
{
#if defined(VTK_OPENGL_HAS_OSMESA) || defined(VTK_OPENGL_HAS_EGL)
  vtkRenderWindow* window = vtkRenderWindow::New();
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  return window;
#else
  return vtkFXOffscreenRenderWindow::New();
#endif
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::CheckSymbolOrder(std::string& why)
{
  std::ostringstream report;
  const std::string clearLib = LibraryDefining("glClear");
  if (clearLib.find("OSMesa") == std::string::npos)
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
      this->ReportGLFailure("GL calls will not reach OSMesa: " + why);
      return false;
    }
  }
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
  return this->BindBuffer();
}

//------------------------------------------------------------------------------
bool vtkFXOffscreenRenderWindow::BindBuffer()
{
  const int width = std::max(1, this->Size[0]);
  const int height = std::max(1, this->Size[1]);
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
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::DestroyContext()
{
  if (this->Context)
  {
    OSMesaDestroyContext(static_cast<OSMesaContext>(this->Context));
    this->Context = nullptr;
  }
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
  // OSMesa draws into a single-buffered default framebuffer.
  this->SetFrontLeftBuffer(GL_FRONT_LEFT);
  this->SetFrontRightBuffer(GL_FRONT_LEFT);
  this->SetBackLeftBuffer(GL_FRONT_LEFT);
  this->SetBackRightBuffer(GL_FRONT_LEFT);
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
  const GLenum result = glewInit();
  // 3 and 4 come from glxewInit, after every GL entry point has been loaded.
  const bool glLoaded = result == GLEW_OK || result == GLEW_ERROR_GLX_VERSION_11_ONLY ||
    result == GLEW_ERROR_NO_GLX_DISPLAY;
  if (!glLoaded || !GLEW_VERSION_3_2)
  {
    std::ostringstream cause;
    cause << "GLEW could not load OpenGL 3.2 through OSMesa (glewInit returned " << result << ": "
          << reinterpret_cast<const char*>(glewGetErrorString(result)) << "). " << OrderFix;
    this->ReportGLFailure(cause.str());
    return;
  }
  this->Initialized = true;
  this->GlewInitValid = true;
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
  this->GlewInitValid = false;
  this->Mapped = 0;
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::MakeCurrent()
{
  if (!this->Context)
  {
    return;
  }
  const bool sameContext = OSMesaGetCurrentContext() == this->Context;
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
  return this->Context && OSMesaGetCurrentContext() == this->Context;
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
void vtkFXOffscreenRenderWindow::PushContext()
{
  Current previous{ OSMesaGetCurrentContext(), nullptr, 0, 0 };
  if (previous.Context)
  {
    GLint format = 0;
    OSMesaGetColorBuffer(static_cast<OSMesaContext>(previous.Context), &previous.Width,
      &previous.Height, &format, &previous.Buffer);
  }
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
  if (previous.Context && previous.Context != OSMesaGetCurrentContext())
  {
    OSMesaMakeCurrent(static_cast<OSMesaContext>(previous.Context), previous.Buffer,
      GL_UNSIGNED_BYTE, previous.Width, previous.Height);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
  }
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
  if (!this->Context || !this->Initialized)
  {
    return std::string();
  }
  this->MakeCurrent();
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
}

//------------------------------------------------------------------------------
void vtkFXOffscreenRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HasContext: " << (this->Context ? "yes" : "no") << "\n";
  os << indent << "GLFailed: " << (this->GLFailed ? "yes" : "no") << "\n";
  os << indent << "BufferSize: " << this->BufferSize[0] << "x" << this->BufferSize[1] << "\n";
}
