// vtkFXOffscreenRenderWindow: headless rendering, resize, several windows,
// readback formats, extreme sizes and the symbol-order check.
#include "vtkFXOffscreenRenderWindow.h"
#include "vtkfxTestUtilities.h"

#include <vtkFloatArray.h>
#include <vtkVersionMacros.h> // which GL loading the window has (as Effects' vtkfxOpenGL.h)

#include <gtest/gtest.h>

#include <cstdlib> // VTKFX_HEADLESS, std::atoi
#include <sstream>

using vtkfx::test::NewSphereActor;
using vtkfx::test::NewWindow;
using vtkfx::test::Pixel;

namespace
{
// 0.2, 0.4, 0.6 are exact multiples of 1/255 after rounding: 51, 102, 153.
void Background(vtkRenderer* renderer)
{
  renderer->SetBackground(0.2, 0.4, 0.6);
  renderer->SetBackgroundAlpha(1.0);
}
}

TEST(OffscreenRenderWindow, GLCallsReachOSMesa)
{
  std::string why;
  EXPECT_TRUE(vtkFXOffscreenRenderWindow::CheckSymbolOrder(why)) << why;
}

TEST(OffscreenRenderWindow, RendersACoreProfileContextHeadless)
{
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  auto window = NewWindow(renderer, 64, 48);
  auto* fx = vtkFXOffscreenRenderWindow::SafeDownCast(window);
  ASSERT_NE(fx, nullptr)
    << "Debian's VTK has no native OSMesa: NewHeadless must give vtkfx's window";
  EXPECT_FALSE(fx->HasContext());
  window->Render();
  EXPECT_TRUE(fx->HasContext());
  const std::string version = fx->GetGLVersionString();
  EXPECT_NE(version.find("Core Profile"), std::string::npos) << version;
  EXPECT_EQ(fx->GetMultiSamples(), 0);
  EXPECT_EQ(Pixel(window, 10, 10), (std::array<int, 4>{ 51, 102, 153, 255 }));
}

TEST(OffscreenRenderWindow, ResizeReallocatesTheBuffer)
{
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  renderer->AddActor(NewSphereActor(32, 1, 1, 1));
  auto window = NewWindow(renderer, 64, 48);
  window->Render();
  EXPECT_EQ(Pixel(window, 0, 0), (std::array<int, 4>{ 51, 102, 153, 255 }));
  EXPECT_GT(Pixel(window, 32, 24)[0], 200); // the lit sphere's centre

  window->SetSize(300, 120);
  window->Render();
  EXPECT_EQ(window->GetSize()[0], 300);
  EXPECT_EQ(window->GetSize()[1], 120);
  vtkNew<vtkUnsignedCharArray> all;
  window->GetRGBACharPixelData(0, 0, 299, 119, 0, all);
  EXPECT_EQ(all->GetNumberOfValues(), 300 * 120 * 4);
  EXPECT_EQ(Pixel(window, 299, 119), (std::array<int, 4>{ 51, 102, 153, 255 }));
  EXPECT_EQ(Pixel(window, 5, 60), (std::array<int, 4>{ 51, 102, 153, 255 }));
  EXPECT_GT(Pixel(window, 150, 60)[0], 200); // still centred after the resize

  window->SetSize(16, 16);
  window->Render();
  EXPECT_EQ(Pixel(window, 15, 15), (std::array<int, 4>{ 51, 102, 153, 255 }));
}

TEST(OffscreenRenderWindow, TwoWindowsKeepTheirOwnContexts)
{
  vtkNew<vtkRenderer> red, green;
  red->SetBackground(1, 0, 0);
  green->SetBackground(0, 1, 0);
  auto a = NewWindow(red, 40, 30);
  auto b = NewWindow(green, 50, 20);
  a->Render();
  b->Render();
  a->Render();
  EXPECT_EQ(Pixel(a, 3, 3)[0], 255);
  EXPECT_EQ(Pixel(a, 3, 3)[1], 0);
  EXPECT_EQ(Pixel(b, 3, 3)[0], 0);
  EXPECT_EQ(Pixel(b, 3, 3)[1], 255);
  EXPECT_EQ(Pixel(a, 3, 3)[0], 255); // reading b did not disturb a
  b->Finalize();
  a->Render(); // a survives b's context going away
  EXPECT_EQ(Pixel(a, 39, 29)[0], 255);
}

