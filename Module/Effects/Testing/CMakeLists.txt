# vtkfx::Effects' own tests that need no window (the window tests are in
# Testing/Unit, run headless and in VTK's X window).
add_executable(vtkfx-effects-tests Cxx/TestEffectDescriptions.cxx)
target_link_libraries(vtkfx-effects-tests PRIVATE vtkfx::Effects GTest::gtest_main
  VTK::CommonCore VTK::RenderingCore)
gtest_discover_tests(vtkfx-effects-tests TEST_PREFIX "unit." DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "unit" TIMEOUT ${vtkfx_unit_timeout})
