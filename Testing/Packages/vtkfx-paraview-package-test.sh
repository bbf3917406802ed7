#!/usr/bin/env bash
# The ParaView plugin's Debian package as a user gets it (./vtkfx package runs this in a clean
# root of the package's release): installed with apt-get from the .deb file (ParaView comes as
# its dependency), then pvbatch and pvpython, with no PV_PLUGIN_PATH and no LoadPlugin, must
# offer the vtkfx representations; removed, ParaView's own configuration must be back.
#   vtkfx-paraview-package-test.sh DEB
set -euo pipefail
deb="$1"
work="$(mktemp -d /tmp/vtkfx-paraview-package-test.XXXXXX)"
log="$work/log"
fail() {
  echo "vtkfx package test: $*" >&2
  tail -n 30 "$log" >&2
  exit 1
}
export DEBIAN_FRONTEND=noninteractive
apt-get -o DPkg::Lock::Timeout=300 update >"$log" 2>&1 || fail "apt-get update failed"
apt-get install -y --no-install-recommends "$deb" >>"$log" 2>&1 ||
  fail "apt-get install of the plugin's package failed"
# pvbatch's and pvpython's Python (python3-paraview, which paraview only recommends) and an X
# server for pvpython: what a pvbatch user has, not the plugin's needs
apt-get install -y --no-install-recommends python3-paraview xvfb xauth >>"$log" 2>&1 ||
  fail "installing python3-paraview failed"
echo "vtkfx package test: installed: $(dpkg-query -W -f='${Package} ${Version}; depends: ${Depends}' vtkfx-paraview)"
conf="$(ls /usr/lib/x86_64-linux-gnu/paraview-*/paraview.conf 2>/dev/null || true)"
cat >"$work/list.py" <<'PYTHON'
from paraview.simple import *

display = Show(Sphere())
offered = [r for r in display.Representation.Available if r.startswith("vtkfx ")]
print("vtkfx representations:", ", ".join(offered))
assert "vtkfx Toon" in offered and "vtkfx Silhouette" in offered, offered
PYTHON
unset PV_PLUGIN_PATH PV_PLUGIN_CONFIG_FILE
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 # root inside the test's root
for program in pvbatch pvpython; do
  xvfb-run -a "$program" "$work/list.py" >"$work/$program.out" 2>&1 ||
    { cat "$work/$program.out" >>"$log"; fail "$program does not offer the vtkfx representations"; }
  echo "vtkfx package test: $program: $(grep "vtkfx representations" "$work/$program.out")"
done
apt-get remove -y vtkfx-paraview >>"$log" 2>&1 || fail "removing the package failed"
if [ -n "$conf" ]; then
  # the diverted paraview.conf is ParaView's own again
  dpkg -V paraview >>"$log" 2>&1 || fail "after removal, paraview's files differ from its package's"
  dpkg-divert --list | grep -q vtkfx && fail "a diversion is left after removal"
fi
echo "vtkfx package test: removed: ParaView's configuration is its own again"
rm -rf "$work"
