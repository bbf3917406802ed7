// Specular highlights at silhouettes (book chapter 31) on the nested
// isosurfaces as glass-like translucent shells lit from behind, over a dark
// background. Left: VTK's Phong highlights with glass's head-on reflectance
// (4 %) at every angle: the backlight hardly shows. Middle: each highlight
// weighted by Schlick's approximation of the Fresnel reflectance of glass
// (n = 1.5), brighter where the light grazes the rims, but VTK's blending
// still multiplies it by the opacity (0.2). Right: the exact Fresnel
// equations with the opacity mode (the book's semitransparent surfaces): the
// opacity grows with the reflectance at the view angle and the highlight is
// not attenuated, so the rims read as glass.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXEffectStack.h>
#include <vtkFXFresnelEffect.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXOrderIndependentPass.h>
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

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(reader->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> glass;
    glass->SetMapper(mapper);
    vtkProperty* p = glass->GetProperty();
    p->SetColor(0.55, 0.7, 0.8);
    p->SetSpecularColor(1, 1, 1);
    p->SetAmbient(0.05);
    p->SetDiffuse(0.4);
    // VTK's Phong: glass's head-on reflectance at every angle; vtkfx: the
    // specular albedo of clean glass, 1, times F
    p->SetSpecular(i == 0 ? 0.04 : 1.0);
    p->SetSpecularPower(20);
    p->SetOpacity(0.2);
    if (i > 0)
    {
      // vtkfx: every light's highlight times F(V.H) of glass
      vtkNew<vtkFXFresnelEffect> fresnel;
      fresnel->SetRefractiveIndex(1.5);
      fresnel->SetMode(i == 1 ? vtkFXFresnelEffect::Schlick : vtkFXFresnelEffect::Exact);
      fresnel->SetAffectsOpacity(i == 2);
      vtkFXEffectStack::For(glass)->AddEffect(fresnel);
    }
    // exact translucency: every layer of the shells sorted per pixel
    vtkNew<vtkRenderStepsPass> steps;
    vtkNew<vtkFXOrderIndependentPass> oit;
    oit->SetMethodToPerPixelLists();
    oit->SetTranslucentPass(steps->GetTranslucentPass());
    steps->SetTranslucentPass(oit);
    vtkNew<vtkRenderer> renderer;
    renderer->SetPass(steps);
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(glass);
    renderer->SetBackground(0.03, 0.03, 0.05);
    // backlights: behind the body, above and to either side
    const double positions[3][3] = { { 2, 4, 3 }, { -3, 4, -1 }, { 0.5, -4, 1 } };
    const double intensities[3] = { 1.6, 1.2, 0.7 }; // the last a fill light from the front
    for (int k = 0; k < 3; ++k)
    {
      AddSceneLight(renderer, { positions[k][0], positions[k][1], positions[k][2] }, { 0, 0, 0 },
        { 1, 1, 1 }, intensities[k]);
    }
    FrameCamera(renderer, { 0.3, -4, 0.8 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.2);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
