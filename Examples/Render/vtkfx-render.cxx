// vtkfx-render: renders polydata headless with vtkfx effects; see --help.
#include "vtkfxRenderOptions.h"
#include "vtkfxRenderScene.h"

#include <iostream>

int main(int argc, char* argv[])
{
  try
  {
    const vtkfx::RenderOptions options =
      vtkfx::ParseRenderOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (options.Help)
    {
      std::cout << vtkfx::RenderUsage();
      return 0;
    }
    if (options.ListEffects)
    {
      std::cout << vtkfx::ListEffects();
      return 0;
    }
    return vtkfx::RenderScene(options, std::cerr);
  }
  catch (const vtkfx::UsageError& error)
  {
    std::cerr << "vtkfx-render: " << error.what() << "\n";
    return 2;
  }
}
