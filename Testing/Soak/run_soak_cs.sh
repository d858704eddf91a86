#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The client-server soak: `mpirun -np <ranks> pvserver` on a free loopback port (no connection
# timeout: the long soak runs for hours) and soak_view.py as its pvpython client, which watches
# every rank's resident memory; the server is stopped however the client ends, and its output
# is shown when the client fails.
# Usage: run_soak_cs.sh <mpirun> <ranks> <pvserver> <pvpython> <PhongShading.so> [soak_view.py options]
set -eu
mpirun=$1 ranks=$2 pvserver=$3 pvpython=$4 plugin=$5
shift 5
here=$(cd "$(dirname "$0")" && pwd)
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
work=$(mktemp -d)
log=$work/pvserver.out
"$mpirun" --allow-run-as-root --oversubscribe -np "$ranks" "$pvserver" --hostname=localhost \
  --server-port="$port" >"$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true; rm -rf "$work"' EXIT
for _ in $(seq 1 150); do
  grep -q "Accepting connection" "$log" && break
  kill -0 $server 2>/dev/null || { cat "$log"; echo "FAIL: pvserver did not start"; exit 1; }
  sleep 0.2
done
status=0
"$pvpython" "$here/soak_view.py" "$plugin" --connect "localhost:$port" "$@" || status=$?
# The server ends when its client disconnects; give it a moment, then the trap stops it.
for _ in $(seq 1 50); do kill -0 $server 2>/dev/null || break; sleep 0.1; done
if [ $status -ne 0 ]; then
  echo "--- pvserver output (last 40 lines) ---"
  tail -40 "$log"
fi
exit $status
