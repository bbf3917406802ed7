// Diffuse reflection of skylight (book chapter 32) on a terrain of hills and a
// valley, coloured by height. Left: VTK's headlight alone. Middle: the sky
// alone (lighting off), the book's shader: a blue sky above the plane z = 0,
// brown ground below, so slopes facing away from the zenith darken and take
// the ground's colour. Right: the same sky under a low sun (a directional
// light), the sky standing in for the ambient light.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkElevationFilter.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXSkylightEffect.h>
#include <vtkLookupTable.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cmath>

namespace
{
// A height field over [-2, 2]^2: three hills and a valley between them.
vtkSmartPointer<vtkPolyData> Terrain()
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-2, -2, 0);
  plane->SetPoint1(2, -2, 0);
  plane->SetPoint2(-2, 2, 0);
  plane->SetResolution(200, 200);
  plane->Update();
  auto terrain = vtkSmartPointer<vtkPolyData>::New();
  terrain->DeepCopy(plane->GetOutput());
  vtkPoints* points = terrain->GetPoints();
  const double hills[3][4] = { { -0.8, 0.6, 0.9, 0.5 }, { 0.9, 0.9, 0.7, 0.6 },
    { 0.3, -1.0, 0.6, 0.8 } }; // x, y, height, width
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    double z = -0.25 * std::exp(-((p[0] - 0.1) * (p[0] - 0.1)) / 0.08); // the valley
    for (const auto& h : hills)
    {
      const double r2 = (p[0] - h[0]) * (p[0] - h[0]) + (p[1] - h[1]) * (p[1] - h[1]);
      z += h[2] * std::exp(-r2 / (h[3] * h[3]));
    }
    p[2] = z + 0.03 * std::sin(7 * p[0]) * std::cos(5 * p[1]); // small ridges
    points->SetPoint(i, p);
  }
  return terrain;
}
}

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkSmartPointer<vtkPolyData> terrain = Terrain();
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(terrain);
  vtkNew<vtkElevationFilter> height; // colour by height
  height->SetInputConnection(normals->GetOutputPort());
  height->SetLowPoint(0, 0, -0.3);
  height->SetHighPoint(0, 0, 1.0);

  vtkNew<vtkLookupTable> land; // meadows low, rock and snow high
  land->SetHueRange(0.28, 0.08);
  land->SetSaturationRange(0.55, 0.05);
  land->SetValueRange(0.55, 0.95);
  land->Build();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(height->GetOutputPort());
    mapper->SetLookupTable(land);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    if (i > 0)
    {
      // vtkfx: the sky's and the ground's colours around the world's z axis
      vtkNew<vtkFXSkylightEffect> sky;
      sky->SetUpperColor(0.55, 0.7, 1.0);
      sky->SetLowerColor(0.35, 0.25, 0.12);
      sky->SetUp(0, 0, 1);
      vtkFXEffectStack::For(actor)->AddEffect(sky);
    }
    actor->GetProperty()->SetLighting(i != 1); // the middle: the sky alone
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(actor);
    renderer->SetBackground(0.75, 0.82, 0.95);
    if (i == 2)
    {
      AddSceneLight(
        renderer, { -3, -1, 1 }, { 0, 0, 0 }, { 1.0, 0.9, 0.7 }, 0.6); // low, from the left
    }
    FrameCamera(renderer, { 1.2, -4.5, 3.2 }, { 0, 0, 0.1 }, { 0, 0, 1 }, 1.6);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
