#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The paraview GUI starts with the plugin on PV_PLUGIN_PATH, runs a test script (gui_test.py:
# Phong Intensity's colours; gui_view_test.py: the Software Phong view) and exits cleanly.
# Usage: run_gui.sh <paraview> <plugin dir> <script> <work dir>
# The GUI gets settings of its own in the work dir (XDG_CONFIG_HOME): the user's are left alone,
# and ParaView 5.11's modal welcome dialog, which opens as soon as a script lets the event loop
# run, is off.
set -eu
paraview=$1 plugin_dir=$2 script=$3 work=$4
mkdir -p "$work/config/ParaView"
marker="$work/gui_marker.txt"
rm -f "$marker" "$marker.progress"
version=$(dpkg-query -W -f='${Version}' paraview 2>/dev/null | grep -o '^[0-9]*\.[0-9]*\.[0-9]*' || true)
for v in ${version:-5.11.0} 5.11.0; do
  printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n' >"$work/config/ParaView/ParaView$v.ini"
done
export PV_PLUGIN_PATH="$plugin_dir" PHONGSHADING_GUI_MARKER="$marker" XDG_RUNTIME_DIR="$work"
export XDG_CONFIG_HOME="$work/config" PHONGSHADING_SCRIPT_DIR=$(cd "$(dirname "$script")" && pwd)
chmod 700 "$work"
"$paraview" --script="$script" --exit
test -s "$marker" || {
  echo "FAIL: the GUI script did not finish (no $marker; its last steps: $(cat "$marker.progress" 2>/dev/null | tail -3 | tr '\n' ' '))"
  exit 1
}
echo "GUI ran the script: $(cat "$marker")"
grep -q "^points [1-9]" "$marker"
grep -q "^PASS$" "$marker"
