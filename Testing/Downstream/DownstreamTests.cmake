# A separate CMake project builds and renders against vtkfx: once from an
# install (cmake --install), once from this build tree; a headless program
# (Effects + Headless) and an on-screen one (Effects alone, on the suite's Xvfb).
string(REPLACE ";" "^^" xvfb_run "${vtkfx_xvfb_run}")
foreach(mode IN ITEMS install build-tree)
  add_test(NAME downstream.${mode}
    COMMAND ${CMAKE_COMMAND} "-DVTKFX_BUILD=${CMAKE_BINARY_DIR}"
      "-DWORK=${CMAKE_BINARY_DIR}/Testing/downstream-${mode}" "-DMODE=${mode}"
      "-DXVFB_RUN=${xvfb_run}" -P "${CMAKE_CURRENT_LIST_DIR}/RunDownstream.cmake")
  set_tests_properties(downstream.${mode} PROPERTIES LABELS "downstream" TIMEOUT 600
    FIXTURES_REQUIRED xvfb)
endforeach()