TEST(OffscreenRenderWindow, ReadbackFormats)
{
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  renderer->AddActor(NewSphereActor(32, 1, 1, 1));
  auto window = NewWindow(renderer, 64, 64);
  window->Render();

  // 8-bit RGB and RGBA
  vtkNew<vtkUnsignedCharArray> rgb;
  window->GetPixelData(0, 0, 0, 0, 0, rgb);
  EXPECT_EQ(rgb->GetNumberOfComponents(), 3);
  EXPECT_EQ(rgb->GetValue(0), 51);
  EXPECT_EQ(rgb->GetValue(2), 153);

  // float RGBA from the 8-bit framebuffer: values are k/255
  vtkNew<vtkFloatArray> rgba;
  window->GetRGBAPixelData(0, 0, 0, 0, 0, rgba);
  EXPECT_NEAR(rgba->GetValue(0), 51.0 / 255.0, 1e-6);
  EXPECT_NEAR(rgba->GetValue(1), 102.0 / 255.0, 1e-6);
  EXPECT_NEAR(rgba->GetValue(3), 1.0, 1e-6);

  // depth: the far plane on the background, nearer on the sphere
  EXPECT_FLOAT_EQ(window->GetZbufferDataAtPoint(0, 0), 1.0f);
  const float centre = window->GetZbufferDataAtPoint(32, 32);
  EXPECT_GT(centre, 0.0f);
  EXPECT_LT(centre, 1.0f);
}

TEST(OffscreenRenderWindow, OneByOneViewport)
{
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  renderer->AddActor(NewSphereActor(16, 1, 0, 0));
  auto window = NewWindow(renderer, 1, 1);
  window->Render();
  const auto p = Pixel(window, 0, 0);
  // the single pixel sample is the sphere's centre: red, lit head-on
  EXPECT_GT(p[0], 200);
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 0);
}

TEST(OffscreenRenderWindow, LargeViewport4096)
{
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  renderer->AddActor(NewSphereActor(16, 0, 1, 0));
  auto window = NewWindow(renderer, 4096, 4096);
  window->Render();
  EXPECT_EQ(Pixel(window, 4095, 4095), (std::array<int, 4>{ 51, 102, 153, 255 }));
  const auto centre = Pixel(window, 2048, 2048);
  EXPECT_EQ(centre[0], 0);
  EXPECT_GT(centre[1], 200);
  window->Finalize(); // frees the 64 MiB buffer now, not at exit
}

TEST(OffscreenRenderWindow, PrintSelfReportsTheContext)
{
  vtkNew<vtkFXOffscreenRenderWindow> window;
  std::ostringstream before;
  window->Print(before);
  EXPECT_NE(before.str().find("HasContext: no"), std::string::npos);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->SetSize(20, 10);
  window->Render();
  std::ostringstream after;
  window->Print(after);
  EXPECT_NE(after.str().find("HasContext: yes"), std::string::npos);
  EXPECT_NE(after.str().find("BufferSize: 20x10"), std::string::npos);
}

TEST(OffscreenRenderWindow, BackendsByName)
{
  for (int backend : { vtkFXOffscreenRenderWindow::Auto, vtkFXOffscreenRenderWindow::EGL,
         vtkFXOffscreenRenderWindow::OSMesa })
  {
    EXPECT_EQ(vtkFXOffscreenRenderWindow::GetBackendFromString(
                vtkFXOffscreenRenderWindow::GetBackendAsString(backend)),
      backend);
  }
  EXPECT_STREQ(
    vtkFXOffscreenRenderWindow::GetBackendAsString(vtkFXOffscreenRenderWindow::EGL), "egl");
  EXPECT_EQ(
    vtkFXOffscreenRenderWindow::GetBackendFromString("glx"), vtkFXOffscreenRenderWindow::Auto);
}

