"""A CAD-like part with its sharp edges drawn over it, from Python:
vtkFeatureEdges finds the creases, VTK offsets lines towards the camera (its
default) so that they stay in front of the faces they lie on. Mirrors
Examples/CadPartEdges.cxx."""
import os

import example_support as support  # imports vtkfx first

from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkFeatureEdges
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "cad_part.vtp"))

part_mapper = vtkPolyDataMapper()
part_mapper.SetInputConnection(reader.GetOutputPort())
part = vtkActor()
part.SetMapper(part_mapper)
part.GetProperty().SetColor(0.75, 0.78, 0.82)
part.GetProperty().SetSpecular(0.4)
part.GetProperty().SetSpecularPower(40)

# The file's normals are split at the creases (its points are duplicated
# there); merge them again so that the creases are edges between faces.
merged = vtkCleanPolyData()
merged.SetInputConnection(reader.GetOutputPort())
creases = vtkFeatureEdges()
creases.SetInputConnection(merged.GetOutputPort())
creases.SetFeatureAngle(30)
creases.BoundaryEdgesOff()
creases.ManifoldEdgesOff()
creases.NonManifoldEdgesOff()
creases.FeatureEdgesOn()
edge_mapper = vtkPolyDataMapper()
edge_mapper.SetInputConnection(creases.GetOutputPort())
edge_mapper.ScalarVisibilityOff()
edges = vtkActor()
edges.SetMapper(edge_mapper)
edges.GetProperty().SetColor(0.05, 0.05, 0.1)
edges.GetProperty().SetLineWidth(2)
edges.GetProperty().LightingOff()

renderer = vtkRenderer()
renderer.AddActor(part)
renderer.AddActor(edges)
renderer.SetBackground(0.95, 0.95, 0.92)
camera = renderer.GetActiveCamera()
camera.SetPosition(3, -4, 3)
camera.SetFocalPoint(0, 0, 0.6)
camera.SetViewUp(0, 0, 1)
renderer.ResetCamera()

window = support.window(args, renderer)
window.Render()
support.write_png(window, args.output)
