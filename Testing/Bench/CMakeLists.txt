# ./vtkfx bench: Google Benchmark frame times, as ratios to plain VTK in the
# same run, with the error of approximate methods. Never a ctest test.
find_package(benchmark REQUIRED)
add_executable(vtkfx-bench
  vtkfx-bench.cxx
  vtkfxBenchBodies.cxx
  vtkfxBenchSpheres.cxx
  vtkfxBenchReport.cxx
  vtkfxBenchCutaway.cxx
  vtkfxBenchLighting.cxx
  vtkfxBenchScenes.cxx
  vtkfxBenchShadows.cxx
  vtkfxBenchTextures.cxx
  vtkfxBenchToon.cxx)
target_compile_definitions(vtkfx-bench PRIVATE VTKFX_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
target_link_libraries(vtkfx-bench PRIVATE
  vtkfx::Effects vtkfx::Headless vtkfxPixelCompare vtkfxRenderCommand benchmark::benchmark
  VTK::ChartsCore VTK::CommonComputationalGeometry VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersHybrid VTK::FiltersSources VTK::ImagingCore
  VTK::IOXML VTK::IOImage VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::RenderingFreeType VTK::RenderingOpenGL2)
# no GL of its own: a frame is waited for through vtkRenderWindow::WaitForCompletion (VTK's
# glFinish), so no GLEW (VTK 9.1 to 9.3) or glad (9.4+) target here
vtk_module_autoinit(TARGETS vtkfx-bench MODULES
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType VTK::RenderingOpenGL2)
set_target_properties(vtkfx-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
