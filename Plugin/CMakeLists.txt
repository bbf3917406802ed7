# vtkfxParaView: vtkfx's effects in ParaView, pvpython, pvbatch and pvserver.
#
# A project of its own, built against Debian's ParaView 5.11 (and the VTK 9.2 inside it) from the
# same Module/ sources as the VTK module, in the ParaView environment that ./vtkfx paraview
# setup makes (a ParaView machine has no libvtk9-dev). ./vtkfx paraview build configures it.
cmake_minimum_required(VERSION 3.16)
# C: ParaView's config probes MPI's C interface
project(vtkfxParaView VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
include(GNUInstallDirs)

# Components, not the whole of ParaView: a plain find_package(ParaView) wants Qt 5's
# development files, which a server-side plugin does not use.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews RemotingServerManager VTKExtensionsCore)

set(CMAKE_POSITION_INDEPENDENT_CODE ON) # static modules inside the plugin's shared library

# The plugin itself: Plugin/vtkfxParaView (paraview.plugin). Each plugin lives in its own folder
# of lib/paraview-5.11/plugins, where PV_PLUGIN_PATH points (./vtkfx paraview run).
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/vtkfxParaView/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  vtkfx_plugins)
paraview_plugin_build(
  PLUGINS                   ${vtkfx_plugins}
  LIBRARY_SUBDIRECTORY      "paraview-5.11/plugins"
  INSTALL_HEADERS           OFF
  DISABLE_XML_DOCUMENTATION ON) # the documentation in XML needs Qt 5's help tools
