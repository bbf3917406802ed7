# vtkfxParaView: vtkfx's effects in ParaView, pvpython, pvbatch and pvserver.
#
# A project of its own, built against Debian's ParaView 5.11 (Debian 12, with VTK 9.2 inside) or
# 5.13 (Debian 13, with VTK 9.3) from the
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
# 5.11 or later, asked without a version: ParaView's package accepts only its own minor version
# (5.13's refuses "5.11"), and a plugin is built for one ParaView version and loads in that one
find_package(ParaView REQUIRED COMPONENTS RemotingViews RemotingServerManager VTKExtensionsCore)
if(ParaView_VERSION VERSION_LESS 5.11)
  message(FATAL_ERROR "vtkfxParaView needs ParaView 5.11 or later; found ${ParaView_VERSION}")
endif()
set(vtkfx_paraview_version "${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}")

set(CMAKE_POSITION_INDEPENDENT_CODE ON) # static modules inside the plugin's shared library

# The plugin itself: Plugin/vtkfxParaView (paraview.plugin). Each plugin lives in its own folder
# of lib/paraview-X.Y/plugins (ParaView's X.Y), where PV_PLUGIN_PATH points (./vtkfx paraview run).
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/vtkfxParaView/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  vtkfx_plugins)
paraview_plugin_build(
  PLUGINS                   ${vtkfx_plugins}
  LIBRARY_SUBDIRECTORY      "paraview-${vtkfx_paraview_version}/plugins"
  INSTALL_HEADERS           OFF
  DISABLE_XML_DOCUMENTATION ON) # the documentation in XML needs Qt 5's help tools
