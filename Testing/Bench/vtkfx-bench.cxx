// vtkfx-bench: frame time of scenes with and without vtkfx, each as a ratio to
// plain VTK rendering of the same scene measured in the same run, and the
// error of each approximate method against an exact reference.
//
//   vtkfx-bench --output-dir DIR [Google Benchmark flags]
//
// Writes DIR/results.csv, DIR/results.md and a chart per scene and measure
// (DIR/<scene>_ratio.png, <scene>_speed_accuracy.png, <scene>_outline_quality.png).
// llvmpipe renders on the CPU, so absolute times say little from one machine
// to the next; the ratios are what to compare: each row's frames are drawn
// interleaved with its baseline's, in one benchmark.
#include "vtkfxBenchReport.h"
#include "vtkfxBenchScenes.h"

#include <benchmark/benchmark.h>

#include <cstdlib> // setenv
#include <iostream>
#include <malloc.h> // mallopt
#include <string>
#include <vector>

namespace
{
// Keeps every run for the report after the console has shown it.
class CollectingReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run>& runs) override
  {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
    {
      // the median of the repetitions when there are several, else the run
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      if ((median || run.run_type == Run::RT_Iteration) && !run.error_occurred)
      {
        this->Times[run.run_name.function_name] = run.GetAdjustedRealTime(); // without /manual_time
        auto base = run.counters.find("baseline_ms");
        if (base != run.counters.end())
        {
          this->Baselines[run.run_name.function_name] = base->second.value;
        }
      }
    }
  }
  std::map<std::string, double> Times;     // ms per frame, by benchmark name
  std::map<std::string, double> Baselines; // the baseline's, interleaved with it
};
}

int main(int argc, char* argv[])
{
  // Frames of two scenes drawn in turn made glibc give llvmpipe's per-frame
  // buffers back to the kernel and map them again every frame: page faults
  // took about a fifth of the main thread and added 10-20 ms at 179k
  // triangles, more to the larger scene, which skewed interleaved ratios.
  // Freed memory is kept instead (the largest mmap threshold glibc takes).
  if (!mallopt(M_MMAP_THRESHOLD, 32 << 20) || !mallopt(M_TRIM_THRESHOLD, 1 << 30))
  {
    std::cerr << "vtkfx-bench: malloc's thresholds could not be set: ratios may be skewed\n";
  }
  // One llvmpipe rasterizer thread: with two cores and a shared machine, the
  // default (a thread a core, beside the main thread) made ratios swing by 3x
  // between runs; single-threaded they repeat within a few percent. Set
  // LP_NUM_THREADS yourself to measure otherwise.
  setenv("LP_NUM_THREADS", "1", 0);
  std::string outputDir = ".";
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--output-dir" && i + 1 < argc)
    {
      outputDir = argv[++i];
    }
    else
    {
      args.push_back(argv[i]);
    }
  }
  // Unless told otherwise: half a second a case, the median of three
  // repetitions (this machine is shared, single runs are noisy).
  static char defaultMinTime[] = "--benchmark_min_time=0.5";
  static char defaultRepetitions[] = "--benchmark_repetitions=3";
  static char defaultAggregates[] = "--benchmark_report_aggregates_only=true";
  args.insert(args.begin() + 1, { defaultMinTime, defaultRepetitions, defaultAggregates });
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data()))
  {
    return 2;
  }

  vtkfx::bench::Bench bench(512, 512);
  std::vector<vtkfx::bench::Case> cases = vtkfx::bench::BaselineCases();
  for (const vtkfx::bench::Case& c : vtkfx::bench::SilhouetteCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::TwoSidedCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::OITCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::ToonCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::CutawayCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::LightingCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::BodyCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::SphereCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::ShadowCases())
  {
    cases.push_back(c);
  }
  for (const vtkfx::bench::Case& c : vtkfx::bench::SphereShadowCases())
  {
    cases.push_back(c);
  }
  for (vtkfx::bench::Case& c : cases)
  {
    for (const vtkfx::bench::Case& other : cases)
    {
      if (other.Scene == c.Scene && other.Method == c.Baseline && other.Triangles == c.Triangles)
      {
        c.BaselineCase = &other;
      }
    }
  }
  for (vtkfx::bench::Case& c : cases)
  {
    benchmark::RegisterBenchmark(
      c.Name().c_str(), [&bench, &c](benchmark::State& state) { bench.Run(c, state); })
      ->Unit(benchmark::kMillisecond)
      ->UseManualTime(); // wall time of the case's own frames (llvmpipe's threads do the work)
  }
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::vector<vtkfx::bench::Case> measured; // --benchmark_filter may leave some out
  for (vtkfx::bench::Case& c : cases)
  {
    auto it = reporter.Times.find(c.Name());
    if (it != reporter.Times.end())
    {
      c.MillisecondsPerFrame = it->second;
      auto base = reporter.Baselines.find(c.Name());
      c.BaselineMilliseconds = base != reporter.Baselines.end() ? base->second : -1.0;
      measured.push_back(c);
    }
  }
  cases = measured;
  bench.SetPictureDirectory(outputDir);
  bench.MeasureErrors(cases);
  return vtkfx::bench::WriteReport(cases, outputDir) ? 0 : 1;
}
