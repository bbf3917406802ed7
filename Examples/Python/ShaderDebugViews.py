"""Shader debugging (book chapter 4) on a sphere with a reversed slice, from
Python: the world normal, the side (front green, back red), the texture
coordinates and the position over the bounds, left to right. Mirrors
Examples/ShaderDebugViews.cxx."""
import math

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkReverseSense
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes


def defective_sphere():
    """A sphere whose slice from 240 to 300 degrees points inwards, with (u, v)."""
    sphere = vtkAppendPolyData()
    for start, end in ((0, 240), (300, 360), (240, 300)):
        piece = vtkSphereSource()
        piece.SetThetaResolution(8 if start == 240 else 40)
        piece.SetPhiResolution(24)
        piece.SetStartTheta(start)
        piece.SetEndTheta(end)
        if start != 240:
            sphere.AddInputConnection(piece.GetOutputPort())
            continue
        reversed_slice = vtkReverseSense()  # the defect: winding and normals inwards
        reversed_slice.SetInputConnection(piece.GetOutputPort())
        reversed_slice.ReverseCellsOn()
        reversed_slice.ReverseNormalsOn()
        sphere.AddInputConnection(reversed_slice.GetOutputPort())
    sphere.Update()
    mesh = vtkPolyData()
    mesh.ShallowCopy(sphere.GetOutput())
    uv = vtkFloatArray()  # the longitude and the latitude
    uv.SetNumberOfComponents(2)
    uv.SetNumberOfTuples(mesh.GetNumberOfPoints())
    for i in range(mesh.GetNumberOfPoints()):
        x, y, z = mesh.GetPoint(i)
        u = math.atan2(y, x) / (2 * math.pi)
        uv.SetTuple2(i, u + 1 if u < 0 else u, 0.5 + math.asin(max(-1.0, min(1.0, 2 * z))) / math.pi)
    mesh.GetPointData().SetTCoords(uv)
    return mesh


args = support.arguments(__doc__.splitlines()[0])
mesh = defective_sphere()
renderers = []
for i, show in enumerate(("normal", "side", "texcoord", "position")):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    actor = vtkActor()
    actor.SetMapper(mapper)
    vtkfx.add_effect(actor, "shader-debug", show=show)  # vtkfx: one quantity as a colour
    renderer = vtkRenderer()
    renderer.SetViewport(i / 4.0, 0, (i + 1) / 4.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.12, 0.12, 0.14)
    # the reversed slice in view
    support.frame_camera(renderer, (0.6, -2.2, 1.0), (0, 0, 0), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 192)
window.Render()
support.write_png(window, args.output)
