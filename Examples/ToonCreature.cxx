// Toon shading (book chapter 36) on a creature built from spheres: body,
// head, snout, ears, legs and eyes, each an actor with vtkFXToonEffect. A
// warm key light drives the two cel bands and the outlines; a cool fill
// light adds a second highlight, as in the eyes of the book's bull. Left: the
// book's outlines (V.N below a thickness that grows where the key light does
// not reach); right: the inverted hull, 3 pixels wide everywhere.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXToonEffect.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

namespace
{
struct Part
{
  double Center[3], Scale[3];
  double Color[3];
  double Shininess; // the highlight's size: large for the glossy eyes
};

// The creature: a round body, a head with a snout, ears, four legs, two eyes.
const Part Parts[] = {
  { { 0, 0, 0 }, { 1.3, 0.9, 0.9 }, { 0.85, 0.55, 0.3 }, 8 },         // body
  { { 1.25, 0.55, 0 }, { 0.6, 0.55, 0.55 }, { 0.85, 0.55, 0.3 }, 8 }, // head
  { { 1.75, 0.4, 0 }, { 0.3, 0.22, 0.28 }, { 0.95, 0.75, 0.6 }, 8 },  // snout
  { { 1.1, 1.05, 0.3 }, { 0.15, 0.3, 0.12 }, { 0.6, 0.35, 0.2 }, 8 }, // ears
  { { 1.1, 1.05, -0.3 }, { 0.15, 0.3, 0.12 }, { 0.6, 0.35, 0.2 }, 8 },
  { { 0.7, -0.85, 0.45 }, { 0.22, 0.45, 0.22 }, { 0.6, 0.35, 0.2 }, 8 }, // legs
  { { 0.7, -0.85, -0.45 }, { 0.22, 0.45, 0.22 }, { 0.6, 0.35, 0.2 }, 8 },
  { { -0.7, -0.85, 0.45 }, { 0.22, 0.45, 0.22 }, { 0.6, 0.35, 0.2 }, 8 },
  { { -0.7, -0.85, -0.45 }, { 0.22, 0.45, 0.22 }, { 0.6, 0.35, 0.2 }, 8 },
  { { 1.76, 0.72, 0.2 }, { 0.09, 0.11, 0.09 }, { 0.08, 0.06, 0.05 }, 40 }, // eyes
  { { 1.76, 0.72, -0.2 }, { 0.09, 0.11, 0.09 }, { 0.08, 0.06, 0.05 }, 40 },
};
}

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(48);
  sphere->SetRadius(1.0);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(720, 360);
  for (int side = 0; side < 2; ++side)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(side / 2.0, 0, (side + 1) / 2.0, 1);
    renderer->SetBackground(0.98, 0.95, 0.85);
    for (const Part& part : Parts)
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(sphere->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->SetPosition(part.Center[0], part.Center[1], part.Center[2]);
      actor->SetScale(part.Scale[0], part.Scale[1], part.Scale[2]);
      actor->GetProperty()->SetColor(part.Color[0], part.Color[1], part.Color[2]);
      // vtkfx: the book's toon shader; the lit colour is the actor's colour
      vtkNew<vtkFXToonEffect> toon;
      toon->SetUnlitColor(0.55 * part.Color[0], 0.45 * part.Color[1], 0.5 * part.Color[2]);
      toon->SetDiffuseThreshold(0.3);
      toon->SetShininess(part.Shininess);
      toon->SetOutlineColor(0.15, 0.08, 0.05);
      if (side == 1)
      {
        toon->SetOutlineMethodToHull();
        toon->SetOutlineWidth(3); // pixels
      }
      vtkFXEffectStack::For(actor)->AddEffect(toon);
      renderer->AddActor(actor);
    }
    AddSceneLight(renderer, { 2, 3, 4 }, { 0, 0, 0 },
      { 1, 0.97, 0.9 }); // the first light: bands, outlines and a highlight
    AddSceneLight(renderer, { 4, 1, -2 }, { 0, 0, 0 }, { 0.8, 0.85, 1 }); // a second highlight only
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(2.5, 1.5, 5);
    camera->SetFocalPoint(0.3, 0, 0);
    renderer->ResetCamera();
    camera->Zoom(1.3);
    window->AddRenderer(renderer);
  }
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
