// Projectors (book chapter 25): an image projected from a camera pose onto a part, the
// photo-on-scan case (here the planet's map stands in for the photograph). Left: the CAD part
// (Data/cad_part.vtp) as VTK draws it. Right: vtkFXProjectorPass around the opaque step throws
// the image from the upper left onto every surface that faces it, multiplying the part's colour
// (blend modulate, a slide); the faces turned away keep the part's own colour.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXImageReader.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXProjectorPass.h>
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
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(512, 256);
  vtkNew<vtkXMLPolyDataReader> part;
  part->SetFileName((args.Data + "/cad_part.vtp").c_str());
  vtkNew<vtkFXImageReader> photo;
  photo->SetFileName((args.Data + "/planet_map.png").c_str());
  photo->Update();
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(part->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.9, 0.9);
    actor->GetProperty()->SetSpecular(0.2);
    actor->GetProperty()->SetSpecularPower(20);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->AddActor(actor);
    renderer->SetBackground(0.95, 0.95, 0.92);
    if (i == 1)
    {
      // vtkfx: the projector around the opaque step of VTK's own render steps
      vtkNew<vtkRenderStepsPass> steps;
      vtkNew<vtkFXProjectorPass> projector;
      projector->SetOpaquePass(steps->GetOpaquePass());
      projector->SetImage(photo->GetOutput());
      projector->SetPosition(-2, -3, 4);
      projector->SetFocalPoint(0, 0, 0.6);
      projector->SetViewUp(0, 0, 1);
      projector->SetViewAngle(35);
      projector->SetBlendToModulate();
      steps->SetOpaquePass(projector);
      renderer->SetPass(steps);
    }
    FrameCamera(renderer, { 3, -4, 3 }, { 0, 0, 0.6 }, { 0, 0, 1 }, 1.2);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
