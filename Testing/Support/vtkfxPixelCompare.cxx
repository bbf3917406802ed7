#include "vtkfxPixelCompare.h"

#include <cmath>   // std::sqrt, std::abs
#include <sstream> // messages

namespace vtkfx
{
//------------------------------------------------------------------------------
void JudgeComparison(ImageComparison& result, const ImageTolerance& tolerance)
{
  std::ostringstream why;
  if (result.BadPixels > tolerance.MaxBadPixels)
  {
    why << result.BadPixels << " pixels differ by more than " << tolerance.PixelTolerance
        << " levels (at most " << tolerance.MaxBadPixels << " allowed); ";
  }
  if (result.MaxError > tolerance.MaxError)
  {
    why << "max error " << result.MaxError << " levels > " << tolerance.MaxError << "; ";
  }
  if (result.Rms > tolerance.MaxRms)
  {
    why << "RMS " << result.Rms << " levels > " << tolerance.MaxRms << "; ";
  }
  result.Failure = why.str();
  if (!result.Failure.empty())
  {
    result.Failure.resize(result.Failure.size() - 2);
  }
  result.Passed = result.Failure.empty();
}

//------------------------------------------------------------------------------
std::string ImageComparison::Summary() const
{
  std::ostringstream out;
  out << Width << "x" << Height << "x" << Channels << ": max error " << MaxError << " levels at ("
      << MaxX << "," << MaxY << ") channel " << MaxChannel << ", RMS " << Rms << " levels, "
      << BadPixels << " bad pixels";
  return out.str();
}

//------------------------------------------------------------------------------
ImageComparison CompareRGBA8(const unsigned char* a, const unsigned char* b, int width, int height,
  const ImageTolerance& tolerance)
{
  ImageComparison result;
  result.Width = width;
  result.Height = height;
  result.Channels = 4;
  double sumSquares = 0.0;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      bool bad = false;
      for (int c = 0; c < 4; ++c)
      {
        const size_t i = 4 * (static_cast<size_t>(y) * width + x) + c;
        const double d = std::abs(static_cast<double>(a[i]) - b[i]);
        sumSquares += d * d;
        bad = bad || d > tolerance.PixelTolerance;
        if (d > result.MaxError)
        {
          result.MaxError = d;
          result.MaxX = x;
          result.MaxY = height - 1 - y; // report with row 0 at the top, as in the PNG
          result.MaxChannel = c;
        }
      }
      result.BadPixels += bad ? 1 : 0;
    }
  }
  const double values = 4.0 * width * height;
  result.Rms = values > 0 ? std::sqrt(sumSquares / values) : 0.0;
  JudgeComparison(result, tolerance);
  return result;
}
}
