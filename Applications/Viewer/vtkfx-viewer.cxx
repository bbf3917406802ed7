// vtkfx-viewer: a Qt application that opens a mesh or a source with
// vtkfx-render's scene options and shows a panel for every effect and pass.
//   vtkfx-viewer [vtkfx-render scene options] [--panel NAME] [--screenshot FILE.png]
//                [--screenshot-panel FILE.png] [--screenshot-window FILE.png]
// --screenshot writes the render view after the first frame and exits (the
// screenshot tests: a new effect's panel changes none of them);
// --screenshot-panel the open panel's controls, --screenshot-window the whole
// window (the gallery); --panel opens an effect's or pass's panel.
#include "vtkfxFreedMemory.h" // keep what llvmpipe frees
#include "vtkfxRenderOptions.h"
#include "vtkfxViewerWindow.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QImage>
#include <QPixmap>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdlib>
#include <iostream>

namespace
{
const char* const Usage =
  R"(usage: vtkfx-viewer [scene options] [--panel NAME] [--screenshot FILE.png]
                    [--screenshot-panel FILE.png] [--screenshot-window FILE.png]

Shows the scene of vtkfx-render's options (see vtkfx-render --help; --size is
the view's size, --output is not used) in a Qt window with a panel for every
effect and pass (vtkfx-render --list-effects): changes show on the next frame.
  --panel NAME          open the panel of this effect or pass
  --screenshot FILE     write the render view after the first frame and exit
  --screenshot-panel FILE
                        write the open panel's controls after the first frame and exit
  --screenshot-window FILE
                        write the whole window after the first frame and exit
Needs an X display (DISPLAY).
)";
}

int main(int argc, char* argv[])
{
  vtkfx::KeepFreedMemory(); // llvmpipe's frames: vtkfxFreedMemory.h
  std::string screenshot, panelShot, windowShot, panel;
  std::vector<std::string> args;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--screenshot" || arg == "--screenshot-panel" || arg == "--screenshot-window" ||
        arg == "--panel")
      {
        if (i + 1 >= argc)
        {
          throw vtkfx::UsageError(arg + " needs a value");
        }
        (arg == "--screenshot"            ? screenshot
            : arg == "--panel"            ? panel
            : arg == "--screenshot-panel" ? panelShot
                                          : windowShot) = argv[++i];
      }
      else if (arg == "--help" || arg == "-h")
      {
        std::cout << Usage;
        return 0;
      }
      else
      {
        args.push_back(arg);
      }
    }
    vtkfx::RenderOptions options = vtkfx::ParseRenderOptions(args, false);
    if (options.Window != "x" && options.Window != "headless")
    {
      throw vtkfx::UsageError("--window: the viewer draws in its own Qt window");
    }
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      throw vtkfx::UsageError("needs an X display: DISPLAY is not set");
    }

    // Before the QApplication, as VTK's QVTKOpenGLNativeWidget asks.
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication application(argc, argv);
    vtkfx::ViewerWindow window(options);
    if (!panel.empty() && !window.SelectPanel(panel))
    {
      throw vtkfx::UsageError(
        "--panel: no panel '" + panel + "' (see vtkfx-render --list-effects)");
    }
    const bool shots = !screenshot.empty() || !panelShot.empty() || !windowShot.empty();
    if (shots)
    {
      // a live frame time would make every screenshot differ
      window.FreezeFrameTimeReadout("frame time: live in the window");
    }
    window.show();
    window.Apply();
    if (shots)
    {
      auto* poll = new QTimer(&window);
      QObject::connect(poll, &QTimer::timeout, [&]() {
        if (window.GetFramesDrawn() == 0)
        {
          return;
        }
        poll->stop();
        const bool viewWritten = screenshot.empty() ||
          window.GetView()
            ->grabFramebuffer()
            .convertToFormat(QImage::Format_RGB32) // opaque, as shown
            .save(QString::fromStdString(screenshot), "PNG");
        const bool panelWritten = panelShot.empty() ||
          window.GrabOpenPanel().save(QString::fromStdString(panelShot), "PNG");
        const bool windowWritten =
          windowShot.empty() || window.grab().save(QString::fromStdString(windowShot), "PNG");
        if (!viewWritten || !panelWritten || !windowWritten)
        {
          std::cerr << "vtkfx-viewer: cannot write "
                    << (!viewWritten       ? screenshot
                           : !panelWritten ? panelShot
                                           : windowShot)
                    << "\n";
          QApplication::exit(2);
          return;
        }
        QApplication::exit(0);
      });
      poll->start(50);
    }
    return QApplication::exec();
  }
  catch (const vtkfx::UsageError& error)
  {
    std::cerr << "vtkfx-viewer: " << error.what() << "\n";
    return 2;
  }
}
