# The Python package `vtkfx`: VTK's wrappers of vtkfx::Effects and
# vtkfx::Headless (vtk_module_wrap_python, Debian's vtkWrapPython-9.1), the
# command layer's checking and factories (_command), the Pythonic layer
# (vtkfx/*.py), and the vtkfx-python launcher. Documentation/python.md.
#
# Where Debian's /usr/bin/python3 looks: lib/python3/dist-packages under /usr,
# lib/python3.X/dist-packages under any other prefix (site.py's Debian rule).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(vtkfx_python_destination "lib/python3/dist-packages")
else()
  set(vtkfx_python_destination
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
endif()
set(vtkfx_python_dir "${CMAKE_BINARY_DIR}/${vtkfx_python_destination}/vtkfx")

vtk_module_wrap_python(
  MODULES             vtkfx::Effects vtkfx::Headless
  TARGET              vtkfx::python
  WRAPPED_MODULES     vtkfx_wrapped_modules
  PYTHON_PACKAGE      vtkfx
  MODULE_DESTINATION  "${vtkfx_python_destination}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC        OFF
  INSTALL_HEADERS     OFF)

# The command layer, for the Pythonic functions' checking and factories.
Python3_add_library(vtkfx_command MODULE WITH_SOABI vtkfxCommandModule.cxx)
target_link_libraries(vtkfx_command PRIVATE vtkfxRenderCommand vtkfx::Effects
  VTK::WrappingPythonCore VTK::RenderingOpenGL2)
set_target_properties(vtkfx_command PROPERTIES
  OUTPUT_NAME _command
  LIBRARY_OUTPUT_DIRECTORY "${vtkfx_python_dir}"
  INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS vtkfx_command LIBRARY DESTINATION "${vtkfx_python_destination}/vtkfx"
  COMPONENT python)

# The pure-Python files, next to the extensions in the build tree too.
set(vtkfx_python_files __init__.py _layer.py _loading.py)
foreach(file IN LISTS vtkfx_python_files)
  configure_file("vtkfx/${file}" "${vtkfx_python_dir}/${file}" COPYONLY)
  install(FILES "vtkfx/${file}" DESTINATION "${vtkfx_python_destination}/vtkfx" COMPONENT python)
endforeach()

# vtkfx-python: the same relative layout in the build tree and an install
# (bin/, lib/, the package folder), so one script serves both.
set(vtkfx_osmesa_real "")
if(VTKFX_USE_OSMESA)
  get_filename_component(vtkfx_osmesa_real "${VTKFX_OSMESA_LIBRARY}" REALPATH)
endif()
set(VTKFX_PYTHON_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
set(VTKFX_PYTHON_PACKAGES "${vtkfx_python_destination}")
set(VTKFX_PYTHON_OSMESA "${vtkfx_osmesa_real}")
set(VTKFX_PYTHON_HEADLESS "libvtkfxHeadless.so")
configure_file(vtkfx-python.in "${CMAKE_BINARY_DIR}/bin/vtkfx-python" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ
    WORLD_EXECUTE)
install(PROGRAMS "${CMAKE_BINARY_DIR}/bin/vtkfx-python" DESTINATION "${CMAKE_INSTALL_BINDIR}"
  COMPONENT python)
set(VTKFX_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/${vtkfx_python_destination}" PARENT_SCOPE)
