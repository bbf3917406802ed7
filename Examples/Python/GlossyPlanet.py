"""Glossy textures (book chapter 18) on the made-up planet, from Python: VTK's own texture with
a specular property, the highlight on land and water alike (left); the glossy-texture effect
reading 1 - alpha of a map whose alpha is 1 on land, so only the water shines (right).
Mirrors Examples/GlossyPlanet.cxx."""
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
    p = planet.GetProperty()
    p.SetAmbient(0.05)
    p.SetSpecular(0.8)
    p.SetSpecularPower(30)
    if i == 0:
        # VTK: the texture multiplies the lit colour, highlight included
        reader = vtkfx.vtkFXImageReader()
        reader.SetFileName(os.path.join(args.data, "planet_map.png"))
        texture = vtkTexture()
        texture.SetInputConnection(reader.GetOutputPort())
        texture.InterpolateOn()
        planet.SetTexture(texture)
    else:
        # vtkfx: RGB the diffuse colour, 1 - alpha the highlight's strength
        vtkfx.add_effect(planet, "glossy-texture", gloss="one-minus-alpha",
                         map=os.path.join(args.data, "planet_land_alpha.png"))
    renderer = vtkRenderer()
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.AddActor(planet)
    renderer.SetBackground(0.01, 0.01, 0.03)
    support.add_scene_light(renderer, (1, -0.2, 0.35), (0, 0, 0), (1, 0.95, 0.85), 1.0)
    support.frame_camera(renderer, (1.2, -2.2, 1.0), (0, 0, 0), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
