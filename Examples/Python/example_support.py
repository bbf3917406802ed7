"""What the Python example pipelines share: their arguments (--output FILE.png,
--data DIR, --window headless|x), the camera and light set-up, and writing the
window with VTK's writer (Examples/ExampleSupport.h for the C++ examples)."""
import argparse
import os

import vtkfx  # first: headless rendering needs vtkfx's library before VTK's OpenGL one

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkLight, vtkRenderWindow, vtkWindowToImageFilter


def arguments(description):
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--output", default="example.png")
    parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
    parser.add_argument("--window", choices=("headless", "x"), default="headless",
                        help="vtkfx's headless window, or VTK's X window on $DISPLAY")
    return parser.parse_args()


def window(args, renderers, width=256, height=256):
    """The example's window with its renderer, or each of a list of renderers."""
    if args.window == "x":
        w = vtkRenderWindow()
        w.SetMultiSamples(0)  # as vtkfx's headless window: the same pictures
        w.SetSize(width, height)
    else:
        w = vtkfx.headless_window(width, height)
    for renderer in renderers if isinstance(renderers, (list, tuple)) else [renderers]:
        w.AddRenderer(renderer)
    return w


def frame_camera(renderer, position, focal_point, view_up, zoom=1.0):
    """The camera at position looking at focal_point, the scene framed, then zoomed."""
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*position)
    camera.SetFocalPoint(*focal_point)
    camera.SetViewUp(*view_up)
    renderer.ResetCamera()
    camera.Zoom(zoom)


def add_scene_light(renderer, position, focal_point, color=(1, 1, 1), intensity=1.0):
    """A scene light (fixed in the world) added to the renderer; returned for more settings."""
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(*position)
    light.SetFocalPoint(*focal_point)
    light.SetColor(*color)
    light.SetIntensity(intensity)
    renderer.AddLight(light)
    return light


def write_png(window, path):
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
