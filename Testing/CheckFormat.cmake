cmake_minimum_required(VERSION 3.16)
# Every C++ file of the project is laid out as .clang-format says (clang-format
# from Debian, which ./vtkfx setup installs). Fails naming the files to format.
find_program(CLANG_FORMAT NAMES clang-format-14 clang-format REQUIRED)
file(GLOB_RECURSE files LIST_DIRECTORIES false
  "${SOURCE}/Module/*.h" "${SOURCE}/Module/*.cxx" "${SOURCE}/Applications/*.h"
  "${SOURCE}/Applications/*.cxx" "${SOURCE}/Examples/*.h" "${SOURCE}/Examples/*.cxx"
  "${SOURCE}/Testing/*.h" "${SOURCE}/Testing/*.cxx" "${SOURCE}/Wrapping/*.h" "${SOURCE}/Wrapping/*.cxx"
  "${SOURCE}/Data/*.h" "${SOURCE}/Data/*.cxx" "${SOURCE}/Plugin/*.h" "${SOURCE}/Plugin/*.cxx")
set(unformatted)
foreach(file IN LISTS files)
  execute_process(COMMAND "${CLANG_FORMAT}" --dry-run --Werror "--style=file:${SOURCE}/.clang-format"
    "${file}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    file(RELATIVE_PATH name "${SOURCE}" "${file}")
    list(APPEND unformatted "${name}")
  endif()
endforeach()
list(LENGTH files checked)
if(unformatted)
  list(JOIN unformatted "\n  " names)
  message(FATAL_ERROR "not laid out as .clang-format says (clang-format -i them):\n  ${names}")
endif()
message(STATUS "${checked} files laid out as .clang-format says")
