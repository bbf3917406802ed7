// Shared pieces of vtkfx's unit tests: the window they draw in and small scenes.
#ifndef vtkfxTestUtilities_h
#define vtkfxTestUtilities_h

#include "vtkFXFloatCapturePass.h"
#include <vtkRenderWindow.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkLight.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <vtkWeakPointer.h>

#include <vtkVersionMacros.h> // the composite mapper's class
// VTK's composite mapper for multiblock data: vtkCompositePolyDataMapper2 in VTK 9.1 and 9.2;
// 9.3 rewrote vtkCompositePolyDataMapper on batched helpers and deprecated the other, which
// 9.5 removed
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
#include <vtkCompositePolyDataMapper.h>
#else
#include <vtkCompositePolyDataMapper2.h>
#endif

#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace vtkfx
{
namespace test
{
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
using CompositeMapper = vtkCompositePolyDataMapper;
#else
using CompositeMapper = vtkCompositePolyDataMapper2;
#endif

/// The window the tests draw in: vtkfx's headless window, or in
/// vtkfx-unit-tests-x VTK's own (vtkXOpenGLRenderWindow on the suite's Xvfb),
/// on screen as a desktop program's, without multisampling as the headless one.
/// The tests are compiled once and linked into both programs: each links the
/// file that defines these two (vtkfxTestWindowHeadless.cxx, vtkfxTestWindowX.cxx).
vtkSmartPointer<vtkRenderWindow> NewWindow();
/// Whether NewWindow gives VTK's X window (vtkfx-unit-tests-x).
bool WindowIsX();

inline vtkSmartPointer<vtkRenderWindow> NewWindow(vtkRenderer* renderer, int width, int height)
{
  auto window = NewWindow();
  window->AddRenderer(renderer);
  window->SetSize(width, height);
  return window;
}

/// A sphere actor of radius 0.5 at the origin.
inline vtkSmartPointer<vtkActor> NewSphereActor(int resolution, double r, double g, double b)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(sphere->GetOutput());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  return actor;
}

/// One mesh in one actor, drawn through a float capture (VTK's render steps
/// as the delegate) into a headless window of width x height: the scene of
/// the float-readback tests, which add their effect and camera.
struct MeshScene
{
  int Width, Height;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkFXFloatCapturePass> Capture;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkSmartPointer<vtkPolyData> Mesh;

  MeshScene(vtkPolyData* mesh, int width, int height)
    : Width(width)
    , Height(height)
    , Mesh(mesh)
  {
    this->Capture->SetDelegatePass(this->Steps);
    this->Renderer->SetPass(this->Capture);
    this->Renderer->SetBackground(0, 0, 0);
    this->Mapper->SetInputData(mesh);
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Window = NewWindow(this->Renderer, width, height);
  }
  ~MeshScene() { this->Window->Finalize(); }
  MeshScene(const MeshScene&) = delete;
  void operator=(const MeshScene&) = delete;

  void Render()
  {
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
  }
};

/// n lights: 1 is VTK's headlight alone (light complexity 1); more are scene lights taking turns
/// as directional, point and spot lights around the scene (complexity 3 from 2 on: a point light
/// is the second), of summed intensity 1.2 so that no channel saturates.
inline void AddLightsOfEveryKind(vtkRenderer* renderer, int n)
{
  if (n == 1)
  {
    return; // VTK makes its headlight on the first render
  }
  for (int i = 0; i < n; ++i)
  {
    const double a = 2 * M_PI * i / n + 0.3;
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPosition(1.6 * std::cos(a), 1.6 * std::sin(a), 1.2 + 0.4 * std::sin(3 * a));
    light->SetFocalPoint(0.1 * std::sin(a), 0, 0);
    light->SetColor(0.6 + 0.4 * std::cos(a), 0.8, 0.6 + 0.4 * std::sin(a));
    light->SetIntensity(1.2 / n);
    const int kind = i % 3;
    light->SetPositional(kind != 0);
    if (kind != 0)
    {
      light->SetAttenuationValues(0.6, 0.2, 0.1);
      light->SetConeAngle(kind == 1 ? 180 : 50); // a point light, a spot
      light->SetExponent(kind == 1 ? 1 : 2);
    }
    renderer->AddLight(light);
  }
}

/// Collects VTK's messages while it lives (errors counted), instead of
/// printing them.
class MessageCapture : public vtkOutputWindow
{
public:
  static MessageCapture* New();
  vtkTypeMacro(MessageCapture, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_ERROR)
    {
      ++this->Errors;
    }
    if (this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_WARNING ||
      this->GetCurrentMessageType() == vtkOutputWindow::MESSAGE_TYPE_GENERIC_WARNING)
    {
      ++this->Warnings;
    }
    this->Text += text ? text : "";
    this->Text += "\n";
  }
  std::string Text;
  int Errors = 0, Warnings = 0;
};
inline MessageCapture* MessageCapture::New()
{
  VTK_STANDARD_NEW_BODY(MessageCapture);
}

