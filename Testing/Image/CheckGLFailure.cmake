cmake_minimum_required(VERSION 3.16) # policies for if() on quoted names
# A headless run whose GL lookups cannot reach OSMesa (VTK's GL libraries
# preloaded ahead of vtkfxHeadless, as in a process that loaded them first):
# the program must live, exit 1, report the cause and the fix once, and leave
# an earlier output file as it was.
#   -DCOMMAND=<vtkfx-render ...^^> -DOUTPUT=<its --output file>
string(REPLACE "^^" ";" COMMAND "${COMMAND}")
file(WRITE "${OUTPUT}" "an earlier output\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E env "LD_PRELOAD=libGLX.so.0 libOpenGL.so.0" ${COMMAND}
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
message(STATUS "exit ${rc}; stderr:\n${err}")
if(NOT rc STREQUAL "1")
  message(FATAL_ERROR "expected exit status 1 (a reported GL failure), got '${rc}'")
endif()
string(REGEX MATCHALL "GL calls will not reach OSMesa" reports "${err}")
list(LENGTH reports n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected the failure reported once, found ${n} times")
endif()
foreach(part "glXGetProcAddressARB resolves in [^ ]*libGLX" "LD_PRELOAD=" "vtkfx::Headless")
  if(NOT err MATCHES "${part}")
    message(FATAL_ERROR "the report does not name '${part}'")
  endif()
endforeach()
file(READ "${OUTPUT}" kept)
if(NOT kept STREQUAL "an earlier output\n")
  message(FATAL_ERROR "the failed run overwrote ${OUTPUT}")
endif()
