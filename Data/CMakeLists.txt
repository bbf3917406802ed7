# Generators of the datasets in this folder (the files are committed; a test
# checks they still match their generator).
add_executable(vtkfx-make-data vtkfx-make-data.cxx)
target_link_libraries(vtkfx-make-data PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::CommonComputationalGeometry
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::FiltersSources VTK::IOXML
  VTK::IOImage)
set_target_properties(vtkfx-make-data PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
