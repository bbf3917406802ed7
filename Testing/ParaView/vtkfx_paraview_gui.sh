#!/bin/bash
# vtkfx_paraview_gui.sh [--render-view] OUT.png [MESH]: in the ParaView environment, ParaView's
# GUI (its own window on this run's Xvfb, the plugin from PV_PLUGIN_PATH) showing MESH (default:
# the CAD part of Data/) with the vtkfx Toon representation selected, photographed for
# Documentation/paraview.md. --render-view: in the vtkfx Render View, with its screen-space
# outlines instead of toon's own (the view's properties shown in the panel).
set -eu
view_type=RenderView
outline_method=hull
view_setup=""
if [ "${1:-}" = "--render-view" ]; then
  shift
  view_type=vtkfxRenderView
  outline_method=none
  view_setup="view.OutlineWidth = 2.5; view.OutlineCreaseAngle = 40"
fi
out="$1"
mesh="${2:-$VTKFX_SOURCE_DIR/Data/cad_part.vtp}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/vtkfx-gui.XXXXXX")"
trap 'kill "$gui" 2>/dev/null || true; rm -rf "$work"' EXIT
cat >"$work/gui.py" <<PY
from paraview.simple import *
part = XMLPolyDataReader(registrationName="cad_part.vtp", FileName=["$mesh"])
if "$view_type" == "RenderView":
    view = GetActiveViewOrCreate("RenderView")
else:
    # the vtkfx Render View in place of the GUI's first view
    layout = GetLayout()
    first = GetActiveView()
    layout.RemoveView(first)
    Delete(first)
    view = CreateView("$view_type")
    AssignViewToLayout(view=view, layout=layout, hint=0)
    SetActiveView(view)
$view_setup
display = Show(part, view)
display.SetRepresentationType("vtkfx Toon")
display.ToonBands = 3
display.ToonLit = [1.0, 0.62, 0.25]
display.ToonOutlineMethod = "$outline_method"
view.OrientationAxesVisibility = 0
SetActiveSource(part)
view.ResetCamera()
cam = view.GetActiveCamera()
cam.Azimuth(35)
cam.Elevation(25)
view.ResetCamera()
Render(view)
open("$work/ready", "w").close()
PY
# a fixed window on the screen's corner; the settings of a fresh user (no saved layout) who
# has closed the welcome dialog for good (it is modal, and the script waits behind it)
# (ParaView 5.11 keeps it as GeneralSettings.ShowWelcomeDialog in ParaView5.11.0.ini)
mkdir -p "$work/.config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' >"$work/.config/ParaView/ParaView5.11.0.ini"
HOME="$work" XDG_CONFIG_HOME="$work/.config" paraview --script="$work/gui.py" -geometry 1280x800+0+0 \
  >"$work/gui.log" 2>&1 &
gui=$!
for _ in $(seq 1 600); do
  [ -f "$work/ready" ] && break
  kill -0 "$gui" 2>/dev/null || { cat "$work/gui.log" >&2; exit 1; }
  sleep 0.1
done
if [ ! -f "$work/ready" ]; then
  python3 "$here/vtkfx_x_grab.py" 0 0 1280 800 "$out.failed.png" || true
  echo "vtkfx: ParaView's GUI did not run the script; the screen: $out.failed.png" >&2
  exit 1
fi
sleep 4 # the panels and the view painted after the script
python3 "$here/vtkfx_x_grab.py" 0 0 1280 800 "$out"
