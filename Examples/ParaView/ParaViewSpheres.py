# pvbatch ParaViewSpheres.py --output OUT.png (one rank): vtkfx's sphere impostors and their
# soft shadows in ParaView, from the vtkfxParaView plugin (./vtkfx paraview run pvbatch
# ParaViewSpheres.py ...). A cloud of 400 points (ParaView's Point Source) drawn as exact spheres
# with vtkfx Sphere Impostors, coloured by height through ParaView's lookup table, over a ground
# plane drawn with vtkfx Sphere Shadows: each sphere's penumbra on the ground widens with its
# height, under ParaView's own light kit.
import argparse

from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--output", required=True)
args = parser.parse_args()

view = CreateView("RenderView")
view.ViewSize = [640, 400]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.95, 0.95, 0.92]

cloud = PointSource(NumberOfPoints=400, Radius=2.0, Center=[0, 0, 2.4])
height = Calculator(Input=cloud, ResultArrayName="height", Function="coordsZ")
spheres = Show(height, view)
spheres.SetRepresentationType("vtkfx Sphere Impostors")
spheres.SphereImpostorsRadius = 0.14
ColorBy(spheres, ("POINTS", "height"))
spheres.LookupTable = GetColorTransferFunction("height")
spheres.LookupTable.ApplyPreset("Viridis (matplotlib)", True)
spheres.Specular = 0.3

floor = Plane(Origin=[-4, -4, 0], Point1=[4, -4, 0], Point2=[-4, 4, 0])
ground = Show(floor, view)
ground.SetRepresentationType("vtkfx Sphere Shadows")
ground.DiffuseColor = [0.9, 0.88, 0.82]

Render(view)  # paraview.simple resets the camera on a view's first render
view.CameraPosition = [7.5, -11, 7.5]
view.CameraFocalPoint = [0, 0, 1.6]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
Render(view)
SaveScreenshot(args.output, view, ImageResolution=view.ViewSize)
