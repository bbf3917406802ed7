#!/usr/bin/env bash
# Compiles vtkfx's modules against the VTK in VTK_DIR (a configured build tree or an install):
# each source alone, every error reported (make -k). Documentation/platforms.md#newer-vtk.
#   Testing/NewerVTK/compile.sh VTK_DIR [WORK [run]]
# run: against a VTK whose libraries are built, also links vtkfx-newer-vtk-run (Parameters and
# Effects) and runs it: every effect drawn in that VTK's own off-screen window.
set -uo pipefail
vtk_dir="$1"
work="${2:-/tmp/vtkfx-newer-vtk}"
run="${3:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work"
cmake -S "$here" -B "$work" -DVTK_DIR="$vtk_dir" -DVTKFX_NEWER_VTK_RUN="$([ "$run" = run ] && echo ON || echo OFF)" \
  >"$work.configure.log" 2>&1 || { tail -n 30 "$work.configure.log"; exit 1; }
make -C "$work" -k -j "$(nproc)" >"$work.log" 2>&1
rc=$?
grep -E "error:" "$work.log" | sed "s|^$here/../../||" | sort | uniq -c | sort -rn
echo "compile.sh: make exit $rc; the log: $work.log"
if [ "$run" = run ] && [ -x "$work/vtkfx-newer-vtk-run" ]; then
  "$work/vtkfx-newer-vtk-run" # VTK 9.4+ draws without a display (EGL); 9.1 to 9.3 need X
  exit $?
fi
exit $rc
