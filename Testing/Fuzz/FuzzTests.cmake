# Fuzz targets: vtkfx-render's option parser and its mesh reading, one target
# per file type (Documentation/reliability.md, "Fuzzing").
#   vtkfx-fuzz-replay-NAME  every build: runs the target on its committed seed
#                           corpus and regression inputs (ctest fuzz.replay.NAME)
#   vtkfx-fuzz-NAME         with -DVTKFX_BUILD_FUZZERS=ON and clang: the libFuzzer
#                           program ./vtkfx fuzz runs for a bounded time
set(vtkfx_fuzz_dir "${CMAKE_CURRENT_LIST_DIR}")
set(vtkfx_fuzz_targets options mesh-ply mesh-obj mesh-stl mesh-vtp mesh-vtu mesh-vtk)
if(VTKFX_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VTKFX_BUILD_FUZZERS needs clang (libFuzzer): configure with "
    "-DCMAKE_CXX_COMPILER=clang++ (./vtkfx fuzz does)")
endif()
if(VTKFX_BUILD_FUZZERS)
  # coverage for libFuzzer in the code under fuzz only: in the tests' CPU
  # models it would slow the sanitizer run of the unit tests tenfold
  # (the parser and the parameters' checks are vtkfx::Parameters' target, Parameters)
  target_compile_options(vtkfxRenderCommand PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(Parameters PRIVATE -fsanitize=fuzzer-no-link)
endif()
foreach(name IN LISTS vtkfx_fuzz_targets)
  if(name STREQUAL "options")
    set(source "${vtkfx_fuzz_dir}/vtkfxFuzzOptions.cxx")
    set(definitions)
  else()
    string(REPLACE "mesh-" "." extension "${name}")
    set(source "${vtkfx_fuzz_dir}/vtkfxFuzzMesh.cxx")
    set(definitions "VTKFX_FUZZ_EXTENSION=\"${extension}\"")
  endif()
  set(programs vtkfx-fuzz-replay-${name})
  add_executable(vtkfx-fuzz-replay-${name} "${source}" "${vtkfx_fuzz_dir}/vtkfxFuzzReplay.cxx")
  if(VTKFX_BUILD_FUZZERS)
    add_executable(vtkfx-fuzz-${name} "${source}")
    target_link_options(vtkfx-fuzz-${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND programs vtkfx-fuzz-${name})
  endif()
  foreach(program IN LISTS programs)
    target_compile_definitions(${program} PRIVATE ${definitions})
    target_link_libraries(${program} PRIVATE vtkfxRenderCommand VTK::CommonCore VTK::CommonDataModel)
    vtk_module_autoinit(TARGETS ${program} MODULES VTK::RenderingOpenGL2)
    set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  endforeach()
  # the seeds and every input a fuzzer found (regressions/NAME), replayed in every build
  set(inputs "${vtkfx_fuzz_dir}/corpus/${name}")
  if(IS_DIRECTORY "${vtkfx_fuzz_dir}/regressions/${name}")
    list(APPEND inputs "${vtkfx_fuzz_dir}/regressions/${name}")
  endif()
  add_test(NAME fuzz.replay.${name} COMMAND vtkfx-fuzz-replay-${name} ${inputs})
  set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS "fuzz" TIMEOUT 300
    ENVIRONMENT "TMPDIR=${vtkfx_test_output}")
endforeach()
