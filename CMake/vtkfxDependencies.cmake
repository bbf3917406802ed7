# What vtkfx's modules need, found the same way by vtkfx's own build and by
# downstream projects through vtkfx-config.cmake.
#
# find_package(VTK) must name its components: without them Debian's VTK 9.1
# fails on its missing Qt5 development files.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel RenderingCore RenderingOpenGL2
  ${VTKFX_EXTRA_VTK_COMPONENTS})

# vtkfx::Headless only: Debian's VTK is built for X only, so the headless
# window draws through OSMesa. vtkfx::Effects does not need it.
if(NOT TARGET vtkfx::OSMesa)
  find_library(VTKFX_OSMESA_LIBRARY NAMES OSMesa)
  find_path(VTKFX_OSMESA_INCLUDE_DIR NAMES GL/osmesa.h)
  if(VTKFX_OSMESA_LIBRARY AND VTKFX_OSMESA_INCLUDE_DIR)
    add_library(vtkfx::OSMesa UNKNOWN IMPORTED)
    set_target_properties(vtkfx::OSMesa PROPERTIES
      IMPORTED_LOCATION "${VTKFX_OSMESA_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${VTKFX_OSMESA_INCLUDE_DIR}")
  endif()
endif()
