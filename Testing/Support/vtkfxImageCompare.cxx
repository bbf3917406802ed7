#include "vtkfxImageCompare.h"

#include <OpenImageIO/imagebuf.h>     // reading the images
#include <OpenImageIO/imagebufalgo.h> // compare, absdiff

#include <sstream> // messages

namespace vtkfx
{
namespace
{
constexpr double Levels = 255.0;

ImageComparison Fail(const std::string& why)
{
  ImageComparison result;
  result.Failure = why;
  return result;
}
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
  JudgeComparison(result, tolerance);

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
}
