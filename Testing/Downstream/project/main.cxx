// Renders an unlit red sphere headless and checks two pixels: exit 0 when the
// picture is right, 1 when not.
#include <vtkActor.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <iostream>

int main()
{
  std::string why;
  if (!vtkFXOffscreenRenderWindow::CheckSymbolOrder(why))
  {
    std::cerr << "symbol order: " << why << "\n";
    return 1;
  }
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 0, 0);
  actor->GetProperty()->LightingOff();
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(64, 64);
  window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(0, 0, 63, 63, 0, rgb);
  const unsigned char* centre = rgb->GetPointer(3 * (32 * 64 + 32));
  const unsigned char* corner = rgb->GetPointer(0);
  std::cout << "centre " << int(centre[0]) << "," << int(centre[1]) << "," << int(centre[2])
            << " corner " << int(corner[0]) << "," << int(corner[1]) << "," << int(corner[2])
            << "\n";
  const bool right = centre[0] == 255 && centre[1] == 0 && centre[2] == 0 && corner[0] == 0;
  return right ? 0 : 1;
}
