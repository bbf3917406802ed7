# The applications: vtkfx-render (the command users and tests drive) with its
# command layer, and vtkfx-viewer. They link vtkfx::Effects (and through it
# vtkfx::Parameters); nothing here is an example.
set(vtkfx_application_vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonComputationalGeometry VTK::FiltersCore VTK::FiltersGeometry
  VTK::FiltersSources VTK::IOChemistry VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2)

# The command layer, a library so that the unit tests can drive its parser.
# It links vtkfx::Effects only: the window comes from the program.
add_library(vtkfxRenderCommand STATIC
  Render/vtkfxFreedMemory.cxx
  Render/vtkfxMeshValidation.cxx
  Render/vtkfxRenderInteractive.cxx
  Render/vtkfxRenderOptions.cxx
  Render/vtkfxRenderScene.cxx)
target_include_directories(vtkfxRenderCommand PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Render")
set_target_properties(vtkfxRenderCommand PROPERTIES POSITION_INDEPENDENT_CODE ON) # into vtkfx._command
target_link_libraries(vtkfxRenderCommand
  PUBLIC vtkfx::Effects VTK::RenderingCore
  PRIVATE ${vtkfx_application_vtk_modules} VTK::InteractionStyle VTK::RenderingFreeType
    vtkfx::OpenImageIO)

# vtkfx-render draws headless (vtkfx::Headless); its twin vtkfx-render-x links
# vtkfx::Effects alone and draws in VTK's X window (--window x, --interactive).
add_executable(vtkfx-render Render/vtkfx-render.cxx)
target_compile_definitions(vtkfx-render PRIVATE VTKFX_RENDER_HEADLESS)
target_link_libraries(vtkfx-render PRIVATE vtkfx::Headless vtkfxRenderCommand)
add_executable(vtkfx-render-x Render/vtkfx-render.cxx)
target_link_libraries(vtkfx-render-x PRIVATE vtkfxRenderCommand VTK::RenderingUI X11)
vtk_module_autoinit(TARGETS vtkfx-render vtkfx-render-x MODULES
  VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingOpenGL2 VTK::RenderingUI)
set_target_properties(vtkfx-render vtkfx-render-x PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS vtkfx-render vtkfx-render-x RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}"
  COMPONENT tools)

# The Qt viewer (Debian: libvtk9-qt-dev, qtbase5-dev).
if(VTKFX_BUILD_VIEWER)
  add_subdirectory(Viewer)
endif()
