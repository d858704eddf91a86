#!/usr/bin/env bash
# The install as a user gets it, away from the build tree (no PYTHONPATH, LD_LIBRARY_PATH or
# PV_PLUGIN_PATH into it):
#   tree  cmake --install into a temporary prefix;
#   deb   cpack -G DEB, dpkg-deb --info, dpkg-deb -x into a temporary root, lintian.
# Then, in the prefix or the extracted /usr: phongshade starts and runs (relative run path),
# Debian's /usr/bin/python3 imports phongshading from the installed site-packages, pvpython and
# the paraview GUI load the installed plugin (its default display shows PhongColor exactly),
# and Examples/Consumer configures against the installed CMake package, builds and runs.
# Usage: check_install.sh tree|deb <build dir> <source dir> <work dir>   (needs X: xvfb-run)
# The CTest tests install.tree / install.deb pass the build's settings in the environment.
set -euo pipefail
mode=$1 build=$2 src=$3 work=$4
: "${CMAKE:=cmake}" "${CPACK:=cpack}" "${USE_PARAVIEW:=OFF}" "${WRAP_PYTHON:=OFF}"
: "${LIBDIR:=lib}" "${PYTHON_DIR:=}" "${PLUGIN_DIR:=}" "${PVPYTHON:=}" "${PARAVIEW:=}"
: "${VTK_DIR:=}" "${CXX_FLAGS:=}" "${BUILD_TYPE:=Release}"
unset PYTHONPATH LD_LIBRARY_PATH PV_PLUGIN_PATH
export ASAN_OPTIONS=detect_leaks=0 # a sanitized build: Mesa keeps its allocations until exit
# Every program the checks start gets 5 minutes: a hang fails the step instead of the suite.
limit() { timeout --kill-after=10 300 "$@"; }
on() { case "${1^^}" in ON | 1 | TRUE | YES) return 0 ;; *) return 1 ;; esac; }
step() { echo; echo "== $*"; }
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"
mkdir -p "$work"

# The project's libraries a binary loads must come from $1 (the installed tree), none missing.
check_links() {
  local prefix=$1 file=$2 deps
  deps=$(ldd "$file")
  if grep -q "not found" <<<"$deps"; then fail "$file: $(grep 'not found' <<<"$deps")"; fi
  if grep "phongshading" <<<"$deps" | grep -v -q -F "$prefix/"; then
    fail "$file loads PhongShading libraries from outside $prefix: $(grep phongshading <<<"$deps")"
  fi
  grep "phongshading" <<<"$deps" | sed 's/^[[:space:]]*/  /'
}

