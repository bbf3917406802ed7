// Image comparison for vtkfx's baseline tests, built on OpenImageIO.
//
// Differences are measured in 8-bit levels (0..255) per channel, over every
// channel both images have (RGBA for vtkfx's PNGs).
#ifndef vtkfxImageCompare_h
#define vtkfxImageCompare_h

#include <string> // paths and messages

namespace vtkfx
{
/// The thresholds an image test fails on. Defaults are tight: llvmpipe is
/// deterministic on one machine.
struct ImageTolerance
{
  double PixelTolerance = 2.0; ///< a channel differing by more is a bad pixel
  long MaxBadPixels = 0;       ///< more bad pixels than this fails
  double MaxError = 255.0;     ///< largest channel difference allowed
  double MaxRms = 1.0;         ///< RMS difference over all channels allowed
};

/// What the comparison found.
struct ImageComparison
{
  bool Passed = false;
  std::string Failure; ///< why it failed, one line; empty when it passed
  int Width = 0, Height = 0, Channels = 0;
  double MaxError = 0.0;                  ///< levels
  int MaxX = 0, MaxY = 0, MaxChannel = 0; ///< where MaxError is (row 0 at the top)
  double Rms = 0.0;                       ///< levels
  long BadPixels = 0;                     ///< pixels with a channel over PixelTolerance

  /// "max error 3 levels at (10,4) channel 1, RMS 0.02 levels, 2 pixels over 2 levels"
  std::string Summary() const;
};

/// Compares two image files. Missing or unreadable files and size or channel
/// mismatches fail with a message saying so. When diffPath is not empty and
/// the images could be compared, the absolute difference times 10 (opaque)
/// is written there.
ImageComparison CompareImageFiles(const std::string& rendered, const std::string& baseline,
  const ImageTolerance& tolerance, const std::string& diffPath = std::string());

/// Compares two 8-bit RGBA buffers (rows bottom to top, as GL reads them).
ImageComparison CompareRGBA8(const unsigned char* a, const unsigned char* b, int width, int height,
  const ImageTolerance& tolerance);
}

#endif
