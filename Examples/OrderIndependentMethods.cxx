// Nested translucent isosurfaces (an onion of density shells,
// Data/nested_isosurfaces.vtp) through each vtkfx order-independent method,
// side by side: book blending, weighted blended OIT (w = 1, VTK's average,
// and McGuire and Bavoil's equation 7), dual depth peeling, and per-pixel
// linked lists (exact).
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXOrderIndependentPass.h>
#include <vtkLookupTable.h>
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
  reader->SetFileName((args.Data + "/nested_isosurfaces.vtp").c_str());
  vtkNew<vtkLookupTable> colours;
  colours->SetHueRange(0.6, 0.0);
  colours->Build();

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(640, 128);
  const struct
  {
    int Method, Weight;
  } methods[] = { { vtkFXOrderIndependentPass::Book, 0 },
    { vtkFXOrderIndependentPass::Weighted, 0 }, { vtkFXOrderIndependentPass::Weighted, 7 },
    { vtkFXOrderIndependentPass::Peeling, 0 }, { vtkFXOrderIndependentPass::PerPixelLists, 0 } };
  for (int i = 0; i < 5; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(reader->GetOutputPort());
    mapper->SetLookupTable(colours);
    mapper->SetScalarRange(0.25, 0.85);
    vtkNew<vtkActor> shells;
    shells->SetMapper(mapper);
    shells->GetProperty()->SetOpacity(0.3);

    // vtkfx: the translucent step of this renderer, two lines
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkFXOrderIndependentPass> oit;
    oit->SetMethod(methods[i].Method);
    oit->SetWeightFunction(methods[i].Weight);
    oit->SetTranslucentPass(steps->GetTranslucentPass());
    steps->SetTranslucentPass(oit);

    vtkNew<vtkRenderer> renderer;
    renderer->SetPass(steps);
    renderer->AddActor(shells);
    renderer->SetBackground(0.1, 0.1, 0.12);
    renderer->SetViewport(i / 5.0, 0.0, (i + 1) / 5.0, 1.0);
    renderer->GetActiveCamera()->Elevation(25);
    renderer->GetActiveCamera()->Azimuth(30);
    renderer->ResetCamera();
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
