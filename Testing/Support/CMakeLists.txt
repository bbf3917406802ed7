# Image comparison (OpenImageIO) for baseline tests: a library for the unit
# tests and the vtkfx-compare command that image tests, in vtkfx and in
# downstream projects, run.


# vtkfxPixelCompare: buffers alone, no image library (the bench: its GPU bundle carries no
# OpenImageIO, whose closure is 345 MB); vtkfxImageCompare: files, through OpenImageIO.
add_library(vtkfxPixelCompare STATIC vtkfxPixelCompare.cxx)
target_include_directories(vtkfxPixelCompare PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(vtkfxPixelCompare PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(vtkfxImageCompare STATIC vtkfxImageCompare.cxx)
target_link_libraries(vtkfxImageCompare PUBLIC vtkfxPixelCompare vtkfx::OpenImageIO)
set_target_properties(vtkfxImageCompare PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(vtkfx-compare vtkfx-compare.cxx)
target_link_libraries(vtkfx-compare PRIVATE vtkfxImageCompare)
set_target_properties(vtkfx-compare PROPERTIES EXPORT_NAME compare
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

install(TARGETS vtkfx-compare EXPORT vtkfx-tools RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  COMPONENT tools)
install(EXPORT vtkfx-tools NAMESPACE vtkfx:: FILE vtkfx-tools-targets.cmake
  DESTINATION "${vtkfx_cmake_destination}" COMPONENT development)
export(EXPORT vtkfx-tools NAMESPACE vtkfx::
  FILE "${CMAKE_BINARY_DIR}/${vtkfx_cmake_destination}/vtkfx-tools-targets.cmake")
