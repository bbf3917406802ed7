"""Toon shading (book chapter 36) on a CAD-like part, with screen-space
outlines, from Python: three cel bands in steel blue, the book's highlight,
and vtkFXOutlinePass drawing the silhouettes and every crease sharper than
40 degrees, 2 pixels wide, from the depth buffer. Mirrors
Examples/ToonMachinePart.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass  # and VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "cad_part.vtp"))
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(reader.GetOutputPort())
part = vtkActor()
part.SetMapper(mapper)
part.GetProperty().SetColor(0.45, 0.62, 0.85)

# vtkfx: cel bands and highlights, no outline from the effect itself
toon = vtkfx.vtkFXToonEffect()
toon.SetNumberOfBands(3)
toon.SetDiffuseThreshold(0.25)
toon.SetUnlitColor(0.16, 0.22, 0.34)
toon.SetShininess(30)
toon.SetOutlineMethodToNone()
vtkfx.vtkFXEffectStack.For(part).AddEffect(toon)

renderer = vtkRenderer()
renderer.AddActor(part)
renderer.SetBackground(0.96, 0.96, 0.94)
support.add_scene_light(renderer, (-1, 2, 3), (0, 0, 0))

# vtkfx: the outlines, around the passes that draw the scene
steps = vtkRenderStepsPass()
outline = vtkfx.vtkFXOutlinePass()
outline.SetDelegatePass(steps)
outline.SetWidth(2)
outline.SetColor(0.05, 0.07, 0.12)
renderer.SetPass(outline)

window = support.window(args, renderer, 480, 400)
renderer.ResetCamera()
camera = renderer.GetActiveCamera()
camera.Azimuth(35)
camera.Elevation(25)
camera.OrthogonalizeViewUp()
renderer.ResetCamera()
camera.Zoom(1.2)
window.Render()
support.write_png(window, args.output)
