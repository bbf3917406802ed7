"""Transparent textures (book chapter 19) on the made-up planet from Python: the water cut away
by the alpha-cutout effect, the far side seen through it (left); the same map blended through
the per-pixel lists at opacity 0.6 (right). Mirrors Examples/CutoutPlanet.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
land = os.path.join(args.data, "planet_land_alpha.png")
renderers = []
for i in range(2):
    sphere = vtkTexturedSphereSource()
    sphere.SetThetaResolution(64)
    sphere.SetPhiResolution(64)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    planet = vtkActor()
    planet.SetMapper(mapper)
    renderer = vtkRenderer()
    if i == 0:
        vtkfx.add_effect(planet, "alpha-cutout", map=land)
    else:
        planet.GetProperty().SetOpacity(0.6)
        vtkfx.add_effect(planet, "alpha-cutout", map=land, blend=True, threshold=0)
        vtkfx.set_pass(renderer, "oit", method="lists")  # every layer sorted per pixel
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.AddActor(planet)
    renderer.SetBackground(0.1, 0.1, 0.15)
    support.frame_camera(renderer, (1.2, -2.2, 1.4), (0, 0, 0), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
