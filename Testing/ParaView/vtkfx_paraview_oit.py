# pvbatch vtkfx_paraview_oit.py --input SPHERES.vtp --method METHOD --output OUT.png: three
# overlapping translucent spheres (opacity 0.5, their own colours) in the vtkfx Render View with
# its OrderIndependentMethod (paraview, or a vtkfx method: weighted, lists, ...).
import argparse

from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--input", required=True)
parser.add_argument("--method", default="paraview")
parser.add_argument("--output", required=True)
args = parser.parse_args()

view = CreateView("vtkfxRenderView")
view.ViewSize = [300, 300]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.05, 0.05, 0.05]
view.OrderIndependentMethod = args.method
spheres = XMLPolyDataReader(FileName=[args.input])
display = Show(spheres, view)
ColorBy(display, ("POINTS", "rgb"))
display.MapScalars = 0  # the colours as they are
display.Opacity = 0.5
view.CameraPosition = [0.3, 0.4, 3]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[300, 300])
