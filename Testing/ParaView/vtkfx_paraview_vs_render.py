# /usr/bin/python3 vtkfx_paraview_vs_render.py NAME WEDGE.vtp --representation TYPE
#   [--set NAME=VALUE ...] [--view VIEW] [--view-set NAME=VALUE ...] --effect SPEC [--render-arg ARG ...]
#   [vtkfx-compare thresholds...]
# The plugin's effect under ParaView's light kit against vtkfx-render drawing the same geometry
# with the same effect under the same lights (read back from ParaView's renderer, in world
# coordinates), the same camera and material. vtkfx-render's effects are checked against their
# CPU models under arbitrary lights by the unit tests; this checks that the plugin and ParaView's
# lights and mapper change nothing in them. ParaView's FXAA is off here (vtkfx-render has none);
# the baseline tests draw with ParaView's default settings, FXAA on.
# Environment: VTKFX_SOURCE_DIR, VTKFX_BUILD_DIR (the host build: vtkfx-render, vtkfx-compare).
import json
import os
import subprocess
import sys

from vtkfx_paraview_scene_export import RenderArgs, Vector

source = os.environ["VTKFX_SOURCE_DIR"]
build = os.environ["VTKFX_BUILD_DIR"]
args = sys.argv[1:]
name = args.pop(0)
wedge = args.pop(0)
effect = None
sets = []
compare = []
render_args = []
representation = "Surface"
view = []
while args:
    a = args.pop(0)
    if a == "--effect":
        effect = args.pop(0)
    elif a == "--set":
        sets += ["--set", args.pop(0)]
    elif a == "--representation":
        representation = args.pop(0)
    elif a == "--view":  # ParaView's view type (vtkfxRenderView)
        view += ["--view", args.pop(0)]
    elif a == "--view-set":
        view += ["--view-set", args.pop(0)]
    elif a == "--render-arg":  # more for vtkfx-render (ParaView's own settings' equivalents)
        render_args.append(args.pop(0))
    else:
        compare.append(a)
out = os.path.join(build, "Testing", "Images")
os.makedirs(out, exist_ok=True)
paraview_png = os.path.join(out, "paraview_lights_%s.paraview.png" % name)
render_png = os.path.join(out, "paraview_lights_%s.vtkfx-render.png" % name)
scene_prefix = os.path.join(out, "paraview_lights_%s" % name)

subprocess.run([os.path.join(source, "Plugin", "Environment", "vtkfx-paraview-env.sh"), "run",
                "timeout", "240", "pvbatch",
                os.path.join(source, "Testing", "ParaView", "vtkfx_paraview_render.py"),
                "--input", wedge, "--representation", representation, *sets, *view,
                "--output", paraview_png, "--export-scene", scene_prefix, "--no-fxaa"], check=True)
with open(scene_prefix + ".json") as f:
    scene = json.load(f)


command = [os.path.join(build, "bin", "vtkfx-render"), "--input", wedge,
           "--color", Vector(scene["color"]), "--opacity", "%.17g" % scene["opacity"],
           "--ambient", "%.17g" % scene["ambient"], "--diffuse", "%.17g" % scene["diffuse"],
           "--specular", "%.17g" % scene["specular"],
           "--specular-power", "%.17g" % scene["specular_power"],
           *RenderArgs(scene), "--output", render_png]
if effect:
    command += ["--effect", effect]
command += render_args
subprocess.run(command, check=True)
result = subprocess.run([os.path.join(build, "bin", "vtkfx-compare"), paraview_png, render_png,
                         *compare])
sys.exit(result.returncode)
