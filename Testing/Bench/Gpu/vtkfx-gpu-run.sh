#!/bin/sh
# vtkfx's GPU bundle (./vtkfx gpu-bundle): run the bench through EGL on this machine's GPU.
#   vtkfx-gpu-run.sh OUT [--check] [benchmark args]
# The bundle holds vtkfx-bench, vtkfx's libraries, the VTK libraries and every library they
# load down to glibc and its loader (Debian 12's), GLVND's loaders (libEGL, libOpenGL, libGLX,
# libGLdispatch, libGL) and the datasets. Only the GPU's own EGL driver comes from this machine
# (NVIDIA's libEGL_nvidia, found through GLVND's vendor files). The bench runs under the
# bundle's loader, so the machine's glibc does not matter.
# Writes into OUT: machine.txt (the card, the driver, the EGL vendors), bench.log and the
# bench's tables, CSV and charts (results.md names the GL renderer of every figure).
# --check: a few cases only (the bundle's test on llvmpipe, ./vtkfx gpu-bundle --check).
set -u
here="$(cd "$(dirname "$0")" && pwd)"
out="${1:?usage: vtkfx-gpu-run.sh OUT [--check] [benchmark args]}"
shift
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
mkdir -p "$out"
lib="$here/lib"
# the machine's libraries after the bundle's: the GPU's EGL and GL driver and its needs
system_libs="/usr/lib/x86_64-linux-gnu:/lib/x86_64-linux-gnu:/usr/lib64:/lib64:/usr/lib"
loader="$lib/ld-linux-x86-64.so.2"

{
  echo "date: $(date -u)"
  echo "host: $(uname -a)"
  command -v nvidia-smi >/dev/null 2>&1 &&
    nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>&1
  echo "EGL vendor files:"
  for d in /usr/share/glvnd/egl_vendor.d /etc/glvnd/egl_vendor.d; do
    [ -d "$d" ] && for f in "$d"/*.json; do [ -f "$f" ] && echo "  $f: $(tr -d '\n ' <"$f")"; done
  done
} >"$out/machine.txt" 2>&1

# GLVND finds the GPU's EGL driver through a vendor file; a machine with NVIDIA's libraries
# but no vendor file (some container images) gets one here
if ! ls /usr/share/glvnd/egl_vendor.d/*.json /etc/glvnd/egl_vendor.d/*.json >/dev/null 2>&1; then
  nv="$(ldconfig -p 2>/dev/null | awk '/libEGL_nvidia.so.0/ {print $NF; exit}')"
  if [ -n "$nv" ]; then
    mkdir -p "$out/egl_vendor.d"
    printf '{"file_format_version":"1.0.0","ICD":{"library_path":"%s"}}\n' "$nv" \
      >"$out/egl_vendor.d/10_nvidia.json"
    export __EGL_VENDOR_LIBRARY_FILENAMES="$out/egl_vendor.d/10_nvidia.json"
    echo "made an EGL vendor file for $nv" >>"$out/machine.txt"
  fi
fi

export VTKFX_HEADLESS=egl VTKFX_DATA_DIR="$here/data"
# 1M spheres as 8x8 glyphs too (1e8 triangles): a GPU draws them
export VTKFX_BENCH_GLYPH_TRIANGLES="${VTKFX_BENCH_GLYPH_TRIANGLES:-1e8}"
# the tables the GPU report needs: silhouette, OIT at 2 to 32 layers, outlines (toon), body
# thickness, impostors against VTK's sphere mapper and glyphs, sphere shadows
filter='^(silhouette sphere|oit (2|8|32) layers 512px|toon |translucent body|spheres |sphere shadows)'
if [ "$check" = 1 ]; then
  filter='^(silhouette sphere/.*/20x20|oit 2 layers 512px|spheres .*/spheres1k/)'
fi
run() {
  "$loader" --library-path "$lib:$system_libs" "$here/bin/vtkfx-bench" "$@"
}
echo "vtkfx gpu: the bench through EGL into $out (the log: $out/bench.log)"
run --output-dir "$out" --benchmark_filter="$filter" --benchmark_min_time=0.2 "$@" \
  >"$out/bench.log" 2>&1
status=$?
grep -m1 "^512x512" "$out/results.md" 2>/dev/null >>"$out/machine.txt"
echo "vtkfx gpu: bench exit status $status"
tail -n 5 "$out/bench.log"
exit $status
