// Nested translucent isosurfaces of a synthetic density (Data/nested_isosurfaces.vtp),
// coloured by density and sorted exactly with VTK's dual depth peeling.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkLookupTable.h>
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
  reader->SetFileName((args.Data + "/nested_isosurfaces.vtp").c_str());

  vtkNew<vtkLookupTable> colours; // low density blue, high density orange
  colours->SetHueRange(0.6, 0.05);
  colours->SetTableRange(0.25, 0.85);
  colours->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->SetLookupTable(colours);
  mapper->SetScalarRange(0.25, 0.85);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(0.35);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(20);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  renderer->SetUseDepthPeeling(true); // exact sorting of the three layers
  renderer->SetMaximumNumberOfPeels(12);
  renderer->SetOcclusionRatio(0.0);
  renderer->GetActiveCamera()->Elevation(25);
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->ResetCamera();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(renderer);
  window->SetSize(256, 256);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
