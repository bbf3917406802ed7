// A particle cloud of one million points drawn as sphere impostors (book
// chapter 38's billboards, taken to spheres): a synthetic spiral galaxy, a
// bulge and two logarithmic arms, each particle a sphere of its own radius,
// coloured by its distance from the centre through a lookup table. One quad
// per particle whatever its size on screen: vtkGlyph3D would need 100
// million triangles for 8 x 8 spheres.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXSphereImpostorMapper.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <random>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  const vtkIdType count = 1000000;
  std::mt19937 random(2026);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(count);
  vtkNew<vtkFloatArray> radius, distance;
  radius->SetName("radius");
  radius->SetNumberOfValues(count);
  distance->SetName("distance");
  distance->SetNumberOfValues(count);
  vtkNew<vtkCellArray> vertices; // VTK takes bounds from the cells
  for (vtkIdType i = 0; i < count; ++i)
  {
    double x, y, z;
    if (i % 5 == 0) // the bulge: a flattened gaussian
    {
      x = 0.12 * gauss(random);
      y = 0.12 * gauss(random);
      z = 0.06 * gauss(random);
    }
    else // two arms r = a exp(b theta), scattered about them
    {
      const double theta = 6.5 * uniform(random);
      const double arm = (i % 2) ? 0.0 : 3.14159265358979;
      const double r = 0.1 * std::exp(0.35 * theta);
      const double spread = 0.015 + 0.04 * r;
      x = r * std::cos(theta + arm) + spread * gauss(random);
      y = r * std::sin(theta + arm) + spread * gauss(random);
      z = 0.02 * gauss(random);
    }
    points->SetPoint(i, x, y, z);
    radius->SetValue(i, static_cast<float>(0.002 + 0.004 * uniform(random)));
    distance->SetValue(i, static_cast<float>(std::sqrt(x * x + y * y)));
    vertices->InsertNextCell(1, &i);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  cloud->SetVerts(vertices);
  cloud->GetPointData()->AddArray(radius);
  cloud->GetPointData()->SetScalars(distance);

  vtkNew<vtkLookupTable> colors; // a warm core, blue arms
  colors->SetTableRange(0.0, 0.9);
  colors->SetHueRange(0.08, 0.6);
  colors->SetSaturationRange(0.6, 0.8);
  colors->SetValueRange(1.0, 0.9);
  colors->Build();
  vtkNew<vtkFXSphereImpostorMapper> mapper;
  mapper->SetInputData(cloud);
  mapper->SetRadiusArrayName("radius");
  mapper->SetLookupTable(colors);
  mapper->SetScalarRange(0.0, 0.9);
  vtkNew<vtkActor> galaxy;
  galaxy->SetMapper(mapper);
  galaxy->GetProperty()->SetAmbient(0.3);
  galaxy->GetProperty()->SetDiffuse(0.7);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(galaxy);
  renderer->SetBackground(0.01, 0.01, 0.03);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0.0, -2.4, 1.6);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(40);
  renderer->ResetCameraClippingRange();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(384, 256);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
