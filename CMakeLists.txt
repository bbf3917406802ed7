# vtkfx: effects from the Wikibook "GLSL Programming/Unity" for VTK polydata.
cmake_minimum_required(VERSION 3.16)
# C is needed: Debian's VTK config probes MPI's C interface.
project(vtkfx VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON) # build.tidy reads compile_commands.json
include(GNUInstallDirs) # vtk_module_build wants relative destinations
set(BUILD_SHARED_LIBS ON) # libvtkfxHeadless.so's glXGetProcAddressARB must be seen by executables
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}") # installed tools find vtkfx's libraries

option(VTKFX_BUILD_TESTING "Build the tests" ON)
option(VTKFX_BUILD_EXAMPLES "Build the example pipelines (vtkfx-render is always built)" ON)
option(VTKFX_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(VTKFX_BUILD_VIEWER "Build vtkfx-viewer, the Qt viewer (needs Qt 5 and VTK's GUISupportQt)" ON)
option(VTKFX_BUILD_FUZZERS "Build the libFuzzer programs (needs clang; ./vtkfx fuzz)" OFF)
option(VTKFX_BUILD_PYTHON "Build the Python package vtkfx (needs python3-dev and python3-vtk9)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
# VTK modules beyond the module's own, for the examples, tests and benchmarks.
set(VTKFX_EXTRA_VTK_COMPONENTS
  CommonComputationalGeometry FiltersCore FiltersGeometry FiltersSources FiltersModeling
  FiltersHybrid FiltersGeneral FiltersTexture
  ImagingCore ImagingHybrid IOChemistry IOGeometry IOLegacy IOPLY IOXML IOImage
  ChartsCore InteractionStyle RenderingContext2D RenderingContextOpenGL2 RenderingFreeType
  RenderingUI RenderingLOD)
include(vtkfxDependencies) # VTK components and OSMesa, shared with vtkfx-config.cmake
# The headless window draws through EGL always and through OSMesa where it is found (Mesa
# 25.1 and later have none): Documentation/headless-rendering.md.
if(TARGET vtkfx::OSMesa)
  set(vtkfx_osmesa_default ON)
else()
  set(vtkfx_osmesa_default OFF)
  message(STATUS "vtkfx: no OSMesa (Debian: libosmesa6-dev): the headless window draws through EGL alone")
endif()
option(VTKFX_USE_OSMESA "The headless window's OSMesa backend (OFF: EGL alone, as for a GPU's EGL)"
  ${vtkfx_osmesa_default})
if(VTKFX_USE_OSMESA AND NOT TARGET vtkfx::OSMesa)
  message(FATAL_ERROR "VTKFX_USE_OSMESA: OSMesa not found (Debian: apt-get install libosmesa6-dev)")
endif()
find_path(VTKFX_EGL_INCLUDE_DIR NAMES EGL/egl.h EGL/eglext.h)
if(NOT VTKFX_EGL_INCLUDE_DIR)
  message(FATAL_ERROR "vtkfx::Headless needs the EGL headers (Debian: apt-get install libegl-dev)")
endif()
if(VTKFX_USE_OSMESA)
  set(VTKFX_HEADLESS_BACKENDS "egl;osmesa")
else()
  set(VTKFX_HEADLESS_BACKENDS "egl")
endif()
unset(VTKFX_EXTRA_VTK_COMPONENTS)
include(vtkfxOpenImageIO) # vtkfx::OpenImageIO for image comparison and vtkfx-render
if(VTKFX_BUILD_PYTHON)
  # Debian's /usr/bin/python3, whatever python3 comes first on PATH
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python vtkfx is built for")
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(VTK REQUIRED COMPONENTS WrappingPythonCore Python)
endif()
if(VTKFX_BUILD_VIEWER)
  # Here, not in Applications/Viewer: VTK::GUISupportQt links Qt5::OpenGL, and
  # imported targets are seen only below the folder that found them.
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Test)
  find_package(VTK REQUIRED COMPONENTS GUISupportQt)
endif()

# Three modules: vtkfx::Parameters (the NAME:k=v parser and the description
# types the front ends read), vtkfx::Effects (every effect and pass, for any
# OpenGL window, each with its description) and vtkfx::Headless (the OSMesa
# window; only programs that link it get its GL redirection).
# Documentation/using-vtkfx.md says which to link.
vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Module/Parameters/vtk.module"
                   "${CMAKE_CURRENT_SOURCE_DIR}/Module/Effects/vtk.module"
                   "${CMAKE_CURRENT_SOURCE_DIR}/Module/Headless/vtk.module"
  REQUEST_MODULES  vtkfx::Parameters vtkfx::Effects vtkfx::Headless
  PROVIDES_MODULES vtkfx_modules
  ENABLE_TESTS     OFF) # tests are GoogleTest/ctest, not VTK's harness (see Documentation/testing.md)

set(vtkfx_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/vtkfx")
vtk_module_build(
  MODULES            ${vtkfx_modules}
  PACKAGE            vtkfx
  INSTALL_EXPORT     vtkfx
  INSTALL_HEADERS    ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/vtkfx"
  CMAKE_DESTINATION  "${vtkfx_cmake_destination}"
  VERSION            "${PROJECT_VERSION}"
  SOVERSION          "0"
  ENABLE_WRAPPING    ${VTKFX_BUILD_PYTHON}) # the hierarchy files Python's wrappers read

# The package: usable from the build tree and from an install.
include(CMakePackageConfigHelpers)
foreach(tree IN ITEMS build install)
  if(tree STREQUAL "build")
    set(out "${CMAKE_BINARY_DIR}/${vtkfx_cmake_destination}")
  else()
    set(out "${CMAKE_BINARY_DIR}/CMakeFiles/vtkfx-install")
  endif()
  configure_file(CMake/vtkfx-config.cmake.in "${out}/vtkfx-config.cmake" @ONLY)
  write_basic_package_version_file("${out}/vtkfx-config-version.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  configure_file(CMake/vtkfxDependencies.cmake "${out}/vtkfxDependencies.cmake" COPYONLY)
  configure_file(CMake/vtkfxImageTest.cmake "${out}/vtkfxImageTest.cmake" COPYONLY)
  configure_file(CMake/vtkfxRunImageTest.cmake "${out}/vtkfxRunImageTest.cmake" COPYONLY)
endforeach()
install(FILES
  "${CMAKE_BINARY_DIR}/CMakeFiles/vtkfx-install/vtkfx-config.cmake"
  "${CMAKE_BINARY_DIR}/CMakeFiles/vtkfx-install/vtkfx-config-version.cmake"
  CMake/vtkfxDependencies.cmake
  CMake/vtkfxImageTest.cmake
  CMake/vtkfxRunImageTest.cmake
  DESTINATION "${vtkfx_cmake_destination}" COMPONENT development)

if(VTKFX_BUILD_TESTING)
  enable_testing()
endif()
add_subdirectory(Testing/Support) # image comparison library and vtkfx-compare
add_subdirectory(Data)            # the datasets' generator
add_subdirectory(Applications)    # vtkfx-render and its command layer, vtkfx-viewer
add_subdirectory(Examples)        # the example pipelines, if asked
if(VTKFX_BUILD_PYTHON)
  add_subdirectory(Wrapping/Python) # the vtkfx package and vtkfx-python
endif()
if(VTKFX_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Bench) # before Testing, whose bench test needs the target
endif()
include(vtkfxPackaging) # cpack: the Debian packages (./vtkfx package)
if(VTKFX_BUILD_TESTING)
  add_subdirectory(Testing)
endif()
