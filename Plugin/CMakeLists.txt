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
# vtkfx::Effects reads the texture effects' image files through OpenImageIO
include("${CMAKE_CURRENT_SOURCE_DIR}/../CMake/vtkfxOpenImageIO.cmake")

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

# ---- the Debian package (./vtkfx package): vtkfx-paraview --------------------------------------
# The plugin where this ParaView looks for plugins by name (lib/paraview-X.Y/plugins/NAME/), an
# XML file marking it to load at start-up, and the configuration file that makes ParaView read
# that XML: Debian's ParaView reads one fixed file, lib/paraview-X.Y/paraview.conf (5.13, owned by
# the paraview package: diverted by this package's preinst and given back by its postrm) or, where
# there is none, paraview.conf beside the executable (5.11: /usr/bin/paraview.conf, no package's).
# Each line names an XML file of plugins; the packaged file keeps the lines ParaView's own had.
# Documentation/packages.md.
set(vtkfx_plugin_dir "${CMAKE_INSTALL_LIBDIR}/paraview-${vtkfx_paraview_version}/plugins")
set(vtkfx_plugin_xml "${vtkfx_plugin_dir}/vtkfxParaView/vtkfxParaView.plugins.xml")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package/vtkfxParaView.plugins.xml"
  "<?xml version=\"1.0\"?>\n<Plugins>\n  <Plugin name=\"vtkfxParaView\" auto_load=\"1\"\n"
  "    filename=\"/usr/${vtkfx_plugin_dir}/vtkfxParaView/vtkfxParaView.so\"/>\n</Plugins>\n")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/package/vtkfxParaView.plugins.xml"
  DESTINATION "${vtkfx_plugin_dir}/vtkfxParaView" COMPONENT paraview_plugins)
set(vtkfx_paraview_conf "/usr/${CMAKE_INSTALL_LIBDIR}/paraview-${vtkfx_paraview_version}/paraview.conf")
if(EXISTS "${vtkfx_paraview_conf}")
  file(STRINGS "${vtkfx_paraview_conf}" vtkfx_conf_lines)
  set(vtkfx_conf_destination "${CMAKE_INSTALL_LIBDIR}/paraview-${vtkfx_paraview_version}")
  set(vtkfx_conf_diverted "${vtkfx_paraview_conf}")
else()
  set(vtkfx_conf_lines "/usr/${vtkfx_plugin_dir}/paraview.plugins.xml")
  set(vtkfx_conf_destination "${CMAKE_INSTALL_BINDIR}")
  set(vtkfx_conf_diverted "")
endif()
list(APPEND vtkfx_conf_lines "/usr/${vtkfx_plugin_xml}")
list(JOIN vtkfx_conf_lines "\n" vtkfx_conf_text)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package/paraview.conf" "${vtkfx_conf_text}\n")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/package/paraview.conf"
  DESTINATION "${vtkfx_conf_destination}" COMPONENT paraview_plugins)
set(vtkfx_control_extra "")
if(vtkfx_conf_diverted)
  set(divert "dpkg-divert --package vtkfx-paraview --rename --divert ${vtkfx_conf_diverted}.distrib")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package/preinst"
    "#!/bin/sh\nset -e\n# ParaView reads this one file: the package's own takes its place\n"
    "if [ \"$1\" = install ] || [ \"$1\" = upgrade ]; then\n"
    "  ${divert} --add ${vtkfx_conf_diverted}\nfi\n")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package/postrm"
    "#!/bin/sh\nset -e\n"
    "if [ \"$1\" = remove ] || [ \"$1\" = purge ] || [ \"$1\" = abort-install ] || [ \"$1\" = disappear ]; then\n"
    "  ${divert} --remove ${vtkfx_conf_diverted}\nfi\n")
  file(CHMOD "${CMAKE_CURRENT_BINARY_DIR}/package/preinst" "${CMAKE_CURRENT_BINARY_DIR}/package/postrm"
    PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(vtkfx_control_extra
    "${CMAKE_CURRENT_BINARY_DIR}/package/preinst;${CMAKE_CURRENT_BINARY_DIR}/package/postrm")
endif()

set(CPACK_PACKAGE_NAME vtkfx-paraview)
set(CPACK_DEBIAN_PACKAGE_NAME vtkfx-paraview)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "vtkfx's effects as ParaView ${vtkfx_paraview_version} representations (plugin, loaded at start-up)")
include("${CMAKE_CURRENT_SOURCE_DIR}/../CMake/vtkfxDebianPackage.cmake") # what the packages share
set(CPACK_DEB_COMPONENT_INSTALL OFF)
# the plugin's library (ParaView 5.11 and 5.13 install it without a component) and the files
# above; not its static modules and CMake files (component development)
set(CPACK_INSTALL_CMAKE_PROJECTS
  "${CMAKE_CURRENT_BINARY_DIR};vtkfxParaView;Unspecified;/"
  "${CMAKE_CURRENT_BINARY_DIR};vtkfxParaView;paraview_plugins;/")
# The plugin links ParaView's own libraries (lib/paraview-X.Y/, no shlibs information), so the
# dependency is read the way dpkg-shlibdeps would: the packages owning what the plugin loads
# (./vtkfx package, dpkg -S), given here; a plugin is built for one ParaView X.Y
set(VTKFX_PARAVIEW_DEPENDS "" CACHE STRING "the package's Depends (./vtkfx package finds them)")
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${VTKFX_PARAVIEW_DEPENDS}")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA "${vtkfx_control_extra}")
include(CPack)
