"""Cutaways (book chapter 6) of nested closed shells, from Python: a thick
outer shell with a quarter cut away, a thinner middle shell cut open at the
front, and a solid core halved, each cut face capped (the outer one hatched),
so the solids look solid; the inside of each shell shows through the cut in
its own back material. Mirrors Examples/CutawayShells.cxx."""
import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkReverseSense
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkProperty,
                                         vtkRenderer)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes


def shell(outer, inner, colour):
    """A closed shell between two spheres: the outer faces outward, the inner
    (reversed) faces into the hollow, so the solid is the material between."""
    append = vtkAppendPolyData()
    for r in (outer, inner):
        if r <= 0:
            continue  # a solid ball
        sphere = vtkSphereSource()
        sphere.SetRadius(r)
        sphere.SetThetaResolution(96)
        sphere.SetPhiResolution(64)
        if r == inner:
            reverse = vtkReverseSense()
            reverse.SetInputConnection(sphere.GetOutputPort())
            reverse.ReverseCellsOn()
            reverse.ReverseNormalsOn()
            append.AddInputConnection(reverse.GetOutputPort())
        else:
            append.AddInputConnection(sphere.GetOutputPort())
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(append.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetAmbient(0.15)
    actor.GetProperty().SetDiffuse(0.8)
    actor.GetProperty().SetSpecular(0.2)
    actor.GetProperty().SetSpecularPower(20)
    return actor


args = support.arguments(__doc__.splitlines()[0])
stone, brick, gold = (0.85, 0.8, 0.7), (0.75, 0.4, 0.3), (0.9, 0.75, 0.3)
renderer = vtkRenderer()
renderer.SetBackground(0.96, 0.95, 0.92)

# vtkfx: the outer shell loses the quarter x > 0, z > 0 (two half-spaces, intersected)
outer = shell(1.0, 0.9, stone)
outer_cut = vtkfx.vtkFXCutawayEffect()
outer_cut.AddPlane(1, 0, 0, 0)
outer_cut.AddPlane(0, 0, 1, 0)
outer_cut.SetCombination(vtkfx.vtkFXCutawayEffect.Intersection)
outer_cut.CappingOn()
outer_cut.SetCapColor(0.7, 0.62, 0.5)
outer_cut.SetCapHatching(6)  # pixels between hatching lines
outer_inside = vtkProperty()
outer_inside.DeepCopy(outer.GetProperty())
outer_inside.SetColor(0.6, 0.6, 0.65)
outer_cut.SetBackProperty(outer_inside)
vtkfx.vtkFXEffectStack.For(outer).AddEffect(outer_cut)

# the middle shell: its front cap cut off by a plane
middle = shell(0.7, 0.62, brick)
middle_cut = vtkfx.vtkFXCutawayEffect()
middle_cut.AddPlane(0, 0, 1, 0.25)
middle_cut.CappingOn()
middle_cut.SetCapColor(0.55, 0.25, 0.2)
vtkfx.vtkFXEffectStack.For(middle).AddEffect(middle_cut)

# the core: a box takes out the quarter x > 0, z > 0
core = shell(0.35, 0.0, gold)
core_cut = vtkfx.vtkFXCutawayEffect()
core_cut.AddBox(0, 1, -1, 1, 0, 1)
core_cut.CappingOn()
core_cut.SetCapColor(0.95, 0.9, 0.6)
vtkfx.vtkFXEffectStack.For(core).AddEffect(core_cut)

for actor in (outer, middle, core):
    renderer.AddActor(actor)
support.add_scene_light(renderer, (2, 3, 4), (0, 0, 0))
support.add_scene_light(renderer, (-3, 1, 2), (0, 0, 0), intensity=0.4)

window = support.window(args, renderer, 480, 480)
support.frame_camera(renderer, (2.6, 1.6, 3.0), (0, 0, 0), (0, 1, 0), 1.3)
window.Render()
support.write_png(window, args.output)
