#include "vtkfxBenchReport.h"

#include "vtkFXOffscreenRenderWindow.h" // vtkfx::Headless

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>
#include <vtkWindowToImageFilter.h>
#include <vtksys/SystemTools.hxx> // the output directory

#include <algorithm>
#include <cctype> // scene names as file names
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace vtkfx
{
namespace bench
{
namespace
{
const Case* BaselineOf(const Case& c, const std::vector<Case>& cases)
{
  for (const Case& other : cases)
  {
    if (other.Scene == c.Scene && other.Method == c.Baseline && other.Triangles == c.Triangles)
    {
      return &other;
    }
  }
  return nullptr;
}

double Ratio(const Case& c, const std::vector<Case>& cases)
{
  if (c.BaselineMilliseconds > 0 && c.MillisecondsPerFrame > 0)
  {
    return c.MillisecondsPerFrame / c.BaselineMilliseconds; // interleaved in one benchmark
  }
  const Case* base = BaselineOf(c, cases);
  return base && base->MillisecondsPerFrame > 0 && c.MillisecondsPerFrame > 0
    ? c.MillisecondsPerFrame / base->MillisecondsPerFrame
    : -1.0;
}

std::string Fixed(double value, int digits)
{
  if (value < 0)
  {
    return "";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

// A chart: the plot, and the legend in a column to its right.
const int PlotWidth = 620, ChartWidth = 960, ChartHeight = 480;

// A scene's name as a file name: "silhouette sphere, lit" -> "silhouette_sphere_lit".
std::string Slug(const std::string& scene)
{
  std::string slug;
  for (char ch : scene)
  {
    const bool word = std::isalnum(static_cast<unsigned char>(ch)) != 0;
    if (word)
    {
      slug += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    else if (!slug.empty() && slug.back() != '_')
    {
      slug += '_';
    }
  }
  while (!slug.empty() && slug.back() == '_')
  {
    slug.pop_back();
  }
  return slug;
}

enum class Measure
{
  Time,  ///< ms per frame against triangles
  Ratio, ///< ratio to the baseline against triangles
  Error, ///< error RMS against ms per frame: the speed-accuracy trade
  Missed ///< toon rows: % of true edge pixels missed against ms per frame
};

// One line per (scene, method).
bool Plot(const std::vector<Case>& cases, const std::string& path, const std::string& title,
  const std::string& yTitle, Measure measure)
{
  const bool ratio = measure == Measure::Ratio;
  const bool missed = measure == Measure::Missed;
  const bool error = measure == Measure::Error || missed;
  double largest = 0;
  std::map<std::string, std::vector<const Case*>> series;
  std::vector<std::string> order;
  for (const Case& c : cases)
  {
    const std::string name = c.Method; // one chart per scene: a series per method
    if (!series.count(name))
    {
      order.push_back(name);
    }
    series[name].push_back(&c);
  }
  vtkNew<vtkChartXY> chart;
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  // the plot on the left, its legend beside it on the right, over nothing
  chart->SetAutoSize(false);
  chart->SetSize(vtkRectf(0, 0, PlotWidth, ChartHeight));
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CUSTOM);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::CUSTOM);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(13);
  const bool spheres =
    !cases.empty() && (!cases[0].Spheres.empty() || cases[0].SphereShadows); // x: their count
  chart->GetAxis(vtkAxis::BOTTOM)
    ->SetTitle(error ? "frame time (ms per frame, 512x512)"
        : spheres    ? "spheres"
                     : "mesh size (triangles)");
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(true);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(yTitle);
  // times span decades; so do errors (0 is drawn at the 0.001 floor)
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(measure == Measure::Time || measure == Measure::Error);
  // ten distinct colours, and five markers so that no two series share both
  const unsigned char palette[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 },
    { 188, 189, 34 }, { 23, 190, 207 } };
  const int markers[] = { vtkPlotPoints::CIRCLE, vtkPlotPoints::SQUARE, vtkPlotPoints::DIAMOND,
    vtkPlotPoints::CROSS, vtkPlotPoints::PLUS };
  std::vector<vtkSmartPointer<vtkTable>> tables;
  int colour = 0;
  for (const std::string& name : order)
  {
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(name.c_str());
    for (const Case* c : series[name])
    {
      double value = missed ? (c->EdgeCoverage >= 0 ? 100.0 - c->EdgeCoverage : -1.0)
        : error             ? c->ErrorRms
        : ratio             ? Ratio(*c, cases)
                            : c->MillisecondsPerFrame;
      if (error && !missed && value >= 0)
      {
        value = std::max(value, 1e-3);
      }
      if (value >= 0 && c->MillisecondsPerFrame > 0)
      {
        x->InsertNextValue(error ? c->MillisecondsPerFrame : c->ActualTriangles);
        y->InsertNextValue(value);
        largest = std::max(largest, value);
      }
    }
    if (x->GetNumberOfTuples() == 0)
    {
      continue;
    }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table);
    // a series of one point is drawn as a point (a line needs two)
    vtkPlot* line = chart->AddPlot(x->GetNumberOfTuples() < 2 ? vtkChart::POINTS : vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    const unsigned char* rgb = palette[colour % 10];
    line->SetColor(rgb[0], rgb[1], rgb[2], 255);
    line->SetWidth(2.0);
    if (auto* points = vtkPlotPoints::SafeDownCast(line)) // vtkPlotLine is one too
    {
      points->SetMarkerStyle(markers[colour % 5]);
      points->SetMarkerSize(9);
    }
    ++colour;
  }
  // the legend's point is its lower left corner: its top level with the plot's
  const float legendHeight = 22.0f * static_cast<float>(tables.size()) + 10.0f;
  chart->GetLegend()->SetPoint(vtkVector2f(PlotWidth + 10, ChartHeight - 40 - legendHeight));
  if (measure == Measure::Ratio || missed)
  {
    // from 0, so that the baseline rows (ratio 1, error 0) show
    chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, missed ? 100.0 : std::max(1.0, largest) * 1.1);
  }
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(chart);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  renderer->AddActor(actor);
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(ChartWidth, ChartHeight);
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff(); // VTK reads its own render framebuffer, not OSMesa's
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  window->Finalize();
  return true;
}
}

bool WriteReport(const std::vector<Case>& cases, const std::string& dir)
{
  if (!vtksys::SystemTools::MakeDirectory(dir))
  {
    std::cerr << "vtkfx-bench: cannot make the output directory " << dir << "\n";
    return false;
  }
  std::ofstream csv(dir + "/results.csv");
  csv << "scene,method,triangles,ms_per_frame,ratio,ratio_to,error_rms_levels,error_max_levels,"
         "percent_pixels_over_1_level,percent_edges_covered,percent_outline_spurious,"
         "cut_update_ms,cut_edge_offset_px,chose\n";
  for (const Case& c : cases)
  {
    csv << "\"" << c.Scene << "\",\"" << c.Method << "\"," << c.ActualTriangles << ","
        << Fixed(c.MillisecondsPerFrame, 3) << "," << Fixed(Ratio(c, cases), 3) << ",\""
        << c.Baseline << "\"," << Fixed(c.ErrorRms, 3) << "," << Fixed(c.ErrorMax, 0) << ","
        << Fixed(c.PercentOver, 2) << "," << Fixed(c.EdgeCoverage, 1) << ","
        << Fixed(c.EdgeSpurious, 1) << "," << Fixed(c.UpdateMilliseconds, 2) << ","
        << Fixed(c.EdgeOffset, 3) << ",\"" << c.Chose << "\"\n";
  }

  std::ostringstream md;
  md << "# vtkfx benchmarks\n\n"
     << "512x512, through "
     << (vtkFXOffscreenRenderWindow::GetProcessBackend() == vtkFXOffscreenRenderWindow::EGL
            ? "EGL"
            : "OSMesa")
     << " (./vtkfx bench --window egl|osmesa): GL " << (GLInUse().empty() ? "?" : GLInUse())
     << ". Frame time is Render() plus glFinish(); the ratio "
        "is\n"
     << "to the row named in \"ratio to\", the same scene measured in the same run. Error is\n"
     << "against an exact reference (dual depth peeling with 64 peels), in 8-bit levels\n"
     << "(RMS over all channels, and the largest channel difference). Toon rows: the share of\n"
     << "true edge pixels (silhouettes and creases over 40 degrees, found on the mesh) with an\n"
     << "outline pixel within 1.5 px, and the share of outline pixels farther than 2.5 px from\n"
     << "any true edge. Cutaway rows: the CPU time to cut again when the cutter moves (geometric\n"
     << "clipping only), and the cut edge's mean offset from the analytic one in pixels. Chose:\n"
     << "what the frame report said each effect drew in the row's last frame (the auto rows pick\n"
     << "within the accuracy budget, 1/255).\n\n"
     << "| scene | method | triangles | ms/frame | ratio | ratio to | error RMS | error max | "
        "% px over 1 level | % edges covered | % outline spurious | cut update ms | cut edge px | "
        "chose |\n"
     << "|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
  for (const Case& c : cases)
  {
    md << "| " << c.Scene << " | " << c.Method << " | " << c.ActualTriangles << " | "
       << Fixed(c.MillisecondsPerFrame, 2) << " | " << Fixed(Ratio(c, cases), 2) << " | "
       << c.Baseline << " | " << Fixed(c.ErrorRms, 2) << " | " << Fixed(c.ErrorMax, 0) << " | "
       << Fixed(c.PercentOver, 2) << " | " << Fixed(c.EdgeCoverage, 1) << " | "
       << Fixed(c.EdgeSpurious, 1) << " | " << Fixed(c.UpdateMilliseconds, 1) << " | "
       << Fixed(c.EdgeOffset, 2) << " | " << c.Chose << " |\n";
  }
  // one chart per scene and measure: the ratio to plain VTK against mesh size,
  // the error against frame time, outline quality against frame time
  std::vector<std::string> scenes;
  for (const Case& c : cases)
  {
    if (std::find(scenes.begin(), scenes.end(), c.Scene) == scenes.end())
    {
      scenes.push_back(c.Scene);
    }
  }
  bool ok = true;
  std::ostringstream charts;
  for (const std::string& scene : scenes)
  {
    std::vector<Case> rows;
    bool errors = false, outlines = false;
    for (const Case& c : cases)
    {
      if (c.Scene == scene)
      {
        rows.push_back(c);
        errors = errors || c.ErrorRms >= 0;
        outlines = outlines || c.EdgeCoverage >= 0;
      }
    }
    const std::string slug = Slug(scene);
    auto chart = [&](const std::string& what, const std::string& title, const std::string& y,
                   Measure measure) {
      const std::string file = slug + "_" + what + ".png";
      charts << "![" << scene << ": " << what << "](" << file << ")\n\n";
      ok = Plot(rows, dir + "/" + file, scene + ": " + title, y, measure) && ok;
    };
    charts << "## " << scene << "\n\n";
    chart("ratio", "frame time as a ratio to plain VTK's, frames interleaved",
      "ratio to plain VTK (frame time / plain frame time)", Measure::Ratio);
    if (errors)
    {
      chart("speed_accuracy", "error against the exact reference vs frame time",
        "error RMS (8-bit levels; 0 drawn at 0.001)", Measure::Error);
    }
    if (outlines)
    {
      chart("outline_quality", "true edge pixels missed vs frame time",
        "true edge pixels missed (%)", Measure::Missed);
    }
  }
  md << "\n" << charts.str();
  std::ofstream(dir + "/results.md") << md.str();
  std::cout << "\n" << md.str();
  return ok;
}
}
}
