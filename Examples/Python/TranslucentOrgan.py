"""Translucent bodies (book chapter 34) on the nested isosurfaces as an
organ-like body, from Python: VTK's one opacity per surface (left), vtkfx's
exact mode, each body's opacity 1 - exp(-sigma t) from its path length t
(middle), and the book's waxiness and backlight on the tissue alone (right).
Mirrors Examples/TranslucentOrgan.cxx."""
import os

import example_support as support  # imports vtkfx first
import vtkfx

from vtkmodules.vtkCommonDataModel import vtkDataObject
from vtkmodules.vtkFiltersCore import vtkThreshold
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  VTK's OpenGL classes

# (density level, colour, sigma per unit length, VTK's one opacity)
TISSUES = ((0.25, (0.95, 0.75, 0.62), 0.7, 0.25),
           (0.55, (0.9, 0.35, 0.3), 1.8, 0.35),
           (0.85, (0.5, 0.1, 0.2), 6.0, 0.6))

args = support.arguments(__doc__.splitlines()[0])
reader = vtkXMLPolyDataReader()
reader.SetFileName(os.path.join(args.data, "nested_isosurfaces.vtp"))

renderers = []
for panel in range(3):
    renderer = vtkRenderer()
    # any vtkfx pass chain measures the bodies before its translucent step
    vtkfx.set_pass(renderer, "oit", method="lists")
    renderer.SetViewport(panel / 3.0, 0, (panel + 1) / 3.0, 1)
    renderer.SetBackground(0.08, 0.09, 0.12)
    for level, colour, sigma, opacity in TISSUES:
        if panel == 2 and level > 0.3:
            break  # the book's mode: the tissue alone
        threshold = vtkThreshold()  # one isosurface of the three: a closed body
        threshold.SetInputConnection(reader.GetOutputPort())
        threshold.SetThresholdFunction(vtkThreshold.THRESHOLD_BETWEEN)
        threshold.SetLowerThreshold(level - 0.01)
        threshold.SetUpperThreshold(level + 0.01)
        surface = vtkGeometryFilter()
        surface.SetInputConnection(threshold.GetOutputPort())
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(surface.GetOutputPort())
        mapper.ScalarVisibilityOff()
        body = vtkActor()
        body.SetMapper(mapper)
        p = body.GetProperty()
        p.SetColor(*colour)
        p.SetAmbient(0.3)
        p.SetDiffuse(0.7)
        p.SetSpecular(0.3)
        p.SetSpecularPower(30)
        p.SetOpacity(opacity)  # VTK's (left); the exact mode replaces it
        if panel == 1:
            vtkfx.add_effect(body, "translucent-body", sigma=sigma)  # makes it translucent
        elif panel == 2:
            p.SetOpacity(1)
            vtkfx.add_effect(body, "translucent-body", mode="book", waxiness=0.3,
                             translucent=(1.0, 0.55, 0.4))
        renderer.AddActor(body)
    for position, intensity in (((1, 2, 3), 0.6 if panel == 2 else 1.0),
                                ((-0.5, 0.6, -3), 1.0 if panel == 2 else 0.0)):
        # a key light; for the book's mode one behind the body
        support.add_scene_light(renderer, position, (0, 0, 0), intensity=intensity)
    support.frame_camera(renderer, (0.2, -1.0, 3.5), (0, 0, 0), (0, 1, 0), 1.3)
    renderers.append(renderer)

window = support.window(args, renderers, 768, 256)
window.Render()
support.write_png(window, args.output)
