// Toon shading (book chapter 36) on a CAD-like part, with screen-space
// outlines: three cel bands in steel blue, the book's highlight, and
// vtkFXOutlinePass drawing the silhouettes and every crease sharper than 40
// degrees, 2 pixels wide, from the depth buffer. The book's own outline test
// (V.N per fragment) fails on such flat faces: each face has one V.N, so
// faces turn to outline whole or not at all; the outline pass does not care.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXOutlinePass.h>
#include <vtkFXToonEffect.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((args.Data + "/cad_part.vtp").c_str());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> part;
  part->SetMapper(mapper);
  part->GetProperty()->SetColor(0.45, 0.62, 0.85);

  // vtkfx: cel bands and highlights, no outline from the effect itself
  vtkNew<vtkFXToonEffect> toon;
  toon->SetNumberOfBands(3);
  toon->SetDiffuseThreshold(0.25);
  toon->SetUnlitColor(0.16, 0.22, 0.34);
  toon->SetShininess(30);
  toon->SetOutlineMethodToNone();
  vtkFXEffectStack::For(part)->AddEffect(toon);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(part);
  renderer->SetBackground(0.96, 0.96, 0.94);
  AddSceneLight(renderer, { -1, 2, 3 }, { 0, 0, 0 });

  // vtkfx: the outlines, around the passes that draw the scene
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXOutlinePass> outline;
  outline->SetDelegatePass(steps);
  outline->SetWidth(2);
  outline->SetColor(0.05, 0.07, 0.12);
  renderer->SetPass(outline);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(480, 400);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->Azimuth(35);
  camera->Elevation(25);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(1.2);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
