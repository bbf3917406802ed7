#include "vtkFXOffscreenRenderWindow.h"

#include "vtkCommand.h"                    // WindowFrameEvent
#include "vtkObjectFactory.h"              // for vtkStandardNewMacro
#include "vtkRenderingOpenGLConfigure.h"   // for VTK_OPENGL_HAS_OSMESA / _EGL
#include "vtk_glew.h"                      // GLEW before GL/osmesa.h, or gl.h errors

#ifndef GLAPI
#define GLAPI extern // glew.h undefines it; osmesa.h needs it
#endif
#include <GL/osmesa.h> // the context

#include <dlfcn.h> // dladdr/dlsym for the symbol-order check

#include <algorithm> // std::max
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
    report << "glClear resolves in " << clearLib
           << ", not libOSMesa: put libOSMesa before libOpenGL/libGL on the link line "
              "(linking vtkfx::Effects does this through its link options). ";
  }
  const std::string procLib = LibraryDefining("glXGetProcAddressARB");
  if (procLib.find("vtkfxEffects") == std::string::npos)
  {
    report << "glXGetProcAddressARB resolves in " << procLib
           << ", not libvtkfxEffects: link vtkfx::Effects before VTK's OpenGL libraries.";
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
      vtkErrorMacro(<< "GL calls will not reach OSMesa: " << why);
      return false;
    }
  }
  const int attributes[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
    OSMESA_STENCIL_BITS, 8, OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 2, 0 };
  this->Context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!this->Context)
  {
    vtkErrorMacro(<< "OSMesaCreateContextAttribs failed to make a 3.2 core context");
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
    vtkErrorMacro(<< "OSMesaMakeCurrent failed for a " << width << "x" << height << " buffer");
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
void vtkFXOffscreenRenderWindow::Initialize()
{
  if (this->Context)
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
    vtkErrorMacro(<< "GLEW could not load OpenGL 3.2 through OSMesa (glewInit returned "
                  << result << ": " << reinterpret_cast<const char*>(glewGetErrorString(result))
                  << ")");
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
    this->ReleaseGraphicsResources(this);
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
  if (!this->Context || !this->Initialized)
  {
    return; // the error was reported when the context was made
  }
  this->MakeCurrent();
  // vtkGenericOpenGLRenderWindow::Render saves and restores an embedding
  // application's GL state; this window owns its context, so skip to VTK's.
  this->vtkOpenGLRenderWindow::Render();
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
  os << indent << "BufferSize: " << this->BufferSize[0] << "x" << this->BufferSize[1] << "\n";
}