// The backend this test process draws with: the one VTKFX_HEADLESS names
// (ctest runs the unit tests under auto, which is EGL here, and again under
// osmesa), reported by the window, the process and the display description.
TEST(OffscreenRenderWindow, TheBackendInUseIsReported)
{
  const char* named = std::getenv("VTKFX_HEADLESS");
  const int wanted = vtkFXOffscreenRenderWindow::GetBackendFromString(named ? named : "auto");
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  auto window = NewWindow(renderer, 16, 16);
  auto* fx = vtkFXOffscreenRenderWindow::SafeDownCast(window);
  ASSERT_NE(fx, nullptr);
  EXPECT_EQ(fx->GetBackendInUse(), vtkFXOffscreenRenderWindow::Auto);
  EXPECT_EQ(fx->GetDisplayDescription(), "");
  window->Render();
  const int used = fx->GetBackendInUse();
  // auto: EGL, since Mesa's surfaceless platform makes a context on these machines, except
  // where libOSMesa is linked and Mesa is 25 or later (Debian 13) under VTK 9.1 to 9.3: its
  // OSMesa keeps a GL dispatch of its own, which VTK's directly linked GL calls reach, so EGL
  // is refused and auto falls back to OSMesa (VTK 9.4+'s glad calls through EGL's pointers)
  const std::string gl = fx->GetGLVersionString();
  const std::size_t mesa = gl.find("Mesa ");
  const int mesaMajor = mesa == std::string::npos ? 0 : std::atoi(gl.c_str() + mesa + 5);
  const bool linkedGL = VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 3, 20240913);
  const int autoBackend = vtkFXOffscreenRenderWindow::HasOSMesa() && mesaMajor >= 25 && linkedGL
    ? vtkFXOffscreenRenderWindow::OSMesa
    : vtkFXOffscreenRenderWindow::EGL;
  EXPECT_EQ(used, wanted == vtkFXOffscreenRenderWindow::Auto ? autoBackend : wanted) << gl;
  EXPECT_EQ(vtkFXOffscreenRenderWindow::GetProcessBackend(), used);
  const std::string display = fx->GetDisplayDescription();
  EXPECT_EQ(display.rfind(used == vtkFXOffscreenRenderWindow::EGL ? "EGL, " : "OSMesa", 0), 0u)
    << display;
  std::ostringstream printed;
  fx->PrintSelf(printed, vtkIndent());
  EXPECT_NE(printed.str().find(
              std::string("BackendInUse: ") + vtkFXOffscreenRenderWindow::GetBackendAsString(used)),
    std::string::npos)
    << printed.str();
  EXPECT_EQ(Pixel(window, 8, 8), (std::array<int, 4>{ 51, 102, 153, 255 }));
}

// GL is loaded once a process: a window asking for the other backend is
// refused with one error naming both, draws nothing, reads back zeros, and
// the first window goes on drawing.
TEST(OffscreenRenderWindow, TheOtherBackendInTheSameProcessIsRefused)
{
  vtkNew<vtkRenderer> first;
  Background(first);
  auto window = NewWindow(first, 16, 16);
  auto* fx = vtkFXOffscreenRenderWindow::SafeDownCast(window);
  ASSERT_NE(fx, nullptr);
  window->Render();
  const int used = fx->GetBackendInUse();
  const int other = used == vtkFXOffscreenRenderWindow::EGL ? vtkFXOffscreenRenderWindow::OSMesa
                                                            : vtkFXOffscreenRenderWindow::EGL;
  vtkNew<vtkFXOffscreenRenderWindow> second;
  second->SetBackend(other);
  vtkNew<vtkRenderer> renderer;
  Background(renderer);
  second->AddRenderer(renderer);
  second->SetSize(8, 8);
  vtkfx::test::CapturedMessages messages;
  second->Render();
  second->Render();
  EXPECT_EQ(messages.Errors(), 1) << messages.Text();
  EXPECT_NE(messages.Text().find(std::string("the headless backend ") +
              vtkFXOffscreenRenderWindow::GetBackendAsString(other) + " cannot be used"),
    std::string::npos)
    << messages.Text();
  EXPECT_NE(messages.Text().find(
              used == vtkFXOffscreenRenderWindow::EGL ? "through EGL" : "through OSMesa"),
    std::string::npos)
    << messages.Text();
  EXPECT_TRUE(second->GetGLFailed());
  EXPECT_EQ(Pixel(second, 4, 4), (std::array<int, 4>{ 0, 0, 0, 0 }));
  window->Render();
  EXPECT_EQ(Pixel(window, 8, 8), (std::array<int, 4>{ 51, 102, 153, 255 }));
  // and a backend cannot change under a window that has a context
  fx->SetBackend(other);
  EXPECT_EQ(messages.Errors(), 2);
  EXPECT_EQ(fx->GetBackend(), vtkFXOffscreenRenderWindow::Auto);
  second->Finalize();
}
