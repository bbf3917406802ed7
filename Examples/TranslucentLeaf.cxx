// Translucent surfaces (book chapter 33) on a leaf lit by the sun from behind.
// Left: VTK alone: the side seen faces away from the sun, so only the sky's
// ambient light shows it. Middle: vtkfx's diffuse translucency: the light
// through the leaf, strongest where the leaf faces the sun. Right: with the
// forward-scattered light too: a glow where the sun shines through towards
// the viewer.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXTranslucentSurfaceEffect.h>
#include <vtkLight.h>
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
// A leaf: along x from stem to tip, its width a lens shape, cupped across
// and bent along its length.
vtkSmartPointer<vtkPolyData> Leaf(int n)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i <= n; ++i)
  {
    const double x = -1.0 + 2.0 * i / n;
    const double half = 0.45 * std::pow(std::max(0.0, 1 - x * x), 0.8);
    for (int j = 0; j <= n; ++j)
    {
      const double y = half * (-1.0 + 2.0 * j / n);
      points->InsertNextPoint(x, y, 0.18 * x * x + 0.6 * y * y);
    }
  }
  vtkNew<vtkCellArray> quads;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const vtkIdType a = i * (n + 1) + j;
      const vtkIdType quad[4] = { a, a + n + 1, a + n + 2, a + 1 };
      quads->InsertNextCell(4, quad);
    }
  }
  auto leaf = vtkSmartPointer<vtkPolyData>::New();
  leaf->SetPoints(points);
  leaf->SetPolys(quads);
  return leaf;
}
}

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(Leaf(80));
  normals->SplittingOff();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(normals->GetOutputPort());
    vtkNew<vtkActor> leaf;
    leaf->SetMapper(mapper);
    vtkProperty* p = leaf->GetProperty();
    p->SetColor(0.25, 0.55, 0.12);
    p->SetAmbient(0.25);
    p->SetDiffuse(0.7);
    p->SetSpecular(0.2);
    p->SetSpecularPower(20);
    if (i > 0)
    {
      // vtkfx: the sunlight through the leaf, a saturated green, and (right)
      // its forward scattering
      vtkNew<vtkFXTranslucentSurfaceEffect> translucent;
      translucent->SetDiffuseTranslucentColor(0.35, 0.75, 0.1);
      translucent->SetForwardTranslucentColor(
        i == 2 ? 0.5 : 0.0, i == 2 ? 0.55 : 0.0, i == 2 ? 0.2 : 0.0);
      translucent->SetSharpness(12);
      vtkFXEffectStack::For(leaf)->AddEffect(translucent);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(leaf);
    renderer->SetBackground(0.55, 0.65, 0.8);
    vtkNew<vtkLight> sun; // behind the leaf, a little to the right and above
    sun->SetLightTypeToSceneLight();
    sun->SetPosition(0.6, 0.5, 3);
    sun->SetFocalPoint(0, 0, 0);
    sun->SetColor(1.0, 0.95, 0.85);
    renderer->AddLight(sun);
    FrameCamera(renderer, { 0.9, -1.5, -2.5 }, { 0, 0, 0.1 }, { 0, 1, 0 },
      1.1); // from below: the side away from the sun
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
