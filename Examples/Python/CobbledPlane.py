"""Parallax mapping (book chapter 22) on a cobbled plane seen at a low angle, from Python: the
stones' height as the colour (glossy-texture) and their normals (normal-map), flat (left); the
parallax effect first, relief mapping, so the near stones hide the mortar behind them (right).
Mirrors Examples/CobbledPlane.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
heights = os.path.join(args.data, "cobbles_height.png")
renderers = []
for i in range(2):
    plane = vtkPlaneSource()  # texture coordinates 0 to 1: one tile of cobbles
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(plane.GetOutputPort())
    ground = vtkActor()
    ground.SetMapper(mapper)
    ground.GetProperty().SetColor(0.95, 0.88, 0.78)
    ground.GetProperty().SetAmbient(0.08)
    if i == 1:
        # vtkfx: the coordinates moved first, for the effects after it
        vtkfx.add_effect(ground, "parallax", height=heights, scale=0.06)
    vtkfx.add_effect(ground, "glossy-texture", map=heights)  # the height as the colour
    vtkfx.add_effect(ground, "normal-map", frame="derivatives",
                     map=os.path.join(args.data, "cobbles_normal.png"))
    renderer = vtkRenderer()
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.AddActor(ground)
    renderer.SetBackground(0.01, 0.01, 0.03)
    support.add_scene_light(renderer, (0.8, 0.9, 0.7), (0, 0, 0), (1, 0.96, 0.88), 1.0)
    support.frame_camera(renderer, (0, -0.7, 0.55), (0, 0, 0), (0, 0, 1), 2.4)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
