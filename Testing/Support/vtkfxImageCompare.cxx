#include "vtkfxImageCompare.h"

#include <OpenImageIO/imagebuf.h>     // reading the images
#include <OpenImageIO/imagebufalgo.h> // compare, absdiff

#include <cmath>   // std::sqrt
#include <sstream> // messages

namespace vtkfx
{
namespace
{
constexpr double Levels = 255.0;

void Judge(ImageComparison& result, const ImageTolerance& tolerance)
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

ImageComparison Fail(const std::string& why)
{
  ImageComparison result;
  result.Failure = why;
  return result;
}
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
ImageComparison CompareImageFiles(const std::string& rendered, const std::string& baseline,
  const ImageTolerance& tolerance, const std::string& diffPath)
{
  // Keep alpha as stored: by default OIIO premultiplies RGBA PNGs on read.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::ImageBuf a(rendered, 0, 0, nullptr, &config);
  if (!a.read(0, 0, true, OIIO::TypeDesc::FLOAT))
  {
    return Fail("cannot read the rendered image " + rendered + ": " + a.geterror());
  }
  OIIO::ImageBuf b(baseline, 0, 0, nullptr, &config);
  if (!b.read(0, 0, true, OIIO::TypeDesc::FLOAT))
  {
    return Fail("baseline " + baseline +
      " is missing or unreadable (make it with ./vtkfx test --rebaseline NAME, then look at it)");
  }
  const OIIO::ImageSpec& sa = a.spec();
  const OIIO::ImageSpec& sb = b.spec();
  if (sa.width != sb.width || sa.height != sb.height)
  {
    std::ostringstream why;
    why << "size mismatch: rendered " << sa.width << "x" << sa.height << ", baseline " << sb.width
        << "x" << sb.height;
    return Fail(why.str());
  }
  if (sa.nchannels != sb.nchannels)
  {
    std::ostringstream why;
    why << "channel mismatch: rendered has " << sa.nchannels << ", baseline " << sb.nchannels;
    return Fail(why.str());
  }

  const float failThreshold = static_cast<float>(tolerance.PixelTolerance / Levels);
  const OIIO::ImageBufAlgo::CompareResults cmp =
    OIIO::ImageBufAlgo::compare(a, b, failThreshold, failThreshold);
  // cmp.error is also set when values exceed the threshold; a real failure
  // leaves a message.
  const std::string oiioError = OIIO::geterror();
  if (cmp.error && !oiioError.empty())
  {
    return Fail("OpenImageIO could not compare the images: " + oiioError);
  }
  ImageComparison result;
  result.Width = sa.width;
  result.Height = sa.height;
  result.Channels = sa.nchannels;
  result.MaxError = cmp.maxerror * Levels;
  result.MaxX = cmp.maxx;
  result.MaxY = cmp.maxy;
  result.MaxChannel = cmp.maxc;
  result.Rms = cmp.rms_error * Levels;
  result.BadPixels = static_cast<long>(cmp.nfail);
  Judge(result, tolerance);

  if (!diffPath.empty())
  {
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
    diff = OIIO::ImageBufAlgo::mul(diff, 10.0f);
    if (diff.nchannels() == 4)
    {
      // opaque, so that the difference is visible whatever the viewer does with alpha
      OIIO::ImageBufAlgo::fill(
        diff, { 1.0f }, OIIO::ROI(0, diff.spec().width, 0, diff.spec().height, 0, 1, 3, 4));
    }
    diff.write(diffPath, OIIO::TypeDesc::UINT8);
  }
  return result;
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
  Judge(result, tolerance);
  return result;
}
}
