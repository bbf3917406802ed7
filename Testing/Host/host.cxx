// A VTK program with no vtkfx effect anywhere: a lit sphere with a highlight,
// a translucent cube in front, edges on a cone. Built with and without
// vtkfx::Effects linked (HostTests.cmake): the pictures must be bit-identical,
// in VTK's X window and in the headless window.
//   host OUTPUT.png
#include <vtkActor.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkWindowToImageFilter.h>
#ifdef HOST_HEADLESS
#include <vtkFXOffscreenRenderWindow.h>
#endif

#include <iostream>

namespace
{
vtkSmartPointer<vtkActor> Add(vtkRenderer* renderer, vtkAlgorithm* source)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor;
}
}

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: host OUTPUT.png\n";
    return 2;
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.1, 0.1, 0.15);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  vtkProperty* ball = Add(renderer, sphere)->GetProperty();
  ball->SetColor(1, 0.5, 0.3);
  ball->SetSpecular(0.6);
  ball->SetSpecularPower(30);
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(0.2, 0, 0.6);
  cube->SetXLength(0.5);
  vtkProperty* box = Add(renderer, cube)->GetProperty();
  box->SetColor(0.3, 0.6, 1);
  box->SetOpacity(0.4);
  vtkNew<vtkConeSource> cone;
  cone->SetCenter(-0.7, 0.3, 0);
  cone->SetRadius(0.2);
  vtkProperty* tip = Add(renderer, cone)->GetProperty();
  tip->EdgeVisibilityOn();
  tip->SetEdgeColor(1, 1, 0);
  renderer->ResetCamera();
#ifdef HOST_HEADLESS
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
#else
  vtkNew<vtkRenderWindow> window; // vtkXOpenGLRenderWindow, VTK's defaults
#endif
  window->AddRenderer(renderer);
  window->SetSize(200, 160);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(argv[1]);
  writer->Write();
  std::cout << window->GetClassName() << "\n";
  return 0;
}
