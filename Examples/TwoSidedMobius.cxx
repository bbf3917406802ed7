// Two-sided lighting on a Möbius strip coloured by a scalar (book chapters 12
// and 14). Left: VTK 9.1 alone with a BackfaceProperty, which VTK ignores
// under scalar colouring, so both sides show the scalars. Middle: vtkfx's
// two-sided effect per pixel: the front keeps the scalars, the back has its
// own orange material (the case of vedo issue 845). Right: the same effect
// per vertex, on a coarser strip: cheaper, the highlights follow the vertices.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXTwoSidedLightingEffect.h>
#include <vtkLight.h>
#include <vtkParametricFunctionSource.h>
#include <vtkParametricMobius.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace
{
// A strip coloured by its parameter u (the source's scalars), in a viewport.
vtkSmartPointer<vtkActor> Strip(int resolution, vtkProperty* back)
{
  vtkNew<vtkParametricMobius> mobius;
  mobius->SetRadius(1.0);
  mobius->SetMinimumV(-0.35);
  mobius->SetMaximumV(0.35);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(mobius);
  source->SetUResolution(resolution);
  source->SetVResolution(resolution / 8);
  source->SetScalarModeToU();
  source->GenerateNormalsOn();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetScalarRange(0, 6.2832);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularPower(30);
  actor->SetBackfaceProperty(back);
  return actor;
}
}

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  // the back's material: orange, dull
  vtkNew<vtkProperty> back;
  back->SetColor(1.0, 0.55, 0.15);
  back->SetSpecular(0.2);
  back->SetSpecularPower(8);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(720, 256);
  const int modes[3] = { -1, vtkFXTwoSidedLightingEffect::Pixel,
    vtkFXTwoSidedLightingEffect::Vertex };
  for (int i = 0; i < 3; ++i)
  {
    vtkSmartPointer<vtkActor> strip = Strip(i == 2 ? 48 : 192, back);
    if (modes[i] >= 0)
    {
      // vtkfx: the back faces take the actor's BackfaceProperty, scalars or not
      vtkNew<vtkFXTwoSidedLightingEffect> twoSided;
      twoSided->SetMode(modes[i]);
      twoSided->SetBackColoring(vtkFXTwoSidedLightingEffect::MaterialColors);
      vtkFXEffectStack::For(strip)->AddEffect(twoSided);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(strip);
    renderer->SetBackground(0.06, 0.06, 0.1);
    AddSceneLight(renderer, { 1, -2, 3 }, { 0, 0, 0 });
    vtkNew<vtkLight> fill;
    fill->SetLightTypeToSceneLight();
    fill->SetPositional(1);
    fill->SetPosition(-1.5, -1.5, -1);
    fill->SetFocalPoint(0, 0, 0);
    fill->SetConeAngle(60);
    fill->SetColor(0.5, 0.6, 1.0);
    renderer->AddLight(fill);
    FrameCamera(renderer, { 0.5, -2.8, -1.3 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.25);
    window->AddRenderer(renderer);
  }
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
