#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The install as a user gets it, away from the build tree (no PYTHONPATH, LD_LIBRARY_PATH or
# PV_PLUGIN_PATH into it):
#   tree  cmake --install into a temporary prefix;
#   deb   cpack -G DEB: the five packages (libphongshading<soversion>, libphongshading-dev,
#         python3-phongshading, paraview-plugin-phongshading, phongshade), each checked
#         (dpkg-deb --info, Depends, copyright, triggers and shlibs, lintian: no warning or
#         error) and installable (apt-get --simulate against this system: alone it needs the
#         library package, with it it installs); each extracted with only the packages its
#         Depends name into a temporary root of its own (dpkg-deb -x) and used from there; then
#         all five extracted together into one root, used as a whole. Extracted roots stand in
#         for /: the libraries' folder <root>/usr/lib/<multiarch> goes on LD_LIBRARY_PATH in
#         place of the dynamic linker's default path (the packages have no run paths).
# Then, in the prefix or the extracted /usr: phongshade starts and runs, Debian's
# /usr/bin/python3 imports phongshading from the installed site-packages, pvpython and the
# paraview GUI load the installed plugin (its default display shows PhongColor exactly), and
# Examples/Consumer configures against the installed CMake package, builds and runs.
# Usage: check_install.sh tree|deb <build dir> <source dir> <work dir>   (needs X: xvfb-run)
# The CTest tests install.tree / install.deb pass the build's settings in the environment.
set -euo pipefail
mode=$1 build=$2 src=$3 work=$4
: "${CMAKE:=cmake}" "${CPACK:=cpack}" "${USE_PARAVIEW:=OFF}" "${WRAP_PYTHON:=OFF}"
: "${LIBDIR:=lib}" "${PYTHON_DIR:=}" "${PLUGIN_DIR:=}" "${PVPYTHON:=}" "${PARAVIEW:=}"
: "${VTK_DIR:=}" "${CXX_FLAGS:=}" "${BUILD_TYPE:=Release}"
unset PYTHONPATH LD_LIBRARY_PATH PV_PLUGIN_PATH
# A sanitized build: LeakSanitizer on, with the project's suppressions (a leak fails the step).
export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS="suppressions='$src/Testing/lsan.supp':print_suppressions=1"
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
  grep "phongshading" <<<"$deps" | sed 's/^[[:space:]]*/  /' || true # (none: a library of its own)
}

# What a user runs from an installed tree: $1 the prefix, $2 a label; then, by part, the
# Python folder and the plugin folder (relative to the prefix).
check_phongshade() { # $3 "help": --help only
  local prefix=$1 label=$2 only=${3:-}
  step "$label: phongshade from $prefix/bin"
  check_links "$prefix" "$prefix/bin/phongshade"
  limit "$prefix/bin/phongshade" --help >/dev/null || fail "phongshade --help"
  echo "  phongshade --help: $(limit "$prefix/bin/phongshade" --help 2>&1 | head -1)"
  if [ "$only" != help ] && [[ "$CXX_FLAGS" != *sanitize* ]]; then # the report, on a tiny sweep
    limit "$prefix/bin/phongshade" --segments 8 --methods pass_phong --size 96x60 --repetitions 1 \
      -o "$work/report-$label" >/dev/null || fail "phongshade report"
    test -s "$work/report-$label/report.md" || fail "phongshade wrote no report.md"
    echo "  report: $work/report-$label/report.md"
  fi
}

check_python() {
  local prefix=$1 label=$2 python_dir=$3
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
}

check_plugin() {
  local prefix=$1 label=$2 plugin_dir=$3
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
}

check_gui() {
  local prefix=$1 label=$2 plugin_dir=$3
  [ -n "$PARAVIEW" ] || return 0
  step "$label: the paraview GUI with PV_PLUGIN_PATH=$prefix/$plugin_dir"
  limit "$src/Testing/ParaView/run_gui.sh" "$PARAVIEW" "$prefix/$plugin_dir" \
    "$src/Testing/ParaView/gui_test.py" "$work/gui-$label" 2>&1 | grep -v QStandardPaths ||
    fail "the GUI with the installed plugin"
}

