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

# a platform's own baseline (VTKFX_BASELINE_VARIANT): compared with where it exists, written
# when rebaselining there
if(VARIANT AND EXISTS "${VARIANT}")
  set(BASELINE "${VARIANT}")
endif()
if("$ENV{VTKFX_REBASELINE}")
  set(written "${BASELINE}")
  if(VARIANT)
    set(written "${VARIANT}")
  endif()
  get_filename_component(dir "${written}" DIRECTORY)
  file(MAKE_DIRECTORY "${dir}")
  file(COPY_FILE "${RENDERED}" "${written}")
  message(STATUS "baseline written: ${written} -- look at it before you commit it")
  return()
endif()

execute_process(COMMAND "${COMPARE}" "${RENDERED}" "${BASELINE}" ${TOLERANCES} --diff "${DIFF}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "image differs from its baseline (see above)")
endif()
