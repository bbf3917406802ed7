// vtkfx-compare: compares a rendered PNG with its baseline for ctest.
//
//   vtkfx-compare RENDERED BASELINE [--pixel-tolerance LEVELS] [--max-bad-pixels N]
//                 [--max-error LEVELS] [--max-rms LEVELS] [--diff FILE]
//
// Prints the measurements; exits 0 when within the thresholds, 1 when not (or
// when the baseline is missing), 2 on bad arguments.
#include "vtkfxImageCompare.h"

#include <cstdlib>  // std::strtod
#include <iostream> // the report
#include <string>   // arguments

int main(int argc, char* argv[])
{
  vtkfx::ImageTolerance tolerance;
  std::string files[2];
  int nfiles = 0;
  std::string diff;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto number = [&](double& out) {
      char* end = nullptr;
      if (i + 1 < argc)
      {
        out = std::strtod(argv[i + 1], &end);
      }
      if (i + 1 >= argc || *end != '\0' || out < 0)
      {
        std::cerr << "vtkfx-compare: " << arg << " needs a number >= 0\n";
        std::exit(2);
      }
      ++i;
    };
    double value = 0;
    if (arg == "--pixel-tolerance")
    {
      number(tolerance.PixelTolerance);
    }
    else if (arg == "--max-bad-pixels")
    {
      number(value);
      tolerance.MaxBadPixels = static_cast<long>(value);
    }
    else if (arg == "--max-error")
    {
      number(tolerance.MaxError);
    }
    else if (arg == "--max-rms")
    {
      number(tolerance.MaxRms);
    }
    else if (arg == "--diff" && i + 1 < argc)
    {
      diff = argv[++i];
    }
    else if (!arg.empty() && arg[0] != '-' && nfiles < 2)
    {
      files[nfiles++] = arg;
    }
    else
    {
      std::cerr << "vtkfx-compare: unknown argument " << arg << "\n";
      return 2;
    }
  }
  if (nfiles != 2)
  {
    std::cerr << "usage: vtkfx-compare RENDERED BASELINE [--pixel-tolerance L] "
                 "[--max-bad-pixels N] [--max-error L] [--max-rms L] [--diff FILE]\n";
    return 2;
  }
  const vtkfx::ImageComparison result =
    vtkfx::CompareImageFiles(files[0], files[1], tolerance, diff);
  if (result.Width > 0)
  {
    std::cout << "compared " << files[0] << " with " << files[1] << ": " << result.Summary()
              << "\n";
  }
  if (!result.Passed)
  {
    std::cout << "FAILED: " << result.Failure << "\n  rendered: " << files[0] << "\n";
    if (!diff.empty() && result.Width > 0)
    {
      std::cout << "  diff (x10): " << diff << "\n";
    }
    return 1;
  }
  std::cout << "passed (pixel tolerance " << tolerance.PixelTolerance << ", max bad pixels "
            << tolerance.MaxBadPixels << ", max error " << tolerance.MaxError << ", max RMS "
            << tolerance.MaxRms << ")\n";
  return 0;
}
