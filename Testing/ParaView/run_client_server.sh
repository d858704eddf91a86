#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# pvserver under MPI with a pvpython client on this machine's loopback: starts the server on a
# free port, runs the client script against it, and stops the server however the client ends.
# Usage: run_client_server.sh <mpirun> <ranks> <pvserver> <pvpython> <client.py> [args...]
set -eu
mpirun=$1 ranks=$2 pvserver=$3 pvpython=$4 script=$5
shift 5
. "$(cd "$(dirname "$0")" && pwd)/start_pvserver.sh"
# Each rank's ParaView log, rendering messages included, goes to $PHONGSHADING_SERVER_LOG.<rank>
# (pvserver --log), for the client to read; the server's own output to $log.
work=$(mktemp -d)
export PHONGSHADING_SERVER_LOG=$work/rank.log
mpirun_options=(-x PARAVIEW_LOG_RENDERING_VERBOSITY=INFO)
pvserver_options=(--timeout=5 --log="$PHONGSHADING_SERVER_LOG")
start_pvserver "$mpirun" "$ranks" "$pvserver"
"$pvpython" "$script" "localhost:$port" "$@"
