# vtkfx-render (the command users and tests drive) and the example pipelines.
set(vtkfx_example_vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonComputationalGeometry VTK::FiltersCore VTK::FiltersGeometry
  VTK::FiltersSources VTK::IOChemistry VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2)



# The command layer, a library so that the unit tests can drive its parser.
# It links vtkfx::Effects only: the window comes from the program.
add_library(vtkfxRenderCommand STATIC
  Render/vtkfxMeshValidation.cxx
  Render/vtkfxRenderInteractive.cxx
  Render/vtkfxRenderOptions.cxx
  Render/vtkfxRenderScene.cxx)
target_include_directories(vtkfxRenderCommand PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Render")
set_target_properties(vtkfxRenderCommand PROPERTIES POSITION_INDEPENDENT_CODE ON) # into vtkfx._command
target_link_libraries(vtkfxRenderCommand
  PUBLIC vtkfx::Effects VTK::RenderingCore
  PRIVATE ${vtkfx_example_vtk_modules} VTK::InteractionStyle VTK::RenderingFreeType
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
install(TARGETS vtkfx-render vtkfx-render-x RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Example pipelines: short programs a VTK user would copy from. Each takes
# --output FILE.png (and --data DIR where it reads Data/ files).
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

# The Qt viewer (Debian: libvtk9-qt-dev, qtbase5-dev).
if(VTKFX_BUILD_VIEWER)
  add_subdirectory(Viewer)
endif()
