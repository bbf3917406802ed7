"""Brushed metal (book chapter 30) on the CAD part of Data/, from Python: VTK's
round Phong highlights (left), Ward's highlights brushed along the shaft
(middle) and around it, as a lathe leaves it, from point tangents (right).
Mirrors Examples/BrushedMetalPart.cxx."""
import math
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "cad_part.vtp"))
reader.Update()
part = vtkPolyData()
part.DeepCopy(reader.GetOutput())
# the lathe's direction at every point: the circle around z through it
tangents = vtkFloatArray()
tangents.SetName("Tangents")
tangents.SetNumberOfComponents(3)
for i in range(part.GetNumberOfPoints()):
    x, y, _ = part.GetPoint(i)
    r = math.sqrt(x * x + y * y)
    tangents.InsertNextTuple3(-y / r if r > 0 else 0.0, x / r if r > 0 else 0.0, 0.0)
part.GetPointData().SetTangents(tangents)

renderers = []
for i in range(3):
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(part)
    actor = vtkActor()
    actor.SetMapper(mapper)
    p = actor.GetProperty()
    p.SetColor(0.62, 0.64, 0.68)
    p.SetSpecularColor(1, 1, 1)
    p.SetAmbient(0.1)
    p.SetDiffuse(0.5)
    p.SetSpecular(0.9)
    p.SetSpecularPower(40)
    if i == 1:  # vtkfx: smooth along the brush, rough across it
        vtkfx.add_effect(actor, "brushed-metal", roughness_x=0.08, roughness_y=0.5, axis=(0, 0, 1))
    elif i == 2:
        vtkfx.add_effect(actor, "brushed-metal", roughness_x=0.08, roughness_y=0.5,
                         tangent="tangents")
    renderer = vtkRenderer()
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(actor)
    renderer.SetBackground(0.15, 0.16, 0.18)
    for position, intensity in (((3, -2, 4), 1.4), ((-3, -1, 1), 0.7)):
        support.add_scene_light(renderer, position, (0, 0, 0.7), intensity=intensity)
    support.frame_camera(renderer, (2.5, -3.5, 2.5), (0, 0, 0.6), (0, 0, 1), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
