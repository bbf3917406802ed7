// Parallax mapping (book chapter 22) on a cobbled plane of two triangles seen at a low angle,
// its colour the stones' height (glossy-texture reading Data/cobbles_height.png) and its
// lighting turned by their normals (normal-map, Data/cobbles_normal.png). Left: the normal map
// alone: the stones are lit as bumps but lie flat, the mortar seen between them everywhere.
// Right: vtkFXParallaxEffect (relief mapping) moves the coordinates both effects read to where
// the view ray meets the height field: the near stones hide the mortar behind them.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXGlossyTextureEffect.h>
#include <vtkFXImageReader.h>
#include <vtkFXNormalMapEffect.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXParallaxEffect.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(512, 256);
  vtkNew<vtkFXImageReader> heights, normals;
  heights->SetFileName((args.Data + "/cobbles_height.png").c_str()); // 16-bit grey
  normals->SetFileName((args.Data + "/cobbles_normal.png").c_str());
  heights->Update();
  normals->Update();
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkPlaneSource> plane; // texture coordinates 0 to 1: one tile of cobbles
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(plane->GetOutputPort());
    vtkNew<vtkActor> ground;
    ground->SetMapper(mapper);
    ground->GetProperty()->SetColor(0.95, 0.88, 0.78);
    ground->GetProperty()->SetAmbient(0.08);
    vtkFXEffectStack* stack = vtkFXEffectStack::For(ground);
    if (i == 1)
    {
      // vtkfx: the coordinates moved first, for the effects after it
      vtkNew<vtkFXParallaxEffect> parallax;
      parallax->SetImage(heights->GetOutput());
      parallax->SetScale(0.06); // as the normal map's relief
      parallax->PrepareActor(ground);
      stack->AddEffect(parallax);
    }
    vtkNew<vtkFXGlossyTextureEffect> colour; // the height as the colour
    colour->SetImage(heights->GetOutput());
    colour->PrepareActor(ground);
    stack->AddEffect(colour);
    vtkNew<vtkFXNormalMapEffect> bumps;
    bumps->SetImage(normals->GetOutput());
    bumps->SetFrameToDerivatives(); // a plane: exact, and nothing added to the mesh
    bumps->PrepareActor(ground);
    stack->AddEffect(bumps);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1);
    renderer->AddActor(ground);
    renderer->SetBackground(0.01, 0.01, 0.03);
    AddSceneLight(renderer, { 0.8, 0.9, 0.7 }, { 0, 0, 0 }, { 1, 0.96, 0.88 }, 1.0);
    FrameCamera(renderer, { 0, -0.7, 0.55 }, { 0, 0, 0 }, { 0, 0, 1 }, 2.4);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
