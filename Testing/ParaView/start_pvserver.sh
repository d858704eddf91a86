# SPDX-License-Identifier: BSD-3-Clause
# Sourced by the client-server scripts (run_client_server.sh, Testing/Soak/run_soak_cs.sh):
#   start_pvserver <mpirun> <ranks> <pvserver>
# starts `mpirun -np <ranks> pvserver` on a free loopback port in the background and returns
# once it accepts connections; the caller's arrays mpirun_options and pvserver_options (if set)
# are added to each command. It sets port, work (a scratch folder, made unless the caller set
# it), log (the server's own output, in work) and server (its PID); an EXIT trap stops the
# server and removes work however the caller ends.
start_pvserver() {
  local mpirun=$1 ranks=$2 pvserver=$3
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  work=${work:-$(mktemp -d)}
  log=$work/pvserver.out
  "$mpirun" --allow-run-as-root --oversubscribe -np "$ranks" \
    ${mpirun_options[@]+"${mpirun_options[@]}"} "$pvserver" --hostname=localhost \
    --server-port="$port" ${pvserver_options[@]+"${pvserver_options[@]}"} >"$log" 2>&1 &
  server=$!
  trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true; rm -rf "$work"' EXIT
  for _ in $(seq 1 150); do
    grep -q "Accepting connection" "$log" && return 0
    kill -0 $server 2>/dev/null || { cat "$log"; echo "FAIL: pvserver did not start"; exit 1; }
    sleep 0.2
  done
  cat "$log"
  echo "FAIL: pvserver did not accept connections within 30 s"
  exit 1
}
