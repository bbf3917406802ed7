# Every public header of Module/ compiles on its own, first in its translation
# unit, as VTK's wrappers and a user who includes it first need: one generated
# source per header, compiled as part of the build.
file(GLOB vtkfx_public_headers CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/Module/Effects/vtkFX*.h" "${PROJECT_SOURCE_DIR}/Module/Effects/vtkfx*.h"
  "${PROJECT_SOURCE_DIR}/Module/Parameters/vtkfx*.h" "${PROJECT_SOURCE_DIR}/Module/Headless/vtkFX*.h")
list(FILTER vtkfx_public_headers EXCLUDE REGEX "vtkFX(RenderTarget|TranslucentTargets)\\.h$") # private
set(vtkfx_header_sources)
foreach(header IN LISTS vtkfx_public_headers)
  get_filename_component(name "${header}" NAME_WE)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/HeaderAlone/${name}.cxx")
  file(CONFIGURE OUTPUT "${source}" CONTENT "#include \"${name}.h\" // alone, first\n")
  list(APPEND vtkfx_header_sources "${source}")
endforeach()
add_library(vtkfx-headers-alone OBJECT ${vtkfx_header_sources})
target_link_libraries(vtkfx-headers-alone PRIVATE vtkfx::Effects vtkfx::Headless)
