"""Normal mapping (book chapter 21) on the made-up planet, from Python: a coarse sphere with
VTK's own texture under a low sun, smooth (left); the normal-map effect turns the normal by the
planet's relief, so the hills catch the light (right). Mirrors Examples/BumpyPlanet.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTexture
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
day = vtkfx.vtkFXImageReader()
day.SetFileName(os.path.join(args.data, "planet_map.png"))
renderers = []
for i in range(2):
    sphere = vtkTexturedSphereSource()
    sphere.SetThetaResolution(32)
    sphere.SetPhiResolution(32)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    planet = vtkActor()
    planet.SetMapper(mapper)
    planet.GetProperty().SetAmbient(0.03)
    texture = vtkTexture()  # VTK's own colour texture on both
    texture.SetInputConnection(day.GetOutputPort())
    texture.InterpolateOn()
    planet.SetTexture(texture)
    if i == 1:
        # vtkfx: the relief turns the normal VTK lights with
        vtkfx.add_effect(planet, "normal-map", strength=3.0,
                         map=os.path.join(args.data, "planet_normal.png"))
    renderer = vtkRenderer()
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.AddActor(planet)
    renderer.SetBackground(0.01, 0.01, 0.03)
    support.add_scene_light(renderer, (2.2, -0.9, 1.0), (0, 0, 0), (1, 0.96, 0.88), 1.0)
    support.frame_camera(renderer, (0.6, -2.4, 0.7), (0, 0, 0), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
