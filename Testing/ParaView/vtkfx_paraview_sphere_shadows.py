# pvbatch vtkfx_paraview_sphere_shadows.py --input ATOMS.pdb --output OUT.png
#   [--export-scene PREFIX] [--ground REPRESENTATION] [--split]
#
# vtkfx's sphere impostors and their soft shadows in ParaView: the atoms of ATOMS.pdb (ParaView's
# PDB reader: van der Waals radii, element colours) drawn with the vtkfx Sphere Impostors
# representation, over a plane at z = 0 drawn with vtkfx Sphere Shadows, under ParaView's light
# kit. --export-scene writes PREFIX.json (camera, lights in world coordinates, materials) for
# the same scene drawn by vtkfx-render (vtkfx_paraview_sphere_shadows_check.py). --ground: the
# plane's representation instead (Surface: the impostors alone, for two ranks against one).
# --split: the atoms and the plane split in space across the ranks (RedistributeDataSet; the
# readers give every atom to rank 0), so that each rank holds its own share of the spheres.
import argparse
import json

from paraview.simple import *
from vtkfx_paraview_scene_export import CameraOf, LightsOf

parser = argparse.ArgumentParser()
parser.add_argument("--input", required=True)
parser.add_argument("--output", required=True)
parser.add_argument("--export-scene")
parser.add_argument("--ground", default="vtkfx Sphere Shadows")
parser.add_argument("--split", action="store_true")
args = parser.parse_args()

size = [320, 320]
view = CreateView("RenderView")
view.ViewSize = size
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.1, 0.1, 0.12]
view.UseFXAA = 0  # vtkfx-render has none

atoms = PDBReader(FileName=args.input)
if args.split:
    # a vertex for every atom: the redistribution keeps only points that cells use
    atoms = MaskPoints(Input=atoms, OnRatio=1, MaximumNumberofPoints=1000000,
                       GenerateVertices=1, SingleVertexPerCell=1)
    atoms = RedistributeDataSet(Input=atoms)
spheres = Show(atoms, view)
spheres.SetRepresentationType("vtkfx Sphere Impostors")
spheres.SphereImpostorsRadiusArray = "radius"
ColorBy(spheres, ("POINTS", "rgb_colors"))
spheres.MapScalars = 0  # the element colours as they are

floor = Plane(Origin=[-9, -9, 0], Point1=[9, -9, 0], Point2=[-9, 9, 0])
if args.split:
    floor.XResolution = floor.YResolution = 16  # cells to split
    floor = RedistributeDataSet(Input=floor)
ground = Show(floor, view)
ground.SetRepresentationType(args.ground)
ground.DiffuseColor = [0.9, 0.9, 0.9]

view.CameraPosition = [4, -20, 16]
view.CameraFocalPoint = [0, 0, 1]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(args.output, view, ImageResolution=size)

if args.export_scene:
    scene = {"camera": CameraOf(view), "lights": LightsOf(view.GetRenderer()),
             "background": list(view.Background), "size": size,
             "spheres": {"ambient": spheres.Ambient, "diffuse": spheres.Diffuse,
                         "specular": spheres.Specular, "specular_power": spheres.SpecularPower},
             "ground": {"color": list(ground.DiffuseColor), "ambient": ground.Ambient,
                        "diffuse": ground.Diffuse, "specular": ground.Specular,
                        "specular_power": ground.SpecularPower}}
    with open(args.export_scene + ".json", "w") as f:
        json.dump(scene, f, indent=1)
