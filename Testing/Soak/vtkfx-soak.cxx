// vtkfx-soak: a long run of the kind an interactive application makes, drawn
// headless, asserting that memory stays bounded and the last picture is right.
//
// Three actors carrying every effect; every frame switches one effect on or
// off and moves the OIT pass to its next method; every 10 frames the window
// changes size (1x1 among the sizes); every 25 an actor leaves the renderer
// and comes back 12 frames later; every 50 the pass chain is replaced (vtkfx's
// OIT with outlines, VTK's dual depth peeling, vtkfx's OIT alone, VTK's default).
// The whole schedule repeats every 600 frames. Every 10 frames the resident set
// size and the bytes malloc has handed out are sampled. A leak: the least
// allocated in a period after the warm-up exceeds the least of the first
// period after it by more than --leak-bound-mb (within a period the amount
// swings by 50 MiB as passes and sizes come and go; its floor does not move
// unless something stays behind). Bounded memory: the
// resident size's peak after the warm-up (two periods by default) exceeds the
// warm-up's by no more than --rss-bound-mb (the allocator keeps some of what is
// freed, and llvmpipe's buffers for 512x512 are large). Under AddressSanitizer
// the allocated bytes are ASan's own exact count of live blocks, and the
// resident size is printed but not bounded: ASan keeps freed blocks in its
// quarantine, never gives its size-class regions back and adds shadow pages,
// so the resident size swings by +-60 MiB with the window sizes (measured over
// 2400 frames) whatever the program holds; the plain build bounds it. At the
// end the scene is put back in its first state and drawn at 128x128; the
// picture must equal that of the same scene built fresh in a new window.
//
// Documentation/reliability.md shows the measured curve. Exit status: 0 pass,
// 1 a bound or the picture failed or VTK reported an error, 2 bad arguments.
#include "vtkFXEffect.h"
#include "vtkFXOffscreenRenderWindow.h"
#include "vtkFXOrderIndependentPass.h"
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkOutputWindow.h>
#include <vtkPNGWriter.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <malloc.h> // mallinfo2
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VTKFX_SOAK_ASAN 1
#include <sanitizer/allocator_interface.h> // __sanitizer_get_current_allocated_bytes
#endif
#endif
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// Counts VTK's errors and keeps the first ones (printed on failure).
class CountingOutput : public vtkOutputWindow
{
public:
  static CountingOutput* New();
  vtkTypeMacro(CountingOutput, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->GetCurrentMessageType() == MESSAGE_TYPE_ERROR)
    {
      if (++this->Errors <= 5)
      {
        this->First += std::string(text ? text : "") + "\n";
      }
    }
  }
  int Errors = 0;
  std::string First;
};
vtkStandardNewMacro(CountingOutput);

/// Bytes malloc has handed out and not had back (arenas and mmapped chunks):
/// unlike the resident size, this does not keep what the allocator holds on to.
/// Under ASan, malloc is ASan's and mallinfo2 reports nothing: its own count.
double AllocatedMiB()
{
#ifdef VTKFX_SOAK_ASAN
  return static_cast<double>(__sanitizer_get_current_allocated_bytes()) / (1 << 20);
#else
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd) / (1 << 20);
#endif
}

#ifdef VTKFX_SOAK_ASAN
constexpr bool ResidentBounded = false; // see the head of the file
#else
constexpr bool ResidentBounded = true;
#endif

double ResidentMiB()
{
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

// The scene: translucent sphere (silhouette, two-sided), translucent torus cut
// open with caps (cutaway, toon with hull outlines), opaque Moebius strip (toon
// bands with the book's outlines); vtkfx's OIT and the outline pass.
const std::vector<std::string> SceneArguments = { "--source", "sphere:radius=0.6,resolution=48",
  "--color", "0.3,0.6,1", "--opacity", "0.4", "--effect", "silhouette:exponent=2", "--effect",
  "two-sided", "--source", "torus:ring-radius=0.9,cross-section-radius=0.25,resolution=48",
  "--opacity", "0.6", "--color", "1,0.7,0.2", "--effect", "cutaway:plane=1,0,0,0.3,cap=1,0,0",
  "--effect", "toon:outline-method=hull,outline-width=3", "--source",
  "mobius:radius=1.5,width=0.5,resolution=64", "--color", "0.6,1,0.5", "--effect", "toon:bands=4",
  "--background", "0.9,0.9,0.9", "--pass", "oit:method=weighted", "--pass", "outline:width=2",
  "--output", "unused.png" };

struct Built
{
  vtkfx::RenderOptions Options;
  vtkfx::Scene Scene;
  vtkSmartPointer<vtkRenderWindow> Window;
  std::vector<vtkfx::NamedParameters> AllEffects;
};

void Build(Built& b, std::ostream& log)
{
  b.Options = vtkfx::ParseRenderOptions(SceneArguments);
  b.Scene = vtkfx::BuildScene(b.Options, log);
  for (const vtkfx::ActorOptions& actor : b.Options.Actors)
  {
    b.AllEffects.insert(b.AllEffects.end(), actor.Effects.begin(), actor.Effects.end());
  }
  b.Window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  b.Window->AddRenderer(b.Scene.Renderer);
}

std::vector<unsigned char> Draw(Built& b, int width, int height)
{
  b.Window->SetSize(width, height);
  b.Scene.Renderer->ResetCamera();
  b.Window->Render();
  vtkNew<vtkUnsignedCharArray> pixels;
  b.Window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, pixels);
  const unsigned char* p = pixels->GetPointer(0);
  return std::vector<unsigned char>(p, p + static_cast<size_t>(width) * height * 4);
}

