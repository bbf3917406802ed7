// Image comparison for vtkfx's baseline tests: image files read through OpenImageIO, measured
// as vtkfxPixelCompare.h says.
#ifndef vtkfxImageCompare_h
#define vtkfxImageCompare_h

#include "vtkfxPixelCompare.h" // the tolerance and the result

#include <string> // paths

namespace vtkfx
{
/// Compares two image files. Missing or unreadable files and size or channel
/// mismatches fail with a message saying so. When diffPath is not empty and
/// the images could be compared, the absolute difference times 10 (opaque)
/// is written there.
ImageComparison CompareImageFiles(const std::string& rendered, const std::string& baseline,
  const ImageTolerance& tolerance, const std::string& diffPath = std::string());
}

#endif
