// Effects on glyphs: arrows along a vortex's velocity field drawn by vtkGlyph3DMapper (one
// instanced draw; the glyphs are never made on the CPU), coloured by speed. Left: VTK alone.
// Middle: toon shading (book chapter 36) in three bands with inverted-hull outlines, which
// keep each arrow readable where they overlap. Right: a cutaway (book chapter 6) removing
// the field above a plane in world space, with caps where it cuts the arrows, so the inner
// layers show. The effects are added to the actor as to any other.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkDoubleArray.h>
#include <vtkFXCutawayEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXToonEffect.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cmath>

namespace
{
/// A Burgers-like vortex sampled on a 7 x 7 x 3 lattice: swirl about z, fastest near the
/// core, an updraft along z at the core; the speed as the scalars.
vtkSmartPointer<vtkPolyData> Vortex()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> velocity, speed;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  speed->SetName("speed");
  for (int k = 0; k < 3; ++k)
  {
    for (int j = 0; j < 7; ++j)
    {
      for (int i = 0; i < 7; ++i)
      {
        const double x = -1.0 + i / 3.0, y = -1.0 + j / 3.0, z = -0.35 + 0.35 * k;
        const double r2 = x * x + y * y;
        const double swirl = (1.0 - std::exp(-r2 / 0.3)) / std::max(r2, 1e-6);
        const double v[3] = { -y * swirl * 0.5, x * swirl * 0.5,
          0.6 * std::exp(-r2 / 0.2) - 0.2 * z };
        points->InsertNextPoint(x, y, z);
        velocity->InsertNextTuple(v);
        speed->InsertNextValue(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      }
    }
  }
  auto field = vtkSmartPointer<vtkPolyData>::New();
  field->SetPoints(points);
  field->GetPointData()->AddArray(velocity);
  field->GetPointData()->SetScalars(speed);
  return field;
}

vtkSmartPointer<vtkActor> Arrows(vtkPolyData* field)
{
  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipResolution(16);
  arrow->SetShaftResolution(12);
  arrow->SetShaftRadius(0.07); // thick enough for the cut faces to show
  arrow->SetTipRadius(0.16);
  arrow->SetTipLength(0.35);
  vtkNew<vtkPolyDataNormals> normals; // sharp rims between the tip's cone and its base
  normals->SetInputConnection(arrow->GetOutputPort());
  normals->SetFeatureAngle(60);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(field);
  mapper->SetSourceConnection(normals->GetOutputPort());
  mapper->SetOrientationArray("velocity");
  mapper->SetScaleModeToNoDataScaling(); // one length: the colour gives the speed
  mapper->SetScaleFactor(0.3);
  mapper->SetScalarRange(field->GetPointData()->GetScalars()->GetRange());
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.62, 0.02);
  table->Build();
  mapper->SetLookupTable(table);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.4);
  actor->GetProperty()->SetSpecularPower(30);
  return actor;
}
}

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  vtkSmartPointer<vtkPolyData> field = Vortex();
  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int i = 0; i < 3; ++i)
  {
    vtkSmartPointer<vtkActor> arrows = Arrows(field);
    if (i == 1)
    {
      vtkNew<vtkFXToonEffect> toon; // lit colour: each arrow's scalar colour
      toon->SetNumberOfBands(3);
      toon->SetOutlineMethodToHull();
      toon->SetOutlineWidth(1.0);
      vtkFXEffectStack::For(arrows)->AddEffect(toon);
    }
    else if (i == 2)
    {
      vtkNew<vtkFXCutawayEffect> cutaway;
      cutaway->AddPlane(0.3, -0.4, 1.0, 0.05, vtkFXCutawayEffect::WorldSpace);
      cutaway->CappingOn();
      cutaway->SetCapColor(0.2, 0.2, 0.25); // dark: the cut faces stand out
      vtkFXEffectStack::For(arrows)->AddEffect(cutaway);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(arrows);
    renderer->SetBackground(0.93, 0.93, 0.95);
    AddSceneLight(renderer, { 1, -2, 4 }, { 0, 0, 0 });
    FrameCamera(renderer, { 0.6, -2.4, 2.0 }, { 0, 0, -0.1 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  window->Render();
  WritePNG(window, args.Output);
  return 0;
}