int Fail(const std::string& why)
{
  std::cerr << "vtkfx-soak: FAILED: " << why << "\n";
  return 1;
}
}

int main(int argc, char* argv[])
{
  int frames = 2400, warmup = 1200;
  const int period = 600; // lcm of the schedule's periods (sizes 60, chains 200, actors 75)
  double bound = 32, leakBound = 4;
  std::string csvPath, pngPath;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--frames" && more)
    {
      frames = std::atoi(argv[++i]);
    }
    else if (a == "--warmup" && more)
    {
      warmup = std::atoi(argv[++i]);
    }
    else if (a == "--rss-bound-mb" && more)
    {
      bound = std::atof(argv[++i]);
    }
    else if (a == "--leak-bound-mb" && more)
    {
      leakBound = std::atof(argv[++i]);
    }
    else if (a == "--csv" && more)
    {
      csvPath = argv[++i];
    }
    else if (a == "--output" && more)
    {
      pngPath = argv[++i];
    }
    else
    {
      std::cerr
        << "usage: vtkfx-soak [--frames N] [--warmup N] [--rss-bound-mb MB] [--leak-bound-mb MB]\n"
           "                  [--csv FILE] [--output LAST.png]\n";
      return 2;
    }
  }
  if (frames < 1 || warmup < 0 || warmup >= frames)
  {
    std::cerr << "vtkfx-soak: need 0 <= --warmup < --frames\n";
    return 2;
  }

  vtkNew<CountingOutput> output;
  vtkOutputWindow::SetInstance(output);
  std::ostringstream log;
  Built soak;
  Build(soak, log);
  vtkfx::Scene& scene = soak.Scene;
  std::vector<vtkFXEffect*> effects;
  for (const auto& list : scene.Effects)
  {
    for (const auto& effect : list)
    {
      effects.push_back(effect);
    }
  }
  const std::vector<std::array<int, 2>> sizes = { { 64, 64 }, { 256, 128 }, { 1, 1 }, { 512, 512 },
    { 97, 61 }, { 200, 200 } };
  // the pass chains, replaced every 100 frames
  const std::vector<std::vector<std::string>> chains = { { "oit:method=weighted",
                                                           "outline:width=2" },
    { "depth-peeling:peels=8" }, { "oit:method=lists" }, {} };
  const int methods = vtkFXOrderIndependentPass::Auto - vtkFXOrderIndependentPass::Additive + 1;

  std::ostringstream csv;
  csv << "frame,rss_mib,allocated_mib,width,height,chain\n";
  double warm = 0, peak = 0;
  std::vector<double> floors; // per period after the warm-up: the least allocated
  int chain = 0;
  std::array<int, 2> size = sizes[0];
  for (int frame = 0; frame < frames; ++frame)
  {
    if (frame % 50 == 0 && frame > 0)
    {
      chain = (chain + 1) % static_cast<int>(chains.size());
      std::vector<vtkfx::NamedParameters> passes;
      for (const std::string& p : chains[chain])
      {
        passes.push_back(vtkfx::NamedParameters::Parse(p, "--pass"));
      }
      vtkfx::InstallPasses(scene, passes, soak.AllEffects);
    }
    if (frame % 10 == 0)
    {
      size = sizes[(frame / 10) % sizes.size()];
    }
    vtkFXEffect* effect = effects[frame % effects.size()];
    effect->SetEnabled(!effect->GetEnabled());
    if (scene.OIT)
    {
      scene.OIT->SetMethod(vtkFXOrderIndependentPass::Additive + frame % methods);
    }
    vtkActor* leaving = scene.Actors[(frame / 25) % scene.Actors.size()];
    if (frame % 25 == 0)
    {
      scene.Renderer->RemoveActor(leaving);
    }
    else if (frame % 25 == 12)
    {
      scene.Renderer->AddActor(leaving);
    }
    soak.Window->SetSize(size[0], size[1]);
    scene.Renderer->ResetCamera();
    soak.Window->Render();
    if (frame % 10 == 9)
    {
      const double rss = ResidentMiB();
      const double allocated = AllocatedMiB();
      if (frame >= warmup)
      {
        const size_t p = static_cast<size_t>((frame - warmup) / period);
        if (p == floors.size())
        {
          floors.push_back(allocated);
        }
        floors[p] = std::min(floors[p], allocated);
      }
      csv << frame << "," << rss << "," << allocated << "," << size[0] << "," << size[1] << ","
          << chain << "\n";
      double& highest = frame < warmup ? warm : peak;
      highest = std::max(highest, rss);
    }
  }
  double leak = 0;
  for (double floor : floors)
  {
    leak = std::max(leak, floor - floors[0]);
  }
  if (!csvPath.empty())
  {
    std::ofstream(csvPath) << csv.str();
  }
  std::cout << "vtkfx-soak: " << frames << " frames; resident at most " << warm
            << " MiB up to frame " << warmup << ", at most " << peak << " MiB after it (growth "
            << peak - warm << " MiB, "
            << (ResidentBounded ? "bound " + std::to_string(static_cast<int>(bound))
                                : std::string("not bounded under AddressSanitizer"))
            << "); least allocated per period after it";
  for (double floor : floors)
  {
    std::cout << " " << floor;
  }
  std::cout << " MiB (growth " << leak << ", bound " << leakBound << ")\n";

  // Back to the first state: every effect on, the first chain, the actors in
  // their first order; then the same scene built fresh.
  for (vtkFXEffect* effect : effects)
  {
    effect->SetEnabled(true);
  }
  std::vector<vtkfx::NamedParameters> first;
  for (const std::string& p : chains[0])
  {
    first.push_back(vtkfx::NamedParameters::Parse(p, "--pass"));
  }
  vtkfx::InstallPasses(scene, first, soak.AllEffects);
  scene.Renderer->RemoveAllViewProps();
  for (vtkActor* actor : scene.Actors)
  {
    scene.Renderer->AddActor(actor);
  }
  const std::vector<unsigned char> last = Draw(soak, 128, 128);
  Built fresh;
  Build(fresh, log);
  const std::vector<unsigned char> want = Draw(fresh, 128, 128);
  int differing = 0, worst = 0;
  for (size_t i = 0; i < want.size(); ++i)
  {
    const int d = std::abs(static_cast<int>(last[i]) - static_cast<int>(want[i]));
    differing += d > 0;
    worst = std::max(worst, d);
  }
  std::cout << "vtkfx-soak: last picture vs a fresh scene: " << differing
            << " channel values differ, by at most " << worst << "\n";
  if (!pngPath.empty())
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(128, 128, 1);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
    std::copy(last.begin(), last.end(), static_cast<unsigned char*>(image->GetScalarPointer()));
    vtkNew<vtkPNGWriter> png;
    png->SetInputData(image);
    png->SetFileName(pngPath.c_str());
    png->Write();
  }
  int covered = 0; // the picture is no empty one
  for (size_t i = 0; i < want.size(); i += 4)
  {
    covered += want[i] + want[i + 1] + want[i + 2] < 3 * 229; // not the background
  }

  if (output->Errors)
  {
    return Fail(std::to_string(output->Errors) + " VTK errors, the first:\n" + output->First);
  }
  if (leak > leakBound)
  {
    return Fail("the least allocated memory of a period grew by " + std::to_string(leak) + " MiB");
  }
  if (floors.size() < 2)
  {
    return Fail("fewer than two periods after the warm-up: no leak measured");
  }
  if (ResidentBounded && peak - warm > bound)
  {
    return Fail("resident memory grew by " + std::to_string(peak - warm) + " MiB after warm-up");
  }
  if (differing)
  {
    return Fail("the last picture differs from a fresh scene's");
  }
  if (covered < 128 * 128 / 4)
  {
    return Fail("the picture covers only " + std::to_string(covered) + " pixels");
  }
  return 0;
}
