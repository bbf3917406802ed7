// Transparent textures (book chapter 19) on the made-up planet, whose map's alpha is 1 on land
// and 0 on water (Data/planet_land_alpha.png). Left: vtkFXAlphaCutoutEffect discards the water
// (the book's alpha discard): the far side's land shows through, seen from inside, with depth
// written and no sorting. Right: the same map blended (the alpha times the actor's opacity 0.6)
// through vtkFXOrderIndependentPass's per-pixel lists, exact whatever the layers.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXAlphaCutoutEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkFXImageReader.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXOrderIndependentPass.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexturedSphereSource.h>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkNew<vtkFXImageReader> map;
  map->SetFileName((args.Data + "/planet_land_alpha.png").c_str());
  map->Update();
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(512, 256);
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(64);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> planet;
    planet->SetMapper(mapper);
    vtkNew<vtkFXAlphaCutoutEffect> cutout;
    cutout->SetImage(map->GetOutput());
    vtkNew<vtkRenderer> renderer;
    if (i == 1)
    {
      // blended: the alpha is the opacity, every layer sorted per pixel
      planet->GetProperty()->SetOpacity(0.6);
      cutout->BlendOn();
      cutout->SetThreshold(0.0);
      vtkNew<vtkRenderStepsPass> steps;
      vtkNew<vtkFXOrderIndependentPass> oit;
      oit->SetMethodToPerPixelLists();
      oit->SetTranslucentPass(steps->GetTranslucentPass());
      steps->SetTranslucentPass(oit);
      renderer->SetPass(steps);
    }
    cutout->PrepareActor(planet); // the texture coordinates; translucent when blended
    vtkFXEffectStack::For(planet)->AddEffect(cutout);
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->AddActor(planet);
    renderer->SetBackground(0.1, 0.1, 0.15);
    FrameCamera(renderer, { 1.2, -2.2, 1.4 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
