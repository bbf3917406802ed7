// Shared pieces of vtkfx's unit tests: a headless window and small scenes.
#ifndef vtkfxTestUtilities_h
#define vtkfxTestUtilities_h

#include "vtkFXOffscreenRenderWindow.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <array>

namespace vtkfx
{
namespace test
{
inline vtkSmartPointer<vtkRenderWindow> NewWindow(vtkRenderer* renderer, int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  return window;
}

/// A sphere actor of radius 0.5 at the origin.
inline vtkSmartPointer<vtkActor> NewSphereActor(int resolution, double r, double g, double b)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sphere->GetOutput());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

/// RGBA8 of pixel (x, y) (GL convention, bottom-left origin).
inline std::array<int, 4> Pixel(vtkRenderWindow* window, int x, int y)
{
  vtkNew<vtkUnsignedCharArray> rgba;
  window->GetRGBACharPixelData(x, y, x, y, 0, rgba);
  const unsigned char* p = rgba->GetPointer(0);
  return { p[0], p[1], p[2], p[3] };
}
}
}

#endif
