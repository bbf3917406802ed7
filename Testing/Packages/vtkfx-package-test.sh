#!/usr/bin/env bash
# The Debian packages as a user gets them (./vtkfx package runs this in a clean root of the
# packages' release, entered with vtkfx-debian-root.sh): installed with apt-get from the .deb
# files, then the downstream project (Testing/Downstream/project) built against /usr and run,
# `import vtkfx` in Debian's python3 drawing headless, vtkfx-render drawing a file.
#   vtkfx-package-test.sh SOURCE DEB...
# SOURCE: the checkout (for the downstream project). Prints one line per check; exit 1 at the
# first that fails.
set -euo pipefail
source="$1"
shift
work="$(mktemp -d /tmp/vtkfx-package-test.XXXXXX)"
log="$work/log"
fail() {
  echo "vtkfx package test: $*" >&2
  [ -f "$log" ] && tail -n 30 "$log" >&2
  exit 1
}
export DEBIAN_FRONTEND=noninteractive
# the packages, what they declare pulled in by apt; a compiler, CMake and an X server for the
# downstream project (an application's build, not vtkfx's needs)
apt-get -o DPkg::Lock::Timeout=300 update >"$log" 2>&1 || fail "apt-get update failed"
apt-get install -y --no-install-recommends "$@" cmake g++ make xvfb xauth >>"$log" 2>&1 ||
  fail "apt-get install of the packages failed"
echo "vtkfx package test: installed: $(dpkg-query -W -f='${Package} ${Version}, ' vtkfx vtkfx-dev)"
# the recommended EGL (libegl1, libegl-mesa0) is installed too: --no-install-recommends is the
# strictest case for the rest, so it is installed by name here
apt-get install -y --no-install-recommends libegl1 libegl-mesa0 >>"$log" 2>&1 ||
  fail "installing the recommended EGL failed"
echo "vtkfx package test: the dependencies: $(dpkg-query -W -f='${Depends}' vtkfx)"

# 1. the downstream project, against /usr (no vtkfx_DIR, no prefix)
cmake -S "$source/Testing/Downstream/project" -B "$work/downstream" -DCMAKE_BUILD_TYPE=Release \
  >>"$log" 2>&1 || fail "configuring the downstream project against /usr failed"
cmake --build "$work/downstream" -j "$(nproc)" >>"$log" 2>&1 ||
  fail "building the downstream project failed"
grep -q "vtkfx_DIR:PATH=/usr/lib/x86_64-linux-gnu/cmake/vtkfx" "$work/downstream/CMakeCache.txt" ||
  fail "the downstream project did not find vtkfx in /usr/lib/x86_64-linux-gnu/cmake/vtkfx"
for program in downstream_headless downstream_headless_vtk_first; do
  env -u DISPLAY "$work/downstream/$program" >>"$log" 2>&1 ||
    fail "$program drew a wrong picture or failed"
done
xvfb-run -a "$work/downstream/downstream_onscreen" >>"$log" 2>&1 ||
  fail "downstream_onscreen (VTK's X window) drew a wrong picture or failed"
echo "vtkfx package test: the downstream project built against /usr; its three programs drew"

# 2. Debian's python3: the package imports from /usr and draws headless, an effect included
env -u DISPLAY -u PYTHONPATH /usr/bin/python3 - >>"$log" 2>&1 <<'PYTHON' ||
import vtkfx  # first, as documented: the headless library before VTK's OpenGL (Debian 13's
# Mesa 25 draws headless only through OSMesa, which must come first)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

assert vtkfx.__file__.startswith("/usr/lib/python3/dist-packages/vtkfx/"), vtkfx.__file__
sphere = vtkSphereSource()
mapper = vtkPolyDataMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(1, 0, 0)
vtkfx.add_effect(actor, "toon", lit=(0, 1, 0), specular=(1, 1, 1, 0))
renderer = vtkRenderer()
renderer.AddActor(actor)
window = vtkfx.headless_window(32, 32)
window.AddRenderer(renderer)
window.Render()
assert not window.GetGLFailed()
def pixel(x, y):
    rgb = vtkUnsignedCharArray()
    window.GetPixelData(x, y, x, y, 0, rgb)
    return tuple(rgb.GetValue(i) for i in range(3))


# toon's lit colour (green) at the centre, not the actor's red: the effect is drawn
assert pixel(16, 16) == (0, 255, 0), pixel(16, 16)
assert pixel(0, 0) == (0, 0, 0), pixel(0, 0)
print("python: toon drawn headless from", vtkfx.__file__)
PYTHON
  fail "import vtkfx in /usr/bin/python3 did not draw the toon-shaded sphere headless"
echo "vtkfx package test: /usr/bin/python3 imports vtkfx from /usr and draws an effect headless"

# 3. the tools
env -u DISPLAY vtkfx-render --size 32,32 --source sphere --effect toon --output "$work/toon.png" \
  >>"$log" 2>&1 || fail "vtkfx-render failed"
[ -s "$work/toon.png" ] || fail "vtkfx-render wrote no picture"
env -u DISPLAY vtkfx-python -c "import vtkfx; print(vtkfx.__file__)" >>"$log" 2>&1 ||
  fail "vtkfx-python failed"
command -v vtkfx-viewer >/dev/null || fail "no vtkfx-viewer"
echo "vtkfx package test: vtkfx-render, vtkfx-python and vtkfx-viewer are installed and run"
rm -rf "$work"
