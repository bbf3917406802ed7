// Translucent bodies (book chapter 34) on an organ-like body: the three nested
// isosurfaces of Data/nested_isosurfaces.vtp (a synthetic density of three
// blobs) as tissue, an inner structure and a core, each a closed body.
// Left: VTK alone, one opacity per surface: every layer equally dense
// whatever its thickness. Middle: vtkfx's exact mode: each body lets
// exp(-sigma t) through, t its path length along the pixel's ray (every
// entry/exit pair), so thin rims are clear and thick middles dense, and the
// denser inner bodies show through where the tissue is thin. Right: the
// book's fakes on the tissue alone, opaque: waxiness 0.3 (a softer diffuse
// term) and the light from behind shining through near its silhouettes.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXBodyThicknessPass.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXOrderIndependentPass.h>
#include <vtkFXTranslucentBodyEffect.h>
#include <vtkGeometryFilter.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkThreshold.h>
#include <vtkXMLPolyDataReader.h>

namespace
{
struct Tissue
{
  double Level;    // the isosurface's density
  double Color[3]; // the body's colour
  double Sigma;    // its extinction per unit length (the data span 2 units)
  double Opacity;  // VTK's one opacity for it (left)
};
const Tissue Tissues[] = { { 0.25, { 0.95, 0.75, 0.62 }, 0.7, 0.25 },
  { 0.55, { 0.9, 0.35, 0.3 }, 1.8, 0.35 }, { 0.85, { 0.5, 0.1, 0.2 }, 6.0, 0.6 } };
}

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((args.Data + "/nested_isosurfaces.vtp").c_str());

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int panel = 0; panel < 3; ++panel)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(panel / 3.0, 0, (panel + 1) / 3.0, 1);
    renderer->SetBackground(0.08, 0.09, 0.12);
    // the translucent step: vtkfx's per-pixel lists (sorted, exact), and for
    // the bodies a vtkFXBodyThicknessPass around it that measures them first
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkFXOrderIndependentPass> oit;
    oit->SetMethodToPerPixelLists();
    oit->SetTranslucentPass(steps->GetTranslucentPass());
    vtkNew<vtkFXBodyThicknessPass> thickness;
    thickness->SetTranslucentPass(oit);
    steps->SetTranslucentPass(thickness);
    renderer->SetPass(steps);
    for (const Tissue& tissue : Tissues)
    {
      if (panel == 2 && tissue.Level > 0.3)
      {
        break; // the book's mode: the tissue alone
      }
      // one isosurface of the three: a closed body
      vtkNew<vtkThreshold> level;
      level->SetInputConnection(reader->GetOutputPort());
      level->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
      level->SetLowerThreshold(tissue.Level - 0.01);
      level->SetUpperThreshold(tissue.Level + 0.01);
      vtkNew<vtkGeometryFilter> surface;
      surface->SetInputConnection(level->GetOutputPort());
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(surface->GetOutputPort());
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> body;
      body->SetMapper(mapper);
      vtkProperty* p = body->GetProperty();
      p->SetColor(tissue.Color[0], tissue.Color[1], tissue.Color[2]);
      p->SetAmbient(0.3);
      p->SetDiffuse(0.7);
      p->SetSpecular(0.3);
      p->SetSpecularPower(30);
      p->SetOpacity(tissue.Opacity); // VTK's (left); the exact mode replaces it
      if (panel > 0)
      {
        // vtkfx: the opacity follows the thickness (middle), or the book's
        // waxiness and backlight (right: opaque, but drawn in the
        // translucent step, after the body's back faces are measured)
        vtkNew<vtkFXTranslucentBodyEffect> translucent;
        translucent->SetSigma(tissue.Sigma);
        if (panel == 2)
        {
          translucent->SetModeToBook();
          translucent->SetWaxiness(0.3);
          translucent->SetTranslucentColor(1.0, 0.55, 0.4);
          p->SetOpacity(1);
          body->ForceTranslucentOn();
        }
        vtkFXEffectStack::For(body)->AddEffect(translucent);
      }
      renderer->AddActor(body);
    }
    AddSceneLight(renderer, { 1, 2, 3 }, { 0, 0, 0 }, { 1, 1, 1 }, panel == 2 ? 0.6 : 1.0);
    AddSceneLight(renderer, { -0.5, 0.6, -3 }, { 0, 0, 0 }, { 1, 1, 1 },
      panel == 2 ? 1.0 : 0.0); // behind the body, for the book's backlight
    FrameCamera(renderer, { 0.2, -1.0, 3.5 }, { 0, 0, 0 }, { 0, 1, 0 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
