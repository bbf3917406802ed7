// vtkfx-bench: frame time of scenes with and without vtkfx, each as a ratio to
// plain VTK rendering of the same scene measured in the same run, and the
// error of each approximate method against an exact reference.
//
//   vtkfx-bench --output-dir DIR [--quick | --smoke] [Google Benchmark flags]
//
// --quick: one size a scene (the middle one by cost; of a scene with an auto
// row, that row and the two fixed modes it chooses between, with the baseline
// and the harness check), 0.1 s a case, one repetition: a look at every scene
// in minutes. --smoke: every case built and
// drawn in two runs of one frame, untimed, then its error measured (the
// suite's check that the bench still runs).
//
// Writes DIR/results.csv, DIR/results.md and a chart per scene and measure
// (DIR/<scene>_ratio.png, <scene>_speed_accuracy.png, <scene>_outline_quality.png).
// llvmpipe renders on the CPU, so absolute times say little from one machine
// to the next; the ratios are what to compare: each row's frames are drawn
// interleaved with its baseline's, in one benchmark.
#include "vtkfxBenchReport.h"
#include "vtkfxBenchScenes.h"
#include "vtkfxFreedMemory.h"

#include <benchmark/benchmark.h>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <chrono>
#include <cmath>   // std::lround
#include <cstdlib> // setenv
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace
{
// Whether a run ended in an error. Google Benchmark 1.8 replaced Run::error_occurred (1.7,
// Debian 12) by Run::skipped (1.9 in Debian 13): the overload that compiles is the one used.
template <class R>
auto RunFailed(const R& run, int) -> decltype(run.error_occurred, bool())
{
  return run.error_occurred;
}
template <class R>
auto RunFailed(const R& run, long) -> decltype(run.skipped, bool())
{
  return static_cast<int>(run.skipped) != 0;
}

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
      if ((median || run.run_type == Run::RT_Iteration) && !RunFailed(run, 0))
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

// The overall progress line: case i of N, the time so far and an estimate of
// what is left (Google Benchmark calls a case several times: counted once).
class Progress
{
public:
  explicit Progress(size_t total)
    : Total(total)
  {
  }
  void Starting(const std::string& name)
  {
    if (!this->Seen.insert(name).second)
    {
      return;
    }
    const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
    const size_t done = this->Seen.size() - 1;
    std::cerr << "vtkfx-bench: case " << done + 1 << " of " << this->Total << " (" << name << "), "
              << Clock(elapsed) << " elapsed";
    if (done > 0)
    {
      std::cerr << ", about " << Clock(elapsed / done * (this->Total - done)) << " left";
    }
    std::cerr << "\n" << std::flush;
  }
  static std::string Clock(double seconds)
  {
    const long s = std::lround(seconds);
    const std::string ss = std::to_string(s % 60);
    return std::to_string(s / 60) + ":" + (ss.size() < 2 ? "0" : "") + ss;
  }

private:
  size_t Total;
  std::set<std::string> Seen;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
};

// A scene's family: its name with the numbers taken out (the OIT scenes are
// one scene a layer count and window size).
std::string Family(const std::string& scene)
{
  return std::regex_replace(scene, std::regex("[0-9]+"), "#");
}

// --quick: of each family, the rows of one size, the middle one by the cost of
// a frame (triangles or layers times pixels); of a family with an auto row,
// only that row, the two fixed modes it chooses between, the baseline and the
// harness check.
std::vector<vtkfx::bench::Case> QuickCases(const std::vector<vtkfx::bench::Case>& cases)
{
  using Variant = std::pair<double, std::string>; // cost, scene and size
  std::map<std::string, std::set<Variant>> variants;
  auto variantOf = [](const vtkfx::bench::Case& c) {
    const std::string name = c.Name();
    const std::string size = name.substr(name.rfind('/') + 1);
    const double cost = static_cast<double>(std::max(c.Triangles, c.Resolution)) * c.Size * c.Size;
    return Variant(cost, c.Scene + "/" + size);
  };
  for (const vtkfx::bench::Case& c : cases)
  {
    variants[Family(c.Scene)].insert(variantOf(c));
  }
  // a family with an auto row: that row, the two fixed modes it chooses
  // between, the baseline and the harness check
  auto isAuto = [](const vtkfx::bench::Case& c) {
    return c.Method.size() >= 4 && c.Method.compare(c.Method.size() - 4, 4, "auto") == 0;
  };
  std::set<std::string> withAuto;
  for (const vtkfx::bench::Case& c : cases)
  {
    if (isAuto(c))
    {
      withAuto.insert(Family(c.Scene));
    }
  }
  std::vector<vtkfx::bench::Case> kept;
  for (const vtkfx::bench::Case& c : cases)
  {
    const std::set<Variant>& sizes = variants[Family(c.Scene)];
    auto middle = sizes.begin();
    std::advance(middle, (sizes.size() - 1) / 2);
    const bool row = !withAuto.count(Family(c.Scene)) || isAuto(c) || c.AutoChoice ||
      c.Method == c.Baseline || c.Method.find("harness check") != std::string::npos;
    if (variantOf(c) == *middle && row)
    {
      kept.push_back(c);
    }
  }
  return kept;
}
}