# Everything a user runs from an installed tree: $1 the prefix, $2 its Python folder, $3 the
# plugin's folder (both relative to the prefix), $4 a label.
check_prefix() {
  local prefix=$1 python_dir=$2 plugin_dir=$3 label=$4
  step "$label: phongshade from $prefix/bin"
  check_links "$prefix" "$prefix/bin/phongshade"
  limit "$prefix/bin/phongshade" --help >/dev/null || fail "phongshade --help"
  if [[ "$CXX_FLAGS" != *sanitize* ]]; then # the report itself, on a tiny sweep
    limit "$prefix/bin/phongshade" --segments 8 --methods pass_phong --size 96x60 --repetitions 1 \
      -o "$work/report-$label" >/dev/null || fail "phongshade report"
    test -s "$work/report-$label/report.md" || fail "phongshade wrote no report.md"
    echo "  report: $work/report-$label/report.md"
  fi

  if on "$WRAP_PYTHON"; then
    step "$label: /usr/bin/python3 imports phongshading from $prefix/$python_dir"
    PYTHONPATH="$prefix/$python_dir" limit /usr/bin/python3 - "$prefix" <<'PY' || fail "python package"
import os, sys
import phongshading
from phongshading import vtkPhongIntensityFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
where = os.path.realpath(phongshading.__file__)
assert where.startswith(os.path.realpath(sys.argv[1]) + "/"), where
sphere = vtkSphereSource()
f = vtkPhongIntensityFilter()
f.SetInputConnection(sphere.GetOutputPort())
f.Update()
colors = f.GetOutput().GetCellData().GetArray("PhongColor")
assert colors is not None and colors.GetNumberOfTuples() == 96, colors
print("  phongshading from", os.path.dirname(where), "- PhongColor red", colors.GetRange(0))
PY
    for m in "$prefix/$python_dir"/phongshading/*.so; do check_links "$prefix" "$m"; done
  fi

  if on "$USE_PARAVIEW"; then
    local plugin="$prefix/$plugin_dir/PhongShading.so"
    step "$label: pvpython loads $plugin"
    test -f "$plugin" || fail "no plugin at $plugin"
    check_links "$prefix" "$plugin"
    cat >"$work/pvpython_plugin.py" <<'PY'
import sys
from paraview.simple import *  # noqa: F403
LoadPlugin(sys.argv[1], ns=globals())
shade = PhongIntensity(Input=Sphere(), ShadingMode="Gouraud")
shade.UpdatePipeline()
assert "PhongColor" in shade.PointData.keys(), shade.PointData.keys()
print("  PhongIntensity from the installed plugin: PhongColor", shade.PointData["PhongColor"].GetRange())
PY
    limit "$PVPYTHON" "$work/pvpython_plugin.py" "$plugin" || fail "pvpython with the installed plugin"
    if [ -n "$PARAVIEW" ]; then
      step "$label: the paraview GUI with PV_PLUGIN_PATH=$prefix/$plugin_dir"
      limit "$src/Testing/ParaView/run_gui.sh" "$PARAVIEW" "$prefix/$plugin_dir" \
        "$src/Testing/ParaView/gui_test.py" "$work/gui-$label" 2>&1 | grep -v QStandardPaths ||
        fail "the GUI with the installed plugin"
    fi
  fi

  step "$label: Examples/Consumer against the installed CMake package"
  local consumer="$work/consumer-$label" args=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE="$BUILD_TYPE")
  if ! on "$USE_PARAVIEW" && [ -n "$VTK_DIR" ]; then args+=(-DVTK_DIR="$VTK_DIR"); fi
  if [ -n "$CXX_FLAGS" ]; then args+=(-DCMAKE_CXX_FLAGS="$CXX_FLAGS"); fi
  "$CMAKE" -S "$src/Examples/Consumer" -B "$consumer" "${args[@]}" >"$consumer.log" 2>&1 ||
    { cat "$consumer.log"; fail "the consumer does not configure"; }
  grep -F -e "PhongShading_DIR:PATH=" "$consumer/CMakeCache.txt" | sed 's/^/  /'
  grep -q -F "PhongShading_DIR:PATH=$prefix/" "$consumer/CMakeCache.txt" ||
    fail "the consumer did not find the installed package"
  "$CMAKE" --build "$consumer" -j 2 >>"$consumer.log" 2>&1 ||
    { cat "$consumer.log"; fail "the consumer does not build"; }
  check_links "$prefix" "$consumer/shade_sphere"
  local out
  out=$(limit "$consumer/shade_sphere" 2>&1) || { echo "$out"; fail "the consumer failed"; }
  sed 's/^/  /' <<<"$out"
}

case "$mode" in
  tree)
    step "cmake --install $build --prefix $work/prefix"
    "$CMAKE" --install "$build" --prefix "$work/prefix" >"$work/install.log" ||
      { cat "$work/install.log"; fail "cmake --install"; }
    for f in PhongShadingConfig.cmake PhongShadingConfigVersion.cmake PhongShading-targets.cmake; do
      test -f "$work/prefix/$LIBDIR/cmake/PhongShading/$f" || fail "no $f installed"
    done
    check_prefix "$work/prefix" "$PYTHON_DIR" "$PLUGIN_DIR" tree
    ;;
  deb)
    step "cpack -G DEB"
    # The build is done: cpack only runs its install scripts. (By default it first builds the
    # "preinstall" target, which would relink libraries while other tests load them; the Ninja
    # generator has no such target, so naming it here skips that step.)
    (cd "$work" && "$CPACK" -G DEB -C "$BUILD_TYPE" --config "$build/CPackConfig.cmake" \
      -B "$work/package" -D CPACK_CMAKE_GENERATOR=Ninja) >"$work/cpack.log" 2>&1 ||
      { cat "$work/cpack.log"; fail "cpack"; }
    if grep -q "Run preinstall" "$work/cpack.log"; then fail "cpack built the project"; fi
    version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
    deb="$work/package/phongshading_${version}_amd64.deb"
    test -f "$deb" || { ls "$work/package"; fail "no $deb"; }
    step "dpkg-deb --info $(basename "$deb")"
    dpkg-deb --info "$deb" | sed 's/^/  /'
    depends=$(dpkg-deb --field "$deb" Depends)
    for p in paraview python3-paraview libopenmesh1 libtbb12 python3; do
      grep -q -E "(^|, )$p( |,|$)" <<<"$depends" || fail "Depends lacks $p: $depends"
    done
    dpkg-deb --contents "$deb" >"$work/contents.txt"
    echo "  $(wc -l <"$work/contents.txt") entries; contents in $work/contents.txt"
    if command -v lintian >/dev/null; then
      step "lintian $(basename "$deb")"
      lintian --display-info --tag-display-limit 0 "$deb" >"$work/lintian.txt" 2>&1 || true
      sed 's/^/  /' "$work/lintian.txt"
      if grep -q "^E: " "$work/lintian.txt"; then fail "lintian errors"; fi
    fi
    step "dpkg-deb -x into $work/root"
    dpkg-deb -x "$deb" "$work/root"
    multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
    plugin_dir=$(sed -n 's/^set(CPACK_PHONGSHADING_DEB_PLUGIN_DIR "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
    case "$plugin_dir" in
      "lib/$multiarch/paraview-"*/plugins/PhongShading) ;;
      *) fail "the .deb's plugin folder is $plugin_dir" ;;
    esac
    check_prefix "$work/root/usr" lib/python3/dist-packages "$plugin_dir" deb
    ;;
  *)
    sed -n '2,/^set -euo/{/^#/p}' "$0"
    exit 2
    ;;
esac
echo
echo "PASS: $mode"
