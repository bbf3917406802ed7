// Soft shadows of spheres (book chapter 35) on a real protein: interleukin-2
// from pymol-data (1025 atoms, van der Waals radii, element colours) drawn
// by vtkFXSphereImpostorMapper over a floor, lit by a sun of angular radius
// 0.03 rad. Left: VTK's lighting alone. Right: vtkFXSphereShadowEffect, the
// atoms shadowing one another (the impostors receive) and the floor (a mesh
// with the effect), each penumbra widening with the distance to its atom.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXSphereImpostorMapper.h>
#include <vtkFXSphereShadowEffect.h>
#include <vtkPDBReader.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtksys/SystemTools.hxx>

#include <iostream>

namespace
{
// The protein, its floor and the sun, in a renderer covering `viewport`;
// with `shadows`, the effect on the floor and on the atoms.
vtkSmartPointer<vtkRenderer> MakeScene(
  vtkPolyData* atoms, const double viewport[4], vtkFXSphereShadowEffect* shadows)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  renderer->SetBackground(0.92, 0.93, 0.95);

  vtkNew<vtkFXSphereImpostorMapper> spheres;
  spheres->SetInputData(atoms);
  spheres->SetRadiusArrayName("radius");
  spheres->SetScalarModeToUsePointFieldData();
  spheres->SelectColorArray("rgb_colors");
  spheres->SetColorModeToDirectScalars();
  vtkNew<vtkActor> protein;
  protein->SetMapper(spheres);
  protein->GetProperty()->SetAmbient(0.3);
  protein->GetProperty()->SetDiffuse(0.8);
  protein->GetProperty()->SetSpecular(0.3);
  protein->GetProperty()->SetSpecularPower(30);
  renderer->AddActor(protein);

  // a floor under the molecule (its bounds: x -6.7..26.8, y -30..6.6, z -5.2..44.6)
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-25, -50, -9);
  plane->SetPoint1(50, -50, -9);
  plane->SetPoint2(-25, 25, -9);
  vtkNew<vtkPolyDataMapper> floorMapper;
  floorMapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> floor;
  floor->SetMapper(floorMapper);
  floor->GetProperty()->SetColor(0.85, 0.82, 0.75);
  floor->GetProperty()->SetAmbient(0.3);
  floor->GetProperty()->SetDiffuse(0.7);
  renderer->AddActor(floor);

  AddSceneLight(renderer, { -0.6, 0.5, 1.0 }, { 0, 0, 0 }); // directional, high and from the side

  if (shadows)
  {
    shadows->AddCaster(protein);
    spheres->SetShadows(shadows);                     // the atoms receive
    vtkFXEffectStack::For(floor)->AddEffect(shadows); // and the floor
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(10, -14, 14);
  camera->SetPosition(70, -120, 70);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(35);
  renderer->ResetCameraClippingRange();
  return renderer;
}
}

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
    std::cerr << "ProteinShadows: " << path << " is missing (apt-get install pymol-data)\n";
    return 2;
  }
  vtkNew<vtkPDBReader> reader;
  reader->SetFileName(path);
  reader->Update();

  vtkNew<vtkFXSphereShadowEffect> shadows;
  shadows->SetLightRadius(0.03); // radians: a sun about six times the real one's
  const double left[4] = { 0.0, 0.0, 0.5, 1.0 }, right[4] = { 0.5, 0.0, 1.0, 1.0 };
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(MakeScene(reader->GetOutput(), left, nullptr));
  window->AddRenderer(MakeScene(reader->GetOutput(), right, shadows));
  window->SetSize(512, 256);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
