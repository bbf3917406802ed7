# pvbatch/pvpython vtkfx_paraview_render.py --input WEDGE.vtp --representation "vtkfx Toon"
#   [--set NAME=VALUE ...] --output OUT.png [--size W,H] [--export-scene PREFIX]
#   [--connect HOST:PORT] [--no-fxaa] [--view vtkfxRenderView] [--view-set NAME=VALUE ...]
#
# The plugin's test scene: the open sphere of vtkfx_paraview_scene.py under ParaView's default
# light kit, drawn with one of the plugin's representations and its
# properties set from Python through the server manager (so that every rank gets them).
# --export-scene writes PREFIX.vtp (the geometry as drawn) and PREFIX.json (camera, lights in
# world coordinates, the actor's material) for the same scene drawn by vtkfx-render.
import argparse
import json
import sys

from paraview import servermanager
from paraview.simple import *
from vtkfx_paraview_scene_export import CameraOf, LightsOf


def value_of(text):
    parts = text.split(",")
    try:
        numbers = [float(p) for p in parts]
    except ValueError:
        return text
    return numbers[0] if len(numbers) == 1 else numbers


parser = argparse.ArgumentParser()
parser.add_argument("--input", required=True)
parser.add_argument("--representation", default="Surface")
parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
parser.add_argument("--output", required=True)
parser.add_argument("--size", default="320,320")
parser.add_argument("--export-scene")
parser.add_argument("--connect")
parser.add_argument("--view", default="RenderView", help="the view: RenderView or vtkfxRenderView")
parser.add_argument("--view-set", action="append", default=[], metavar="NAME=VALUE",
                    help="a property of the view (text as it is)")
parser.add_argument("--no-fxaa", action="store_true",
                    help="ParaView's FXAA off (on by default in its settings)")
args = parser.parse_args()
width, height = (int(v) for v in args.size.split(","))

if args.connect:
    host, port = args.connect.split(":")
    Connect(host, int(port))

sphere = XMLPolyDataReader(FileName=[args.input])
view = CreateView(args.view)
view.ViewSize = [width, height]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.12]
if args.no_fxaa:
    view.UseFXAA = 0
for assignment in args.view_set:
    name, value = assignment.split("=", 1)
    setattr(view, name, value)
display = Show(sphere, view)
display.Specular = 0.4
display.SpecularPower = 20
display.SetRepresentationType(args.representation)
for assignment in args.set:
    name, value = assignment.split("=", 1)
    if name not in display.ListProperties():
        sys.exit("vtkfx_paraview_render: the display has no property %s" % name)
    # text properties (choices, lists of numbers) take the text as it is
    smproperty = display.GetProperty(name).SMProperty
    if smproperty.IsA("vtkSMStringVectorProperty"):
        setattr(display, name, value)
    elif smproperty.IsA("vtkSMIntVectorProperty"):
        setattr(display, name, int(value))
    else:
        setattr(display, name, value_of(value))

# looking into the wedge's opening
view.CameraPosition = [2.1, -1.3, 1.4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[width, height])

if args.export_scene:
    # what the renderer drew with: camera, lights in world coordinates (ParaView's light kit is
    # made of camera lights), background and the actor's material
    scene = {
        "camera": CameraOf(view),
        "lights": LightsOf(view.GetRenderer()),
        "background": list(view.Background),
        "size": [width, height],
        "color": list(display.DiffuseColor), "opacity": display.Opacity,
        "ambient": display.Ambient, "diffuse": display.Diffuse,
        "specular": display.Specular, "specular_power": display.SpecularPower,
    }
    with open(args.export_scene + ".json", "w") as f:
        json.dump(scene, f, indent=1)
