#!/usr/bin/env bash
# PhongShading driver: installs what is missing (Debian 12, as root), configures, builds, runs.
#   ./run.sh demo [phongshade args]  the main job on the built-in scene (or a mesh you name)
#   ./run.sh test                    every test (C++, Python, render, standalone-VTK configure)
#   ./run.sh bench                   the benchmark tables (normals; whole-frame rendering)
#   ./run.sh build                   configure and build only
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build="${PHONGSHADING_BUILD:-$here/build}"
jobs=$(nproc 2>/dev/null || echo 2)

packages=(cmake g++ make pkg-config
  paraview paraview-dev python3-paraview libopenmpi-dev libglew-dev
  libopenmesh-dev libglm-dev libtbb-dev googletest libgtest-dev openmpi-bin
  python3-numpy xvfb xauth)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run.sh: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "${missing[@]}" # with recommends, as tested
}

configure_and_build() {
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
  cmake --build "$build" -j "$jobs"
}

# Everything that renders needs an X server; xvfb-run provides one (Mesa llvmpipe draws).
with_x() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24" "$@"; fi
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  demo)
    install_missing
    configure_and_build
    with_x "$build/bin/phongshade" -o "$here/out" "$@"
    ;;
  test)
    install_missing
    configure_and_build
    # The second CMake path first: find_package(VTK) alone, no ParaView (here ParaView's VTK
    # stands in for a standalone VTK >= 9.1); same sources. Built with AddressSanitizer and
    # UBSan, its core and filter tests must pass too.
    vtk_dir=$(sed -n 's/^VTK_DIR:PATH=//p' "$build/CMakeCache.txt")
    cmake -S "$here" -B "$build-vtk" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DPHONGSHADING_USE_PARAVIEW=OFF -DVTK_DIR="$vtk_dir" -DPHONGSHADING_WRAP_PYTHON=OFF \
      -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
      >/dev/null
    cmake --build "$build-vtk" -j "$jobs" --target TestCore TestFilters TestSoftwarePass TestPassPrecision TestExtremeCases >/dev/null
    for t in TestCore TestFilters TestSoftwarePass TestPassPrecision TestExtremeCases; do
      echo "sanitized standalone-VTK build: $t"
      # (Mesa's GL driver keeps allocations until exit: leaks are not checked.)
      with_x env ASAN_OPTIONS=detect_leaks=0 "$build-vtk/bin/$t" --gtest_brief=1
    done
    with_x ctest --test-dir "$build" --output-on-failure -j "$jobs"
    ;;
  bench)
    install_missing
    configure_and_build
    "$build/bin/BenchNormals"
    with_x "$build/bin/BenchRender"
    ;;
  build)
    install_missing
    configure_and_build
    ;;
  *)
    sed -n '2,7p' "$0"
    exit 2
    ;;
esac
