#!/usr/bin/env bash
# The ParaView environment: a Debian bookworm root with Debian's ParaView 5.11 and its
# development files, and no libvtk9-dev (python3-paraview conflicts with python3-vtk9, so one
# system cannot hold both stacks; a ParaView user's machine has ParaView alone).
#   vtkfx-paraview-env.sh setup          make the root (a no-op when it is ready)
#   vtkfx-paraview-env.sh run CMD...     run CMD inside it, on its own Xvfb, with the checkout,
#                                        the build folder and /tmp at the same paths
# Made with debootstrap from the host's Debian mirror; kept between runs in
# VTKFX_PARAVIEW_ROOT (default /var/cache/vtkfx/paraview-bookworm). A failed setup leaves an
# earlier root as it was: the new one is made beside it and moved into place when complete.
set -euo pipefail
# debootstrap, unshare and chroot need root: through sudo for another user
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1; then
  exec sudo --preserve-env "$0" "$@"
fi
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
root="${VTKFX_PARAVIEW_ROOT:-/var/cache/vtkfx/paraview-bookworm}"
build="${VTKFX_BUILD_DIR:-$here/build}"
log="${VTKFX_PARAVIEW_LOG:-$build/paraview-setup.log}"

# What the plugin builds and runs with. The ParaView components the plugin asks for need no
# Qt development files, but their VTK modules' own dependencies' (X11, GL, GLEW, double-conversion,
# the image and compression libraries, ...): paraview-dev's CMake files look for them.
# paraview (the GUI) is there for the documentation's screenshot.
packages=(paraview paraview-dev python3-paraview openmpi-bin libopenmpi-dev cmake g++ make
  xvfb xauth python3-numpy ccache libx11-dev libgl-dev libxt-dev libglew-dev
  libdouble-conversion-dev liblz4-dev liblzma-dev zlib1g-dev libexpat1-dev libfreetype-dev
  libpng-dev libjpeg-dev libtiff-dev libxml2-dev libeigen3-dev libutfcpp-dev libgl2ps-dev)
# The stamp names what the root holds: a changed list makes a new root.
stamp_text="vtkfx paraview root 1: ${packages[*]}"

fail() {
  echo "vtkfx paraview: $*" >&2
  exit 1
}

host_mirror() {
  # the first Debian archive the host's apt uses (deb822 or one-line sources)
  local uri
  uri="$(grep -h '^URIs:' /etc/apt/sources.list.d/*.sources 2>/dev/null |
    awk '{print $2}' | grep -v security | head -n 1 || true)"
  [ -n "$uri" ] || uri="$(grep -h '^deb ' /etc/apt/sources.list 2>/dev/null |
    awk '{print $2}' | grep -v security | head -n 1 || true)"
  echo "${uri:-http://deb.debian.org/debian}"
}

ready() {
  [ -f "$root/etc/vtkfx-paraview-stamp" ] && [ "$(cat "$root/etc/vtkfx-paraview-stamp")" = "$stamp_text" ]
}

host_packages() {
  # debootstrap is the host's only need
  command -v debootstrap >/dev/null 2>&1 && return 0
  env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 update >>"$log" 2>&1 &&
    env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 install -y \
      --no-install-recommends debootstrap >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "installing debootstrap failed (log: $log)"; }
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

setup() {
  if ready; then
    shim_ready || make_shim "$root"
    return 0
  fi
  [ "$(id -u)" -eq 0 ] || fail "making the ParaView root needs root or sudo (debootstrap and chroot)"
  mkdir -p "$(dirname "$log")" "$(dirname "$root")"
  : >"$log"
  host_packages
  local mirror new="$root.new"
  mirror="$(host_mirror)"
  echo "vtkfx paraview: making a Debian bookworm root with ParaView 5.11 in $root"
  echo "vtkfx paraview: (about 5 minutes and 500 MB from $mirror; the log is $log)"
  rm -rf "$new"
  debootstrap --variant=minbase bookworm "$new" "$mirror" >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "debootstrap failed (log: $log)"; }
  local security="${mirror%/debian}/debian-security"
  cat >"$new/etc/apt/sources.list" <<SOURCES
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
SOURCES
  cp /etc/resolv.conf "$new/etc/resolv.conf"
  inside "$new" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 update \
    >>"$log" 2>&1 || { tail -n 20 "$log" >&2; fail "apt-get update inside the root failed (log: $log)"; }
  inside "$new" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    "${packages[@]}" >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "installing ParaView inside the root failed (log: $log)"; }
  inside "$new" apt-get clean >>"$log" 2>&1
  make_shim "$new"
  echo "$stamp_text" >"$new/etc/vtkfx-paraview-stamp"
  # the old root goes only once the new one is whole
  rm -rf "$root.old"
  [ -d "$root" ] && mv "$root" "$root.old"
  mv "$new" "$root"
  rm -rf "$root.old"
  echo "vtkfx paraview: ready"
}

# inside ROOT CMD...: CMD in ROOT, in a private mount namespace (the mounts vanish with it),
# with proc, sys, dev, the checkout, the build folder and /tmp at the host's paths
inside() {
  local r="$1"
  shift
  local binds=("$here" "$build" "${TMPDIR:-/tmp}")
  unshare --mount --propagation private -- /bin/bash -c '
    set -e
    r="$1"; shift
    n="$1"; shift
    mount -t proc proc "$r/proc"
    mount --rbind /sys "$r/sys"
    mount --rbind /dev "$r/dev"
    for ((i = 0; i < n; i++)); do
      mkdir -p "$r$1" "$1"
      mount --bind "$1" "$r$1"
      shift
    done
    exec chroot "$r" "$@"' inside "$r" "${#binds[@]}" "${binds[@]}" "$@"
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
  local plugin_dir="${VTKFX_PARAVIEW_PLUGIN_DIR:-$build/paraview/lib/paraview-5.11/plugins/vtkfxParaView}"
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
