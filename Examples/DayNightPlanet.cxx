// Layers of textures (book chapter 20) on the made-up planet under a sun from the side. Left:
// VTK's own texture (Data/planet_map.png) through vtkTexturedSphereSource's coordinates: the
// side away from the sun is black. Right: vtkFXTextureLayersEffect with the same day map and
// Data/planet_night.png, the towns' lights, blended by the sun's N.L as the book's Earth: the
// night side shows its lights, fading in across the terminator.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXImageReader.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXTextureLayersEffect.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTexture.h>
#include <vtkTexturedSphereSource.h>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(512, 256);
  vtkNew<vtkFXImageReader> day, night;
  day->SetFileName((args.Data + "/planet_map.png").c_str());
  night->SetFileName((args.Data + "/planet_night.png").c_str());
  day->Update();
  night->Update();
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(64);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> planet;
    planet->SetMapper(mapper);
    if (i == 0)
    {
      // VTK: the day map, lit; nothing on the night side
      vtkNew<vtkTexture> texture;
      texture->SetInputData(day->GetOutput());
      texture->InterpolateOn();
      planet->SetTexture(texture);
    }
    else
    {
      // vtkfx: the day map lit by VTK's lights, the night map where the sun does not reach
      vtkNew<vtkFXTextureLayersEffect> layers;
      layers->SetDayImage(day->GetOutput());
      layers->SetNightImage(night->GetOutput());
      layers->PrepareActor(planet); // the mesh's texture coordinates to the effect's attribute
      vtkFXEffectStack::For(planet)->AddEffect(layers);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->AddActor(planet);
    renderer->SetBackground(0.01, 0.01, 0.03);
    AddSceneLight(renderer, { 2.4, 0.2, 0.5 }, { 0, 0, 0 }, { 1, 0.97, 0.9 }, 1.0);
    FrameCamera(renderer, { 0.6, -2.4, 0.7 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
