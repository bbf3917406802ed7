// Normal mapping (book chapter 21) on the made-up planet: a coarse sphere (32 x 32) with VTK's
// own texture (Data/planet_map.png) under a low sun. Left: VTK lights the smooth sphere. Right:
// vtkFXNormalMapEffect turns the normal by the planet's relief (Data/planet_normal.png, a
// tangent-space normal map), so the continents' hills catch the light and cast their dark
// slopes on a mesh of 1900 triangles.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXImageReader.h>
#include <vtkFXNormalMapEffect.h>
#include <vtkFXOffscreenRenderWindow.h>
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
  vtkNew<vtkFXImageReader> day, relief;
  day->SetFileName((args.Data + "/planet_map.png").c_str());
  relief->SetFileName((args.Data + "/planet_normal.png").c_str());
  relief->Update();
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> planet;
    planet->SetMapper(mapper);
    planet->GetProperty()->SetAmbient(0.03);
    vtkNew<vtkTexture> texture; // VTK's own colour texture on both
    texture->SetInputConnection(day->GetOutputPort());
    texture->InterpolateOn();
    planet->SetTexture(texture);
    if (i == 1)
    {
      // vtkfx: the relief turns the normal VTK lights with
      vtkNew<vtkFXNormalMapEffect> bumps;
      bumps->SetImage(relief->GetOutput());
      bumps->SetStrength(3.0);
      bumps->PrepareActor(planet); // tangents and coordinates from the mesh
      vtkFXEffectStack::For(planet)->AddEffect(bumps);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->AddActor(planet);
    renderer->SetBackground(0.01, 0.01, 0.03);
    AddSceneLight(renderer, { 2.2, -0.9, 1.0 }, { 0, 0, 0 }, { 1, 0.96, 0.88 }, 1.0);
    FrameCamera(renderer, { 0.6, -2.4, 0.7 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
