# vtkfx-viewer: the Qt viewer (QVTKOpenGLNativeWidget), vtkfx::Effects alone.
# Qt 5 and VTK::GUISupportQt are found by the top-level CMakeLists.txt.

# The window as a library: the viewer and its event-driven test use it.
add_library(vtkfxViewer STATIC vtkfxViewerWindow.cxx)
target_include_directories(vtkfxViewer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkfxViewer
  PUBLIC vtkfxRenderCommand Qt5::Widgets VTK::GUISupportQt
  PRIVATE vtkfx::Effects VTK::RenderingCore VTK::RenderingOpenGL2)

add_executable(vtkfx-viewer vtkfx-viewer.cxx)
target_link_libraries(vtkfx-viewer PRIVATE vtkfxViewer)
vtk_module_autoinit(TARGETS vtkfx-viewer MODULES
  VTK::GUISupportQt VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingOpenGL2
  VTK::RenderingUI)
set_target_properties(vtkfx-viewer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS vtkfx-viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT tools)
