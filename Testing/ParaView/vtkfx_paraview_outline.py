# pvbatch vtkfx_paraview_outline.py --input WEDGE.vtp --output OUT.png [--width PIXELS]
#   [--opacity OPACITY] [--connect HOST:PORT]
#
# The vtkfx Render View's outlines (vtkFXOutlinePass after IceT's compositing) around the plugin
# tests' open sphere: red outlines 3 pixels wide on ParaView's grey Surface, so that outline
# pixels are told from the surface's by colour alone (vtkfx_paraview_seams.py counts them).
# --connect: a pvpython client of a pvserver that renders remotely whatever the data's size
# (IceT composites on the server, the outline follows there, the client shows the picture).
import argparse

from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--input", required=True)
parser.add_argument("--output", required=True)
parser.add_argument("--width", type=float, default=3)
parser.add_argument("--opacity", type=float, default=1, help="the surface's opacity")
parser.add_argument("--connect")
args = parser.parse_args()

if args.connect:
    host, port = args.connect.split(":")
    Connect(host, int(port))
    GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0  # the server renders

view = CreateView("vtkfxRenderView")
view.ViewSize = [320, 320]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.12]
view.OutlineWidth = args.width
view.OutlineColor = [1, 0, 0]
view.OutlineCreaseAngle = 60  # the sphere's facets (7.5 degrees apart) are no creases
sphere = XMLPolyDataReader(FileName=[args.input])
display = Show(sphere, view)
display.Opacity = args.opacity
# looking into the wedge's opening, as vtkfx_paraview_render.py does
view.CameraPosition = [2.1, -1.3, 1.4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[320, 320])
