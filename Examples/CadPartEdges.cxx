// A CAD-like part (Data/cad_part.vtp) with its sharp edges drawn over it:
// vtkFeatureEdges finds the creases, VTK offsets lines towards the camera (its default) so that they stay in
// front of the faces they lie on.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCleanPolyData.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFeatureEdges.h>
#include <vtkMapper.h>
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
  reader->SetFileName((args.Data + "/cad_part.vtp").c_str());

  vtkNew<vtkPolyDataMapper> partMapper;
  partMapper->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkActor> part;
  part->SetMapper(partMapper);
  part->GetProperty()->SetColor(0.75, 0.78, 0.82);
  part->GetProperty()->SetSpecular(0.4);
  part->GetProperty()->SetSpecularPower(40);

  // The file's normals are split at the creases (its points are duplicated
  // there); merge them again so that the creases are edges between faces.
  vtkNew<vtkCleanPolyData> merged;
  merged->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkFeatureEdges> creases;
  creases->SetInputConnection(merged->GetOutputPort());
  creases->SetFeatureAngle(30);
  creases->BoundaryEdgesOff();
  creases->ManifoldEdgesOff();
  creases->NonManifoldEdgesOff();
  creases->FeatureEdgesOn();
  vtkNew<vtkPolyDataMapper> edgeMapper;
  edgeMapper->SetInputConnection(creases->GetOutputPort());
  edgeMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> edges;
  edges->SetMapper(edgeMapper);
  edges->GetProperty()->SetColor(0.05, 0.05, 0.1);
  edges->GetProperty()->SetLineWidth(2);
  edges->GetProperty()->LightingOff();

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(part);
  renderer->AddActor(edges);
  renderer->SetBackground(0.95, 0.95, 0.92);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(3, -4, 3);
  camera->SetFocalPoint(0, 0, 0.6);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(256, 256);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
