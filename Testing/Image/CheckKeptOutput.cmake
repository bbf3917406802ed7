cmake_minimum_required(VERSION 3.16) # policies for if() on quoted names
# Runs COMMAND with OUTPUT holding an earlier file: the exit status must be
# EXPECT_RC, stderr one line matching EXPECT_REGEX, and OUTPUT unchanged.
string(REPLACE "^^" ";" COMMAND "${COMMAND}")
file(WRITE "${OUTPUT}" "an earlier output\n")
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
string(REGEX REPLACE "\n$" "" err "${err}")
message(STATUS "exit ${rc}: ${err}")
if(NOT rc STREQUAL EXPECT_RC OR err MATCHES "\n" OR NOT err MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "expected exit ${EXPECT_RC} and one line matching '${EXPECT_REGEX}'")
endif()
file(READ "${OUTPUT}" kept)
if(NOT kept STREQUAL "an earlier output\n")
  message(FATAL_ERROR "the failed run changed ${OUTPUT}")
endif()
