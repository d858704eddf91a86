#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# pvserver under MPI with a pvpython client on this machine's loopback: starts the server on a
# free port, runs the client script against it, and stops the server however the client ends.
# Usage: run_client_server.sh <mpirun> <ranks> <pvserver> <pvpython> <client.py> [args...]
set -eu
mpirun=$1 ranks=$2 pvserver=$3 pvpython=$4 script=$5
shift 5
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# Each rank's ParaView log, rendering messages included, goes to $PHONGSHADING_SERVER_LOG.<rank>
# (pvserver --log), for the client to read; the server's own output to $log.
work=$(mktemp -d)
log=$work/pvserver.out
export PHONGSHADING_SERVER_LOG=$work/rank.log
PARAVIEW_LOG_RENDERING_VERBOSITY=INFO "$mpirun" --allow-run-as-root --oversubscribe -np "$ranks" \
  -x PARAVIEW_LOG_RENDERING_VERBOSITY "$pvserver" --hostname=localhost --server-port="$port" \
  --timeout=5 --log="$PHONGSHADING_SERVER_LOG" >"$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 1 100); do
  grep -q "Accepting connection" "$log" && break
  kill -0 $server 2>/dev/null || { cat "$log"; echo "FAIL: pvserver did not start"; exit 1; }
  sleep 0.2
done
"$pvpython" "$script" "localhost:$port" "$@"
