// Fuzz target: one mesh file type (VTKFX_FUZZ_EXTENSION, ".ply" and so on)
// read as vtkfx-render reads --input: vtkfx's checks before and after VTK's
// reader (Applications/Render/vtkfxMeshValidation.h), the reader between them.
//
// The input is the file's bytes. vtkfx::ReadMesh may refuse it (UsageError:
// vtkfx-render's exit 2); a signal, a sanitizer report, any other exception,
// a timeout or unbounded memory is a finding.
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"

#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#ifndef VTKFX_FUZZ_EXTENSION
#error "VTKFX_FUZZ_EXTENSION names the file type, e.g. \".ply\""
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const std::string path = [] {
    vtkObject::GlobalWarningDisplayOff(); // readers' complaints are expected here
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/vtkfx-fuzz-" + std::to_string(getpid()) +
      VTKFX_FUZZ_EXTENSION;
  }();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    std::perror(path.c_str());
    std::abort();
  }
  if (size && std::fwrite(data, 1, size, file) != size)
  {
    std::perror(path.c_str());
    std::abort();
  }
  std::fclose(file);
  vtkNew<vtkPolyData> mesh;
  try
  {
    vtkfx::ReadMesh(path, mesh);
  }
  // NOLINTNEXTLINE(bugprone-empty-catch): a refusal is a right answer here
  catch (const vtkfx::UsageError&)
  {
    // refused with one line: vtkfx-render's exit 2
  }
  std::remove(path.c_str());
  return 0;
}
