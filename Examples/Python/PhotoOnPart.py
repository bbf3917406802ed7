"""Projectors (book chapter 25), from Python: the CAD part as VTK draws it (left), and with the
projector pass throwing an image from the upper left onto every surface that faces it,
multiplying the part's colour (right). Mirrors Examples/PhotoOnPart.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
part = vtkXMLPolyDataReader()
part.SetFileName(os.path.join(args.data, "cad_part.vtp"))
renderers = []
for i in range(2):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(part.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.9, 0.9, 0.9)
    actor.GetProperty().SetSpecular(0.2)
    actor.GetProperty().SetSpecularPower(20)
    renderer = vtkRenderer()
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.95, 0.95, 0.92)
    if i == 1:
        # vtkfx: the projector around the opaque step
        vtkfx.set_pass(renderer, "projector", image=os.path.join(args.data, "planet_map.png"),
                       position=(-2, -3, 4), focal_point=(0, 0, 0.6), view_up=(0, 0, 1),
                       view_angle=35, blend="modulate")
    support.frame_camera(renderer, (3, -4, 3), (0, 0, 0.6), (0, 0, 1), 1.2)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
