"""Nested translucent isosurfaces of a synthetic density, from Python:
coloured by density and sorted exactly with VTK's dual depth peeling.
Mirrors Examples/TranslucentIsosurfaces.cxx."""
import os

import example_support as support  # imports vtkfx first

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "nested_isosurfaces.vtp"))

colours = vtkLookupTable()  # low density blue, high density orange
colours.SetHueRange(0.6, 0.05)
colours.SetTableRange(0.25, 0.85)
colours.Build()
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(reader.GetOutputPort())
mapper.SetLookupTable(colours)
mapper.SetScalarRange(0.25, 0.85)
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetOpacity(0.35)
actor.GetProperty().SetSpecular(0.3)
actor.GetProperty().SetSpecularPower(20)

renderer = vtkRenderer()
renderer.AddActor(actor)
renderer.SetBackground(1, 1, 1)
renderer.SetUseDepthPeeling(True)  # exact sorting of the three layers
renderer.SetMaximumNumberOfPeels(12)
renderer.SetOcclusionRatio(0.0)
renderer.GetActiveCamera().Elevation(25)
renderer.GetActiveCamera().Azimuth(30)
renderer.ResetCamera()

window = support.window(args, renderer)
window.Render()
support.write_png(window, args.output)
