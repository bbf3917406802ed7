# pvpython vtkfx_paraview_spheres.py OUT.vtp: the translucency tests' geometry, three overlapping
# spheres with RGB point colours (red, green, blue), written in two pieces as
# vtkfx_paraview_scene.py does (the same triangles on one rank and on two).
import os
import sys

from paraview.vtk.vtkCommonCore import vtkUnsignedCharArray
from paraview.vtk.vtkFiltersCore import vtkAppendPolyData
from paraview.vtk.vtkFiltersSources import vtkSphereSource
from paraview.vtk.vtkIOXML import vtkXMLPolyDataWriter

append = vtkAppendPolyData()
for center, rgb in [((0, 0, 0), (230, 50, 50)), ((0.35, 0, 0.2), (50, 230, 50)),
                    ((-0.2, 0.3, -0.3), (50, 80, 230))]:
    sphere = vtkSphereSource()
    sphere.SetCenter(center)
    sphere.SetRadius(0.4)
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(48)
    sphere.Update()
    data = sphere.GetOutput()
    colors = vtkUnsignedCharArray()
    colors.SetName("rgb")
    colors.SetNumberOfComponents(3)
    for _ in range(data.GetNumberOfPoints()):
        colors.InsertNextTuple3(*rgb)
    data.GetPointData().AddArray(colors)
    append.AddInputData(data)
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(append.GetOutputPort())
writer.SetNumberOfPieces(2)
writer.SetFileName(sys.argv[1] + ".tmp.vtp")
if not writer.Write():
    sys.exit("vtkfx_paraview_spheres: cannot write " + sys.argv[1])
os.replace(sys.argv[1] + ".tmp.vtp", sys.argv[1])
