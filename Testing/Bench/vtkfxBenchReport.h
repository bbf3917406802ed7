// The benchmark report: CSV, a Markdown table and plots drawn with VTK's
// Charts through the headless window.
#ifndef vtkfxBenchReport_h
#define vtkfxBenchReport_h

#include "vtkfxBenchScenes.h" // Case

#include <string>
#include <vector>

namespace vtkfx
{
namespace bench
{
/// Writes results.csv, results.md, frame_time.png and ratio.png into dir.
bool WriteReport(const std::vector<Case>& cases, const std::string& dir);
}
}

#endif
