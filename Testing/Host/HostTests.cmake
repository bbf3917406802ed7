# vtkfx::Effects changes nothing in a host that attaches no effect: the same
# program (Host/host.cxx) built with and without it renders bit-identically,
# on the suite's Xvfb (VTK's X window, VTK's defaults) and headless. And the
# library itself carries no GL lookup override and no OSMesa dependency.
set(host_links VTK::CommonCore VTK::FiltersSources VTK::IOImage VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingUI)
set(host_dir "${CMAKE_CURRENT_LIST_DIR}")
foreach(window x headless)
  foreach(variant vtk fx)
    set(target vtkfx-host-${window}-${variant})
    add_executable(${target} "${host_dir}/host.cxx")
    target_link_libraries(${target} PRIVATE ${host_links})
    if(window STREQUAL "headless")
      target_compile_definitions(${target} PRIVATE HOST_HEADLESS)
      target_link_libraries(${target} PRIVATE vtkfx::Headless)
    endif()
    if(variant STREQUAL "fx")
      # linked and loaded although no symbol of it is used
      target_link_options(${target} PRIVATE "LINKER:--no-as-needed")
      target_link_libraries(${target} PRIVATE vtkfx::Effects)
    endif()
    vtk_module_autoinit(TARGETS ${target} MODULES VTK::RenderingOpenGL2 VTK::RenderingUI)
  endforeach()
  set(launcher)
  if(window STREQUAL "x")
    set(launcher ${vtkfx_xvfb_run})
  endif()
  string(REPLACE ";" "^^" launcher "${launcher}")
  add_test(NAME host.${window}.identical_with_vtkfx_linked
    COMMAND ${CMAKE_COMMAND} "-DLAUNCHER=${launcher}"
      "-DPLAIN=$<TARGET_FILE:vtkfx-host-${window}-vtk>" "-DWITH_FX=$<TARGET_FILE:vtkfx-host-${window}-fx>"
      "-DCOMPARE=$<TARGET_FILE:vtkfx-compare>" "-DOUT=${vtkfx_test_output}/host-${window}"
      -P "${host_dir}/CheckHost.cmake")
  set_tests_properties(host.${window}.identical_with_vtkfx_linked PROPERTIES LABELS "host")
  if(window STREQUAL "x")
    set_tests_properties(host.x.identical_with_vtkfx_linked PROPERTIES
      FIXTURES_REQUIRED xvfb LABELS "host;x")
  endif()
endforeach()

add_test(NAME host.effects_library_has_no_gl_overrides
  COMMAND ${CMAKE_COMMAND} "-DEFFECTS=$<TARGET_FILE:vtkfx::Effects>"
    "-DHEADLESS=$<TARGET_FILE:vtkfx::Headless>" "-DUSE_OSMESA=${VTKFX_USE_OSMESA}"
    -P "${host_dir}/CheckLibraries.cmake")
set_tests_properties(host.effects_library_has_no_gl_overrides PROPERTIES LABELS "host")
