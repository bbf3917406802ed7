// Brushed metal (book chapter 30) on the CAD part of Data/, a stepped shaft
// with a flange and a hexagonal nut, turned around the z axis. Left: VTK's
// Phong highlights, round. Middle: Ward's anisotropic highlights brushed
// along the shaft (the axis z): smooth along it, rough across, so the
// highlights stretch around the part (under these lights, onto its far side:
// the turned faces seen stay dull). Right: brushed around the shaft, as a
// lathe leaves it (point tangents, circles around z): the highlights run
// along the shaft.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkFXBrushedMetalEffect.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>

namespace
{
// The lathe's direction at every point: the circle around z through it
// (zero on the axis).
void AddLatheTangents(vtkPolyData* part)
{
  vtkNew<vtkFloatArray> tangents;
  tangents->SetName("Tangents");
  tangents->SetNumberOfComponents(3);
  for (vtkIdType i = 0; i < part->GetNumberOfPoints(); ++i)
  {
    double p[3];
    part->GetPoint(i, p);
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    tangents->InsertNextTuple3(r > 0 ? -p[1] / r : 0.0, r > 0 ? p[0] / r : 0.0, 0.0);
  }
  part->GetPointData()->SetTangents(tangents);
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
  reader->Update();
  vtkNew<vtkPolyData> part;
  part->DeepCopy(reader->GetOutput());
  AddLatheTangents(part);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 256);
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(part);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    vtkProperty* p = actor->GetProperty();
    p->SetColor(0.62, 0.64, 0.68);
    p->SetSpecularColor(1, 1, 1);
    p->SetAmbient(0.1);
    p->SetDiffuse(0.5);
    p->SetSpecular(0.9);
    p->SetSpecularPower(40);
    if (i > 0)
    {
      // vtkfx: smooth along the brush, rough across it
      vtkNew<vtkFXBrushedMetalEffect> metal;
      metal->SetRoughnessX(0.08);
      metal->SetRoughnessY(0.5);
      if (i == 1)
      {
        metal->SetAxis(0, 0, 1); // along the shaft
      }
      else
      {
        metal->SetTangentSourceToPointTangents(); // around it
      }
      vtkFXEffectStack::For(actor)->AddEffect(metal);
    }
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1);
    renderer->AddActor(actor);
    renderer->SetBackground(0.15, 0.16, 0.18);
    const double positions[2][3] = { { 3, -2, 4 }, { -3, -1, 1 } };
    const double intensities[2] = { 1.4, 0.7 };
    for (int k = 0; k < 2; ++k)
    {
      AddSceneLight(renderer, { positions[k][0], positions[k][1], positions[k][2] }, { 0, 0, 0.7 },
        { 1, 1, 1 }, intensities[k]);
    }
    FrameCamera(renderer, { 2.5, -3.5, 2.5 }, { 0, 0, 0.6 }, { 0, 0, 1 }, 1.3);
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
