"""What the Python example pipelines share: their arguments (--output FILE.png,
--data DIR, --window headless|x) and writing the window with VTK's writer."""
import argparse
import os

import vtkfx  # first: headless rendering needs vtkfx's library before VTK's OpenGL one

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkWindowToImageFilter


def arguments(description):
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--output", default="example.png")
    parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
    parser.add_argument("--window", choices=("headless", "x"), default="headless",
                        help="vtkfx's headless window, or VTK's X window on $DISPLAY")
    return parser.parse_args()


def window(args, renderer, width=256, height=256):
    if args.window == "x":
        w = vtkRenderWindow()
        w.SetMultiSamples(0)  # as vtkfx's headless window: the same pictures
        w.SetSize(width, height)
    else:
        w = vtkfx.headless_window(width, height)
    w.AddRenderer(renderer)
    return w


def write_png(window, path):
    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()
