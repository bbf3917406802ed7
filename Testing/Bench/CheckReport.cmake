# Runs vtkfx-bench on the smallest scenes for a moment and checks that the
# report is complete: the CSV has a row per case and every plot is written.
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${BENCH}" --output-dir "${OUT}" --benchmark_filter=/10k
  --benchmark_min_time=0.01 --benchmark_repetitions=1 RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "vtkfx-bench failed (${rc}):\n${log}")
endif()
file(STRINGS "${OUT}/results.csv" rows)
list(LENGTH rows n)
if(NOT n EQUAL 11) # header, the three 10k baseline cases and the seven 10k cutaway cases
  message(FATAL_ERROR "results.csv has ${n} lines, expected 11:\n${rows}")
endif()
# a chart per scene and measure
foreach(plot opaque_ratio translucent_ratio translucent_speed_accuracy cutaway_sphere_ratio)
  file(SIZE "${OUT}/${plot}.png" size)
  if(size LESS 5000) # an empty 960x480 PNG is a few hundred bytes
    message(FATAL_ERROR "${plot}.png is missing or empty (${size} bytes)")
  endif()
endforeach()
file(READ "${OUT}/results.md" table)
if(NOT table MATCHES "\\| translucent \\| plain VTK \\(default OIT, w=1\\) \\| [0-9]+ \\| [0-9.]+ \\| 1.00 \\|")
  message(FATAL_ERROR "results.md lacks the translucent baseline row:\n${table}")
endif()
if(NOT table MATCHES "\\| cutaway sphere \\| cutaway cutting nothing \\(idle\\) \\| [0-9]+ \\| [0-9.]+ \\| [0-9.]+ \\| plain VTK \\(uncut\\) \\|")
  message(FATAL_ERROR "results.md lacks the idle cutaway row with its interleaved ratio:\n${table}")
endif()
if(NOT table MATCHES "\\| cutaway sphere \\| vtkClipClosedSurface \\| [0-9]+ \\| [0-9.]+ \\| [0-9.]+ \\| plain VTK \\(uncut\\) \\|[^\n]*\\| [0-9.]+ \\| [0-9.]+ \\| [^|\n]*\\|\n")
  message(FATAL_ERROR "results.md lacks the geometric cutaway row with its update time and edge offset (then the chose column):\n${table}")
endif()
