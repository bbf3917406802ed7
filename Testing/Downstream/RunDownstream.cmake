# Builds Testing/Downstream/project against a vtkfx package and runs it.
#   -DVTKFX_BUILD=<vtkfx build dir> -DWORK=<scratch dir> -DMODE=install|build-tree
#   -DXVFB_RUN=<the suite's Xvfb launcher, ^^-separated> for the on-screen program
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
if(MODE STREQUAL "install")
  execute_process(COMMAND "${CMAKE_COMMAND}" --install "${VTKFX_BUILD}" --prefix "${WORK}/prefix"
    RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed (${rc})")
  endif()
  set(package_dir "${WORK}/prefix/lib/cmake/vtkfx")
else()
  set(package_dir "${VTKFX_BUILD}/lib/cmake/vtkfx")
endif()
if(NOT EXISTS "${package_dir}/vtkfx-config.cmake")
  message(FATAL_ERROR "no vtkfx-config.cmake in ${package_dir}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_CURRENT_LIST_DIR}/project"
  -B "${WORK}/build" "-Dvtkfx_DIR=${package_dir}" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the downstream project failed:\n${out}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK}/build"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the downstream project failed:\n${out}")
endif()
string(REPLACE "^^" ";" XVFB_RUN "${XVFB_RUN}")
foreach(program downstream_headless downstream_headless_vtk_first downstream_onscreen)
  set(launcher)
  if(program STREQUAL "downstream_onscreen")
    set(launcher ${XVFB_RUN})
  endif()
  execute_process(COMMAND ${launcher} "${WORK}/build/${program}" RESULT_VARIABLE rc
    OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message(STATUS "${program}: ${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${program} rendered a wrong picture or failed (${rc}):\n${out}")
  endif()
endforeach()

# The installed Python package and launcher: relocated (RPATH) and found
# under the prefix, headless whatever the import order.
if(MODE STREQUAL "install" AND EXISTS "${WORK}/prefix/bin/vtkfx-python")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=PYTHONPATH
      "${WORK}/prefix/bin/vtkfx-python" -c
      "import vtkmodules.vtkRenderingOpenGL2, vtkfx; w = vtkfx.headless_window(8, 8); w.Render(); print(vtkfx.__file__, w.GetGLFailed())"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "installed vtkfx-python: ${out}${err}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^${WORK}/prefix/lib/python3[.0-9]*/dist-packages/vtkfx/__init__.py False")
    message(FATAL_ERROR "the installed Python package does not import and render from ${WORK}/prefix")
  endif()
endif()
