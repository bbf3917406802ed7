#[==[
vtkfx_add_image_test: one baseline-image test in one line.

  vtkfx_add_image_test(<name>
    COMMAND <program> [<arg>...]     # renders; "--output <png>" is appended
    [OUTPUT_OPTION <option>]         # the option that names the picture, instead of --output
    BASELINE_DIR <dir>               # holds <name>.png
    | BASELINE <file>                # or the baseline itself (one picture, several tests)
    [PIXEL_TOLERANCE <levels>]       # default 2: a channel off by more is a bad pixel
    [MAX_BAD_PIXELS <n>]             # default 0
    [MAX_ERROR <levels>]             # default 255 (bounded by MAX_BAD_PIXELS)
    [MAX_RMS <levels>]               # default 1
    [REASON <text>]                  # required when a threshold is loosened
    [ENVIRONMENT <VAR=value>...])    # the program's environment (VTKFX_HEADLESS=egl)

A platform's own baseline: where VTKFX_BASELINE_VARIANT is set (e.g. vtk-9.3) and
<baseline's folder>/<variant>/<baseline's name> exists, the test compares with that one, and
VTKFX_REBASELINE=1 writes there (a second baseline for what that platform draws differently;
say why beside it).

The test is named image.<name>. It writes the rendered image and, on failure,
a difference image (x10) to <build>/Testing/Images/ and prints their paths. A
missing baseline fails. With VTKFX_REBASELINE=1 in the environment the
rendered image replaces the baseline instead (./vtkfx test --rebaseline NAME);
look at it before committing it.
#]==]
set(_vtkfx_image_test_script "${CMAKE_CURRENT_LIST_DIR}/vtkfxRunImageTest.cmake")

function(vtkfx_add_image_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg ""
    "BASELINE_DIR;BASELINE;OUTPUT_OPTION;PIXEL_TOLERANCE;MAX_BAD_PIXELS;MAX_ERROR;MAX_RMS;REASON"
    "COMMAND;ENVIRONMENT")
  if(NOT arg_OUTPUT_OPTION)
    set(arg_OUTPUT_OPTION --output)
  endif()
  if(NOT arg_BASELINE AND arg_BASELINE_DIR)
    set(arg_BASELINE "${arg_BASELINE_DIR}/${name}.png")
  endif()
  if(NOT arg_COMMAND OR NOT arg_BASELINE)
    message(FATAL_ERROR "vtkfx_add_image_test(${name}): COMMAND and BASELINE_DIR (or BASELINE) are required")
  endif()
  # the platform's own baseline, taken when the test runs where it exists then
  set(variant "")
  if(VTKFX_BASELINE_VARIANT)
    get_filename_component(dir "${arg_BASELINE}" DIRECTORY)
    get_filename_component(file "${arg_BASELINE}" NAME)
    set(variant "${dir}/${VTKFX_BASELINE_VARIANT}/${file}")
  endif()
  set(defaults PIXEL_TOLERANCE 2 MAX_BAD_PIXELS 0 MAX_ERROR 255 MAX_RMS 1)
  set(loosened FALSE)
  while(defaults)
    list(POP_FRONT defaults key value)
    if(NOT DEFINED arg_${key})
      set(arg_${key} ${value})
    elseif(arg_${key} GREATER value)
      set(loosened TRUE)
    endif()
  endwhile()
  if(loosened AND NOT arg_REASON)
    message(FATAL_ERROR "vtkfx_add_image_test(${name}): a loosened threshold needs a REASON")
  endif()
  if(TARGET vtkfx-compare)
    set(compare "$<TARGET_FILE:vtkfx-compare>")
  else()
    set(compare "$<TARGET_FILE:vtkfx::compare>")
  endif()
  set(out "${CMAKE_BINARY_DIR}/Testing/Images")
  string(REPLACE ";" "^^" command "${arg_COMMAND}")
  add_test(NAME image.${name}
    COMMAND ${CMAKE_COMMAND}
      "-DCOMMAND=${command}"
      "-DOUTPUT_OPTION=${arg_OUTPUT_OPTION}"
      "-DRENDERED=${out}/${name}.png"
      "-DDIFF=${out}/${name}.diff.png"
      "-DBASELINE=${arg_BASELINE}"
      "-DVARIANT=${variant}"
      "-DCOMPARE=${compare}"
      "-DTOLERANCES=--pixel-tolerance^^${arg_PIXEL_TOLERANCE}^^--max-bad-pixels^^${arg_MAX_BAD_PIXELS}^^--max-error^^${arg_MAX_ERROR}^^--max-rms^^${arg_MAX_RMS}"
      -P "${_vtkfx_image_test_script}")
  set_tests_properties(image.${name} PROPERTIES LABELS "image" TIMEOUT 300)
  if(arg_ENVIRONMENT)
    set_tests_properties(image.${name} PROPERTIES ENVIRONMENT "${arg_ENVIRONMENT}")
  endif()
endfunction()
