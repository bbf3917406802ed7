// vtkfx::CompareImageFiles: what passes, what fails and what it reports.
#include "vtkfxImageCompare.h"

#include <OpenImageIO/imagebuf.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace
{
const int W = 32, H = 24;

std::string TempPath(const std::string& name)
{
  return std::string(VTKFX_TEST_OUTPUT_DIR) + "/compare_" + name;
}

// A deterministic gradient image, with one pixel optionally changed.
std::string WriteImage(const std::string& name, int width, int height, int changedX = -1,
  int changedY = -1, int delta = 0, int channels = 4)
{
  std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * channels);
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      for (int c = 0; c < channels; ++c)
      {
        int v = (x * 7 + y * 5 + c * 40) % 200 + 20;
        if (x == changedX && y == changedY && c == 1)
        {
          v += delta;
        }
        pixels[(static_cast<size_t>(y) * width + x) * channels + c] = static_cast<unsigned char>(v);
      }
    }
  }
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1); // write the values as given
  OIIO::ImageBuf buffer(spec, pixels.data());
  std::string path = TempPath(name);
  EXPECT_TRUE(buffer.write(path)) << buffer.geterror();
  return path;
}
}

TEST(ImageCompare, IdenticalImagesHaveZeroError)
{
  const std::string a = WriteImage("same_a.png", W, H);
  const std::string b = WriteImage("same_b.png", W, H);
  vtkfx::ImageTolerance strict;
  strict.PixelTolerance = 0;
  strict.MaxRms = 0;
  strict.MaxError = 0;
  const vtkfx::ImageComparison result = vtkfx::CompareImageFiles(a, b, strict);
  EXPECT_TRUE(result.Passed) << result.Failure;
  EXPECT_EQ(result.MaxError, 0.0);
  EXPECT_EQ(result.Rms, 0.0);
  EXPECT_EQ(result.BadPixels, 0);
  EXPECT_EQ(result.Width, W);
  EXPECT_EQ(result.Height, H);
  EXPECT_EQ(result.Channels, 4);
}

TEST(ImageCompare, OnePixelBeyondToleranceFailsAndIsLocated)
{
  const std::string a = WriteImage("one_a.png", W, H);
  const std::string b = WriteImage("one_b.png", W, H, 9, 4, 10);
  const std::string diff = TempPath("one_diff.png");
  std::remove(diff.c_str());
  const vtkfx::ImageComparison result = vtkfx::CompareImageFiles(b, a, {}, diff);
  EXPECT_FALSE(result.Passed);
  EXPECT_EQ(result.BadPixels, 1);
  EXPECT_NEAR(result.MaxError, 10.0, 1e-3);
  EXPECT_EQ(result.MaxX, 9);
  EXPECT_EQ(result.MaxY, 4);
  EXPECT_EQ(result.MaxChannel, 1);
  EXPECT_NE(result.Failure.find("1 pixels differ by more than 2 levels"), std::string::npos)
    << result.Failure;

  // The diff image shows the difference x10 in the changed channel, opaque.
  OIIO::ImageBuf d(diff);
  ASSERT_TRUE(d.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << d.geterror();
  float value[4];
  d.getpixel(9, 4, value, 4);
  EXPECT_NEAR(value[1] * 255.0f, 100.0f, 0.5f);
  EXPECT_NEAR(value[0], 0.0f, 1e-6f);
  EXPECT_NEAR(value[3], 1.0f, 1e-6f);
  d.getpixel(0, 0, value, 4);
  EXPECT_NEAR(value[1], 0.0f, 1e-6f);
}

TEST(ImageCompare, DifferenceWithinTolerancePasses)
{
  const std::string a = WriteImage("small_a.png", W, H);
  const std::string b = WriteImage("small_b.png", W, H, 3, 3, 2);
  const vtkfx::ImageComparison result = vtkfx::CompareImageFiles(b, a, {});
  EXPECT_TRUE(result.Passed) << result.Failure;
  EXPECT_NEAR(result.MaxError, 2.0, 1e-3);
  EXPECT_EQ(result.BadPixels, 0);

  vtkfx::ImageTolerance exact;
  exact.PixelTolerance = 1;
  EXPECT_FALSE(vtkfx::CompareImageFiles(b, a, exact).Passed);
}

TEST(ImageCompare, BadPixelBudgetAndRmsAreEnforced)
{
  const std::string a = WriteImage("budget_a.png", W, H);
  const std::string b = WriteImage("budget_b.png", W, H, 5, 5, 30);
  vtkfx::ImageTolerance budget;
  budget.MaxBadPixels = 1;
  EXPECT_TRUE(vtkfx::CompareImageFiles(b, a, budget).Passed);
  budget.MaxError = 20;
  const vtkfx::ImageComparison capped = vtkfx::CompareImageFiles(b, a, budget);
  EXPECT_FALSE(capped.Passed);
  EXPECT_NE(capped.Failure.find("max error 30"), std::string::npos) << capped.Failure;
  budget.MaxError = 255;
  budget.MaxRms = 0.1; // one channel off by 30 in 32*24*4 values: RMS 0.44
  const vtkfx::ImageComparison rms = vtkfx::CompareImageFiles(b, a, budget);
  EXPECT_FALSE(rms.Passed);
  EXPECT_NEAR(rms.Rms, 30.0 / std::sqrt(W * H * 4.0), 1e-3);
}

TEST(ImageCompare, SizeMismatchIsAClearFailure)
{
  const std::string a = WriteImage("size_a.png", W, H);
  const std::string b = WriteImage("size_b.png", W + 1, H);
  const vtkfx::ImageComparison result = vtkfx::CompareImageFiles(b, a, {});
  EXPECT_FALSE(result.Passed);
  EXPECT_EQ(result.Failure, "size mismatch: rendered 33x24, baseline 32x24");
}

TEST(ImageCompare, ChannelMismatchIsAClearFailure)
{
  const std::string a = WriteImage("chan_a.png", W, H);
  const std::string b = WriteImage("chan_b.png", W, H, -1, -1, 0, 3);
  const vtkfx::ImageComparison result = vtkfx::CompareImageFiles(b, a, {});
  EXPECT_FALSE(result.Passed);
  EXPECT_EQ(result.Failure, "channel mismatch: rendered has 3, baseline 4");
}

TEST(ImageCompare, MissingBaselineFails)
{
  const std::string a = WriteImage("missing_a.png", W, H);
  const vtkfx::ImageComparison result =
    vtkfx::CompareImageFiles(a, TempPath("does_not_exist.png"), {});
  EXPECT_FALSE(result.Passed);
  EXPECT_NE(result.Failure.find("is missing or unreadable"), std::string::npos) << result.Failure;
}

TEST(ImageCompare, BufferComparisonMatchesFileComparison)
{
  std::vector<unsigned char> a(8 * 8 * 4, 100), b = a;
  b[(2 * 8 + 3) * 4 + 2] = 110; // pixel (3, row 2 from the bottom), channel 2
  const vtkfx::ImageComparison result = vtkfx::CompareRGBA8(b.data(), a.data(), 8, 8, {});
  EXPECT_FALSE(result.Passed);
  EXPECT_EQ(result.BadPixels, 1);
  EXPECT_EQ(result.MaxError, 10.0);
  EXPECT_EQ(result.MaxX, 3);
  EXPECT_EQ(result.MaxY, 5); // row 2 from the bottom of 8 is row 5 from the top
  EXPECT_EQ(result.MaxChannel, 2);
  EXPECT_TRUE(vtkfx::CompareRGBA8(a.data(), a.data(), 8, 8, {}).Passed);
}
