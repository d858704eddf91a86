#!/usr/bin/env bash
# The paraview GUI starts with the plugin on PV_PLUGIN_PATH, applies Phong Intensity from a
# script (its default display shows the computed colours exactly: screenshots checked) and exits
# cleanly. Usage: run_gui.sh <paraview> <plugin dir> <gui_test.py> <work dir>
set -eu
paraview=$1 plugin_dir=$2 script=$3 work=$4
mkdir -p "$work"
marker="$work/gui_marker.txt"
rm -f "$marker"
export PV_PLUGIN_PATH="$plugin_dir" PHONGSHADING_GUI_MARKER="$marker" XDG_RUNTIME_DIR="$work"
"$paraview" --script="$script" --exit
test -s "$marker" || { echo "FAIL: the GUI script did not run (no $marker)"; exit 1; }
echo "GUI ran the script: $(cat "$marker")"
grep -q "^points [1-9]" "$marker"
grep -q "^PASS$" "$marker"
