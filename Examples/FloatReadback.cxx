// Reading back linear float colour: vtkFXFloatCapturePass renders into a
// 32-bit float framebuffer, so values above 1 (an over-bright highlight) and
// below 1/255 survive. Prints the centre pixel; writes the usual 8-bit PNG.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXFloatCapturePass.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkLight.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.3, 0.6, 1.0);
  actor->GetProperty()->SetSpecular(0.8);
  actor->GetProperty()->SetSpecularPower(10);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  vtkNew<vtkLight> light; // an intensity above 1 makes the highlight exceed 1
  light->SetLightTypeToHeadlight();
  light->SetIntensity(1.6);
  renderer->AddLight(light);

  // The capture pass wraps VTK's usual render steps.
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXFloatCapturePass> capture;
  capture->SetDelegatePass(steps);
  renderer->SetPass(capture);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(256, 256);
  window->Render();

  float rgba[4];
  capture->GetPixel(128, 128, rgba);
  std::cout << "centre pixel, linear float: " << rgba[0] << " " << rgba[1] << " " << rgba[2] << " "
            << rgba[3] << " (depth " << capture->GetDepth(128, 128) << ")\n";
  WritePNG(window, args.Output);
  window->Finalize(); // release the pass's framebuffer while the context exists
  return 0;
}
