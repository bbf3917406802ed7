# The example pipelines: short programs a VTK user would copy from, which
# nothing links (as VTK's Examples/). The applications are in Applications/.
set(vtkfx_example_vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonComputationalGeometry VTK::FiltersCore VTK::FiltersGeometry
  VTK::FiltersSources VTK::IOChemistry VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2)

# Each takes --output FILE.png (and --data DIR where it reads Data/ files).
# Every Examples/*.cxx is one (a new effect's example joins by its file alone).
file(GLOB vtkfx_examples RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
list(TRANSFORM vtkfx_examples REPLACE "\\.cxx$" "")
if(NOT VTKFX_BUILD_EXAMPLES)
  set(vtkfx_examples)
endif()
foreach(example IN LISTS vtkfx_examples)
  add_executable(${example} ${example}.cxx)
  target_link_libraries(${example} PRIVATE vtkfx::Effects vtkfx::Headless ${vtkfx_example_vtk_modules})
  target_compile_definitions(${example} PRIVATE VTKFX_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
  set_target_properties(${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endforeach()
