// Fuzz target: vtkfx-render's command line, parsed and built into a scene.
//
// The input is the argument list, one argument a line. Parsing may refuse
// it (vtkfx::UsageError, the one line vtkfx-render prints with exit 2); what
// it accepts must build: any VTK error while the scene is built means the
// parser let through what a class then rejects, and aborts (a finding), as
// does any other exception or signal. Nothing is drawn and no file is read:
// arguments naming an input file are dropped before building.
#include "vtkfxDescriptions.h"
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"

#include <algorithm> // the file parameters left out

#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace
{
/// VTK's errors and warnings end the run: the parser should have refused.
class AbortingOutput : public vtkOutputWindow
{
public:
  static AbortingOutput* New();
  vtkTypeMacro(AbortingOutput, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->GetCurrentMessageType() == MESSAGE_TYPE_ERROR)
    {
      std::fprintf(stderr, "vtkfx-fuzz-options: VTK error for accepted options:\n%s\n", text);
      std::abort();
    }
  }
};
vtkStandardNewMacro(AbortingOutput);
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool installed = [] {
    vtkOutputWindow::SetInstance(vtkSmartPointer<AbortingOutput>::New());
    return true;
  }();
  (void)installed;
  std::vector<std::string> args;
  std::string current;
  for (size_t i = 0; i < size; ++i)
  {
    if (data[i] == '\n')
    {
      args.push_back(current);
      current.clear();
    }
    else
    {
      current += static_cast<char>(data[i]);
    }
  }
  if (!current.empty())
  {
    args.push_back(current);
  }
  vtkfx::RenderOptions options;
  try
  {
    options = vtkfx::ParseRenderOptions(args);
  }
  catch (const vtkfx::UsageError&)
  {
    return 0; // refused with a message: what vtkfx-render does with exit 2
  }
  for (vtkfx::ActorOptions& actor : options.Actors)
  {
    if (!actor.Input.empty()) // no file reading here (the mesh targets do that)
    {
      actor.Input.clear();
      actor.Source = vtkfx::NamedParameters::Parse("sphere:resolution=8", "--source");
    }
    actor.Texture.clear(); // nor image files: the effects go without their maps (idle)
    for (vtkfx::NamedParameters& effect : actor.Effects)
    {
      const vtkfx::Description& d = vtkfx::FindDescription("--effect", effect.Name);
      auto& p = effect.Parameters;
      p.erase(std::remove_if(p.begin(), p.end(),
                [&](const std::pair<std::string, std::string>& kv) {
                  const vtkfx::ParameterDescription* found = d.Find(kv.first);
                  return found && found->Type == vtkfx::ParameterType::File;
                }),
        p.end());
    }
  }
  std::ostringstream log;
  try
  {
    vtkfx::BuildScene(options, log);
  }
  // NOLINTNEXTLINE(bugprone-empty-catch): a refusal is a right answer here
  catch (const vtkfx::UsageError&)
  {
    // refused while building (a source's parameters against its limits)
  }
  return 0;
}
