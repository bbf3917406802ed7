cmake_minimum_required(VERSION 3.16) # policies for if() on quoted names
# Runs PLAIN and WITH_FX (through LAUNCHER) and checks that WITH_FX really
# loads libvtkfxEffects, PLAIN does not, and their pictures are identical.
string(REPLACE "^^" ";" LAUNCHER "${LAUNCHER}")
file(MAKE_DIRECTORY "${OUT}")
foreach(program PLAIN WITH_FX)
  execute_process(COMMAND ${LAUNCHER} env LD_DEBUG=files "${${program}}" "${OUT}/${program}.png"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE loaded)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${program}} failed (${rc}):\n${out}")
  endif()
  string(FIND "${loaded}" "libvtkfxEffects" at)
  if(program STREQUAL "WITH_FX" AND at EQUAL -1)
    message(FATAL_ERROR "${${program}} did not load libvtkfxEffects: the comparison would prove nothing")
  elseif(program STREQUAL "PLAIN" AND NOT at EQUAL -1)
    message(FATAL_ERROR "${${program}} loads libvtkfxEffects but should not")
  endif()
  message(STATUS "${program}: ${out}")
endforeach()
execute_process(COMMAND "${COMPARE}" "${OUT}/PLAIN.png" "${OUT}/WITH_FX.png"
  --pixel-tolerance 0 --max-bad-pixels 0 --diff "${OUT}/diff.png" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "linking vtkfx::Effects changed the host's picture")
endif()
