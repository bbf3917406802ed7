// Shader debugging (book chapter 4) on a mesh with a defect, as an exporter
// or a careless merge leaves one: a sphere whose slice on the camera's side
// was reversed (its winding and normals point inwards). Left to right, one
// vtkFXShaderDebugEffect each: the world normal (N + 1) / 2, where the slice
// shows the colours of the opposite side; the side, the mesh's front faces
// green and the reversed slice red; the texture coordinates (u, v, 0) that
// the mesh carries (the longitude and the latitude); the position over the bounds.
#include "ExampleSupport.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkFXEffectStack.h>
#include <vtkFXOffscreenRenderWindow.h>
#include <vtkFXShaderDebugEffect.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderer.h>
#include <vtkReverseSense.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>
#include <iostream>

int main(int argc, char* argv[])
{
  ExampleArguments args;
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  // the sphere in three pieces, the slice from 240 to 300 degrees reversed
  vtkNew<vtkAppendPolyData> sphere;
  const double ranges[3][2] = { { 0, 240 }, { 300, 360 }, { 240, 300 } };
  for (const auto& range : ranges)
  {
    vtkNew<vtkSphereSource> piece;
    piece->SetThetaResolution(range[0] == 240 ? 8 : 40);
    piece->SetPhiResolution(24);
    piece->SetStartTheta(range[0]);
    piece->SetEndTheta(range[1]);
    if (range[0] != 240)
    {
      sphere->AddInputConnection(piece->GetOutputPort());
      continue;
    }
    vtkNew<vtkReverseSense> reversed; // the defect: winding and normals inwards
    reversed->SetInputConnection(piece->GetOutputPort());
    reversed->ReverseCellsOn();
    reversed->ReverseNormalsOn();
    sphere->AddInputConnection(reversed->GetOutputPort());
  }
  sphere->Update();
  // texture coordinates by the direction from the centre: u the longitude, v the latitude
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(sphere->GetOutput());
  vtkNew<vtkFloatArray> uv;
  uv->SetNumberOfComponents(2);
  uv->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double pi = 3.14159265358979323846;
    const double u = std::atan2(p[1], p[0]) / (2 * pi);
    uv->SetTuple2(
      i, u < 0 ? u + 1 : u, 0.5 + std::asin(std::max(-1.0, std::min(1.0, 2 * p[2]))) / pi);
  }
  mesh->GetPointData()->SetTCoords(uv);

  auto window = vtkSmartPointer<vtkRenderWindow>::Take(vtkFXOffscreenRenderWindow::NewHeadless());
  window->SetSize(768, 192);
  const int shown[4] = { vtkFXShaderDebugEffect::Normal, vtkFXShaderDebugEffect::Side,
    vtkFXShaderDebugEffect::TextureCoordinates, vtkFXShaderDebugEffect::Position };
  for (int i = 0; i < 4; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    // vtkfx: one quantity as a colour; PrepareActor brings the texture
    // coordinates to the shader (VTK 9.1 sends them only with a texture)
    vtkNew<vtkFXShaderDebugEffect> debug;
    debug->SetShow(shown[i]);
    const std::string refused = debug->PrepareActor(actor);
    if (!refused.empty())
    {
      std::cerr << "ShaderDebugViews: " << refused << "\n";
      return 1;
    }
    vtkFXEffectStack::For(actor)->AddEffect(debug);
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(i / 4.0, 0, (i + 1) / 4.0, 1);
    renderer->AddActor(actor);
    renderer->SetBackground(0.12, 0.12, 0.14);
    FrameCamera(
      renderer, { 0.6, -2.2, 1.0 }, { 0, 0, 0 }, { 0, 0, 1 }, 1.3); // the reversed slice in view
    window->AddRenderer(renderer);
  }
  RenderAndWrite(window, args.Output);
  return 0;
}
