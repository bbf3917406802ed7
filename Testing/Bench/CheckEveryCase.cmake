# Runs every vtkfx-bench case in two runs of a frame, untimed (vtkfx-bench
# --smoke: a kept renderer draws again, as in the bench), with the error
# measurements, and checks that each case reached the report: a bench
# that no longer runs (a crash in one case, issue 33) fails the suite.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${BENCH}" --output-dir "${OUT}" --smoke
  RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  string(LENGTH "${log}" length)
  math(EXPR from "${length} - 3000")
  if(from LESS 0)
    set(from 0)
  endif()
  string(SUBSTRING "${log}" ${from} -1 tail)
  message(FATAL_ERROR "vtkfx-bench --smoke failed (${rc}); the end of its output:\n${tail}")
endif()
if(NOT log MATCHES "vtkfx-bench: ([0-9]+) cases, each built and drawn in two runs")
  message(FATAL_ERROR "vtkfx-bench --smoke did not say how many cases it runs:\n${log}")
endif()
set(cases ${CMAKE_MATCH_1})
if(cases LESS 295) # 295 when this test was written: a lost scene shows here
  message(FATAL_ERROR "vtkfx-bench --smoke ran only ${cases} cases")
endif()
file(STRINGS "${OUT}/results.csv" rows)
list(LENGTH rows n)
math(EXPR expected "${cases} + 1") # and the header
if(NOT n EQUAL expected)
  message(FATAL_ERROR "results.csv has ${n} lines, expected ${expected} (a case that did not report)")
endif()
# the progress line reached the last case
if(NOT log MATCHES "vtkfx-bench: case ${cases} of ${cases} ")
  message(FATAL_ERROR "the progress line never reached case ${cases} of ${cases}")
endif()
