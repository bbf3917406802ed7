cmake_minimum_required(VERSION 3.16) # policies for if() on quoted names
# Configures vtkfx with each documented combination of its build options
# (README, Documentation/testing.md); generation fails on a target one option
# removed and another still names.
set(combinations
  "-DVTKFX_BUILD_EXAMPLES=OFF"
  "-DVTKFX_BUILD_BENCHMARKS=OFF"
  "-DVTKFX_BUILD_TESTING=OFF"
  "-DVTKFX_USE_OSMESA=OFF"
  "-DVTKFX_BUILD_EXAMPLES=OFF^^-DVTKFX_BUILD_BENCHMARKS=OFF"
  "-DVTKFX_BUILD_EXAMPLES=OFF^^-DVTKFX_BUILD_TESTING=OFF^^-DVTKFX_BUILD_BENCHMARKS=OFF")
set(i 0)
foreach(combination IN LISTS combinations)
  string(REPLACE "^^" ";" options "${combination}")
  set(dir "${WORK}/${i}")
  file(REMOVE_RECURSE "${dir}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${dir}" ${options}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring with ${options} failed:\n${out}")
  endif()
  message(STATUS "configures: ${options}")
  file(REMOVE_RECURSE "${dir}")
  math(EXPR i "${i} + 1")
endforeach()
