# /usr/bin/python3 vtkfx_paraview_sphere_shadows_check.py ATOMS.pdb [vtkfx-compare thresholds...]
# vtkfx Sphere Impostors and vtkfx Sphere Shadows in ParaView (vtkfx_paraview_sphere_shadows.py,
# pvbatch on one rank) against vtkfx-render drawing the same atoms and plane with the same
# effect under the same lights (ParaView's light kit, read back in world coordinates), camera
# and materials. vtkfx-render's impostors and shadows are checked against their CPU models by
# the unit tests; this checks that the plugin, ParaView's PDB reader, colouring and lights change
# nothing in them. Environment: VTKFX_SOURCE_DIR, VTKFX_BUILD_DIR (vtkfx-render, vtkfx-compare).
import json
import os
import subprocess
import sys

from vtkfx_paraview_scene_export import RenderArgs, Vector

source = os.environ["VTKFX_SOURCE_DIR"]
build = os.environ["VTKFX_BUILD_DIR"]
atoms = sys.argv[1]
compare = sys.argv[2:]
out = os.path.join(build, "Testing", "Images")
os.makedirs(out, exist_ok=True)
paraview_png = os.path.join(out, "paraview_sphere_shadows_check.paraview.png")
render_png = os.path.join(out, "paraview_sphere_shadows_check.vtkfx-render.png")
prefix = os.path.join(out, "paraview_sphere_shadows_check")
subprocess.run([os.path.join(source, "Plugin", "Environment", "vtkfx-paraview-env.sh"), "run",
                "timeout", "240", "pvbatch",
                os.path.join(source, "Testing", "ParaView", "vtkfx_paraview_sphere_shadows.py"),
                "--input", atoms, "--output", paraview_png, "--export-scene", prefix], check=True)
with open(prefix + ".json") as f:
    scene = json.load(f)


def material(m):
    return ["--ambient", "%.17g" % m["ambient"], "--diffuse", "%.17g" % m["diffuse"],
            "--specular", "%.17g" % m["specular"], "--specular-power", "%.17g" % m["specular_power"]]


ground = scene["ground"]
command = [os.path.join(build, "bin", "vtkfx-render"),
           "--source", "plane:size=18,center=0,0,0", "--color", Vector(ground["color"]),
           *material(ground), "--effect", "sphere-shadows",
           "--input", atoms, *material(scene["spheres"]), *RenderArgs(scene),
           "--output", render_png]
subprocess.run(command, check=True)
result = subprocess.run([os.path.join(build, "bin", "vtkfx-compare"), paraview_png, render_png,
                         *compare])
sys.exit(result.returncode)
