#!/bin/bash
# vtkfx_paraview_client_server.sh RENDER_SCRIPT ARGS...: in the ParaView environment, a two-rank
# pvserver (mpirun -np 2) on a free loopback port, and RENDER_SCRIPT run by a pvpython client
# connected to it with ARGS (--connect added). Both load the plugin from PV_PLUGIN_PATH. The
# server is stopped however the client ends; the client's status is returned.
set -eu
script="$1"
shift
port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
log="$(mktemp "${TMPDIR:-/tmp}/vtkfx-pvserver.XXXXXX")"
timeout 300 mpirun -np 2 pvserver --server-port="$port" >"$log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; rm -f "$log"' EXIT
for _ in $(seq 1 600); do
  grep -q "Accepting connection" "$log" && break
  if ! kill -0 "$server" 2>/dev/null; then
    echo "vtkfx: pvserver ended before it accepted a connection; its output:" >&2
    cat "$log" >&2
    exit 1
  fi
  sleep 0.1
done
grep -q "Accepting connection" "$log" || { echo "vtkfx: pvserver did not listen on $port" >&2; exit 1; }
timeout 240 pvpython "$script" --connect "127.0.0.1:$port" "$@" # the root has no /etc/hosts
