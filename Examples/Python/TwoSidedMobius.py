"""Two-sided lighting (book chapters 12 and 14) on a scalar-coloured Mobius
strip, from Python: VTK 9.1 alone ignores the BackfaceProperty under scalar
colouring (left); vtkfx's two-sided effect per pixel (middle) and per vertex
on a coarser strip (right) give the back its own orange material.
Mirrors Examples/TwoSidedMobius.cxx."""
import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonComputationalGeometry import vtkParametricMobius
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkLight,
    vtkPolyDataMapper,
    vtkProperty,
    vtkRenderer,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes


def strip(resolution, back):
    """A strip coloured by its parameter u (the source's scalars)."""
    mobius = vtkParametricMobius()
    mobius.SetRadius(1.0)
    mobius.SetMinimumV(-0.35)
    mobius.SetMaximumV(0.35)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(mobius)
    source.SetUResolution(resolution)
    source.SetVResolution(resolution // 8)
    source.SetScalarModeToU()
    source.GenerateNormalsOn()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(source.GetOutputPort())
    mapper.SetScalarRange(0, 6.2832)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetSpecular(0.5)
    actor.GetProperty().SetSpecularPower(30)
    actor.SetBackfaceProperty(back)
    return actor


args = support.arguments(__doc__.splitlines()[0])
back = vtkProperty()  # the back's material: orange, dull
back.SetColor(1.0, 0.55, 0.15)
back.SetSpecular(0.2)
back.SetSpecularPower(8)

modes = [None, vtkfx.vtkFXTwoSidedLightingEffect.Pixel, vtkfx.vtkFXTwoSidedLightingEffect.Vertex]
renderers = []
for i, mode in enumerate(modes):
    actor = strip(48 if i == 2 else 192, back)
    if mode is not None:
        # vtkfx: the back faces take the actor's BackfaceProperty, scalars or not
        two_sided = vtkfx.vtkFXTwoSidedLightingEffect()
        two_sided.SetMode(mode)
        two_sided.SetBackColoring(vtkfx.vtkFXTwoSidedLightingEffect.MaterialColors)
        vtkfx.vtkFXEffectStack.For(actor).AddEffect(two_sided)
    renderer = vtkRenderer()
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.06, 0.06, 0.1)
    support.add_scene_light(renderer, (1, -2, 3), (0, 0, 0))
    fill = vtkLight()
    fill.SetLightTypeToSceneLight()
    fill.SetPositional(1)
    fill.SetPosition(-1.5, -1.5, -1)
    fill.SetFocalPoint(0, 0, 0)
    fill.SetConeAngle(60)
    fill.SetColor(0.5, 0.6, 1.0)
    renderer.AddLight(fill)
    support.frame_camera(renderer, (0.5, -2.8, -1.3), (0, 0, 0), (0, 0, 1), 1.25)
    renderers.append(renderer)

window = support.window(args, renderers, 720, 256)
window.Render()
support.write_png(window, args.output)
