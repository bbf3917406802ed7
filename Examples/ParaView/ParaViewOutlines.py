# pvbatch ParaViewOutlines.py --data DATA_DIR --output OUT.png (any number of MPI ranks):
# the vtkfx Render View's screen-space outlines (vtkFXOutlinePass after IceT's compositing),
# from the vtkfxParaView plugin (./vtkfx paraview run mpirun -np 2 pvbatch ParaViewOutlines.py
# ...). The CAD part and the trefoil tube are split in space across the ranks
# (RedistributeDataSet), each rank draws its pieces, IceT composites colour and depth, and the
# outlines (silhouettes, boundaries, creases) are found in the composited picture: none where
# one rank's piece meets another's. The part is drawn with vtkfx Toon without outlines of its
# own (the view's are toon's "screen" outlines), the tube with ParaView's own Surface.
import argparse
import os

from paraview.simple import *

parser = argparse.ArgumentParser()
parser.add_argument("--data", required=True)
parser.add_argument("--output", required=True)
args = parser.parse_args()

view = CreateView("vtkfxRenderView")
view.ViewSize = [640, 400]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.97, 0.97, 0.92]
view.OutlineWidth = 2.5
view.OutlineColor = [0.1, 0.1, 0.15]
view.OutlineCreaseAngle = 40

part = XMLPolyDataReader(FileName=[os.path.join(args.data, "cad_part.vtp")])
toon = Show(RedistributeDataSet(Input=part), view)
toon.SetRepresentationType("vtkfx Toon")
toon.ToonBands = 3
toon.ToonLit = [1.0, 0.62, 0.25]
toon.ToonOutlineMethod = "none"

tube = XMLPolyDataReader(FileName=[os.path.join(args.data, "trefoil_tube.vtp")])
# beside the part: moved by its bounds, whatever the files' coordinates
part.UpdatePipeline()
tube.UpdatePipeline()
a = part.GetDataInformation().GetBounds()
b = tube.GetDataInformation().GetBounds()
scale = max(a[1] - a[0], a[3] - a[2], a[5] - a[4]) / max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
moved = Transform(Input=tube)
moved.Transform.Scale = [scale] * 3
moved.Transform.Translate = [a[1] - scale * b[0] + 0.3 * (a[1] - a[0]),
                             (a[2] + a[3]) / 2 - scale * (b[2] + b[3]) / 2,
                             (a[4] + a[5]) / 2 - scale * (b[4] + b[5]) / 2]
surface = Show(RedistributeDataSet(Input=moved), view)
surface.DiffuseColor = [0.35, 0.6, 0.85]

view.ResetCamera()
camera = view.GetActiveCamera()
camera.Azimuth(30)
camera.Elevation(20)
view.ResetCamera()
Render(view)  # paraview.simple resets the camera on a view's first render
camera.Zoom(1.6)
Render(view)
SaveScreenshot(args.output, view, ImageResolution=view.ViewSize)
