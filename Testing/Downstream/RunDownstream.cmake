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
