# pvbatch ParaViewEffects.py --data DATA_DIR --output OUT.png (any number of MPI ranks):
# vtkfx's effects on ParaView's surfaces, from the vtkfxParaView plugin (loaded from
# PV_PLUGIN_PATH: ./vtkfx paraview run mpirun -np 2 pvbatch ParaViewEffects.py ...).
# The CAD part drawn with the vtkfx Toon representation (bands and inverted-hull outlines),
# beside the jellyfish with vtkfx Silhouette (translucent, more opaque where seen edge-on),
# under ParaView's own light kit. Each rank draws its piece of each; IceT composites.
import argparse
import os

from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--data", required=True)
parser.add_argument("--output", required=True)
args = parser.parse_args()

view = CreateView("RenderView")
view.ViewSize = [640, 400]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 0.95]

part = XMLPolyDataReader(FileName=[os.path.join(args.data, "cad_part.vtp")])
toon = Show(part, view)
toon.SetRepresentationType("vtkfx Toon")
toon.ToonBands = 3
toon.ToonLit = [1.0, 0.62, 0.25]
toon.ToonOutlineMethod = "hull"
toon.ToonOutlineWidth = 2

jellyfish = XMLPolyDataReader(FileName=[os.path.join(args.data, "jellyfish.vtp")])
# beside the part: moved by its bounds, whatever the files' coordinates
part.UpdatePipeline()
jellyfish.UpdatePipeline()
a = part.GetDataInformation().GetBounds()
b = jellyfish.GetDataInformation().GetBounds()
scale = (a[5] - a[4]) / max(b[5] - b[4], 1e-12)
moved = Transform(Input=jellyfish)
moved.Transform.Scale = [scale] * 3
moved.Transform.Translate = [a[1] - scale * b[0] + 0.2 * (a[1] - a[0]),
                             (a[2] + a[3]) / 2 - scale * (b[2] + b[3]) / 2,
                             (a[4] + a[5]) / 2 - scale * (b[4] + b[5]) / 2]
silhouette = Show(moved, view)
silhouette.SetRepresentationType("vtkfx Silhouette")
silhouette.DiffuseColor = [0.3, 0.55, 0.9]
silhouette.Opacity = 0.35
silhouette.SilhouetteExponent = 1.5

view.ResetCamera()
camera = view.GetActiveCamera()
camera.Azimuth(30)
camera.Elevation(20)
view.ResetCamera()
Render(view)
SaveScreenshot(args.output, view, ImageResolution=view.ViewSize)
