// Glossy textures (book chapter 18) on the made-up planet, lit by a low sun whose highlight
// falls across a coast. Left: VTK's own texture (Data/planet_map.png, RGB) through
// vtkTexturedSphereSource's coordinates with a specular property: the highlight lies on land
// and water alike, and VTK multiplies it by the texel too. Right: vtkFXGlossyTextureEffect with
// Data/planet_land_alpha.png, whose alpha is 1 on land: read as 1 - alpha (the book's Earth),
// only the water shines, and the highlight keeps the light's colour.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXGlossyTextureEffect.h>
#include <vtkFXImageReader.h>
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
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkTexturedSphereSource> sphere;
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(64);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> planet;
    planet->SetMapper(mapper);
    vtkProperty* p = planet->GetProperty();
    p->SetAmbient(0.05);
    p->SetSpecular(0.8);
    p->SetSpecularPower(30);
    vtkNew<vtkFXImageReader> map;
    map->SetFileName((args.Data + (i == 0 ? "/planet_map.png" : "/planet_land_alpha.png")).c_str());
    if (i == 0)
    {
      // VTK: the texture multiplies the lit colour, highlight included
      vtkNew<vtkTexture> texture;
      texture->SetInputConnection(map->GetOutputPort());
      texture->InterpolateOn();
      planet->SetTexture(texture);
    }
    else
    {
      // vtkfx: RGB the diffuse colour, 1 - alpha the highlight's strength
      map->Update();
      vtkNew<vtkFXGlossyTextureEffect> gloss;
      gloss->SetImage(map->GetOutput());
      gloss->SetGlossToOneMinusAlpha();
      gloss->PrepareActor(planet); // the mesh's texture coordinates to the effect's attribute
      vtkFXEffectStack::For(planet)->AddEffect(gloss);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->AddActor(planet);
    renderer->SetBackground(0.01, 0.01, 0.03);
    AddSceneLight(renderer, { 1, -0.2, 0.35 }, { 0, 0, 0 }, { 1, 0.95, 0.85 }, 1.0);
    FrameCamera(renderer, { 1.2, -2.2, 1.0 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
