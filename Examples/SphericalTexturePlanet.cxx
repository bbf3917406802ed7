// Textured spheres and their lighting (book chapters 16 and 17) on a made-up planet
// (Data/planet_map.png, longitude across, latitude up), seen from above its north pole's
// latitude. Left: VTK's own texture through vtkTexturedSphereSource's coordinates at the
// vertices, on a coarse 16 x 16 sphere: the polar cap is drawn as a star of pinched
// triangles. Middle: the same mesh with vtkFXSphericalTextureEffect, which reads the map by
// the direction from the centre at every pixel: a round cap, graticule and coasts where the
// map has them. Right: the effect on a flattened, finer sphere lit by a low sun, the map as the
// diffuse colour and the highlight in the light's colour (the book's separate specular).
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXImageReader.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXSphericalTextureEffect.h>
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
  vtkNew<vtkFXImageReader> map;
  map->SetFileName((args.Data + "/planet_map.png").c_str());
  map->Update();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(i < 2 ? 16 : 64);
    sphere->SetPhiResolution(i < 2 ? 16 : 64);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> planet;
    planet->SetMapper(mapper);
    if (i == 0)
    {
      // VTK: the map through the texture coordinates at the vertices
      vtkNew<vtkTexture> texture;
      texture->SetInputConnection(map->GetOutputPort());
      texture->InterpolateOn();
      planet->SetTexture(texture);
    }
    else
    {
      // vtkfx: the map by the direction from the centre, per pixel
      vtkNew<vtkFXSphericalTextureEffect> globe;
      globe->SetImage(map->GetOutput());
      vtkFXEffectStack::For(planet)->AddEffect(globe);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(planet);
    renderer->SetBackground(0.01, 0.01, 0.03);
    if (i < 2)
    {
      planet->GetProperty()->LightingOff();
    }
    else
    {
      planet->SetScale(1, 1, 0.85); // any mesh about the centre: a flattened planet
      vtkProperty* p = planet->GetProperty();
      p->SetAmbient(0.08);
      p->SetDiffuse(0.9);
      p->SetSpecular(0.35);
      p->SetSpecularPower(25);
      p->SetSpecularColor(1, 0.95, 0.8);
      AddSceneLight(renderer, { 3, -1.5, 1.2 }, { 0, 0, 0 }, { 1, 0.95, 0.85 }, 1.0);
    }
    FrameCamera(renderer, { 1.2, -2.2, 2.4 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
