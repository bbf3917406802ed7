"""Translucent surfaces (book chapter 33) on a leaf lit by the sun from behind,
from Python: VTK alone (left), vtkfx's diffuse translucency (middle), and with
the forward-scattered light too (right). Mirrors Examples/TranslucentLeaf.cxx."""
import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes


def leaf(n):
    """Along x from stem to tip, its width a lens shape, cupped across and bent."""
    points = vtkPoints()
    for i in range(n + 1):
        x = -1.0 + 2.0 * i / n
        half = 0.45 * max(0.0, 1 - x * x) ** 0.8
        for j in range(n + 1):
            y = half * (-1.0 + 2.0 * j / n)
            points.InsertNextPoint(x, y, 0.18 * x * x + 0.6 * y * y)
    quads = vtkCellArray()
    for i in range(n):
        for j in range(n):
            a = i * (n + 1) + j
            quads.InsertNextCell(4, (a, a + n + 1, a + n + 2, a + 1))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(quads)
    return mesh


args = support.arguments(__doc__.splitlines()[0])
normals = vtkPolyDataNormals()
normals.SetInputData(leaf(80))
normals.SplittingOff()

renderers = []
for i in range(3):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    p = actor.GetProperty()
    p.SetColor(0.25, 0.55, 0.12)
    p.SetAmbient(0.25)
    p.SetDiffuse(0.7)
    p.SetSpecular(0.2)
    p.SetSpecularPower(20)
    if i > 0:
        # vtkfx: the sunlight through the leaf, and (right) its forward scattering
        vtkfx.add_effect(actor, "translucent-surface", diffuse=(0.35, 0.75, 0.1),
                         forward=(0.5, 0.55, 0.2) if i == 2 else (0, 0, 0), sharpness=12)
    renderer = vtkRenderer()
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.55, 0.65, 0.8)
    sun = vtkLight()  # behind the leaf, a little to the right and above
    sun.SetLightTypeToSceneLight()
    sun.SetPosition(0.6, 0.5, 3)
    sun.SetFocalPoint(0, 0, 0)
    sun.SetColor(1.0, 0.95, 0.85)
    renderer.AddLight(sun)
    # from below: the side away from the sun
    support.frame_camera(renderer, (0.9, -1.5, -2.5), (0, 0, 0.1), (0, 1, 0), 1.1)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