int main(int argc, char* argv[])
{
  // Frames of two scenes drawn in turn made glibc give llvmpipe's per-frame
  // buffers back to the kernel and map them again every frame: page faults
  // took about a fifth of the main thread and added 10-20 ms at 179k
  // triangles, more to the larger scene, which skewed interleaved ratios.
  // Freed memory is kept instead, up to 1 GiB (vtkfxFreedMemory.h; the
  // programs keep 64 MiB).
  if (!vtkfx::KeepFreedMemory(std::size_t(1) << 30))
  {
    std::cerr << "vtkfx-bench: malloc's thresholds could not be set: ratios may be skewed\n";
  }
  // One llvmpipe rasterizer thread: with two cores and a shared machine, the
  // default (a thread a core, beside the main thread) made ratios swing by 3x
  // between runs; single-threaded they repeat within a few percent. Set
  // LP_NUM_THREADS yourself to measure otherwise.
  setenv("LP_NUM_THREADS", "1", 0);
  std::string outputDir = ".";
  bool quick = false, smoke = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--output-dir" && i + 1 < argc)
    {
      outputDir = argv[++i];
    }
    else if (std::string(argv[i]) == "--quick")
    {
      quick = true;
    }
    else if (std::string(argv[i]) == "--smoke")
    {
      smoke = true;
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
  // --quick: a tenth of a second a case, once (given flags still come later and win)
  static char quickMinTime[] = "--benchmark_min_time=0.1";
  static char quickRepetitions[] = "--benchmark_repetitions=1";
  if (quick)
  {
    args.insert(args.begin() + 4, { quickMinTime, quickRepetitions });
  }
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data()))
  {
    return 2;
  }
  // before the cases: the error measurements write pictures there (the
  // outline rows' wrote nothing into a folder that did not exist yet)
  if (!vtksys::SystemTools::MakeDirectory(outputDir))
  {
    std::cerr << "vtkfx-bench: cannot make the output directory " << outputDir << "\n";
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
  for (const vtkfx::bench::Case& c : vtkfx::bench::TextureCases())
  {
    cases.push_back(c);
  }
  if (quick)
  {
    cases = QuickCases(cases);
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
  // the cases --benchmark_filter leaves, as Google Benchmark 1.7 reads it (an
  // extended regular expression; a leading '-' negates it)
  std::string filter = benchmark::GetBenchmarkFilter();
  const bool negated = !filter.empty() && filter[0] == '-';
  filter = negated ? filter.substr(1) : filter;
  const std::regex selects(filter.empty() || filter == "all" ? "." : filter, std::regex::extended);
  const size_t selected = std::count_if(cases.begin(), cases.end(),
    [&](const vtkfx::bench::Case& c) { return std::regex_search(c.Name(), selects) != negated; });
  Progress progress(selected);
  if (smoke)
  {
    bench.SetWarmupFrames(0);
    std::cerr << "vtkfx-bench: " << selected << " cases, each built and drawn in two runs\n";
  }
  else
  {
    // measured at the defaults on the 2-core machine with llvmpipe: about 7
    // cases a minute (--quick: 88 cases in 82 s, 2026-12-23)
    std::cerr << "vtkfx-bench: " << selected << " cases, expected to take about "
              << Progress::Clock(selected * (quick ? 1.0 : 8.6)) << " (min:s) at "
              << (quick ? "--quick's" : "the default")
              << " settings, then the error measurements\n";
  }
  for (vtkfx::bench::Case& c : cases)
  {
    benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(
      c.Name().c_str(), [&bench, &c, &progress](benchmark::State& state) {
        progress.Starting(c.Name());
        bench.Run(c, state);
      });
    b->Unit(benchmark::kMillisecond)
      ->UseManualTime(); // wall time of the case's own frames (llvmpipe's threads do the work)
    if (smoke)
    {
      // twice, as Google Benchmark runs every case more than once: a renderer
      // kept between runs must draw again after its resources were freed
      b->Iterations(1)->Repetitions(2);
    }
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
