"""Cookies and attenuation maps (book chapters 23 and 24), from Python: a floor and a ball under
a spot light and a low lamp, as VTK lights them (left), and with the cookie effect putting a
window in the spot's beam and the attenuation-map effect ending the lamp's light at 4 units
(right). Mirrors Examples/WindowAndLamp.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
renderers = []
for i in range(2):
    floor = vtkPlaneSource()
    floor.SetOrigin(-3, -3, 0)
    floor.SetPoint1(3, -3, 0)
    floor.SetPoint2(-3, 3, 0)
    floor.SetResolution(64, 64)
    ball = vtkSphereSource()
    ball.SetCenter(0.3, 0.4, 0.7)
    ball.SetRadius(0.7)
    ball.SetThetaResolution(64)
    ball.SetPhiResolution(64)
    renderer = vtkRenderer()
    renderer.SetViewport(i / 2.0, 0, (i + 1) / 2.0, 1)
    renderer.SetBackground(0.02, 0.02, 0.03)
    spot = support.add_scene_light(renderer, (-1, -1, 5), (0, 0, 0), (1, 0.95, 0.85))
    spot.SetPositional(True)
    spot.SetConeAngle(24)
    spot.SetExponent(0.5)
    lamp = support.add_scene_light(renderer, (1.6, -1.4, 0.5), (0, 0, 0), (0.5, 0.7, 1), 3.0)
    lamp.SetPositional(True)
    if i == 0:
        lamp.SetAttenuationValues(1, 0, 1)  # VTK: 1 / (1 + d^2), never quite ending
    for source, colour, specular in ((floor, (0.85, 0.85, 0.8), 0.0), (ball, (0.9, 0.6, 0.4), 0.4)):
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(source.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*colour)
        actor.GetProperty().SetSpecular(specular)
        actor.GetProperty().SetSpecularPower(30)
        if i == 1:
            # the lights by their place in the renderer's lights: the spot 0, the lamp 1
            vtkfx.add_effect(actor, "cookie", map=os.path.join(args.data, "cookie_window.png"),
                             light=0)
            vtkfx.add_effect(actor, "attenuation-map",
                             map=os.path.join(args.data, "attenuation_smooth.png"), light=1,
                             range=4)
        renderer.AddActor(actor)
    support.frame_camera(renderer, (0, -6, 5), (0, 0, 0.3), (0, 0, 1), 1.2)
    renderers.append(renderer)

window = support.window(args, renderers, 512, 256)
window.Render()
support.write_png(window, args.output)
