#!/bin/sh
# The test suite's own X server: an Xvfb on a free display number (never the
# user's DISPLAY), started and stopped by ctest fixtures (Testing/CMakeLists.txt).
#   vtkfx-xvfb.sh start STATE    start Xvfb; STATE holds "DISPLAY PID" once it is ready
#                                (-noreset; VTKFX_XVFB_RESET=1: without, as xvfb-run's server)
#   vtkfx-xvfb.sh stop STATE     stop it
#   vtkfx-xvfb.sh run STATE CMD  run CMD with DISPLAY set to that server; without
#                                STATE (gtest's test listing at ctest start), with no DISPLAY
set -eu
action="$1"
state="$2"
shift 2
case "$action" in
  start)
    command -v Xvfb >/dev/null 2>&1 || { echo "Xvfb is missing (Debian package xvfb; ./vtkfx setup installs it)" >&2; exit 1; }
    rm -f "$state" "$state.display"
    # 4224x4224: the 4096x4096 viewport tests need a screen that holds the window.
    noreset=-noreset
    [ "${VTKFX_XVFB_RESET:-0}" = 1 ] && noreset=""
    setsid Xvfb -displayfd 3 -screen 0 4224x4224x24 -nolisten tcp $noreset \
      3>"$state.display" >"$state.log" 2>&1 </dev/null &
    pid=$!
    i=0
    while [ ! -s "$state.display" ]; do
      i=$((i + 1))
      if [ "$i" -gt 200 ] || ! kill -0 "$pid" 2>/dev/null; then
        echo "Xvfb did not start; its log:" >&2
        cat "$state.log" >&2
        kill "$pid" 2>/dev/null || true
        exit 1
      fi
      sleep 0.1
    done
    echo ":$(tr -d '\n' <"$state.display") $pid" >"$state"
    echo "Xvfb on $(cut -d' ' -f1 "$state") (pid $pid)"
    ;;
  stop)
    [ -f "$state" ] || exit 0
    pid="$(cut -d' ' -f2 "$state")"
    kill "$pid" 2>/dev/null || true
    rm -f "$state" "$state.display"
    ;;
  run)
    if [ -f "$state" ]; then
      DISPLAY="$(cut -d' ' -f1 "$state")"
      export DISPLAY
    else
      unset DISPLAY
    fi
    export XAUTHORITY=/dev/null # the server runs without access control files
    # Qt wants a private runtime folder
    XDG_RUNTIME_DIR="${state}.runtime"
    mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
    export XDG_RUNTIME_DIR
    exec "$@"
    ;;
  *)
    echo "usage: vtkfx-xvfb.sh start|stop|run STATE [CMD...]" >&2
    exit 2
    ;;
esac
