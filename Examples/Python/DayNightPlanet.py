"""Layers of textures (book chapter 20) on the made-up planet, from Python: VTK's own texture,
black on the side away from the sun (left); the texture-layers effect with the same day map and
the towns' lights as the night map, blended by the sun's N.L as the book's Earth (right).
Mirrors Examples/DayNightPlanet.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTexture
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
renderers = []
for i in range(2):
    sphere = vtkTexturedSphereSource()
    sphere.SetThetaResolution(64)
    sphere.SetPhiResolution(64)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    planet = vtkActor()
    planet.SetMapper(mapper)
    if i == 0:
        # VTK: the day map, lit; nothing on the night side
        reader = vtkfx.vtkFXImageReader()
        reader.SetFileName(os.path.join(args.data, "planet_map.png"))
        texture = vtkTexture()
        texture.SetInputConnection(reader.GetOutputPort())
        texture.InterpolateOn()
        planet.SetTexture(texture)
    else:
        # vtkfx: the day map lit by VTK's lights, the night map where the sun does not reach
        vtkfx.add_effect(planet, "texture-layers",
                         day=os.path.join(args.data, "planet_map.png"),
                         night=os.path.join(args.data, "planet_night.png"))
    renderer = vtkRenderer()
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.AddActor(planet)
    renderer.SetBackground(0.01, 0.01, 0.03)
    support.add_scene_light(renderer, (2.4, 0.2, 0.5), (0, 0, 0), (1, 0.97, 0.9), 1.0)
    support.frame_camera(renderer, (0.6, -2.4, 0.7), (0, 0, 0), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
