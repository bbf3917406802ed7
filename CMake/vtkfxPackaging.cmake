# Debian packages of vtkfx (./vtkfx package; Documentation/packages.md), made by CPack's DEB
# generator from the install rules, for the Debian release the build runs on:
#   vtkfx      the libraries (vtkfx::Parameters, Effects, Headless), vtkfx-render, vtkfx-render-x,
#              vtkfx-viewer, vtkfx-compare, the Python package for Debian's python3 and the
#              vtkfx-python launcher (install components runtime, python, tools);
#   vtkfx-dev  the headers and the CMake package: find_package(vtkfx COMPONENTS Effects
#              Headless) from /usr (component development).
# The library dependencies are dpkg-shlibdeps' (CPACK_DEBIAN_PACKAGE_SHLIBDEPS) from what the
# programs and libraries link; the few written here are what no ELF file names, each with why.
set(CPACK_PACKAGE_NAME vtkfx)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "effects of the Wikibook GLSL Programming/Unity for VTK polydata rendering")
include("${CMAKE_CURRENT_LIST_DIR}/vtkfxDebianPackage.cmake") # what the packages share

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
set(CPACK_COMPONENTS_ALL runtime python tools development)
foreach(component IN ITEMS runtime python tools)
  string(TOUPPER "${component}" upper)
  set(CPACK_COMPONENT_${upper}_GROUP vtkfx)
endforeach()
set(CPACK_COMPONENT_DEVELOPMENT_GROUP vtkfx-dev)
set(CPACK_COMPONENT_GROUP_VTKFX_DESCRIPTION
  "vtkfx's effects and passes for VTK ${VTK_VERSION}, its tools and its Python package\n"
  "Silhouettes, toon shading, cutaways, two-sided lighting, order-independent translucency\n"
  "and more for the actors of VTK applications; vtkfx-render and vtkfx-viewer; the vtkfx\n"
  "package for Debian's python3.")
set(CPACK_COMPONENT_GROUP_VTKFX-DEV_DESCRIPTION
  "vtkfx's headers and CMake package\n"
  "find_package(vtkfx COMPONENTS Effects Headless) for applications built against VTK ${VTK_VERSION}.")
set(CPACK_DEBIAN_VTKFX_PACKAGE_NAME vtkfx)
set(CPACK_DEBIAN_VTKFX-DEV_PACKAGE_NAME vtkfx-dev)
set(CPACK_DEBIAN_VTKFX_PACKAGE_SHLIBDEPS ON)
set(vtkfx_package_version "${CPACK_PACKAGE_VERSION}-${CPACK_DEBIAN_PACKAGE_RELEASE}")
set(vtkfx_runtime_depends "")
if(VTKFX_BUILD_PYTHON)
  # `import vtkfx` imports vtkmodules (python3-vtk9: Python modules, not linked), and the
  # extension modules are built for this python3 only
  math(EXPR vtkfx_python_next "${Python3_VERSION_MINOR} + 1")
  set(vtkfx_runtime_depends "python3-vtk9, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${vtkfx_python_next})")
endif()
set(CPACK_DEBIAN_VTKFX_PACKAGE_DEPENDS "${vtkfx_runtime_depends}")
# libEGL is loaded at run time (vtkFXHeadlessBackend: dlopen), so no ELF file names it; Mesa's
# EGL gives the surfaceless display on a machine without a GPU's own EGL
set(CPACK_DEBIAN_VTKFX_PACKAGE_RECOMMENDS "libegl1, libegl-mesa0")
# vtkfx-dev: the CMake package finds VTK's (vtkfxDependencies.cmake) and, where the Headless
# module was built with OSMesa, OSMesa's library (its link options put libOSMesa first); the
# public headers include neither EGL's nor OSMesa's. The libraries are vtkfx's own, same build.
set(vtkfx_dev_depends "vtkfx (= ${vtkfx_package_version}), libvtk9-dev")
if(VTKFX_USE_OSMESA)
  string(APPEND vtkfx_dev_depends ", libosmesa6-dev")
endif()
set(CPACK_DEBIAN_VTKFX-DEV_PACKAGE_DEPENDS "${vtkfx_dev_depends}")
include(CPack)
