# The vtkfxParaView plugin: vtkfx::Parameters and vtkfx::Effects (built from Module/, as for the VTK modules),
# the representations (Plugin/Representations) and the ServerManager XML written from the
# parameter descriptions.
set(vtkfx_source_dir "${CMAKE_CURRENT_SOURCE_DIR}/../..")

# The modules go into the plugin's own shared library: static here, position independent.
set(BUILD_SHARED_LIBS OFF)
vtk_module_scan(
  MODULE_FILES     "${vtkfx_source_dir}/Module/Parameters/vtk.module"
                   "${vtkfx_source_dir}/Module/Effects/vtk.module"
                   "${vtkfx_source_dir}/Plugin/Representations/vtk.module"
  REQUEST_MODULES  vtkfx::Parameters vtkfx::Effects vtkfx::ParaViewRepresentations
  PROVIDES_MODULES vtkfx_modules
  ENABLE_TESTS     OFF)
vtk_module_build(MODULES ${vtkfx_modules} PACKAGE vtkfxParaView INSTALL_HEADERS OFF)

# The plugin's names for the parameter descriptions (names, ranges, defaults, help,
# factories) that vtkfx::Effects declares with each effect and vtkfx-render and the
# viewer read.
add_library(vtkfxParaViewCommand STATIC vtkfxParaViewNames.cxx)
target_include_directories(vtkfxParaViewCommand PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vtkfxParaViewCommand PUBLIC vtkfx::Effects VTK::RenderingCore)

# The ServerManager XML, written from the descriptions at build time.
add_executable(vtkfx-paraview-xml vtkfxParaViewXML.cxx)
# (VTK::opengl: the descriptions live in the effects' objects, which call GL; the static
# vtkfx::Effects does not carry ParaView's GL libraries to a program)
target_link_libraries(vtkfx-paraview-xml PRIVATE vtkfxParaViewCommand VTK::opengl)
set(vtkfx_xml "${CMAKE_CURRENT_BINARY_DIR}/vtkfxParaView.xml")
add_custom_command(OUTPUT "${vtkfx_xml}"
  COMMAND vtkfx-paraview-xml "${vtkfx_xml}"
  DEPENDS vtkfx-paraview-xml
  COMMENT "vtkfx: the plugin's ServerManager XML from the parameter descriptions")
# (paraview_add_plugin's XML target, in this folder, runs the command above)

set(BUILD_SHARED_LIBS ON) # the plugin: a shared library ParaView loads
paraview_add_plugin(vtkfxParaView
  VERSION            "${PROJECT_VERSION}"
  MODULES            vtkfx::ParaViewRepresentations
  SERVER_MANAGER_XML "${vtkfx_xml}"
  XML_DOCUMENTATION  OFF)
