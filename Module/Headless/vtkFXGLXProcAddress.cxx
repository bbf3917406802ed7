// Debian's VTK 9.1 uses the system GLEW, a GLX build: glewInit looks every GL
// entry point up through glXGetProcAddressARB. Without an X display those
// lookups return GLVND stubs that never reach a headless context, VTK logs
// "GLEW could not be initialized" and the first render crashes. These
// definitions take the lookups to the process's headless backend instead
// (eglGetProcAddress or OSMesaGetProcAddress, vtkFXHeadlessBackend). They win
// over libGLX's because libvtkfxHeadless is a direct dependency of the
// executable (vtkFXOffscreenRenderWindow checks at run time that they did
// win, and says so if not).
//
// They also break GLX for the whole process: that is why they live in
// vtkfx::Headless and never in vtkfx::Effects.
//
// Not needed (and not used) where VTK has native OSMesa or EGL support, and left out from
// VTK 9.4 (glad): glad never looks glXGetProcAddressARB up by name, and these definitions would
// still break GLX.
#include "vtkfxOpenGL.h" // VTKFX_VTK_GLAD

#if !VTKFX_VTK_GLAD
#include "vtkFXHeadlessBackend.h" // where the lookups go

extern "C"
{
  using vtkfxProc = void (*)();

  __attribute__((visibility("default"))) vtkfxProc glXGetProcAddressARB(const unsigned char* name)
  {
    return reinterpret_cast<vtkfxProc>(
      vtkfx::headless::ProcAddress(reinterpret_cast<const char*>(name)));
  }

  __attribute__((visibility("default"))) vtkfxProc glXGetProcAddress(const unsigned char* name)
  {
    return glXGetProcAddressARB(name);
  }
}
#endif
