# vtkfx's test suite: GoogleTest unit tests, baseline-image tests, command
# exit-status tests and the downstream-package tests. Run it with ./vtkfx test.
find_package(GTest REQUIRED)
find_package(glm REQUIRED CONFIG)
include(GoogleTest)
include("${PROJECT_SOURCE_DIR}/CMake/vtkfxImageTest.cmake")

set(vtkfx_test_output "${CMAKE_BINARY_DIR}/Testing/Output")
file(MAKE_DIRECTORY "${vtkfx_test_output}")

# ---- unit tests ---------------------------------------------------------
add_executable(vtkfx-unit-tests
  Unit/TestCutawayEffect.cxx
  Unit/TestEffectFramework.cxx
  Unit/TestFloatReadback.cxx
  Unit/TestImageCompare.cxx
  Unit/TestOffscreenRenderWindow.cxx
  Unit/TestOrderIndependentPass.cxx
  Unit/TestRenderOptions.cxx
  Unit/TestSilhouetteEffect.cxx
  Unit/TestOutlinePass.cxx
  Unit/TestToonEffect.cxx
  Unit/TestTwoSidedLightingEffect.cxx)
target_compile_definitions(vtkfx-unit-tests PRIVATE
  VTKFX_TEST_OUTPUT_DIR="${vtkfx_test_output}" VTKFX_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
target_link_libraries(vtkfx-unit-tests PRIVATE
  vtkfx::Effects vtkfxImageCompare vtkfxRenderCommand vtkfx::OpenImageIO glm::glm GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOCore
  VTK::CommonTransforms VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::RenderingCore
  VTK::RenderingOpenGL2)
gtest_discover_tests(vtkfx-unit-tests TEST_PREFIX "unit." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "unit" TIMEOUT 300)

# ---- baseline-image tests: one line each ------------------------------------
set(vtkfx_baselines "${CMAKE_CURRENT_SOURCE_DIR}/Baselines")
# vtkfx_render_test(<name> <vtkfx-render args>... [PIXEL_TOLERANCE n] [MAX_BAD_PIXELS n]
#                   [MAX_ERROR n] [MAX_RMS n] [REASON text])
function(vtkfx_render_test name)
  set(keys PIXEL_TOLERANCE MAX_BAD_PIXELS MAX_ERROR MAX_RMS REASON)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "${keys}" "")
  set(thresholds)
  foreach(key IN LISTS keys)
    if(DEFINED arg_${key})
      list(APPEND thresholds ${key} "${arg_${key}}")
    endif()
  endforeach()
  vtkfx_add_image_test(${name} BASELINE_DIR "${vtkfx_baselines}" ${thresholds}
    COMMAND "$<TARGET_FILE:vtkfx-render>" ${arg_UNPARSED_ARGUMENTS})
endfunction()
# Example pipelines (Examples/*.cxx) take --output too.
function(vtkfx_example_test name example)
  vtkfx_add_image_test(${name} BASELINE_DIR "${vtkfx_baselines}"
    COMMAND "$<TARGET_FILE:${example}>" ${ARGN})
endfunction()
include(Image/ImageTests.cmake)

# ---- vtkfx-render's exit status on bad input ----------------------------
include(Image/CommandTests.cmake)

# ---- the installed package, used by a separate CMake project -------------
include(Downstream/DownstreamTests.cmake)

# ---- the benchmark harness still runs and writes its report --------------
# (no timing is asserted: only that the table, CSV and plots are written)
add_test(NAME bench.report_is_written
  COMMAND ${CMAKE_COMMAND} "-DBENCH=$<TARGET_FILE:vtkfx-bench>"
    "-DOUT=${CMAKE_BINARY_DIR}/Testing/bench" -P "${CMAKE_CURRENT_SOURCE_DIR}/Bench/CheckReport.cmake")
set_tests_properties(bench.report_is_written PROPERTIES LABELS "bench" TIMEOUT 300)
