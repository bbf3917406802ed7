// Renders a sphere with vtkfx's toon effect (two bands, the book's outline)
// and checks three pixels: exit 0 when the picture is right, 1 when not.
// Built headless (vtkfx::Headless's window) and on screen (VTK's own window).
// Headless, the effect comes from its installed description (vtkfx::Parameters'
// parser, vtkfx::Effects' factory), as vtkfx-render makes it; on screen from
// the class.
#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXToonEffect.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#ifdef DOWNSTREAM_HEADLESS
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkfxDescriptions.h>
#endif

#include <cstdlib>
#include <iostream>

int main()
{
#ifdef DOWNSTREAM_HEADLESS
  std::string why;
  if (!vtkFXOffscreenRenderWindow::CheckSymbolOrder(why))
  {
    std::cerr << "symbol order: " << why << "\n";
    return 1;
  }
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
#else
  if (!std::getenv("DISPLAY"))
  {
    std::cerr << "no DISPLAY\n";
    return 1;
  }
  vtkNew<vtkRenderWindow> window;
#endif
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1, 0, 0);
  // lit red, the book's black outline where V.N is small, no stylized
  // highlight (the centre stays lit red)
#ifdef DOWNSTREAM_HEADLESS
  vtkSmartPointer<vtkFXEffect> toon;
  try
  {
    const auto given =
      vtkfx::NamedParameters::Parse("toon:lit=1,0,0,specular=1,1,1,0,threshold=0.5", "--effect");
    const vtkfx::Description& description = vtkfx::FindDescription("--effect", given.Name);
    vtkfx::CheckParameters(description, given, "--effect");
    toon = description.Make(given, actor->GetProperty());
  }
  catch (const vtkfx::UsageError& error)
  {
    std::cerr << error.what() << "\n";
    return 1;
  }
#else
  vtkNew<vtkFXToonEffect> toon;
  toon->SetLitColor(1, 0, 0);
  toon->SetSpecularColor(1, 1, 1, 0);
  toon->SetDiffuseThreshold(0.5);
#endif
  vtkFXEffectStack::For(actor)->AddEffect(toon);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0, 0, 1);
  window->AddRenderer(renderer);
  window->SetMultiSamples(0);
  window->SetSize(64, 64);
  window->Render();
  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(0, 0, 63, 63, 0, rgb);
  auto at = [&](int x, int y) { return rgb->GetPointer(3 * (y * 64 + x)); };
  const unsigned char* centre = at(32, 32); // faces the headlight: lit band
  const unsigned char* corner = at(0, 0);   // background
  // The first sphere pixel down the middle column lies on the silhouette:
  // V.N is small there, so the outline's black.
  int top = 63;
  while (top > 0 && at(32, top)[2] == 255 && at(32, top)[0] == 0)
  {
    --top;
  }
  const unsigned char* rim = at(32, top);
  std::cout << window->GetClassName() << ": centre " << int(centre[0]) << "," << int(centre[1])
            << "," << int(centre[2]) << " rim " << int(rim[0]) << "," << int(rim[1]) << ","
            << int(rim[2]) << " corner " << int(corner[0]) << "," << int(corner[1]) << ","
            << int(corner[2]) << "\n";
  const bool right = centre[0] == 255 && centre[1] == 0 && centre[2] == 0 && rim[0] == 0 &&
    rim[1] == 0 && rim[2] == 0 && corner[0] == 0 && corner[1] == 0 && corner[2] == 255;
  return right ? 0 : 1;
}
