# OpenImageIO without its CMake config: Debian bookworm's OpenImageIOTargets
# names /usr/include/opencv4 in its include directories, which does not exist
# unless libopencv-dev is installed, and CMake then refuses to generate.
find_path(VTKFX_OIIO_INCLUDE_DIR NAMES OpenImageIO/imageio.h)
find_library(VTKFX_OIIO_LIBRARY NAMES OpenImageIO)
find_library(VTKFX_OIIO_UTIL_LIBRARY NAMES OpenImageIO_Util)
if(NOT VTKFX_OIIO_INCLUDE_DIR OR NOT VTKFX_OIIO_LIBRARY OR NOT VTKFX_OIIO_UTIL_LIBRARY)
  message(FATAL_ERROR "vtkfx needs OpenImageIO (Debian: apt-get install libopenimageio-dev)")
endif()
if(NOT TARGET vtkfx::OpenImageIO)
  add_library(vtkfx::OpenImageIO INTERFACE IMPORTED)
  set_target_properties(vtkfx::OpenImageIO PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${VTKFX_OIIO_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${VTKFX_OIIO_LIBRARY};${VTKFX_OIIO_UTIL_LIBRARY}")
endif()
