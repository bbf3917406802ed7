// Cookies and attenuation maps (book chapters 23 and 24) on a floor and a ball lit by a spot
// light from above and a low lamp beside them. Left: VTK's lights as they are (the spot's cone,
// the lamp's 1 / (1 + d^2)). Right: vtkFXCookieEffect puts a window (Data/cookie_window.png) in
// the spot's beam, its panes projected over floor and ball alike, and vtkFXAttenuationMapEffect
// ends the lamp's light at 4 units with Data/attenuation_smooth.png instead of VTK's formula.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXAttenuationMapEffect.h>
#include <vtkFXCookieEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkFXImageReader.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkLight.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(512, 256);
  vtkNew<vtkFXImageReader> cookieImage, lampImage;
  cookieImage->SetFileName((args.Data + "/cookie_window.png").c_str());
  lampImage->SetFileName((args.Data + "/attenuation_smooth.png").c_str());
  cookieImage->Update();
  lampImage->Update();
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkPlaneSource> floor;
    floor->SetOrigin(-3, -3, 0);
    floor->SetPoint1(3, -3, 0);
    floor->SetPoint2(-3, 3, 0);
    floor->SetResolution(64, 64);
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(0.3, 0.4, 0.7);
    ball->SetRadius(0.7);
    ball->SetThetaResolution(64);
    ball->SetPhiResolution(64);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->SetBackground(0.02, 0.02, 0.03);
    vtkLight* spot = AddSceneLight(renderer, { -1, -1, 5 }, { 0, 0, 0 }, { 1, 0.95, 0.85 });
    spot->SetPositional(true);
    spot->SetConeAngle(24);
    spot->SetExponent(0.5);
    vtkLight* lamp = AddSceneLight(renderer, { 1.6, -1.4, 0.5 }, { 0, 0, 0 }, { 0.5, 0.7, 1 }, 3.0);
    lamp->SetPositional(true);
    if (i == 0)
    {
      lamp->SetAttenuationValues(1, 0, 1); // VTK: 1 / (1 + d^2), never quite ending
    }
    // vtkfx: one cookie and one map, each on its light, attached to every actor it should shape
    vtkNew<vtkFXCookieEffect> cookie;
    cookie->SetLight(spot);
    cookie->SetImage(cookieImage->GetOutput());
    vtkNew<vtkFXAttenuationMapEffect> lampMap;
    lampMap->SetLight(lamp);
    lampMap->SetImage(lampImage->GetOutput());
    lampMap->SetRange(4.0);
    for (vtkPolyDataAlgorithm* source : { static_cast<vtkPolyDataAlgorithm*>(floor.Get()),
           static_cast<vtkPolyDataAlgorithm*>(ball.Get()) })
    {
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(source->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(source == floor.Get() ? 0.85 : 0.9,
        source == floor.Get() ? 0.85 : 0.6, source == floor.Get() ? 0.8 : 0.4);
      actor->GetProperty()->SetSpecular(source == floor.Get() ? 0.0 : 0.4);
      actor->GetProperty()->SetSpecularPower(30);
      if (i == 1)
      {
        vtkFXEffectStack::For(actor)->AddEffect(cookie);
        vtkFXEffectStack::For(actor)->AddEffect(lampMap);
      }
      renderer->AddActor(actor);
    }
    FrameCamera(renderer, { 0, -6, 5 }, { 0, 0, 0.3 }, { 0, 0, 1 }, 1.2);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
