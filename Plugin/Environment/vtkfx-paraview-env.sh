#!/usr/bin/env bash
# The ParaView environment: a Debian root with Debian's ParaView and its development files
# (Debian 12 bookworm: ParaView 5.11; VTKFX_PARAVIEW_DEBIAN=13, trixie: ParaView 5.13), and no
# libvtk9-dev (python3-paraview conflicts with python3-vtk9, so one
# system cannot hold both stacks; a ParaView user's machine has ParaView alone).
#   vtkfx-paraview-env.sh setup          make the root (a no-op when it is ready)
#   vtkfx-paraview-env.sh run CMD...     run CMD inside it, on its own Xvfb, with the checkout,
#                                        the build folder and /tmp at the same paths
# Made with debootstrap from the host's Debian mirror; kept between runs in
# VTKFX_PARAVIEW_ROOT (default $VTKFX_DEBIAN_ROOT_DIR/paraview-CODENAME, the folder of every
# vtkfx root: /var/cache/vtkfx unless set). A failed setup leaves an
# earlier root as it was: the new one is made beside it and moved into place when complete.
set -euo pipefail
# debootstrap, unshare and chroot need root: through sudo for another user
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1; then
  exec sudo --preserve-env "$0" "$@"
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
number="${VTKFX_PARAVIEW_DEBIAN:-12}"
release="$("$here/Testing/Support/vtkfx-debian-root.sh" release "$number")" || exit 2
root="${VTKFX_PARAVIEW_ROOT:-${VTKFX_DEBIAN_ROOT_DIR:-/var/cache/vtkfx}/paraview-$release}"
build="${VTKFX_BUILD_DIR:-$here/build}"
# the plugin's build: build/paraview (Debian 12), build/paraview-debian-13
plugin_build="${VTKFX_PARAVIEW_BUILD_DIR:-$build/paraview}"
log="${VTKFX_PARAVIEW_LOG:-$build/paraview-setup.log}"

# What the plugin builds and runs with. The ParaView components the plugin asks for need no
# Qt development files, but their VTK modules' own dependencies' (X11, GL, GLEW, double-conversion,
# the image and compression libraries, ...): paraview-dev's CMake files look for them.
# paraview (the GUI) is there for the documentation's screenshot; OpenImageIO for the texture
# effects' image files (vtkFXImageReader).
packages=(paraview paraview-dev python3-paraview openmpi-bin libopenmpi-dev cmake g++ make
  xvfb xauth python3-numpy ccache libx11-dev libgl-dev libxt-dev libglew-dev
  libdouble-conversion-dev liblz4-dev liblzma-dev zlib1g-dev libexpat1-dev libfreetype-dev
  libpng-dev libjpeg-dev libtiff-dev libxml2-dev libeigen3-dev libutfcpp-dev libgl2ps-dev
  libopenimageio-dev)
# ParaView 5.13's VTK::Python names Python3::Module, which needs Python's headers
[ "$release" = bookworm ] || packages+=(python3-dev)
# The stamp names what the root holds: a changed list makes a new root.
stamp_text="vtkfx paraview root 1: ${packages[*]}"
# making and entering roots (Testing/Support/vtkfx-debian-root.sh), with the checkout and the
# build folder at the host's paths
root_tool="$here/Testing/Support/vtkfx-debian-root.sh"
export VTKFX_ROOT_BINDS="$here:$build" VTKFX_ROOT_LOG="$log"

fail() {
  echo "vtkfx paraview: $*" >&2
  exit 1
}

ready() {
  "$root_tool" ready "$root" "$stamp_text"
}

inside() {
  "$root_tool" run "$@"
}

# The expat workaround (vtkfx-expat-reparse.c says why), in every process of the root through
# /etc/ld.so.preload; remade when its source changes, without remaking the root.
shim_source="$here/Plugin/Environment/vtkfx-expat-reparse.c"
shim_ready() {
  [ -f "$root/usr/local/lib/vtkfx-expat-reparse.stamp" ] &&
    [ "$(cat "$root/usr/local/lib/vtkfx-expat-reparse.stamp")" = "$(sha256sum <"$shim_source")" ]
}

