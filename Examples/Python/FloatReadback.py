"""Reading back linear float colour from Python: vtkFXFloatCapturePass renders
into a 32-bit float framebuffer, so values above 1 (an over-bright highlight)
and below 1/255 survive. Prints the centre pixel; writes the usual 8-bit PNG.
Mirrors Examples/FloatReadback.cxx."""
import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass

args = support.arguments(__doc__.splitlines()[0])
sphere = vtkSphereSource()
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(64)
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(0.3, 0.6, 1.0)
actor.GetProperty().SetSpecular(0.8)
actor.GetProperty().SetSpecularPower(10)

renderer = vtkRenderer()
renderer.AddActor(actor)
light = vtkLight()  # an intensity above 1 makes the highlight exceed 1
light.SetLightTypeToHeadlight()
light.SetIntensity(1.6)
renderer.AddLight(light)

# The capture pass wraps VTK's usual render steps.
steps = vtkRenderStepsPass()
capture = vtkfx.vtkFXFloatCapturePass()
capture.SetDelegatePass(steps)
renderer.SetPass(capture)

window = support.window(args, renderer, 256, 256)
window.Render()

rgba = [0.0, 0.0, 0.0, 0.0]
capture.GetPixel(128, 128, rgba)
print("centre pixel, linear float: %g %g %g %g (depth %g)"
      % (rgba[0], rgba[1], rgba[2], rgba[3], capture.GetDepth(128, 128)))
support.write_png(window, args.output)
window.Finalize()  # release the pass's framebuffer while the context exists
