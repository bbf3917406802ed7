// Cutaways (book chapter 6) of nested closed shells, in the manner of the
// cutaway drawing of Brunelleschi's dome that opens the chapter: a thick
// outer shell with a quarter cut away, a thinner middle shell cut open at the
// front, and a solid core halved, each cut face capped (the outer one
// hatched), so the solids look solid; the inside of each shell shows through
// the cut in its own back material.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkFXCutawayEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkReverseSense.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

namespace
{
// A closed shell between two spheres: the outer faces outward, the inner
// (reversed) faces into the hollow, so the solid is the material between.
vtkSmartPointer<vtkActor> Shell(double outer, double inner, const double colour[3])
{
  vtkNew<vtkAppendPolyData> shell;
  for (const double r : { outer, inner })
  {
    if (r <= 0)
    {
      continue; // a solid ball
    }
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(r);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(64);
    if (r == inner)
    {
      vtkNew<vtkReverseSense> reverse;
      reverse->SetInputConnection(sphere->GetOutputPort());
      reverse->ReverseCellsOn();
      reverse->ReverseNormalsOn();
      shell->AddInputConnection(reverse->GetOutputPort());
    }
    else
    {
      shell->AddInputConnection(sphere->GetOutputPort());
    }
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(shell->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetAmbient(0.15);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.2);
  actor->GetProperty()->SetSpecularPower(20);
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
  const double stone[3] = { 0.85, 0.8, 0.7 }, brick[3] = { 0.75, 0.4, 0.3 },
               gold[3] = { 0.9, 0.75, 0.3 };
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.96, 0.95, 0.92);

  // vtkfx: the outer shell loses the quarter x > 0, z > 0 (two half-spaces, intersected)
  vtkSmartPointer<vtkActor> outer = Shell(1.0, 0.9, stone);
  vtkNew<vtkFXCutawayEffect> outerCut;
  outerCut->AddPlane(1, 0, 0, 0);
  outerCut->AddPlane(0, 0, 1, 0);
  outerCut->SetCombination(vtkFXCutawayEffect::Intersection);
  outerCut->CappingOn();
  outerCut->SetCapColor(0.7, 0.62, 0.5);
  outerCut->SetCapHatching(6); // pixels between hatching lines
  vtkNew<vtkProperty> outerInside;
  outerInside->DeepCopy(outer->GetProperty());
  outerInside->SetColor(0.6, 0.6, 0.65);
  outerCut->SetBackProperty(outerInside);
  vtkFXEffectStack::For(outer)->AddEffect(outerCut);

  // the middle shell: its front cap cut off by a plane
  vtkSmartPointer<vtkActor> middle = Shell(0.7, 0.62, brick);
  vtkNew<vtkFXCutawayEffect> middleCut;
  middleCut->AddPlane(0, 0, 1, 0.25);
  middleCut->CappingOn();
  middleCut->SetCapColor(0.55, 0.25, 0.2);
  vtkFXEffectStack::For(middle)->AddEffect(middleCut);

  // the core: a box takes out the quarter x > 0, z > 0
  vtkSmartPointer<vtkActor> core = Shell(0.35, 0.0, gold);
  vtkNew<vtkFXCutawayEffect> coreCut;
  coreCut->AddBox(0, 1, -1, 1, 0, 1);
  coreCut->CappingOn();
  coreCut->SetCapColor(0.95, 0.9, 0.6);
  vtkFXEffectStack::For(core)->AddEffect(coreCut);

  for (vtkActor* actor : { outer.Get(), middle.Get(), core.Get() })
  {
    renderer->AddActor(actor);
  }
  AddSceneLight(renderer, { 2, 3, 4 }, { 0, 0, 0 });
  AddSceneLight(renderer, { -3, 1, 2 }, { 0, 0, 0 }, { 1, 1, 1 }, 0.4);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(480, 480);
  window->AddRenderer(renderer);
  FrameCamera(renderer, { 2.6, 1.6, 3.0 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.3);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
