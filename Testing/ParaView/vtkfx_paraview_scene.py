# pvpython vtkfx_paraview_scene.py OUT.vtp: the plugin tests' geometry, an open sphere (a
# 300-degree wedge, so that its inside shows) written in two pieces. One rank reads both, each of
# two ranks reads one: the same triangles with the same normals either way (a sphere source
# asked for pieces triangulates its seams otherwise, and thresholds such as toon's bands show
# the difference).
import sys

from paraview.vtk.vtkFiltersSources import vtkSphereSource
from paraview.vtk.vtkIOXML import vtkXMLPolyDataWriter

sphere = vtkSphereSource()
sphere.SetRadius(0.5)
sphere.SetThetaResolution(48)
sphere.SetPhiResolution(48)
sphere.SetStartTheta(0)
sphere.SetEndTheta(300)
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(sphere.GetOutputPort()) # the source makes the two pieces
writer.SetNumberOfPieces(2)
writer.SetFileName(sys.argv[1] + ".tmp.vtp")
if not writer.Write():
    sys.exit("vtkfx_paraview_scene: cannot write " + sys.argv[1])
import os

os.replace(sys.argv[1] + ".tmp.vtp", sys.argv[1])
