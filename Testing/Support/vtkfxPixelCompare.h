// Pixel comparison for vtkfx's baseline tests and the bench's error columns: two 8-bit RGBA
// buffers, and the verdict against a tolerance. No image library: the bench links this alone
// (vtkfxImageCompare.h reads image files through OpenImageIO).
//
// Differences are measured in 8-bit levels (0..255) per channel, over every
// channel both images have (RGBA for vtkfx's PNGs).
#ifndef vtkfxPixelCompare_h
#define vtkfxPixelCompare_h

#include <string> // messages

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

/// Compares two 8-bit RGBA buffers (rows bottom to top, as GL reads them).
ImageComparison CompareRGBA8(const unsigned char* a, const unsigned char* b, int width, int height,
  const ImageTolerance& tolerance);

/// Sets result.Passed and result.Failure from its measures and the tolerance.
void JudgeComparison(ImageComparison& result, const ImageTolerance& tolerance);
}

#endif
