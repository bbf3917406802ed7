// What every example pipeline shares: its two arguments, the camera and light
// set-up, and writing the window to a PNG with VTK's own writer.
#ifndef ExampleSupport_h
#define ExampleSupport_h

#include <vtkCamera.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <array>
#include <iostream>
#include <string>

struct ExampleArguments
{
  std::string Output = "example.png"; // --output FILE.png
  std::string Data = VTKFX_DATA_DIR;  // --data DIR (vtkfx's Data/ folder)

  bool Parse(int argc, char* argv[])
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if ((arg == "--output" || arg == "--data") && i + 1 < argc)
      {
        (arg == "--output" ? this->Output : this->Data) = argv[++i];
      }
      else
      {
        std::cerr << argv[0] << ": unknown argument " << arg
                  << " (valid: --output FILE.png, --data DIR)\n";
        return false;
      }
    }
    return true;
  }
};

inline void WritePNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
}

/// The renderer's camera at `position` looking at `focal` with `up`, the
/// scene framed (vtkRenderer::ResetCamera) and then zoomed by `zoom`.
inline void FrameCamera(vtkRenderer* renderer, const std::array<double, 3>& position,
  const std::array<double, 3>& focal, const std::array<double, 3>& up, double zoom = 1.0)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  renderer->ResetCamera();
  camera->Zoom(zoom);
}

/// A scene light (fixed in the world) at `position` shining at `focal`, of
/// `color` and `intensity`, added to the renderer; returned for more settings.
inline vtkLight* AddSceneLight(vtkRenderer* renderer, const std::array<double, 3>& position,
  const std::array<double, 3>& focal, const std::array<double, 3>& color = { 1, 1, 1 },
  double intensity = 1.0)
{
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(position.data());
  light->SetFocalPoint(focal.data());
  light->SetColor(color.data());
  light->SetIntensity(intensity);
  renderer->AddLight(light);
  return light;
}

/// Draws the window, writes it to `path` and releases its GL resources.
inline void RenderAndWrite(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  WritePNG(window, path);
  window->Finalize();
}

#endif