make_shim() {
  local r="$1"
  inside "$r" gcc -shared -fPIC -O2 -Wall -o /usr/local/lib/vtkfx-expat-reparse.so.new \
    "$shim_source" -ldl || fail "building the expat workaround failed"
  mv "$r/usr/local/lib/vtkfx-expat-reparse.so.new" "$r/usr/local/lib/vtkfx-expat-reparse.so"
  echo /usr/local/lib/vtkfx-expat-reparse.so >"$r/etc/ld.so.preload"
  sha256sum <"$shim_source" >"$r/usr/local/lib/vtkfx-expat-reparse.stamp"
}

# Debian 13's python3-paraview installs VTK's and ParaView's Python modules (vtkmodules/,
# paraview/) as NAME.cpython-313-x86_64-linux-gnu.so while ParaView 5.13's CMake package
# names NAME.so, so
# find_package(ParaView) stops ("The imported target VTK::vtkCommonCorePython references the
# file ... but this file does not exist"): the root gets NAME.so beside each, as a link.
# (Debian 12's ParaView 5.11 names them as installed.) Documentation/paraview.md says so.
python_module_links() {
  local packages="$root/usr/lib/python3/dist-packages" f base
  [ -d "$packages/vtkmodules" ] || return 0
  while IFS= read -r f; do
    base="${f%%.cpython-*}.so"
    [ -e "$base" ] || ln -s "$(basename "$f")" "$base"
  done < <(find "$packages/vtkmodules" "$packages/paraview" -name '*.cpython-3*-x86_64-linux-gnu.so' 2>/dev/null)
}

setup() {
  if ! ready; then
    mkdir -p "$(dirname "$log")"
    echo "vtkfx paraview: the ParaView environment of Debian $number (about 5 minutes the first time)"
    "$root_tool" make "$root" "$release" "$stamp_text" "${packages[@]}" || exit 1
  fi
  shim_ready || make_shim "$root"
  python_module_links
}

run() {
  ready && shim_ready || fail "the ParaView environment is not made: run ./vtkfx paraview setup"
  (($#)) || fail "run needs a command"
  # its own X server on a free display (Xvfb from the root's xvfb), the plugin on
  # PV_PLUGIN_PATH, mpirun allowed as root, the caller's working folder
  # what passes from the caller: ccache's switch and the tests' rebaseline request
  local passed=() v
  for v in CCACHE_DISABLE VTKFX_REBASELINE; do
    [ -n "${!v:-}" ] && passed+=("$v=${!v}")
  done
  # lib/paraview-X.Y/plugins/vtkfxParaView, X.Y that ParaView's
  local plugin_dir="${VTKFX_PARAVIEW_PLUGIN_DIR:-}"
  if [ -z "$plugin_dir" ]; then
    plugin_dir="$(ls -d "$plugin_build"/lib/paraview-*/plugins/vtkfxParaView 2>/dev/null | head -n 1 || true)"
    plugin_dir="${plugin_dir:-$plugin_build/lib/paraview/plugins/vtkfxParaView}"
  fi
  inside "$root" /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin HOME=/root LANG=C.UTF-8 \
    PV_PLUGIN_PATH="$plugin_dir" OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
    OMPI_MCA_rmaps_base_oversubscribe=1 VTKFX_SOURCE_DIR="$here" VTKFX_BUILD_DIR="$build" \
    "${passed[@]}" \
    /bin/bash "$here/Testing/Support/vtkfx-xvfb-run.sh" "$PWD" "$@"
}

action="${1:-}"
[ $# -gt 0 ] && shift
case "$action" in
  setup) setup ;;
  run) run "$@" ;;
  root) echo "$root" ;;
  *)
    echo "usage: vtkfx-paraview-env.sh setup | run CMD... | root" >&2
    exit 2
    ;;
esac
