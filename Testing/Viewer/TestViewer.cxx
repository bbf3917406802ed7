// vtkfx-viewer, driven as a user drives it (QTest events on its controls) in
// a Qt window on the suite's Xvfb: the rendered pixels must change as the
// silhouette effect's model says. Exit 0 when they do.
//
// Scene: a white unlit sphere of opacity 0.2, back faces culled, radius 0.5
// under parallel projection filling a 200x200 view (100 px radius). At the
// pixel whose centre lies at r = 0.866 of the radius, V.N = sqrt(1 - r^2) =
// 0.5, so the silhouette effect's opacity' = min(1, 0.2 / 0.5^p): with p = 0
// 0.2 (51 levels over black), with p = 1 0.4 (102), with p = 2 0.8 (204).
#include "vtkfxRenderOptions.h"
#include "vtkfxViewerWindow.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLabel>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTest>

#include <cmath>
#include <iostream>

namespace
{
int failures = 0;

void Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  failures += ok ? 0 : 1;
}

// Waits until the view drew a new frame, then reads the red level at the
// pixel 86.6 px right of the centre (what the screen shows, from the widget).
int RedAtVN05(vtkfx::ViewerWindow& window, int framesBefore)
{
  for (int i = 0; i < 200 && window.GetFramesDrawn() <= framesBefore; ++i)
  {
    QTest::qWait(20);
  }
  const QImage image = window.GetView()->grabFramebuffer();
  const int x = 100 + static_cast<int>(std::floor(0.866 * 100)); // centre 186.5: r = 0.865
  return qRed(image.pixel(x, 100));
}

double Expected(double exponent)
{
  const double r = (86 + 0.5) / 100;
  const double vn = std::sqrt(1 - r * r);
  return 255 * std::min(1.0, 0.2 / std::pow(vn, exponent));
}
}

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication application(argc, argv);
  const vtkfx::RenderOptions options = vtkfx::ParseRenderOptions(
    { "--source", "sphere:resolution=192", "--color", "1,1,1", "--opacity", "0.2", "--lighting",
      "off", "--culling", "back", "--effect", "silhouette:exponent=0", "--parallel-scale", "0.5",
      "--size", "200,200" },
    false);
  vtkfx::ViewerWindow window(options);
  window.SelectPanel("silhouette");
  window.show();
  if (!QTest::qWaitForWindowExposed(&window))
  {
    std::cout << "FAILED: the window was never exposed\n";
    return 1;
  }
  window.Apply();
  // 8-bit colour and the tessellation: within 3 levels of the model.
  int red = RedAtVN05(window, 0);
  Check(std::abs(red - Expected(0)) <= 3,
    "exponent 0: red " + std::to_string(red) + ", model " + std::to_string(Expected(0)));

  auto* exponent = window.findChild<QDoubleSpinBox*>("silhouette.exponent");
  Check(exponent != nullptr, "the panel has a spin box silhouette.exponent");
  if (!exponent)
  {
    return 1;
  }
  // Type 1 and Enter, as a user does.
  int frames = window.GetFramesDrawn();
  exponent->setFocus();
  exponent->selectAll();
  QTest::keyClicks(exponent, "1");
  QTest::keyClick(exponent, Qt::Key_Return);
  red = RedAtVN05(window, frames);
  Check(std::abs(red - Expected(1)) <= 3,
    "exponent 1: red " + std::to_string(red) + ", model " + std::to_string(Expected(1)));

  // The slider moves the same parameter: its right end is the useful
  // maximum 8, far enough that opacity' is 1 (255).
  auto* slider = window.findChild<QSlider*>("silhouette.exponent.slider");
  Check(slider != nullptr, "the panel has a slider silhouette.exponent.slider");
  if (slider)
  {
    frames = window.GetFramesDrawn();
    slider->setFocus();
    QTest::keyClick(slider, Qt::Key_End);
    red = RedAtVN05(window, frames);
    Check(std::abs(exponent->value() - 8) < 1e-9 && red >= 254,
      "slider at its end: exponent " + std::to_string(exponent->value()) + ", red " +
        std::to_string(red));
  }

  // The scene panel's tolerance (the accuracy budget) and its readout of what
  // the frame chose: at 1/255 the silhouette on this sphere of about two
  // triangles a pixel interpolates V.N (its bound 1e-4); at 0 it is exact.
  auto* tolerance = window.findChild<QDoubleSpinBox*>("scene.tolerance");
  auto* choices = window.findChild<QLabel*>("scene.choices");
  Check(tolerance != nullptr && choices != nullptr, "scene.tolerance and scene.choices exist");
  if (tolerance && choices)
  {
    Check(std::abs(tolerance->value() - 0.00392) < 1e-5,
      "the tolerance starts at 1/255: " + std::to_string(tolerance->value()));
    Check(choices->text().startsWith("1: silhouette: fragment, V.N per vertex (bound "),
      "the readout says the silhouette interpolates V.N: " + choices->text().toStdString());
    frames = window.GetFramesDrawn();
    tolerance->setFocus();
    tolerance->selectAll();
    QTest::keyClicks(tolerance, "0");
    QTest::keyClick(tolerance, Qt::Key_Enter);
    red = RedAtVN05(window, frames);
    Check(tolerance->value() == 0.0 && choices->text() == "1: silhouette: fragment (bound 0)",
      "tolerance 0: exact, " + choices->text().toStdString());
    Check(std::abs(red - Expected(exponent ? exponent->value() : 8)) <= 3,
      "tolerance 0: red " + std::to_string(red) + " as the model says");
  }

  // Switching the effect off through its check box gives back VTK's 0.2.
  auto* enabled = window.findChild<QCheckBox*>("silhouette.enabled");
  Check(enabled != nullptr && enabled->isChecked(), "silhouette.enabled is checked");
  if (enabled)
  {
    frames = window.GetFramesDrawn();
    QTest::mouseClick(enabled, Qt::LeftButton, {}, QPoint(8, enabled->height() / 2));
    red = RedAtVN05(window, frames);
    Check(!enabled->isChecked() && std::abs(red - Expected(0)) <= 3,
      "effect off: red " + std::to_string(red) + ", model " + std::to_string(Expected(0)));
  }
  return failures == 0 ? 0 : 1;
}
