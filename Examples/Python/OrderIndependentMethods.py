"""Nested translucent isosurfaces through each vtkfx order-independent method,
from Python, left to right: the book's blending, weighted blended OIT with
w = 1 (VTK's average) and with McGuire and Bavoil's equation 7, dual depth
peeling, and per-pixel linked lists (exact).
Mirrors Examples/OrderIndependentMethods.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()  # an onion of density shells
reader.SetFileName(os.path.join(args.data, "nested_isosurfaces.vtp"))
colours = vtkLookupTable()
colours.SetHueRange(0.6, 0.0)
colours.Build()

Pass = vtkfx.vtkFXOrderIndependentPass
methods = [(Pass.Book, 0), (Pass.Weighted, 0), (Pass.Weighted, 7), (Pass.Peeling, 0), (Pass.PerPixelLists, 0)]
renderers = []
for i, (method, weight) in enumerate(methods):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetLookupTable(colours)
    mapper.SetScalarRange(0.25, 0.85)
    shells = vtkActor()
    shells.SetMapper(mapper)
    shells.GetProperty().SetOpacity(0.3)

    # vtkfx: the translucent step of this renderer, two lines
    steps = vtkRenderStepsPass()
    oit = vtkfx.vtkFXOrderIndependentPass()
    oit.SetMethod(method)
    oit.SetWeightFunction(weight)
    oit.SetTranslucentPass(steps.GetTranslucentPass())
    steps.SetTranslucentPass(oit)

    renderer = vtkRenderer()
    renderer.SetPass(steps)
    renderer.AddActor(shells)
    renderer.SetBackground(0.1, 0.1, 0.12)
    renderer.SetViewport(i / 5.0, 0.0, (i + 1) / 5.0, 1.0)
    renderer.GetActiveCamera().Elevation(25)
    renderer.GetActiveCamera().Azimuth(30)
    renderer.ResetCamera()
    renderers.append(renderer)

window = support.window(args, renderers, 640, 128)
window.Render()
support.write_png(window, args.output)
window.Finalize()  # release the passes' framebuffers while the context exists