check_consumer() {
  local prefix=$1 label=$2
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
  local out run=("$consumer/shade_sphere") dri
  dri=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
  dri=/usr/lib/$dri/dri/swrast_dri.so
  if [[ "$CXX_FLAGS" == *sanitize=*address* ]] && [ -f "$dri" ]; then
    # Its window's own X display closing unloads Mesa's driver, whose one-time allocation then
    # has no referrer at exit (Testing/lsan.supp). Preloaded (after ASan's runtime, which must
    # be first), the software driver stays loaded until LeakSanitizer has looked.
    run=(env LIBGL_ALWAYS_SOFTWARE=1
      "LD_PRELOAD=$(ldd "$consumer/shade_sphere" | awk '$1 ~ /^libasan/ { print $3 }'):$dri" "${run[@]}")
  fi
  out=$(limit "${run[@]}" 2>&1) || { echo "$out"; fail "the consumer failed"; }
  sed 's/^/  /' <<<"$out"
}

# Everything, from one installed tree.
check_prefix() {
  local prefix=$1 python_dir=$2 plugin_dir=$3 label=$4
  check_phongshade "$prefix" "$label"
  if on "$WRAP_PYTHON"; then check_python "$prefix" "$label" "$python_dir"; fi
  if on "$USE_PARAVIEW"; then
    check_plugin "$prefix" "$label" "$plugin_dir"
    check_gui "$prefix" "$label" "$plugin_dir"
  fi
  check_consumer "$prefix" "$label"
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
    cpack_var() { sed -n "s/^set($1 \"\(.*\)\")\$/\1/p" "$build/CPackConfig.cmake"; }
    version=$(cpack_var CPACK_PACKAGE_VERSION)
    lib=$(cpack_var CPACK_DEBIAN_RUNTIME_PACKAGE_NAME)
    maintainer=$(cpack_var CPACK_DEBIAN_PACKAGE_MAINTAINER)
    multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)
    plugin_dir=$(cpack_var CPACK_PHONGSHADING_DEB_PLUGIN_DIR)
    case "$plugin_dir" in
      "lib/$multiarch/paraview-"*/plugins/PhongShading) ;;
      *) fail "the plugin's folder is $plugin_dir" ;;
    esac
    [[ "$lib" =~ ^libphongshading[0-9]+\.[0-9]+$ ]] || fail "the library package is named $lib"
    packages=("$lib" libphongshading-dev python3-phongshading paraview-plugin-phongshading phongshade)
    declare -A deb
    for p in "${packages[@]}"; do
      deb[$p]="$work/package/${p}_${version}_amd64.deb"
      test -f "${deb[$p]}" || { ls "$work/package"; fail "no ${deb[$p]}"; }
    done
    n=$(ls "$work/package"/*.deb | wc -l)
    [ "$n" -eq ${#packages[@]} ] || { ls "$work/package"; fail "$n packages, not ${#packages[@]}"; }

    # Whether the Depends field $1 names the package $2 (any version, alone or as an alternative).
    has_dep() { tr ',|' '\n\n' <<<"$1" | sed 's/^ *//; s/[ (].*//' | grep -q -x -F "$2"; }
    # What each package must depend on (besides what dpkg-shlibdeps finds).
    declare -A needs=(
      [$lib]="libc6 libstdc++6 libopenmesh1 libtbb12 paraview"
      [libphongshading-dev]="$lib paraview-dev libopenmesh-dev libglm-dev libtbb-dev"
      [python3-phongshading]="$lib python3 python3-paraview paraview"
      [paraview-plugin-phongshading]="$lib paraview"
      [phongshade]="$lib paraview libtbb12")
    for p in "${packages[@]}"; do
      d=${deb[$p]}
      step "$p: dpkg-deb --info $(basename "$d") ($(stat -c %s "$d") bytes)"
      dpkg-deb --info "$d" | sed 's/^/ /'
      [ "$(dpkg-deb --field "$d" Maintainer)" = "$maintainer" ] || fail "$p: Maintainer"
      depends=$(dpkg-deb --field "$d" Depends)
      for q in ${needs[$p]}; do
        has_dep "$depends" "$q" || fail "$p: Depends lacks $q: $depends"
      done
      if [ "$p" != "$lib" ]; then
        grep -q -F "$lib (= $version)" <<<"$depends" || fail "$p: Depends lacks $lib (= $version)"
      fi
      dpkg-deb --contents "$d" >"$work/contents-$p.txt"
      grep -q " ./usr/share/doc/$p/copyright$" "$work/contents-$p.txt" || fail "$p: no copyright"
      grep -q " ./usr/share/doc/$p/changelog.gz$" "$work/contents-$p.txt" || fail "$p: no changelog"
      ctl="$work/control-$p"
      dpkg-deb --control "$d" "$ctl"
      if [ "$p" = "$lib" ]; then
        grep -q -x "activate-noawait ldconfig" "$ctl/triggers" || fail "$p: no ldconfig trigger"
        for s in postinst postrm; do
          if [ -e "$ctl/$s" ]; then fail "$p: has a $s script"; fi
        done
        sed 's/^/  shlibs: /' "$ctl/shlibs"
      fi
    done
    # The library package: its files are named by their SONAMEs, which end in its version.
    sover=${lib#libphongshading}
    dpkg-deb -x "${deb[$lib]}" "$work/lib-only"
    for f in "$work/lib-only/usr/lib/$multiarch"/lib*.so.*; do
      [ -L "$f" ] && continue
      soname=$(objdump -p "$f" | sed -n 's/^ *SONAME *//p')
      [[ "$soname" == lib*.so."$sover" ]] || fail "$f: SONAME $soname, package $lib"
      [ -L "$work/lib-only/usr/lib/$multiarch/$soname" ] || fail "no $soname link"
      echo "  SONAME $soname"
    done
    grep -q -F "./usr/lib/$multiarch/${soname%.so.*}.so ->" "$work/contents-libphongshading-dev.txt" ||
      fail "libphongshading-dev has no ${soname%.so.*}.so link"

    if command -v lintian >/dev/null; then
      step "lintian (warnings and errors fail; info tags listed)"
      lintian --display-info --tag-display-limit 0 "${deb[@]}" >"$work/lintian.txt" 2>&1 || true
      grep -v "running with root privileges" "$work/lintian.txt" | sed 's/^/  /'
      if grep -q -E "^[EW]: " "$work/lintian.txt"; then fail "lintian warnings or errors"; fi
    fi

    # Installable here (simulated: the system is not changed): a package that needs the library
    # cannot be installed without it, and can with it.
    step "apt-get --simulate install"
    for p in "${packages[@]}"; do
      [ "$p" = "$lib" ] && continue
      if apt-get install -s -q "${deb[$p]}" >"$work/apt-$p-alone.txt" 2>&1 &&
        ! grep -q "unmet dependencies" "$work/apt-$p-alone.txt"; then
        fail "$p installs without $lib"
      fi
      apt-get install -s -q "${deb[$p]}" "${deb[$lib]}" >"$work/apt-$p.txt" 2>&1 ||
        { cat "$work/apt-$p.txt"; fail "$p with $lib does not install"; }
      echo "  $p: not without $lib; with it: $(grep -c '^Inst ' "$work/apt-$p.txt") to install"
    done
    apt-get install -s -q "${deb[@]}" >"$work/apt-all.txt" 2>&1 ||
      { cat "$work/apt-all.txt"; fail "the five packages do not install together"; }

    # Each package alone, with what its Depends name among these packages.
    closure() { # $1 a package: it and, recursively, the packages of this set it depends on
      local p=$1 q
      echo "$p"
      for q in "${packages[@]}"; do
        if [ "$q" != "$p" ] && has_dep "$(dpkg-deb --field "${deb[$p]}" Depends)" "$q"; then
          closure "$q"
        fi
      done
    }
    extract() { # $1 the root, then the packages
      local root=$1 q
      shift
      rm -rf "$root"
      for q in "$@"; do dpkg-deb -x "${deb[$q]}" "$root"; done
      echo "  $(basename "$root"): $*"
    }
    for p in "${packages[@]}"; do
      root="$work/root-$p"
      step "$p alone"
      mapfile -t set < <(closure "$p" | sort -u)
      extract "$root" "${set[@]}"
      export LD_LIBRARY_PATH="$root/usr/lib/$multiarch" # the linker's default path, in the root
      case "$p" in
        "$lib")
          for f in "$root/usr/lib/$multiarch"/lib*.so.*; do [ -L "$f" ] || check_links "$root/usr" "$f"; done ;;
        libphongshading-dev) check_consumer "$root/usr" "dev-alone" ;;
        python3-phongshading) check_python "$root/usr" "python-alone" lib/python3/dist-packages ;;
        paraview-plugin-phongshading) check_plugin "$root/usr" "plugin-alone" "$plugin_dir" ;;
        phongshade) check_phongshade "$root/usr" "phongshade-alone" help ;;
      esac
      unset LD_LIBRARY_PATH
    done

    step "all five together"
    root="$work/root"
    extract "$root" "${packages[@]}"
    export LD_LIBRARY_PATH="$root/usr/lib/$multiarch"
    check_prefix "$root/usr" lib/python3/dist-packages "$plugin_dir" deb
    unset LD_LIBRARY_PATH
    ;;
  *)
    sed -n '2,/^set -euo/{/^#/p}' "$0"
    exit 2
    ;;
esac
echo
echo "PASS: $mode"
