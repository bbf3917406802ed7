# vtkfx::Headless: the headless window (EGL, and OSMesa where found) and the GL
# lookup redirection that makes it work with Debian's X-only VTK 9.1
# (Documentation/headless-rendering.md).
# Only programs that link this library get that redirection.
vtk_module_add_module(vtkfx::Headless
  CLASSES vtkFXOffscreenRenderWindow
  SOURCES vtkFXGLXProcAddress.cxx vtkFXHeadlessBackend.cxx
  PRIVATE_HEADERS vtkFXHeadlessBackend.h)
# GLEW or glad, by VTK's version: Effects' vtkfxOpenGL.h, the one place that decides (VTK 9.1 to
# 9.3 bring VTK::glew through VTK::RenderingOpenGL2, 9.4+ VTK::glad).
vtk_module_include(vtkfx::Headless PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../Effects")
# EGL: libEGL.so.1 is loaded at run time (vtkFXHeadlessBackend.cxx); only its headers here.
vtk_module_include(vtkfx::Headless PRIVATE "${VTKFX_EGL_INCLUDE_DIR}")
vtk_module_link(vtkfx::Headless PRIVATE ${CMAKE_DL_LIBS})
if(NOT VTKFX_USE_OSMESA)
  # EGL alone: VTK's GL 1.x calls go to GLVND's libOpenGL/libGL, which dispatch to the
  # context any EGL (a GPU's included) made current; libvtkfxHeadless first in every
  # executable, so that its glXGetProcAddressARB wins over libGL's.
  vtk_module_link_options(vtkfx::Headless INTERFACE
    "SHELL:-Wl,--push-state,--no-as-needed $<TARGET_FILE:vtkfx::Headless> -Wl,--pop-state")
  return()
endif()
vtk_module_definitions(vtkfx::Headless PRIVATE VTKFX_HEADLESS_HAS_OSMESA)
vtk_module_link(vtkfx::Headless PRIVATE vtkfx::OSMesa)
# VTK calls GL 1.x entry points (glClear, glEnable, ...) directly; they reach
# OSMesa only if libOSMesa comes before libOpenGL/libGL in the executable's
# symbol lookup order. A link option is placed before every library on the
# link line, so each executable that links vtkfx::Headless gets libOSMesa first.
vtk_module_link_options(vtkfx::Headless INTERFACE
  "SHELL:-Wl,--push-state,--no-as-needed $<TARGET_FILE:vtkfx::OSMesa> -Wl,--pop-state")
