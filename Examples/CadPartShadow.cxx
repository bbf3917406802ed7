// A CAD-like part (Data/cad_part.vtp) standing on a ground plane, lit by a
// directional light, with its shadow on the ground: projected onto the plane
// by vtkFXPlanarShadowPass (book chapter 40; left), and by VTK's
// vtkShadowMapPass with a 1024 x 1024 map (right), which also shadows the part
// itself but blurs and shifts the shadow's outline by the map's texels.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXPlanarShadowPass.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderPassCollection.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSequencePass.h>
#include <vtkShadowMapBakerPass.h>
#include <vtkShadowMapPass.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

namespace
{
// The part, its ground and the light, in a renderer covering `viewport`.
vtkSmartPointer<vtkRenderer> MakeScene(vtkAlgorithmOutput* part, const double viewport[4])
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  renderer->SetBackground(0.95, 0.95, 0.92);

  vtkNew<vtkPolyDataMapper> partMapper;
  partMapper->SetInputConnection(part);
  vtkNew<vtkActor> partActor;
  partActor->SetMapper(partMapper);
  partActor->GetProperty()->SetColor(0.55, 0.62, 0.75);
  partActor->GetProperty()->SetAmbient(0.25);
  partActor->GetProperty()->SetSpecular(0.4);
  partActor->GetProperty()->SetSpecularPower(40);
  renderer->AddActor(partActor);

  // the ground z = 0, which the part stands on
  vtkNew<vtkPlaneSource> ground;
  ground->SetOrigin(-3, -3, 0);
  ground->SetPoint1(3, -3, 0);
  ground->SetPoint2(-3, 3, 0);
  vtkNew<vtkPolyDataMapper> groundMapper;
  groundMapper->SetInputConnection(ground->GetOutputPort());
  vtkNew<vtkActor> groundActor;
  groundActor->SetMapper(groundMapper);
  groundActor->GetProperty()->SetColor(0.78, 0.76, 0.7);
  groundActor->GetProperty()->SetAmbient(0.25);
  renderer->AddActor(groundActor);

  AddSceneLight(renderer, { -3, -1.2, 2.2 }, { 0, 0, 0 }); // directional, low from the left

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(3.5, -5, 4);
  camera->SetFocalPoint(0, 0, 0.4);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(32);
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
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((args.Data + "/cad_part.vtp").c_str());

  // Left: the steps VTK draws with, the opaque step wrapped by the planar shadow.
  const double left[4] = { 0.0, 0.0, 0.5, 1.0 };
  vtkSmartPointer<vtkRenderer> planar = MakeScene(reader->GetOutputPort(), left);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkFXPlanarShadowPass> shadow;
  shadow->SetPlane(0, 0, 1, 0);
  shadow->SetOpacity(0.55);
  shadow->SetOpaquePass(steps->GetOpaquePass());
  steps->SetOpaquePass(shadow);
  planar->SetPass(steps);

  // Right: VTK's shadow maps, set up as VTK's own TestShadowMapPass does.
  const double right[4] = { 0.5, 0.0, 1.0, 1.0 };
  vtkSmartPointer<vtkRenderer> mapped = MakeScene(reader->GetOutputPort(), right);
  vtkNew<vtkShadowMapPass> shadowMap;
  shadowMap->GetShadowMapBakerPass()->SetResolution(1024);
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(shadowMap->GetShadowMapBakerPass());
  passes->AddItem(shadowMap);
  vtkNew<vtkSequencePass> sequence;
  sequence->SetPasses(passes);
  vtkNew<vtkCameraPass> cameraPass;
  cameraPass->SetDelegatePass(sequence);
  mapped->SetPass(cameraPass);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->AddRenderer(planar);
  window->AddRenderer(mapped);
  window->SetSize(512, 256);
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
