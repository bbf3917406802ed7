"""The smallest vtkfx program in Python: a lit sphere rendered to a PNG,
headless (no X server) by default. Mirrors Examples/HeadlessSphere.cxx."""
import example_support as support  # imports vtkfx first

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
sphere = vtkSphereSource()
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(64)
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(0.9, 0.4, 0.2)
actor.GetProperty().SetSpecular(0.5)
actor.GetProperty().SetSpecularPower(30)

renderer = vtkRenderer()
renderer.AddActor(actor)
renderer.SetBackground(0.1, 0.12, 0.18)

# The one vtkfx line: a headless window in place of vtkRenderWindow().
window = support.window(args, renderer)
window.Render()
support.write_png(window, args.output)
