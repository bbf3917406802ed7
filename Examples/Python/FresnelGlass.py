"""Specular highlights at silhouettes (book chapter 31) on the nested
isosurfaces as backlit glass-like shells, from Python: VTK's Phong highlights
with glass's head-on reflectance (left), Schlick's Fresnel factor (middle),
and the exact Fresnel equations with the opacity mode (right).
Mirrors Examples/FresnelGlass.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "nested_isosurfaces.vtp"))

renderers = []
for i in range(3):
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.ScalarVisibilityOff()
    glass = vtkActor()
    glass.SetMapper(mapper)
    p = glass.GetProperty()
    p.SetColor(0.55, 0.7, 0.8)
    p.SetSpecularColor(1, 1, 1)
    p.SetAmbient(0.05)
    p.SetDiffuse(0.4)
    # VTK's Phong: glass's head-on reflectance at every angle; vtkfx: the
    # specular albedo of clean glass, 1, times F
    p.SetSpecular(0.04 if i == 0 else 1.0)
    p.SetSpecularPower(20)
    p.SetOpacity(0.2)
    if i > 0:
        # vtkfx: every light's highlight times F(V.H) of glass
        vtkfx.add_effect(glass, "fresnel", mode="schlick" if i == 1 else "exact", index=1.5,
                         opacity=int(i == 2))
    renderer = vtkRenderer()
    vtkfx.set_pass(renderer, "oit", method="lists")  # every layer sorted per pixel
    renderer.SetViewport(i / 3.0, 0, (i + 1) / 3.0, 1)
    renderer.AddActor(glass)
    renderer.SetBackground(0.03, 0.03, 0.05)
    # backlights: behind the body, above and to either side; a fill light from the front
    for position, intensity in (((2, 4, 3), 1.6), ((-3, 4, -1), 1.2), ((0.5, -4, 1), 0.7)):
        support.add_scene_light(renderer, position, (0, 0, 0), intensity=intensity)
    support.frame_camera(renderer, (0.3, -4, 0.8), (0, 0, 0), (0, 0, 1), 1.2)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