/// Installs a MessageCapture as VTK's output window for a scope.
struct CapturedMessages
{
  vtkNew<MessageCapture> Capture;
  vtkSmartPointer<vtkOutputWindow> Previous = vtkOutputWindow::GetInstance();
  vtkLogger::Verbosity PreviousVerbosity = vtkLogger::GetCurrentVerbosityCutoff();
  CapturedMessages()
  {
    vtkOutputWindow::SetInstance(this->Capture);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // expected errors stay quiet
  }
  ~CapturedMessages()
  {
    vtkOutputWindow::SetInstance(this->Previous);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_INFO);
  }
  const std::string& Text() const { return this->Capture->Text; }
  int Errors() const { return this->Capture->Errors; }
  int Warnings() const { return this->Capture->Warnings; }
};

/// Records the shaders a mapper draws with (its UpdateShaderEvent) while it
/// lives: the programs, the last program's sources and every fragment shader.
struct ShaderRecorder
{
  std::set<vtkShaderProgram*> Programs;
  std::string VS, GS, FS;
  std::vector<std::string> Fragments;
  vtkNew<vtkCallbackCommand> Callback;
  vtkWeakPointer<vtkMapper> Mapper;
  unsigned long Tag = 0;

  explicit ShaderRecorder(vtkMapper* mapper)
    : Mapper(mapper)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* recorder = static_cast<ShaderRecorder*>(self);
      auto* program = static_cast<vtkShaderProgram*>(data);
      recorder->Programs.insert(program);
      recorder->VS = program->GetVertexShader()->GetSource();
      recorder->FS = program->GetFragmentShader()->GetSource();
      recorder->GS = program->GetGeometryShader() ? program->GetGeometryShader()->GetSource() : "";
      recorder->Fragments.push_back(recorder->FS);
    });
    this->Tag = mapper->AddObserver(vtkCommand::UpdateShaderEvent, this->Callback);
  }
  ~ShaderRecorder()
  {
    if (this->Mapper)
    {
      this->Mapper->RemoveObserver(this->Tag);
    }
  }
  ShaderRecorder(const ShaderRecorder&) = delete;
  void operator=(const ShaderRecorder&) = delete;

  /// How often `text` occurs in the last fragment shader.
  int CountInFS(const std::string& text) const
  {
    int n = 0;
    for (size_t at = this->FS.find(text); at != std::string::npos; at = this->FS.find(text, at + 1))
    {
      ++n;
    }
    return n;
  }
};

/// RGBA8 of pixel (x, y) (GL convention, bottom-left origin).
inline std::array<int, 4> Pixel(vtkRenderWindow* window, int x, int y)
{
  vtkNew<vtkUnsignedCharArray> rgba;
  window->GetRGBACharPixelData(x, y, x, y, 0, rgba);
  const unsigned char* p = rgba->GetPointer(0);
  return { p[0], p[1], p[2], p[3] };
}
}
}

#endif
