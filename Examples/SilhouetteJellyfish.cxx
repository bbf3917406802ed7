// Silhouette enhancement on a translucent jellyfish (Data/jellyfish.vtp), as
// in chapter 9 of the GLSL Wikibook: the body is almost transparent where it
// faces the viewer and grows opaque where it turns away. Two lines of vtkfx
// on an ordinary actor: make the effect, add it to the actor's stack.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXSilhouetteEffect.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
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
  reader->SetFileName((args.Data + "/jellyfish.vtp").c_str());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> jellyfish;
  jellyfish->SetMapper(mapper);
  jellyfish->GetProperty()->SetColor(0.55, 0.75, 1.0);
  jellyfish->GetProperty()->SetOpacity(0.15);
  jellyfish->GetProperty()->LightingOff(); // the book's shader is unlit

  // vtkfx: opacity' = min(1, opacity / |V.N|^exponent), per fragment.
  vtkNew<vtkFXSilhouetteEffect> silhouette;
  silhouette->SetExponent(1.0);
  vtkFXEffectStack::For(jellyfish)->AddEffect(silhouette);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(jellyfish);
  renderer->SetBackground(0.02, 0.05, 0.15);
  renderer->SetUseDepthPeeling(true); // the body's layers, sorted
  renderer->SetMaximumNumberOfPeels(8);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, -4, 1.2);
  camera->SetFocalPoint(0, 0, -0.5);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(256, 256);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
