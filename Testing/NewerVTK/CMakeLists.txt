# Compiles vtkfx's modules (Module/Parameters, Effects, Headless) against another VTK, to see
# what a newer VTK breaks (Documentation/platforms.md#newer-vtk). Not part of the build or CI:
#   Testing/NewerVTK/compile.sh VTK_BUILD_OR_INSTALL_DIR [WORK]
# Each source is compiled alone (object libraries: nothing is linked, so VTK's libraries need
# not be built, only its headers configured and generated); the report is the compiler's.
cmake_minimum_required(VERSION 3.16)
project(vtkfxNewerVTK C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore
  RenderingCore RenderingOpenGL2)
message(STATUS "vtkfx against VTK ${VTK_VERSION} (${VTK_DIR})")
set(source "${CMAKE_CURRENT_SOURCE_DIR}/../../Module")
# the GLSL embedded as vtkfx's build does (vtk_encode_string, VTK's own)
file(GLOB glsl_files "${source}/Effects/glsl/*.glsl")
set(glsl_sources)
foreach(glsl IN LISTS glsl_files)
  vtk_encode_string(INPUT "${glsl}" HEADER_OUTPUT header SOURCE_OUTPUT generated)
  list(APPEND glsl_sources "${generated}")
endforeach()
# the modules' export headers, as vtk_module_build writes them, for a static object library
foreach(module IN ITEMS Parameters Effects Headless)
  string(TOUPPER "${module}" upper)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/vtkfx${module}Module.h"
    "#ifndef vtkfx${module}Module_h\n#define vtkfx${module}Module_h\n"
    "#define VTKFX${upper}_EXPORT\n#define VTKFX${upper}_NO_EXPORT\n#endif\n")
endforeach()
find_path(osmesa_include NAMES GL/osmesa.h)
find_path(VTKFX_EGL_INCLUDE_DIR NAMES EGL/egl.h)
foreach(module IN ITEMS Parameters Effects Headless)
  file(GLOB sources "${source}/${module}/*.cxx")
  if(module STREQUAL "Effects")
    list(APPEND sources ${glsl_sources})
  endif()
  add_library(${module} OBJECT ${sources})
  target_include_directories(${module} PRIVATE "${CMAKE_CURRENT_BINARY_DIR}" "${VTKFX_EGL_INCLUDE_DIR}"
    "${source}/Parameters" "${source}/Effects" "${source}/Headless")
  target_link_libraries(${module} PRIVATE VTK::CommonCore VTK::CommonDataModel
    VTK::CommonExecutionModel VTK::FiltersCore VTK::RenderingCore VTK::RenderingOpenGL2)
  if(module STREQUAL "Headless" AND osmesa_include)
    target_compile_definitions(${module} PRIVATE VTKFX_HEADLESS_HAS_OSMESA)
    target_include_directories(${module} PRIVATE "${osmesa_include}")
  endif()
endforeach()

# With -DVTKFX_NEWER_VTK_RUN=ON (compile.sh VTK_DIR WORK run), against a VTK whose libraries are
# built: vtkfx-newer-vtk-run draws every effect in that VTK's own window (Headless is left out).
option(VTKFX_NEWER_VTK_RUN "link and run the effects against this VTK" OFF)
if(VTKFX_NEWER_VTK_RUN)
  find_package(VTK REQUIRED COMPONENTS FiltersSources)
  add_executable(vtkfx-newer-vtk-run vtkfx-newer-vtk-run.cxx)
  target_include_directories(vtkfx-newer-vtk-run PRIVATE "${CMAKE_CURRENT_BINARY_DIR}"
    "${source}/Parameters" "${source}/Effects")
  target_link_libraries(vtkfx-newer-vtk-run PRIVATE Parameters Effects VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersSources
    VTK::RenderingCore VTK::RenderingOpenGL2)
  # GL 1.1 names (glGetTexImage): VTK 9.1 to 9.3's GLEW leaves them to the GL library, which
  # VTK::RenderingOpenGL2 links privately; 9.4's glad loads every name at run time
  find_package(OpenGL)
  if(TARGET OpenGL::OpenGL)
    target_link_libraries(vtkfx-newer-vtk-run PRIVATE OpenGL::OpenGL)
  elseif(TARGET OpenGL::GL)
    target_link_libraries(vtkfx-newer-vtk-run PRIVATE OpenGL::GL)
  endif()
  vtk_module_autoinit(TARGETS vtkfx-newer-vtk-run MODULES VTK::RenderingOpenGL2)
endif()
