cmake_minimum_required(VERSION 3.16) # policies for if() on quoted names
# A headless run whose GL cannot be set up: the program must live, exit 1,
# report the cause and the fix once, and leave an earlier output file as it was.
#   -DCOMMAND=<vtkfx-render ...^^> -DOUTPUT=<its --output file>
#   -DENVIRONMENT=<VAR=value^^...> what breaks it (default: VTK's GL libraries
#     preloaded ahead of vtkfxHeadless, as in a process that loaded them first)
#   -DREPORT=<regex> the report, found once; -DPARTS=<regex^^...> it must name
string(REPLACE "^^" ";" COMMAND "${COMMAND}")
if(NOT DEFINED ENVIRONMENT)
  set(ENVIRONMENT "LD_PRELOAD=libGLX.so.0 libOpenGL.so.0")
  set(REPORT "GL calls will not reach the headless context")
  set(PARTS "glXGetProcAddressARB resolves in [^ ]*libGLX^^LD_PRELOAD=^^vtkfx::Headless")
endif()
string(REPLACE "^^" ";" ENVIRONMENT "${ENVIRONMENT}")
string(REPLACE "^^" ";" PARTS "${PARTS}")
file(WRITE "${OUTPUT}" "an earlier output\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${ENVIRONMENT} ${COMMAND}
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
message(STATUS "exit ${rc}; stderr:\n${err}")
if(NOT rc STREQUAL "1")
  message(FATAL_ERROR "expected exit status 1 (a reported GL failure), got '${rc}'")
endif()
string(REGEX MATCHALL "${REPORT}" reports "${err}")
list(LENGTH reports n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected the failure '${REPORT}' reported once, found ${n} times")
endif()
foreach(part IN LISTS PARTS)
  if(NOT err MATCHES "${part}")
    message(FATAL_ERROR "the report does not name '${part}'")
  endif()
endforeach()
file(READ "${OUTPUT}" kept)
if(NOT kept STREQUAL "an earlier output\n")
  message(FATAL_ERROR "the failed run overwrote ${OUTPUT}")
endif()
