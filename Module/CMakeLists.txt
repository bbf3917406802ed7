set(classes
  vtkFXCutawayEffect
  vtkFXEffect
  vtkFXEffectStack
  vtkFXFloatCapturePass
  vtkFXOffscreenRenderWindow
  vtkFXOrderIndependentPass
  vtkFXOutlinePass
  vtkFXPolyDataMapper
  vtkFXShaderCode
  vtkFXSilhouetteEffect
  vtkFXToonEffect
  vtkFXTwoSidedLightingEffect)

# GLSL lives in glsl/*.glsl and is embedded as C strings at build time, the way
# VTK embeds its own templates.
file(GLOB vtkfx_glsl_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/glsl/*.glsl")
set(glsl_sources)
set(glsl_headers)
foreach(glsl IN LISTS vtkfx_glsl_files)
  vtk_encode_string(
    INPUT         "${glsl}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND glsl_sources "${source}")
  list(APPEND glsl_headers "${header}")
endforeach()

vtk_module_add_module(vtkfx::Effects
  CLASSES ${classes}
  SOURCES vtkFXGLXProcAddress.cxx vtkFXRenderTarget.cxx ${glsl_sources}
  PRIVATE_HEADERS vtkFXRenderTarget.h ${glsl_headers})

vtk_module_link(vtkfx::Effects PRIVATE vtkfx::OSMesa ${CMAKE_DL_LIBS})
# VTK calls GL 1.x entry points (glClear, glEnable, ...) directly; they reach
# OSMesa only if libOSMesa comes before libOpenGL/libGL in the executable's
# symbol lookup order. A link option is placed before every library on the
# link line, so each executable that links vtkfx::Effects needs libOSMesa first.
vtk_module_link_options(vtkfx::Effects INTERFACE
  "SHELL:-Wl,--push-state,--no-as-needed $<TARGET_FILE:vtkfx::OSMesa> -Wl,--pop-state")
