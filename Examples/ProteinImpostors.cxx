// Sphere impostors (book chapter 38's billboards, taken to spheres) on a
// real protein: interleukin-2 from pymol-data (1025 atoms, van der Waals
// radii, element colours), seen from close up with a wide lens. Left: VTK's
// vtkGlyph3D spheres of 8 x 8 facets, faceted outlines and intersections.
// Middle: VTK 9.1's vtkOpenGLSphereMapper, exact inside its quad, a
// triangle whose incircle has radius r: under perspective a sphere's outline
// is wider (r d / sqrt(d^2 - r^2) at distance d), so a sphere near the eye
// loses its rim. Right: vtkFXSphereImpostorMapper, exact to the outline.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXSphereImpostorMapper.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkOpenGLSphereMapper.h>
#include <vtkPDBReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtksys/SystemTools.hxx>

#include <iostream>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  const char* path = "/usr/share/pymol/data/demo/il2.pdb"; // Debian's pymol-data
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    std::cerr << "ProteinImpostors: " << path << " is missing (apt-get install pymol-data)\n";
    return 2;
  }
  vtkNew<vtkPDBReader> reader;
  reader->SetFileName(path);
  reader->Update();
  vtkPolyData* atoms = reader->GetOutput();
  // one radius a point for VTK's sphere mapper and the glyphs (the reader's
  // "radius" has three equal components)
  vtkNew<vtkFloatArray> radius;
  radius->SetName("r");
  radius->SetNumberOfValues(atoms->GetNumberOfPoints());
  vtkDataArray* vdw = atoms->GetPointData()->GetArray("radius");
  for (vtkIdType i = 0; i < atoms->GetNumberOfPoints(); ++i)
  {
    radius->SetValue(i, static_cast<float>(vdw->GetComponent(i, 0)));
  }
  atoms->GetPointData()->AddArray(radius);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(900, 300);
  for (int i = 0; i < 3; ++i)
  {
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    if (i == 0)
    {
      vtkNew<vtkSphereSource> ball; // radius 0.5: the glyphs scale it by 2 r
      ball->SetThetaResolution(8);
      ball->SetPhiResolution(8);
      vtkNew<vtkGlyph3D> glyphs;
      glyphs->SetInputData(atoms);
      glyphs->SetSourceConnection(ball->GetOutputPort());
      glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "r");
      glyphs->SetScaleModeToScaleByScalar();
      glyphs->SetScaleFactor(2.0);
      glyphs->SetColorModeToColorByScalar();
      mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      mapper->SetInputConnection(glyphs->GetOutputPort());
    }
    else if (i == 1)
    {
      auto vtkSpheres = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
      vtkSpheres->SetInputData(atoms);
      vtkSpheres->SetScaleArray("r");
      mapper = vtkSpheres;
    }
    else
    {
      auto impostors = vtkSmartPointer<vtkFXSphereImpostorMapper>::New();
      impostors->SetInputData(atoms);
      impostors->SetRadiusArrayName("radius");
      mapper = impostors;
    }
    // the element colours the reader gives
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("rgb_colors");
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetSpecular(0.4);
    actor->GetProperty()->SetSpecularPower(30);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(actor);
    renderer->SetBackground(0.12, 0.12, 0.14);
    vtkCamera* camera = renderer->GetActiveCamera();
    renderer->ResetCamera(atoms->GetBounds());
    // close up with a wide lens: the near atoms a few radii from the eye
    camera->SetViewAngle(60);
    camera->Elevation(-20);
    camera->Dolly(2.8);
    renderer->ResetCameraClippingRange();
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
