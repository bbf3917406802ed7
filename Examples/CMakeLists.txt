# vtkfx-render (the command users and tests drive) and the example pipelines.
set(vtkfx_example_vtk_modules
  VTK::CommonCore VTK::CommonDataModel VTK::CommonComputationalGeometry VTK::FiltersCore VTK::FiltersGeometry
  VTK::FiltersSources VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOImage
  VTK::RenderingCore VTK::RenderingOpenGL2)



# The command layer, a library so that the unit tests can drive its parser.
add_library(vtkfxRenderCommand STATIC
  Render/vtkfxRenderOptions.cxx
  Render/vtkfxRenderScene.cxx)
target_include_directories(vtkfxRenderCommand PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Render")
target_link_libraries(vtkfxRenderCommand
  PUBLIC vtkfx::Effects
  PRIVATE ${vtkfx_example_vtk_modules} vtkfx::OpenImageIO)

add_executable(vtkfx-render Render/vtkfx-render.cxx)
target_link_libraries(vtkfx-render PRIVATE vtkfxRenderCommand)
set_target_properties(vtkfx-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS vtkfx-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Example pipelines: short programs a VTK user would copy from. Each takes
# --output FILE.png (and --data DIR where it reads Data/ files).
set(vtkfx_examples
  CadPartEdges
  CutawayShells
  FloatReadback
  HeadlessSphere
  OrderIndependentMethods
  SilhouetteJellyfish
  ToonCreature
  ToonMachinePart
  TranslucentIsosurfaces
  TwoSidedMobius)
foreach(example IN LISTS vtkfx_examples)
  add_executable(${example} ${example}.cxx)
  target_link_libraries(${example} PRIVATE vtkfx::Effects ${vtkfx_example_vtk_modules})
  target_compile_definitions(${example} PRIVATE VTKFX_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
  set_target_properties(${example} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endforeach()
