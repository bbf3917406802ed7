# vtkfx's test suite: GoogleTest unit tests, baseline-image tests, command
# exit-status tests and the downstream-package tests. Run it with ./vtkfx test.
find_package(GTest REQUIRED)
find_package(glm REQUIRED CONFIG)
include(GoogleTest)
include("${PROJECT_SOURCE_DIR}/CMake/vtkfxImageTest.cmake")

set(vtkfx_test_output "${CMAKE_BINARY_DIR}/Testing/Output")
# Under AddressSanitizer (./vtkfx test --sanitize) the tests' CPU reference
# models run up to 40 times slower: their time limits too.
set(vtkfx_unit_timeout 300)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  set(vtkfx_unit_timeout 1500)
endif()
file(MAKE_DIRECTORY "${vtkfx_test_output}")

# ---- the suite's own X server (Support/vtkfx-xvfb.sh) ---------------------
# Tests that draw in VTK's X window require the fixture "xvfb" and run through
# the launcher, which sets DISPLAY to this server and never to the user's.
set(vtkfx_xvfb_state "${CMAKE_BINARY_DIR}/Testing/xvfb.state")
set(vtkfx_xvfb_run "${CMAKE_CURRENT_SOURCE_DIR}/Support/vtkfx-xvfb.sh" run "${vtkfx_xvfb_state}")
add_test(NAME xvfb.start COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Support/vtkfx-xvfb.sh" start "${vtkfx_xvfb_state}")
add_test(NAME xvfb.stop COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/Support/vtkfx-xvfb.sh" stop "${vtkfx_xvfb_state}")
set_tests_properties(xvfb.start PROPERTIES FIXTURES_SETUP xvfb LABELS "x")
set_tests_properties(xvfb.stop PROPERTIES FIXTURES_CLEANUP xvfb LABELS "x")

# ---- every public header compiles alone (at build time) -------------------
include(HeaderTests.cmake)

# ---- unit tests ---------------------------------------------------------
# The same tests twice: through vtkfx's headless window (vtkfx-unit-tests,
# which links vtkfx::Headless) and through VTK's own X window on the suite's
# Xvfb (vtkfx-unit-tests-x, vtkfx::Effects alone, as a desktop program links).
# Every Unit/Test*.cxx is a window test but those that need one kind of
# window (the headless-only and X-only lists below): a new effect's test joins
# by its file name alone. The window tests are compiled once (an object
# library): each program links the one file that makes its window.
set(vtkfx_headless_only_tests
  Unit/TestImageCompare.cxx
  Unit/TestMeshValidation.cxx
  Unit/TestOffscreenRenderWindow.cxx
  Unit/TestRenderOptions.cxx)
set(vtkfx_x_only_tests
  Unit/TestInteractive.cxx # the interactive window needs an X display
  Unit/vtkfxHoldXServer.cxx) # an X connection held through the run (the file says why)
file(GLOB vtkfx_window_tests RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/Unit/Test*.cxx")
list(REMOVE_ITEM vtkfx_window_tests ${vtkfx_headless_only_tests} ${vtkfx_x_only_tests})
set(vtkfx_unit_links
  vtkfx::Effects vtkfxImageCompare vtkfxRenderCommand vtkfx::OpenImageIO glm::glm GTest::gtest
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOCore
  VTK::CommonTransforms VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::FiltersTexture VTK::RenderingLOD)
add_library(vtkfx-unit-window-tests OBJECT ${vtkfx_window_tests})
target_link_libraries(vtkfx-unit-window-tests PRIVATE ${vtkfx_unit_links})
add_executable(vtkfx-unit-tests Unit/vtkfxTestWindowHeadless.cxx ${vtkfx_headless_only_tests})
target_link_libraries(vtkfx-unit-tests PRIVATE vtkfx-unit-window-tests vtkfx::Headless
  ${vtkfx_unit_links} GTest::gtest_main)
add_executable(vtkfx-unit-tests-x Unit/vtkfxTestWindowX.cxx ${vtkfx_x_only_tests})
target_link_libraries(vtkfx-unit-tests-x PRIVATE vtkfx-unit-window-tests ${vtkfx_unit_links}
  GTest::gtest_main VTK::RenderingUI VTK::InteractionStyle VTK::RenderingFreeType X11)
foreach(target vtkfx-unit-window-tests vtkfx-unit-tests vtkfx-unit-tests-x)
  target_compile_definitions(${target} PRIVATE
    VTKFX_TEST_OUTPUT_DIR="${vtkfx_test_output}" VTKFX_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
  vtk_module_autoinit(TARGETS ${target} MODULES VTK::InteractionStyle VTK::RenderingFreeType
    VTK::RenderingOpenGL2 VTK::RenderingUI)
endforeach()
# The headless unit tests twice: under the default backend (auto: EGL where a
# context can be made, as here) and under OSMesa (Documentation/headless-rendering.md). The
# OSMesa repeats leave out each effect's own tests (suites <Name>Effect and the impostor
# mapper's): the image tests draw every effect through OSMesa already, and Debian 13 runs
# the whole unit suite through it; what the window changes (the framework, the passes, the
# window tests, the configuration matrix) is repeated.
gtest_discover_tests(vtkfx-unit-tests TEST_PREFIX "unit." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "unit" TIMEOUT ${vtkfx_unit_timeout})
if(VTKFX_USE_OSMESA)
  gtest_discover_tests(vtkfx-unit-tests TEST_PREFIX "unit-osmesa." DISCOVERY_MODE PRE_TEST
    TEST_FILTER "-*Effect.*:SphereImpostorMapper.*"
    PROPERTIES LABELS "osmesa" TIMEOUT ${vtkfx_unit_timeout} ENVIRONMENT "VTKFX_HEADLESS=osmesa")
endif()
# gtest_discover_tests runs the tests (and their listing) through the target's
# CROSSCOMPILING_EMULATOR: here the Xvfb launcher. The X-window repeats leave out each
# effect's own suites too, for the same reason: the window is VTK's X window, the same
# llvmpipe behind it as EGL's, and what an X window changes is what the framework, the
# passes, the window tests and the configuration matrix (every effect in every window)
# exercise; the image tests draw a scene of each effect file in the X window too.
set_target_properties(vtkfx-unit-tests-x PROPERTIES CROSSCOMPILING_EMULATOR "${vtkfx_xvfb_run}")
gtest_discover_tests(vtkfx-unit-tests-x TEST_PREFIX "unit-x." DISCOVERY_MODE PRE_TEST
  TEST_FILTER "-*Effect.*:SphereImpostorMapper.*"
  PROPERTIES LABELS x TIMEOUT ${vtkfx_unit_timeout} FIXTURES_REQUIRED xvfb) # one label: the list would split
# Windows finalized and made again, one process, on an X server that resets when its last
# client leaves (xvfb-run's): without the held connection (Unit/vtkfxHoldXServer.cxx) VTK aborts
add_test(NAME x.windows_survive_a_server_that_resets
  COMMAND env VTKFX_XVFB_RESET=1 "${PROJECT_SOURCE_DIR}/Testing/Support/vtkfx-xvfb-run.sh"
    "${CMAKE_CURRENT_BINARY_DIR}" $<TARGET_FILE:vtkfx-unit-tests-x> --gtest_filter=WindowChanges.*)
set_tests_properties(x.windows_survive_a_server_that_resets PROPERTIES LABELS x TIMEOUT 300)

# ---- the modules' own tests, beside them (Module/NAME/Testing) ------------
add_subdirectory("${PROJECT_SOURCE_DIR}/Module/Effects/Testing" "${CMAKE_BINARY_DIR}/Module/Effects/Testing")

# ---- a long run: memory bounded, the last picture right (Soak/vtkfx-soak.cxx) ----
add_executable(vtkfx-soak Soak/vtkfx-soak.cxx)
target_link_libraries(vtkfx-soak PRIVATE vtkfx::Headless vtkfxRenderCommand VTK::RenderingCore VTK::IOImage)
vtk_module_autoinit(TARGETS vtkfx-soak MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
add_test(NAME soak.memory_bounded_and_last_picture_right
  COMMAND vtkfx-soak --frames 2400 --warmup 1200 --rss-bound-mb 32 --leak-bound-mb 4
    --csv "${vtkfx_test_output}/soak.csv" --output "${vtkfx_test_output}/soak_last.png")
set_tests_properties(soak.memory_bounded_and_last_picture_right PROPERTIES LABELS "soak" COST 60
  TIMEOUT ${vtkfx_unit_timeout})

# ---- baseline-image tests: one line each ------------------------------------
set(vtkfx_baselines "${CMAKE_CURRENT_SOURCE_DIR}/Baselines")
# Debian 12's VTK 9.1 draws the baselines; another VTK (with its Mesa) may have a second
# baseline where it draws a picture differently: Baselines/vtk-9.3/ (its README says why)
if(NOT VTK_VERSION VERSION_LESS 9.2)
  set(VTKFX_BASELINE_VARIANT "vtk-${VTK_VERSION_MAJOR}.${VTK_VERSION_MINOR}")
endif()
option(VTKFX_TEST_ALL_TWINS "Every image test of each effect's file also through EGL and in an X window" OFF)
# vtkfx_headless_image_test(<name> [NO_EGL_TWIN] <vtkfx_add_image_test args>... [EGL <looser thresholds, REASON>]):
# a headless picture through both backends against one baseline: image.<name> through OSMesa
# (the baselines' backend) and image.egl.<name> through EGL, with the same thresholds unless
# EGL names looser ones (Documentation/headless-rendering.md).
function(vtkfx_headless_image_test name)
  set(args ${ARGN})
  set(twin ON)
  if(args MATCHES "^NO_EGL_TWIN;")
    list(POP_FRONT args)
    set(twin OFF)
  endif()
  set(egl)
  list(FIND args EGL at)
  if(at GREATER_EQUAL 0)
    list(SUBLIST args ${at} -1 egl)
    list(SUBLIST args 0 ${at} args)
    list(POP_FRONT egl)
  endif()
  if(NOT VTKFX_USE_OSMESA) # EGL alone: one test
    vtkfx_add_image_test(${name} ${args} ${egl} ENVIRONMENT VTKFX_HEADLESS=egl)
    return()
  endif()
  vtkfx_add_image_test(${name} ${args} ENVIRONMENT VTKFX_HEADLESS=osmesa)
  if(NOT twin)
    return()
  endif()
  if(NOT args MATCHES "BASELINE;")
    list(APPEND args BASELINE "${vtkfx_baselines}/${name}.png") # the OSMesa test's
  endif()
  vtkfx_add_image_test(egl.${name} ${args} ${egl} ENVIRONMENT VTKFX_HEADLESS=egl)
  get_test_property(image.${name} LABELS labels)
  set_tests_properties(image.egl.${name} PROPERTIES LABELS "${labels};egl")
endfunction()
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
  # The twins through EGL and in VTK's X window: for every scene of ImageTests.cmake and the
  # first of each effect's file (Effects/*.cmake), unless VTKFX_TEST_ALL_TWINS. Measured: both
  # backends and GLX draw the baselines' pixels exactly (Documentation/testing.md); the unit
  # tests draw every effect through EGL, and the configuration matrix in the X window.
  set(twins ON)
  if(NOT VTKFX_TEST_ALL_TWINS AND CMAKE_CURRENT_LIST_FILE MATCHES "/Effects/[^/]*$")
    get_property(twinned GLOBAL PROPERTY vtkfx_twinned_files)
    if(CMAKE_CURRENT_LIST_FILE IN_LIST twinned)
      set(twins OFF)
    else()
      set_property(GLOBAL APPEND PROPERTY vtkfx_twinned_files "${CMAKE_CURRENT_LIST_FILE}")
    endif()
  endif()
  set(no_twin)
  if(NOT twins)
    set(no_twin NO_EGL_TWIN)
  endif()
  vtkfx_headless_image_test(${name} ${no_twin} BASELINE_DIR "${vtkfx_baselines}" ${thresholds}
    COMMAND "$<TARGET_FILE:vtkfx-render>" ${arg_UNPARSED_ARGUMENTS})
  if(NOT twins)
    return()
  endif()
  # The same scene in VTK's X window, against the same baseline and thresholds.
  vtkfx_add_image_test(x.${name} BASELINE "${vtkfx_baselines}/${name}.png" ${thresholds}
    COMMAND ${vtkfx_xvfb_run} "$<TARGET_FILE:vtkfx-render-x>" --window x ${arg_UNPARSED_ARGUMENTS})
  set_tests_properties(image.x.${name} PROPERTIES FIXTURES_REQUIRED xvfb LABELS "image;x")
endfunction()
# vtkfx_snake_case(<out> <name>): SilhouetteJellyfish -> silhouette_jellyfish, the
# name of an example's baseline.
function(vtkfx_snake_case out name)
  string(REGEX REPLACE "([a-z0-9])([A-Z])" "\\1_\\2" snake "${name}")
  string(TOLOWER "${snake}" snake)
  set(${out} "${snake}" PARENT_SCOPE)
endfunction()
# Example pipelines (Examples/*.cxx) take --output too.
function(vtkfx_example_test name example)
  if(NOT TARGET ${example})
    return() # -DVTKFX_BUILD_EXAMPLES=OFF
  endif()
  vtkfx_headless_image_test(${name} BASELINE_DIR "${vtkfx_baselines}"
    COMMAND "$<TARGET_FILE:${example}>" ${ARGN})
endfunction()
include(Image/ImageTests.cmake)

# ---- vtkfx-viewer (Qt): its controls change the pixels as the model says,
# and a screenshot (panel included) per effect and pass panel -------------
if(TARGET vtkfx-viewer)
  add_executable(vtkfx-viewer-tests Viewer/TestViewer.cxx)
  target_link_libraries(vtkfx-viewer-tests PRIVATE vtkfxViewer Qt5::Test)
  vtk_module_autoinit(TARGETS vtkfx-viewer-tests MODULES VTK::GUISupportQt VTK::InteractionStyle
    VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
  add_test(NAME viewer.controls_change_the_pixels_as_the_model_says
    COMMAND ${vtkfx_xvfb_run} "$<TARGET_FILE:vtkfx-viewer-tests>")
  set_tests_properties(viewer.controls_change_the_pixels_as_the_model_says PROPERTIES
    FIXTURES_REQUIRED xvfb LABELS "viewer;x" TIMEOUT 300)
  # vtkfx_viewer_test(<name> <vtkfx-viewer args>...): the render view after the first frame;
  # vtkfx_viewer_panel_test(<name> <args>...): the open panel's controls. A new effect's panel
  # changes neither kind of picture of another effect.
  function(vtkfx_viewer_test name)
    vtkfx_add_image_test(viewer_${name} BASELINE_DIR "${vtkfx_baselines}" OUTPUT_OPTION --screenshot
      COMMAND ${vtkfx_xvfb_run} "$<TARGET_FILE:vtkfx-viewer>" ${ARGN})
    set_tests_properties(image.viewer_${name} PROPERTIES FIXTURES_REQUIRED xvfb LABELS "image;viewer;x")
  endfunction()
  function(vtkfx_viewer_panel_test name)
    vtkfx_add_image_test(viewer_panel_${name} BASELINE_DIR "${vtkfx_baselines}"
      OUTPUT_OPTION --screenshot-panel COMMAND ${vtkfx_xvfb_run} "$<TARGET_FILE:vtkfx-viewer>" ${ARGN})
    set_tests_properties(image.viewer_panel_${name} PROPERTIES FIXTURES_REQUIRED xvfb
      LABELS "image;viewer;x")
  endfunction()
  include(Viewer/ViewerTests.cmake)
endif()

# ---- Python (Wrapping/Python): /usr/bin/python3 with the built package ----
if(VTKFX_BUILD_PYTHON)
  include(Python/PythonTests.cmake)
endif()

# ---- the ParaView plugin, in the ParaView environment (Plugin/) -----------
# Not in the sanitizer build: the plugin is built with ParaView's own toolchain and VTK.
set(vtkfx_test_paraview_default ON)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=")
  set(vtkfx_test_paraview_default OFF)
endif()
option(VTKFX_TEST_PARAVIEW "Test the ParaView plugin (./vtkfx test builds it first)"
  ${vtkfx_test_paraview_default})
if(VTKFX_TEST_PARAVIEW)
  include(ParaView/ParaViewTests.cmake)
endif()

# ---- vtkfx-render's exit status on bad input ----------------------------
include(Image/CommandTests.cmake)

# ---- fuzz targets: their seed corpus and regression inputs replayed ------
include(Fuzz/FuzzTests.cmake)

# ---- the installed package, used by a separate CMake project -------------
include(Downstream/DownstreamTests.cmake)
# every installed file in a component the Debian packages take (./vtkfx package tries the
# packages themselves, in a clean root: too long for the suite)
add_test(NAME package.every_installed_file_is_packaged COMMAND ${CMAKE_COMMAND}
  "-DBUILD=${CMAKE_BINARY_DIR}" "-DWORK=${CMAKE_BINARY_DIR}/Testing/package-components"
  "-DCOMPONENTS=${CPACK_COMPONENTS_ALL}" -P "${CMAKE_CURRENT_SOURCE_DIR}/Packages/CheckComponents.cmake")
set_tests_properties(package.every_installed_file_is_packaged PROPERTIES LABELS "package")

# ---- linking vtkfx::Effects changes nothing in a host ---------------------
include(Host/HostTests.cmake)

# ---- the documented build options configure in every combination ---------
add_test(NAME build.option_combinations
  COMMAND ${CMAKE_COMMAND} "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DWORK=${CMAKE_BINARY_DIR}/Testing/options"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckOptions.cmake")
set_tests_properties(build.option_combinations PROPERTIES LABELS "build" TIMEOUT 600 COST 45)

# ---- the pages generated from the program (./vtkfx docs writes them) -----
add_test(NAME docs.render_usage_is_the_programs COMMAND ${CMAKE_COMMAND}
  "-DRENDER=$<TARGET_FILE:vtkfx-render>" "-DDOC=${PROJECT_SOURCE_DIR}/Documentation/vtkfx-render.md"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckUsageDoc.cmake")
set_tests_properties(docs.render_usage_is_the_programs PROPERTIES LABELS "build")
add_test(NAME docs.effects_index_is_the_pages COMMAND ${CMAKE_COMMAND}
  "-DRENDER=$<TARGET_FILE:vtkfx-render>" "-DDIR=${PROJECT_SOURCE_DIR}/Documentation/effects"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckEffectsIndex.cmake")
set_tests_properties(docs.effects_index_is_the_pages PROPERTIES LABELS "build")

# ---- the layout of every C++ file (.clang-format) ------------------------
add_test(NAME build.format COMMAND ${CMAKE_COMMAND} "-DSOURCE=${PROJECT_SOURCE_DIR}"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckFormat.cmake")
set_tests_properties(build.format PROPERTIES LABELS "build")

# ---- the checks of .clang-tidy, on every C++ file built here --------------
# (not Plugin/: it builds against ParaView's headers in the ParaView environment; not
# Testing/Downstream and Testing/Host: separate projects, built at test time)
# Support/vtkfx-tidy.py checks only the translation units whose key (what clang-tidy reads,
# preprocessed) is not in Tidy/passed.txt: a changed file or header is always checked, an
# unchanged one not again (the whole tree took 5 minutes of both cores). `./vtkfx tidy`
# records the keys that pass.
find_program(VTKFX_CLANG_TIDY NAMES clang-tidy-14 clang-tidy)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(VTKFX_CLANG_TIDY AND Python3_Interpreter_FOUND)
  add_test(NAME build.tidy COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Support/vtkfx-tidy.py"
    "${VTKFX_CLANG_TIDY}" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
    "^${PROJECT_SOURCE_DIR}/(Module|Applications|Examples|Testing/(Bench|Fuzz|Soak|Support|Unit|Viewer)|Wrapping|Data)/.*[.]cxx$")
  # COST (seconds measured on 2 cores, with the keys of the tree recorded): ctest starts the
  # longest tests first, so that none of them runs alone at the end of a first run
  set_tests_properties(build.tidy PROPERTIES LABELS "build" PROCESSORS 2 TIMEOUT 900 COST 60)
endif()

# ---- the benchmark harness still runs and writes its report --------------
# (no timing is asserted: only that the table, CSV and plots are written)
if(TARGET vtkfx-bench)
add_test(NAME bench.report_is_written
  COMMAND ${CMAKE_COMMAND} "-DBENCH=$<TARGET_FILE:vtkfx-bench>"
    "-DOUT=${CMAKE_BINARY_DIR}/Testing/bench" -P "${CMAKE_CURRENT_SOURCE_DIR}/Bench/CheckReport.cmake")
set_tests_properties(bench.report_is_written PROPERTIES LABELS "bench" TIMEOUT 300)
# every case of the bench built and drawn once (no timing asserted)
add_test(NAME bench.every_case_runs
  COMMAND ${CMAKE_COMMAND} "-DBENCH=$<TARGET_FILE:vtkfx-bench>"
    "-DOUT=${CMAKE_BINARY_DIR}/Testing/bench-smoke" -P "${CMAKE_CURRENT_SOURCE_DIR}/Bench/CheckEveryCase.cmake")
set_tests_properties(bench.every_case_runs PROPERTIES LABELS "bench" TIMEOUT 1500 COST 300)
endif()

# ---- EGL where this build cannot use it ------------------------------------
# With libOSMesa linked, Mesa 25 (Debian 13) keeps OSMesa's GL dispatch apart from its EGL
# driver's, and the window refuses EGL with one message naming the cause (auto then takes
# OSMesa). There the tests of label egl are reported skipped, on that message alone; any other
# failure fails. A build with -DVTKFX_USE_OSMESA=OFF draws them through EGL.
get_directory_property(vtkfx_tests TESTS)
foreach(test IN LISTS vtkfx_tests)
  get_test_property(${test} LABELS labels)
  if("egl" IN_LIST labels)
    # (any white space between the words: CMake's messages wrap lines)
    set_tests_properties(${test} PROPERTIES
      SKIP_REGULAR_EXPRESSION "do[ \n]+not[ \n]+share[ \n]+their[ \n]+GL[ \n]+dispatch")
  endif()
endforeach()
