"""Silhouette enhancement (book chapter 9) on a translucent jellyfish, from
Python: the body is almost transparent where it faces the viewer and grows
opaque where it turns away. Mirrors Examples/SilhouetteJellyfish.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "jellyfish.vtp"))
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(reader.GetOutputPort())
jellyfish = vtkActor()
jellyfish.SetMapper(mapper)
jellyfish.GetProperty().SetColor(0.55, 0.75, 1.0)
jellyfish.GetProperty().SetOpacity(0.15)
jellyfish.GetProperty().LightingOff()  # the book's shader is unlit

# vtkfx: opacity' = min(1, opacity / |V.N|^exponent), per fragment.
vtkfx.add_effect(jellyfish, "silhouette", exponent=1)

renderer = vtkRenderer()
renderer.AddActor(jellyfish)
renderer.SetBackground(0.02, 0.05, 0.15)
renderer.SetUseDepthPeeling(True)  # the body's layers, sorted
renderer.SetMaximumNumberOfPeels(8)
camera = renderer.GetActiveCamera()
camera.SetPosition(0, -4, 1.2)
camera.SetFocalPoint(0, 0, -0.5)
camera.SetViewUp(0, 0, 1)
renderer.ResetCamera()

window = support.window(args, renderer)
window.Render()
support.write_png(window, args.output)
