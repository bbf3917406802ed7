"""A vedo scene with vtkfx effects: the trefoil tube of Data/ toon-shaded with
the inverted-hull outline, and a sphere cut open with a hatched cap.

    vtkfx-python VedoToon.py --data DIR --output out.png              headless
    python3 VedoToon.py --data DIR --output out.png --window x        on a display

vtkfx.add_effect takes a vedo Mesh as it is (vedo 2023.4's is a vtkActor, later
ones hold it in Mesh.actor). vedo builds VTK's own window, which needs a display; headless, vtkfx
swaps in its OSMesa window (vtkfx.vedo_headless) before anything is drawn.
"""
import argparse
import os

import vtkfx  # before vedo: headless rendering needs vtkfx's library first (or vtkfx-python)
import vedo

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
parser.add_argument("--output", required=True)
parser.add_argument("--window", choices=("headless", "x"), default="headless")
args = parser.parse_args()

vedo.settings.multi_samples = 0  # as vtkfx's windows: the same pictures on screen and headless
tube = vedo.load(os.path.join(args.data, "trefoil_tube.vtp")).c((0.9, 0.55, 0.2)).lighting("plastic")
vtkfx.add_effect(tube, "toon", unlit=(0.35, 0.2, 0.15), outline_method="hull", outline_width=3)
ball = vedo.Sphere(pos=(0, 0, 0), r=1.2, res=96).c((0.3, 0.6, 1))
vtkfx.add_effect(ball, "cutaway", plane=(0, 0, 1, 0.2), space="world", cap=(1, 0.8, 0.3), hatch=6)

plotter = vedo.Plotter(offscreen=True, size=(320, 320), bg=(1, 1, 0.95))
if args.window == "headless":
    vtkfx.vedo_headless(plotter)
plotter.show(tube, ball, camera={"pos": (3, -7, 13), "focal_point": (0, 0, 0), "viewup": (0, 1, 0)},
             resetcam=False)
plotter.screenshot(args.output)
plotter.close()
