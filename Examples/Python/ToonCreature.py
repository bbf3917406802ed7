"""Toon shading (book chapter 36) on a creature of spheres, from Python: the
book's outlines, thicker where unlit (left), and the inverted hull, 3 pixels
wide everywhere (right). Mirrors Examples/ToonCreature.cxx."""
import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

# Body, head, snout, ears, legs and eyes: each an actor with vtkFXToonEffect.
# A warm key light drives the two cel bands and the outlines; a cool fill
# light adds a second highlight, as in the eyes of the book's bull.
# The creature: a round body, a head with a snout, ears, four legs, two eyes.
# (centre, scale, colour, shininess: the highlight's size, large for the glossy eyes)
PARTS = [
    ((0, 0, 0), (1.3, 0.9, 0.9), (0.85, 0.55, 0.3), 8),  # body
    ((1.25, 0.55, 0), (0.6, 0.55, 0.55), (0.85, 0.55, 0.3), 8),  # head
    ((1.75, 0.4, 0), (0.3, 0.22, 0.28), (0.95, 0.75, 0.6), 8),  # snout
    ((1.1, 1.05, 0.3), (0.15, 0.3, 0.12), (0.6, 0.35, 0.2), 8),  # ears
    ((1.1, 1.05, -0.3), (0.15, 0.3, 0.12), (0.6, 0.35, 0.2), 8),
    ((0.7, -0.85, 0.45), (0.22, 0.45, 0.22), (0.6, 0.35, 0.2), 8),  # legs
    ((0.7, -0.85, -0.45), (0.22, 0.45, 0.22), (0.6, 0.35, 0.2), 8),
    ((-0.7, -0.85, 0.45), (0.22, 0.45, 0.22), (0.6, 0.35, 0.2), 8),
    ((-0.7, -0.85, -0.45), (0.22, 0.45, 0.22), (0.6, 0.35, 0.2), 8),
    ((1.76, 0.72, 0.2), (0.09, 0.11, 0.09), (0.08, 0.06, 0.05), 40),  # eyes
    ((1.76, 0.72, -0.2), (0.09, 0.11, 0.09), (0.08, 0.06, 0.05), 40),
]

args = support.arguments(__doc__.splitlines()[0])
sphere = vtkSphereSource()
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(48)
sphere.SetRadius(1.0)

renderers = []
for side in range(2):
    renderer = vtkRenderer()
    renderer.SetViewport(side / 2.0, 0, (side + 1) / 2.0, 1)
    renderer.SetBackground(0.98, 0.95, 0.85)
    for center, scale, color, shininess in PARTS:
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(sphere.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.SetPosition(*center)
        actor.SetScale(*scale)
        actor.GetProperty().SetColor(*color)
        # vtkfx: the book's toon shader; the lit colour is the actor's colour
        toon = vtkfx.vtkFXToonEffect()
        toon.SetUnlitColor(0.55 * color[0], 0.45 * color[1], 0.5 * color[2])
        toon.SetDiffuseThreshold(0.3)
        toon.SetShininess(shininess)
        toon.SetOutlineColor(0.15, 0.08, 0.05)
        if side == 1:
            toon.SetOutlineMethodToHull()
            toon.SetOutlineWidth(3)  # pixels
        vtkfx.vtkFXEffectStack.For(actor).AddEffect(toon)
        renderer.AddActor(actor)
    # the first light: bands, outlines and a highlight
    support.add_scene_light(renderer, (2, 3, 4), (0, 0, 0), (1, 0.97, 0.9))
    # a second highlight only
    support.add_scene_light(renderer, (4, 1, -2), (0, 0, 0), (0.8, 0.85, 1))
    camera = renderer.GetActiveCamera()
    camera.SetPosition(2.5, 1.5, 5)
    camera.SetFocalPoint(0.3, 0, 0)
    renderer.ResetCamera()
    camera.Zoom(1.3)
    renderers.append(renderer)

window = support.window(args, renderers[0], 720, 360)
window.AddRenderer(renderers[1])
window.Render()
support.write_png(window, args.output)
