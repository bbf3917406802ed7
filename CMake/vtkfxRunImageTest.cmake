# Runs one image test (see vtkfxImageTest.cmake): render, then compare with the
# baseline, or replace the baseline when VTKFX_REBASELINE is set.
string(REPLACE "^^" ";" COMMAND "${COMMAND}")
string(REPLACE "^^" ";" TOLERANCES "${TOLERANCES}")
get_filename_component(dir "${RENDERED}" DIRECTORY)
file(MAKE_DIRECTORY "${dir}")
file(REMOVE "${RENDERED}" "${DIFF}")

if(NOT OUTPUT_OPTION)
  set(OUTPUT_OPTION --output)
endif()
execute_process(COMMAND ${COMMAND} ${OUTPUT_OPTION} "${RENDERED}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the render command failed (${rc}): ${COMMAND}")
endif()
if(NOT EXISTS "${RENDERED}")
  message(FATAL_ERROR "the render command wrote no image: ${COMMAND}")
endif()

if("$ENV{VTKFX_REBASELINE}")
  if(NOT REBASELINE_TO) # a test made by an earlier vtkfxImageTest.cmake
    set(REBASELINE_TO "${BASELINE}")
  endif()
  get_filename_component(dir "${REBASELINE_TO}" DIRECTORY)
  file(MAKE_DIRECTORY "${dir}")
  file(COPY_FILE "${RENDERED}" "${REBASELINE_TO}")
  message(STATUS "baseline written: ${REBASELINE_TO} -- look at it before you commit it")
  return()
endif()

execute_process(COMMAND "${COMPARE}" "${RENDERED}" "${BASELINE}" ${TOLERANCES} --diff "${DIFF}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "image differs from its baseline (see above)")
endif()
