"""Shared pieces of the Python tests: the window the test runs in (headless
through vtkfx, or VTK's X window when VTKFX_TEST_WINDOW=x) and small scenes
under parallel projection, so that a pixel's normal is known analytically."""
import os

import vtkfx  # first: headless rendering needs vtkfx's library before VTK's OpenGL one

from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  the OpenGL factories

SIZE = 200


def window(renderer):
    if os.environ.get("VTKFX_TEST_WINDOW") == "x":
        w = vtkRenderWindow()  # vtkXOpenGLRenderWindow on the suite's Xvfb
        w.SetMultiSamples(0)
        w.SetSize(SIZE, SIZE)
    else:
        w = vtkfx.headless_window(SIZE, SIZE)
    w.AddRenderer(renderer)
    return w


def actor(source, color=(1, 1, 1), opacity=1.0, lighting=True):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    a = vtkActor()
    a.SetMapper(mapper)
    a.GetProperty().SetColor(*color)
    a.GetProperty().SetOpacity(opacity)
    a.GetProperty().SetLighting(lighting)
    return a


def sphere(resolution=192):
    s = vtkSphereSource()  # radius 0.5 at the origin
    s.SetThetaResolution(resolution)
    s.SetPhiResolution(resolution)
    return s


def plane(z, size=2.0):
    p = vtkPlaneSource()
    p.SetOrigin(-size / 2, -size / 2, z)
    p.SetPoint1(size / 2, -size / 2, z)
    p.SetPoint2(-size / 2, size / 2, z)
    return p


def scene(*actors, scale=0.5):
    """A renderer looking down -z with parallel scale `scale` (0.5: the
    sphere's radius is 100 px in the 200 px window)."""
    r = vtkRenderer()
    r.SetBackground(0, 0, 0)
    for a in actors:
        r.AddActor(a)
    camera = r.GetActiveCamera()
    camera.ParallelProjectionOn()
    r.ResetCamera()
    camera.SetParallelScale(scale)
    r.ResetCameraClippingRange()
    return r


def render(renderer, win):
    """Renders through a float capture; returns the (rows from the bottom) RGBA array."""
    capture = vtkfx.float_capture(renderer)
    win.Render()
    return vtkfx.read_float(capture)
