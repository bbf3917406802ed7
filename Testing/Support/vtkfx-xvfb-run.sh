#!/bin/bash
# vtkfx-xvfb-run.sh DIR CMD...: run CMD in DIR on an Xvfb of its own (vtkfx-xvfb.sh), stopped
# when CMD ends however it ends; CMD's exit status is returned.
set -eu
cd "$1"
shift
support="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
state="$(mktemp -d "${TMPDIR:-/tmp}/vtkfx-xvfb.XXXXXX")/state"
trap '"$support/vtkfx-xvfb.sh" stop "$state"; rm -rf "$(dirname "$state")"' EXIT
"$support/vtkfx-xvfb.sh" start "$state" >/dev/null
status=0
"$support/vtkfx-xvfb.sh" run "$state" "$@" || status=$?
exit "$status"
