"""Effects on glyphs, from Python: arrows along a vortex's velocity field drawn
by vtkGlyph3DMapper, coloured by speed. Left: VTK alone. Middle: toon shading
(book chapter 36) in three bands with inverted-hull outlines. Right: a cutaway
(book chapter 6) removing the field above a plane in world space, with caps.
Mirrors Examples/VectorFieldGlyphs.cxx."""
import math

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkLookupTable, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkFiltersSources import vtkArrowSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkGlyph3DMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes


def vortex():
    """A Burgers-like vortex on a 7 x 7 x 3 lattice; the speed as the scalars."""
    points = vtkPoints()
    velocity = vtkDoubleArray()
    velocity.SetName("velocity")
    velocity.SetNumberOfComponents(3)
    speed = vtkDoubleArray()
    speed.SetName("speed")
    for k in range(3):
        for j in range(7):
            for i in range(7):
                x, y, z = -1.0 + i / 3.0, -1.0 + j / 3.0, -0.35 + 0.35 * k
                r2 = x * x + y * y
                swirl = (1.0 - math.exp(-r2 / 0.3)) / max(r2, 1e-6)
                v = (-y * swirl * 0.5, x * swirl * 0.5, 0.6 * math.exp(-r2 / 0.2) - 0.2 * z)
                points.InsertNextPoint(x, y, z)
                velocity.InsertNextTuple(v)
                speed.InsertNextValue(math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2))
    field = vtkPolyData()
    field.SetPoints(points)
    field.GetPointData().AddArray(velocity)
    field.GetPointData().SetScalars(speed)
    return field


def arrows(field):
    arrow = vtkArrowSource()
    arrow.SetTipResolution(16)
    arrow.SetShaftResolution(12)
    arrow.SetShaftRadius(0.07)
    arrow.SetTipRadius(0.16)
    arrow.SetTipLength(0.35)
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(arrow.GetOutputPort())
    normals.SetFeatureAngle(60)
    mapper = vtkGlyph3DMapper()
    mapper.SetInputData(field)
    mapper.SetSourceConnection(normals.GetOutputPort())
    mapper.SetOrientationArray("velocity")
    mapper.SetScaleModeToNoDataScaling()
    mapper.SetScaleFactor(0.3)
    mapper.SetScalarRange(field.GetPointData().GetScalars().GetRange())
    table = vtkLookupTable()
    table.SetHueRange(0.62, 0.02)
    table.Build()
    mapper.SetLookupTable(table)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetSpecular(0.4)
    actor.GetProperty().SetSpecularPower(30)
    return actor


args = support.arguments(__doc__.splitlines()[0])
field = vortex()
renderers = []
for i in range(3):
    actor = arrows(field)
    if i == 1:
        toon = vtkfx.vtkFXToonEffect()  # lit colour: each arrow's scalar colour
        toon.SetNumberOfBands(3)
        toon.SetOutlineMethodToHull()
        toon.SetOutlineWidth(1.0)
        vtkfx.vtkFXEffectStack.For(actor).AddEffect(toon)
    elif i == 2:
        cutaway = vtkfx.vtkFXCutawayEffect()
        cutaway.AddPlane(0.3, -0.4, 1.0, 0.05, vtkfx.vtkFXCutawayEffect.WorldSpace)
        cutaway.CappingOn()
        cutaway.SetCapColor(0.2, 0.2, 0.25)
        vtkfx.vtkFXEffectStack.For(actor).AddEffect(cutaway)
    renderer = vtkRenderer()
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.93, 0.93, 0.95)
    support.add_scene_light(renderer, (1, -2, 4), (0, 0, 0))
    support.frame_camera(renderer, (0.6, -2.4, 2.0), (0, 0, -0.1), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
