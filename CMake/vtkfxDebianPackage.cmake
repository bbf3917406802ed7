# What every vtkfx Debian package shares (CMake/vtkfxPackaging.cmake's vtkfx and vtkfx-dev,
# Plugin/CMakeLists.txt's vtkfx-paraview): the maintainer, the version, the release of Debian
# the build runs on in the package's release (1~debian12: the packages of one release link its
# libraries), the file names, the section and the install prefix. Include it after
# CPACK_PACKAGE_NAME and before include(CPack).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_CONTACT "vtkfx developers <vtkfx@localhost>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
file(STRINGS /etc/os-release vtkfx_os_version REGEX "^VERSION_ID=")
string(REGEX REPLACE "^VERSION_ID=\"?([0-9]+).*" "\\1" vtkfx_os_version "${vtkfx_os_version}")
set(CPACK_DEBIAN_PACKAGE_RELEASE "1~debian${vtkfx_os_version}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # NAME_VERSION-RELEASE_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://en.wikibooks.org/wiki/GLSL_Programming/Unity")
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
