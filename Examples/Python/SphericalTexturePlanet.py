"""Textured spheres and their lighting (book chapters 16 and 17) on a made-up planet, from
Python: VTK's own texture through vtkTexturedSphereSource's per-vertex coordinates on a coarse
sphere, pinched at the pole (left); the spherical-texture effect on the same mesh, read per
pixel (middle); the effect on a flattened sphere lit by a low sun, the highlight apart (right).
Mirrors Examples/SphericalTexturePlanet.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkTexturedSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTexture
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
planet_map = os.path.join(args.data, "planet_map.png")
reader = vtkfx.vtkFXImageReader()
reader.SetFileName(planet_map)

renderers = []
for i in range(3):
    sphere = vtkTexturedSphereSource()
    sphere.SetThetaResolution(16 if i < 2 else 64)
    sphere.SetPhiResolution(16 if i < 2 else 64)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    planet = vtkActor()
    planet.SetMapper(mapper)
    if i == 0:
        # VTK: the map through the texture coordinates at the vertices
        texture = vtkTexture()
        texture.SetInputConnection(reader.GetOutputPort())
        texture.InterpolateOn()
        planet.SetTexture(texture)
    else:
        # vtkfx: the map by the direction from the centre, per pixel
        vtkfx.add_effect(planet, "spherical-texture", map=planet_map)
    renderer = vtkRenderer()
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(planet)
    renderer.SetBackground(0.01, 0.01, 0.03)
    if i < 2:
        planet.GetProperty().LightingOff()
    else:
        planet.SetScale(1, 1, 0.85)  # any mesh about the centre: a flattened planet
        p = planet.GetProperty()
        p.SetAmbient(0.08)
        p.SetDiffuse(0.9)
        p.SetSpecular(0.35)
        p.SetSpecularPower(25)
        p.SetSpecularColor(1, 0.95, 0.8)
        support.add_scene_light(renderer, (3, -1.5, 1.2), (0, 0, 0), (1, 0.95, 0.85), 1.0)
    support.frame_camera(renderer, (1.2, -2.2, 2.4), (0, 0, 0), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
