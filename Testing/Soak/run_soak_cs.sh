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
. "$here/../ParaView/start_pvserver.sh"
start_pvserver "$mpirun" "$ranks" "$pvserver" # no connection timeout: the long soak runs for hours
status=0
"$pvpython" "$here/soak_view.py" "$plugin" --connect "localhost:$port" "$@" || status=$?
# The server ends when its client disconnects; give it a moment, then the trap stops it.
for _ in $(seq 1 50); do kill -0 $server 2>/dev/null || break; sleep 0.1; done
if [ $status -ne 0 ]; then
  echo "--- pvserver output (last 40 lines) ---"
  tail -40 "$log"
fi
exit $status
