"""Diffuse reflection of skylight (book chapter 32) on a terrain of hills and
a valley, coloured by height, from Python: VTK's headlight alone (left), the
sky alone with lighting off, the book's shader (middle), and the sky under a
low sun (right). Mirrors Examples/SkylitTerrain.cxx."""
import math

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkElevationFilter, vtkPolyDataNormals
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes


def terrain():
    """A height field over [-2, 2]^2: three hills and a valley between them."""
    plane = vtkPlaneSource()
    plane.SetOrigin(-2, -2, 0)
    plane.SetPoint1(2, -2, 0)
    plane.SetPoint2(-2, 2, 0)
    plane.SetResolution(200, 200)
    plane.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(plane.GetOutput())
    points = mesh.GetPoints()
    hills = [(-0.8, 0.6, 0.9, 0.5), (0.9, 0.9, 0.7, 0.6), (0.3, -1.0, 0.6, 0.8)]
    for i in range(points.GetNumberOfPoints()):
        x, y, _ = points.GetPoint(i)
        z = -0.25 * math.exp(-((x - 0.1) * (x - 0.1)) / 0.08)  # the valley
        for hx, hy, hz, hw in hills:
            z += hz * math.exp(-((x - hx) ** 2 + (y - hy) ** 2) / (hw * hw))
        points.SetPoint(i, x, y, z + 0.03 * math.sin(7 * x) * math.cos(5 * y))
    return mesh


args = support.arguments(__doc__.splitlines()[0])
normals = vtkPolyDataNormals()
normals.SetInputData(terrain())
height = vtkElevationFilter()  # colour by height
height.SetInputConnection(normals.GetOutputPort())
height.SetLowPoint(0, 0, -0.3)
height.SetHighPoint(0, 0, 1.0)
land = vtkLookupTable()  # meadows low, rock and snow high
land.SetHueRange(0.28, 0.08)
land.SetSaturationRange(0.55, 0.05)
land.SetValueRange(0.55, 0.95)
land.Build()

renderers = []
for i in range(3):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(height.GetOutputPort())
    mapper.SetLookupTable(land)
    actor = vtkActor()
    actor.SetMapper(mapper)
    if i > 0:
        # vtkfx: the sky's and the ground's colours around the world's z axis
        vtkfx.add_effect(actor, "skylight", upper=(0.55, 0.7, 1.0), lower=(0.35, 0.25, 0.12),
                         up=(0, 0, 1))
    actor.GetProperty().SetLighting(i != 1)  # the middle: the sky alone
    renderer = vtkRenderer()
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.75, 0.82, 0.95)
    if i == 2:
        # low, from the left
        support.add_scene_light(renderer, (-3, -1, 1), (0, 0, 0), (1.0, 0.9, 0.7), 0.6)
    support.frame_camera(renderer, (1.2, -4.5, 3.2), (0, 0, 0.1), (0, 0, 1), 1.6)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
