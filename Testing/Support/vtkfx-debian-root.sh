#!/usr/bin/env bash
# Debian roots made with debootstrap from the host's mirror: the ParaView environments
# (Plugin/Environment/vtkfx-paraview-env.sh) and the other Debian releases the suite runs on
# (./vtkfx test --debian N). One place for making a root and for entering it.
#   vtkfx-debian-root.sh make ROOT RELEASE STAMP PACKAGE...
#       make ROOT (a Debian RELEASE, e.g. trixie) holding PACKAGE...; a no-op when ROOT's stamp
#       (/etc/vtkfx-root-stamp) reads STAMP, so a changed package list makes a new root. A failed
#       make leaves an earlier root as it was: the new one is made beside it and moved into
#       place when complete. The log: $VTKFX_ROOT_LOG (default /tmp/vtkfx-root.log).
#   vtkfx-debian-root.sh ready ROOT STAMP     exit 0 when ROOT is made and reads STAMP
#   vtkfx-debian-root.sh run ROOT CMD...
#       CMD in ROOT, in a private mount namespace (the mounts vanish with it), with proc, sys,
#       dev, the folders in $VTKFX_ROOT_BINDS (colon-separated) and ${TMPDIR:-/tmp} at the
#       host's paths
#   vtkfx-debian-root.sh release N            the code name of Debian N (12, 13, 14)
set -euo pipefail
# debootstrap, unshare and chroot need root: through sudo for another user
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1; then
  exec sudo --preserve-env "$0" "$@"
fi
log="${VTKFX_ROOT_LOG:-/tmp/vtkfx-root.log}"

fail() {
  echo "vtkfx root: $*" >&2
  exit 1
}

release_name() {
  case "$1" in
    12 | bookworm) echo bookworm ;;
    13 | trixie) echo trixie ;;
    # testing (VTK 9.6, Mesa 26 without OSMesa): Testing/NewerVTK only, kept out of CI, since it moves
    14 | forky) echo forky ;;
    *) fail "no Debian release '$1' (valid: 12, 13, 14)" ;;
  esac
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
  [ -f "$1/etc/vtkfx-root-stamp" ] && [ "$(cat "$1/etc/vtkfx-root-stamp")" = "$2" ]
}

host_packages() {
  # debootstrap is the host's only need
  command -v debootstrap >/dev/null 2>&1 && return 0
  env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 update >>"$log" 2>&1 &&
    env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 install -y \
      --no-install-recommends debootstrap >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "installing debootstrap failed (log: $log)"; }
}

inside() {
  local r="$1"
  shift
  local binds=("${TMPDIR:-/tmp}") b
  IFS=: read -r -a extra <<<"${VTKFX_ROOT_BINDS:-}"
  for b in "${extra[@]}"; do [ -n "$b" ] && binds+=("$b"); done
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

make_root() {
  local root="$1" release="$2" stamp="$3"
  shift 3
  ready "$root" "$stamp" && return 0
  [ "$(id -u)" -eq 0 ] || fail "making $root needs root or sudo (debootstrap and chroot)"
  mkdir -p "$(dirname "$log")" "$(dirname "$root")"
  : >"$log"
  host_packages
  local mirror new="$root.new"
  mirror="$(host_mirror)"
  echo "vtkfx root: making a Debian $release root in $root"
  echo "vtkfx root: (a few minutes and about 1 GB from $mirror; the log is $log)"
  rm -rf "$new"
  # Debian 12's debootstrap has no script for releases after it (forky): they are made as sid
  local script=()
  [ -e "/usr/share/debootstrap/scripts/$release" ] || script=(/usr/share/debootstrap/scripts/sid)
  debootstrap --variant=minbase "$release" "$new" "$mirror" "${script[@]}" >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "debootstrap failed (log: $log)"; }
  local security="${mirror%/debian}/debian-security"
  if [ "$release" = forky ]; then
    # testing: one suite (its -updates and -security go stale), and a mirror's snapshot of it
    # may be past its Release file's Valid-Until date (this machine's was, by 48 days)
    echo "deb $mirror $release main" >"$new/etc/apt/sources.list"
    echo 'Acquire::Check-Valid-Until "false";' >"$new/etc/apt/apt.conf.d/90vtkfx-testing"
  else
    cat >"$new/etc/apt/sources.list" <<SOURCES
deb $mirror $release main
deb $mirror $release-updates main
deb $security $release-security main
SOURCES
  fi
  cp /etc/resolv.conf "$new/etc/resolv.conf"
  # /proc is mounted while packages install: openjdk's scripts (libvtk9-dev pulls Java) need it
  VTKFX_ROOT_BINDS="" inside "$new" env DEBIAN_FRONTEND=noninteractive apt-get \
    -o DPkg::Lock::Timeout=300 update >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "apt-get update inside the root failed (log: $log)"; }
  VTKFX_ROOT_BINDS="" inside "$new" env DEBIAN_FRONTEND=noninteractive apt-get install -y \
    --no-install-recommends "$@" >>"$log" 2>&1 ||
    { tail -n 20 "$log" >&2; fail "installing packages inside the root failed (log: $log)"; }
  VTKFX_ROOT_BINDS="" inside "$new" apt-get clean >>"$log" 2>&1
  # Xvfb's socket folder (a fresh /tmp bound from the host may lack it)
  mkdir -p "$new/tmp/.X11-unix" && chmod 1777 "$new/tmp/.X11-unix"
  echo "$stamp" >"$new/etc/vtkfx-root-stamp"
  # the old root goes only once the new one is whole
  rm -rf "$root.old"
  [ -d "$root" ] && mv "$root" "$root.old"
  mv "$new" "$root"
  rm -rf "$root.old"
  echo "vtkfx root: $root ready"
}

action="${1:-}"
[ $# -gt 0 ] && shift
case "$action" in
  make)
    (($# >= 4)) || fail "make ROOT RELEASE STAMP PACKAGE..."
    make_root "$1" "$(release_name "$2")" "$3" "${@:4}"
    ;;
  ready) (($# == 2)) || fail "ready ROOT STAMP"; ready "$1" "$2" ;;
  run)
    (($# >= 2)) || fail "run ROOT CMD..."
    [ -d "$1/etc" ] || fail "no root at $1"
    inside "$@"
    ;;
  release) (($# == 1)) || fail "release N"; release_name "$1" ;;
  *)
    echo "usage: vtkfx-debian-root.sh make ROOT RELEASE STAMP PACKAGE... | ready ROOT STAMP |" \
      "run ROOT CMD... | release N" >&2
    exit 2
    ;;
esac
