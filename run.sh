#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# PhongShading driver: installs what is missing (Debian 12, as root), configures, builds, runs.
#   ./run.sh demo [phongshade args]  the main job on the built-in scene (or a mesh you name)
#   ./run.sh test                    every test (C++, Python, render, standalone-VTK configure)
#   ./run.sh test-standalone         every test against Debian 12's own VTK 9.1, in a cached root
#   ./run.sh bench                   the benchmark tables (normals; frames; adaptive; light shapes)
#   ./run.sh bench-memory            peak bytes per triangle, 1M–10M triangles (~10 min)
#   ./run.sh fuzz [seconds]          the long fuzz campaign: each libFuzzer target N s (1800)
#   ./run.sh soak [frames]           the memory soaks, 10,000 frames each (pass and filters, the
#                                    view in pvbatch and client-server; ~2.5 h, for a night)
#   ./run.sh vtk-scripts             VTK 9.2's own Python test scripts, by VTK and by the pass
#   ./run.sh coverage                the tests in a --coverage build, and gcovr's per-file summary
#   ./run.sh package                 the Debian packages build/*_<version>_amd64.deb: library,
#                                    -dev, python3, ParaView plugin, phongshade
#   ./run.sh format                  rewrite the sources with clang-format-14 (VTK's style)
#   ./run.sh build                   configure and build only
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build="${PHONGSHADING_BUILD:-$here/build}"
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_targets="FuzzShade FuzzLightShapes FuzzRasterizer FuzzPolyData"

packages=(cmake g++ make pkg-config
  paraview paraview-dev python3-paraview libopenmpi-dev libglew-dev
  libopenmesh-dev libglm-dev libtbb-dev googletest libgtest-dev openmpi-bin
  python3-numpy xvfb xauth dpkg-dev lintian)

# The libFuzzer targets (Testing/Fuzz/README.md) in $build-fuzz: clang-14, ASan and UBSan on
# the project's own code, linked to the main build's VTK as it is.
build_fuzz() {
  packages=(clang-14 libclang-rt-14-dev)
  install_missing
  local vtk_dir
  vtk_dir=$(sed -n 's/^VTK_DIR:PATH=//p' "$build/CMakeCache.txt")
  cmake -S "$here" -B "$build-fuzz" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
    -DCMAKE_C_COMPILER=clang-14 -DPHONGSHADING_USE_PARAVIEW=OFF -DVTK_DIR="$vtk_dir" \
    -DPHONGSHADING_WRAP_PYTHON=OFF -DPHONGSHADING_FUZZ=ON \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
    >/dev/null
  cmake --build "$build-fuzz" -j "$jobs" --target $fuzz_targets >/dev/null
}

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

# The tree follows VTK's .clang-format (clang-format 14, Debian's); an unformatted source fails
# the test command before anything builds. `./run.sh format` rewrites the files in place.
format_sources() {
  local packages=(clang-format-14)
  install_missing
  git -C "$here" ls-files -z '*.cxx' '*.h' '*.cpp' '*.hpp' '*.txx' |
    (cd "$here" && xargs -0 clang-format-14 "$@")
}
check_format() {
  echo "run.sh: clang-format-14 --dry-run --Werror (VTK's .clang-format)"
  format_sources --dry-run --Werror
}

# Everything that renders needs an X server; xvfb-run provides one (Mesa llvmpipe draws).
# -noreset: by default the X server resets when its last client disconnects, and a client
# connecting during the reset fails ("bad X server connection"): the ParaView tests run one
# at a time, each often the only client (2 of 9 client-server runs failed so; 0 of 10 with it).
with_x() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"; fi
}

# test-standalone: Debian 12's own VTK 9.1 (libvtk9-dev, python3-vtk9) conflicts with
# python3-paraview, so it lives in a debootstrap root, cached outside the clone (CI clones fresh).
standalone_root="${PHONGSHADING_STANDALONE_ROOT:-${XDG_CACHE_HOME:-$HOME/.cache}/phongshading/bookworm-vtk9}"
standalone_packages=(cmake g++ make ccache libvtk9-dev python3-vtk9 python3-numpy
  libopenmesh-dev libglm-dev libtbb-dev googletest libgtest-dev xvfb xauth libgl1-mesa-dri)

# Unmounts whatever is mounted at or below $1, deepest first (leftovers of a killed run).
unmount_below() {
  awk -v r="$1" '$5 == r || index($5, r "/") == 1 { print $5 }' /proc/self/mountinfo | sort -r |
    while read -r m; do umount -l "$m" || true; done
}

# Runs "$@" chrooted in the standalone root, in private mount and PID namespaces: /proc, /dev,
# /sys, a fresh /tmp and the sources (read-only at /src) are mounted there only, so they vanish
# with the namespace however the run ends, and so do stray processes (Xvfb; bash stays PID 1,
# the init that reaps). --offline adds a private network namespace: Xvfb's abstract socket then
# cannot clash with a display on the host.
in_root() {
  local unshare=(unshare --mount --pid --fork --kill-child --propagation private)
  if [ "$1" = --offline ]; then unshare+=(--net); shift; fi
  "${unshare[@]}" /bin/bash -euo pipefail -c '
    root=$1; src=$2; shift 2
    mount -t proc proc "$root/proc"
    mount --rbind /dev "$root/dev"
    mount --rbind /sys "$root/sys"
    mount -t tmpfs tmpfs "$root/tmp"
    mkdir -p "$root/src"
    mount --bind -o ro "$src" "$root/src"
    trap "exit 143" INT TERM # PID 1 leaving ends the namespace: Ctrl-C stops everything
    chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
      LANG=C.UTF-8 DEBIAN_FRONTEND=noninteractive "$@" &
    wait $!' in_root "$standalone_root" "$here" "$@"
}

# Makes the root unless its stamp (written last, naming the packages) says it is complete.
make_standalone_root() {
  local root=$standalone_root want="bookworm ${standalone_packages[*]}"
  if [ "$(cat "$root/.phongshading-root" 2>/dev/null)" = "$want" ]; then return 0; fi
  echo "run.sh: making the Debian 12 root $root (debootstrap, once)"
  if ! command -v debootstrap >/dev/null; then
    packages=(debootstrap)
    install_missing
  fi
  unmount_below "$root"
  rm -rf --one-file-system "$root" # never follows a mount into the host
  mkdir -p "$(dirname "$root")"
  # The host's Debian mirror (its apt sources), else deb.debian.org.
  local mirror="${PHONGSHADING_DEBIAN_MIRROR:-}"
  if [ -z "$mirror" ]; then
    mirror=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list \
      /etc/apt/sources.list.d/*.sources 2>/dev/null | grep -v '^[[:space:]]*#' |
      grep -oE '(https?|file):[^[:space:]]*/debian/?([[:space:]]|$)' | head -1 | tr -d '[:space:]' || true)
  fi
  mirror="${mirror:-http://deb.debian.org/debian}"
  unshare --mount --propagation private debootstrap --variant=minbase bookworm "$root" "$mirror"
  echo "deb $mirror bookworm-updates main" >>"$root/etc/apt/sources.list"
  in_root apt-get update -q
  in_root apt-get install -y -q --no-install-recommends "${standalone_packages[@]}"
  in_root apt-get clean
  echo "$want" >"$root/.phongshading-root"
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
    check_format
    "$here/cmake/spdx.sh" # every source file's SPDX-License-Identifier line
    configure_and_build
    # The second CMake path first: find_package(VTK) alone, no ParaView (here ParaView's VTK
    # stands in for a standalone VTK >= 9.1); same sources. Built with AddressSanitizer and
    # UBSan, its core and filter tests must pass too.
    vtk_dir=$(sed -n 's/^VTK_DIR:PATH=//p' "$build/CMakeCache.txt")
    cmake -S "$here" -B "$build-vtk" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DPHONGSHADING_USE_PARAVIEW=OFF -DVTK_DIR="$vtk_dir" -DPHONGSHADING_WRAP_PYTHON=OFF \
      -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
      >/dev/null
    cmake --build "$build-vtk" -j "$jobs" --target TestCore TestFilters TestSoftwarePass TestPassPrecision TestExtremeCases TestBadInput \
      TestPassCaches TestAdaptiveBound >/dev/null
    for t in TestCore TestFilters TestSoftwarePass TestPassPrecision TestExtremeCases TestBadInput \
      TestPassCaches TestAdaptiveBound; do
      echo "sanitized standalone-VTK build: $t"
      # LeakSanitizer on: a leak at exit fails the test (exit code 1) unless Testing/lsan.supp
      # suppresses it (VTK's, ParaView's or the GL driver's own only, each with its why).
      with_x env ASAN_OPTIONS=detect_leaks=1 \
        LSAN_OPTIONS="suppressions='$here/Testing/lsan.supp':print_suppressions=1" \
        PHONGSHADING_EXTREME_TABLE="$build-vtk/extreme-cases.md" \
        PHONGSHADING_BAD_INPUT_TABLE="$build-vtk/bad-input.md" \
        "$build-vtk/bin/$t" --gtest_brief=1
    done
    # libFuzzer targets (Testing/Fuzz/README.md): the project's own code built with clang-14,
    # ASan and UBSan (VTK's libraries as they are). The test command replays each seed corpus,
    # input by input, then fuzzes each target briefly from it with a fixed seed (in a scratch
    # copy: the repository's corpus is not written). Long campaigns: Testing/Fuzz/README.md.
    build_fuzz
    for t in $fuzz_targets; do
      echo "fuzz corpus replay: $t"
      if ! "$build-fuzz/bin/$t" "$here/Testing/Fuzz/corpus/$t"/* >"$build-fuzz/$t.log" 2>&1; then
        cat "$build-fuzz/$t.log"
        exit 1
      fi
      grep -c '^Executed ' "$build-fuzz/$t.log"
      case $t in FuzzShade) runs=200000 ;; FuzzLightShapes) runs=20000 ;; FuzzRasterizer) runs=3000 ;; *) runs=2000 ;; esac
      scratch=$(mktemp -d)
      cp "$here/Testing/Fuzz/corpus/$t"/* "$scratch/"
      echo "short fuzz run: $t, -seed=1 -runs=$runs (at most 20 s)"
      if ! "$build-fuzz/bin/$t" -seed=1 -runs="$runs" -max_total_time=20 -print_final_stats=1 \
        "$scratch" >"$build-fuzz/$t.fuzz.log" 2>&1; then
        tail -40 "$build-fuzz/$t.fuzz.log"
        rm -rf "$scratch"
        exit 1
      fi
      grep -E '^stat::number_of_executed_units' "$build-fuzz/$t.fuzz.log" || true
      rm -rf "$scratch"
    done
    # Its install: Examples/Consumer configured against it (CTest's install.tree; the install
    # needs phongshade and the modules' wrapping hierarchies too).
    cmake --build "$build-vtk" -j "$jobs" --target phongshade phongshadingFilters-hierarchy \
      phongshadingRendering-hierarchy >/dev/null
    with_x ctest --test-dir "$build-vtk" -R '^install\.tree$' --output-on-failure
    with_x ctest --test-dir "$build" --output-on-failure -j "$jobs"
    ;;
  test-standalone)
    # The whole CTest suite with -DPHONGSHADING_USE_PARAVIEW=OFF against Debian's VTK 9.1 and
    # its python3-vtk9 (the ParaView tests are not configured there), in a fresh /build; the
    # root's ccache (it hashes contents, so a fresh clone hits) keeps a cached run short.
    mkdir -p "$(dirname "$standalone_root")"
    exec 9>"$standalone_root.lock"
    flock 9 # one run at a time per root
    trap 'unmount_below "$standalone_root"' EXIT
    make_standalone_root
    rm -rf --one-file-system "$standalone_root/build"
    in_root --offline /bin/bash -euo pipefail -c '
      cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DPHONGSHADING_USE_PARAVIEW=OFF \
        -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
      cmake --build /build -j "$1"
      xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" ctest --test-dir /build --output-on-failure -j "$1"
    ' test-standalone "$jobs"
    ;;
  coverage)
    # A debug build with gcov counters; every CTest test runs, then gcovr sums the project's own
    # sources (Debian's gcovr 5.2 needs --gcov-ignore-parse-errors with this GCC).
    install_missing
    packages=(gcovr)
    install_missing
    cmake -S "$here" -B "$build-coverage" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_FLAGS="--coverage -O0" -DCMAKE_EXE_LINKER_FLAGS=--coverage \
      -DCMAKE_SHARED_LINKER_FLAGS=--coverage -DCMAKE_MODULE_LINKER_FLAGS=--coverage >/dev/null
    cmake --build "$build-coverage" -j "$jobs" >/dev/null
    find "$build-coverage" -name '*.gcda' -delete
    with_x ctest --test-dir "$build-coverage" -j "$jobs" --output-on-failure -E '^install\.' || true
    gcovr --gcov-ignore-parse-errors -r "$here" --object-directory "$build-coverage" \
      -e "$here/Testing/" -e "$build-coverage/" -e "$here/Examples/" --print-summary \
      | tee "$build-coverage/coverage.txt"
    ;;
  bench)
    install_missing
    configure_and_build
    "$build/bin/BenchNormals"
    with_x "$build/bin/BenchRender"
    with_x "$build/bin/BenchAdaptive"
    with_x "$build/bin/BenchLightShapes"
    # ParaView: Render View against the Software Phong view (serial, 2 and 3 ranks), and rank
    # 0's peak memory for a 6M-triangle sphere, serial against 3 ranks (view and filter).
    plugin="$build/lib/paraview-plugins/PhongShading/PhongShading.so"
    export PYTHONPATH="$build/lib/python3.11/site-packages"
    with_x pvbatch "$here/Testing/Benchmark/bench_view.py" "$plugin"
    for ranks in 2 3; do
      with_x mpirun --allow-run-as-root --oversubscribe -np $ranks -x PYTHONPATH pvbatch --mpi \
        "$here/Testing/Benchmark/bench_view.py" "$plugin" 2>/dev/null | sed -n '/^## /,$p'
    done
    with_x /usr/bin/python3 "$here/Testing/Benchmark/bench_view_memory.py" "$(command -v pvbatch)" \
      "$(command -v mpirun)" "$plugin"
    ;;
  fuzz)
    # The long fuzz campaign, for a night: each target for N seconds (default 1800) from a
    # scratch copy of its seed corpus; a finding stops it, its input kept in $build-fuzz/findings.
    install_missing
    configure_and_build
    build_fuzz
    seconds="${1:-1800}"
    mkdir -p "$build-fuzz/findings"
    for t in $fuzz_targets; do
      scratch=$(mktemp -d)
      cp "$here/Testing/Fuzz/corpus/$t"/* "$scratch/"
      echo "fuzz campaign: $t, $seconds s"
      "$build-fuzz/bin/$t" -max_total_time="$seconds" -print_final_stats=1 \
        -artifact_prefix="$build-fuzz/findings/$t-" "$scratch" 2>&1 | grep -E '^(stat::|#[0-9]+ *DONE)' || true
      rm -rf "$scratch"
      if compgen -G "$build-fuzz/findings/$t-*" >/dev/null; then
        echo "FAILED: $t found an input: $(ls "$build-fuzz/findings/$t-"*)"
        exit 1
      fi
    done
    ;;
  soak)
    # Testing/Soak/README.md: a new dataset per frame, resident memory after the warm-up (10%)
    # may grow at most 5%, printed every 10%; issue 24's three-round loop first. Every soak
    # runs; the status is 1 when any failed. Logs: $build/soak-*.log.
    install_missing
    configure_and_build
    frames="${1:-10000}"
    plugin="$build/lib/paraview-plugins/PhongShading/PhongShading.so"
    export PYTHONPATH="$build/lib/python3.11/site-packages"
    soak_status=0
    soak_run() {
      local name=$1
      shift
      echo "run.sh soak: $name"
      with_x "$@" 2>&1 | tee "$build/soak-$name.log" || soak_status=1
    }
    soak_run rounds /usr/bin/python3 "$here/Testing/Soak/soak_rounds.py"
    soak_run vtk /usr/bin/python3 "$here/Testing/Soak/soak_vtk.py" --frames "$frames"
    soak_run view-pvbatch pvbatch "$here/Testing/Soak/soak_view.py" "$plugin" --frames "$frames"
    soak_run view-cs "$here/Testing/Soak/run_soak_cs.sh" "$(command -v mpirun)" 2 \
      "$(command -v pvserver)" "$(command -v pvpython)" "$plugin" --frames "$frames"
    grep -h -E ': (warm-up RSS|RSS after each round|PASSED|FAILED)' "$build"/soak-*.log || true
    exit $soak_status
    ;;
  bench-memory)
    install_missing
    configure_and_build
    PYTHONPATH="$build/lib/python3.11/site-packages" with_x nice -n 10 /usr/bin/python3 \
      "$here/Testing/Benchmark/bench_memory.py" --build "$build" --markdown "$build/memory.md" "$@"
    ;;
  vtk-scripts)
    # Testing/VTKScripts/README.md: needs a Kitware/VTK checkout (--vtk-git DIR or --vtk-src DIR).
    install_missing
    configure_and_build
    with_x /usr/bin/python3 "$here/Testing/VTKScripts/run_vtk_scripts.py" --build "$build" "$@"
    ;;
  package)
    install_missing
    configure_and_build
    # One .deb per install component, as Debian splits VTK and ParaView
    # (cmake/PhongShadingCPack.cmake).
    rm -f "$build"/*.deb
    (cd "$build" && cpack -G DEB)
    ls -l "$build"/*.deb
    lintian --display-info "$build"/*.deb || true
    ;;
  format)
    format_sources -i
    ;;
  build)
    install_missing
    configure_and_build
    ;;
  *)
    sed -n '2,/^set -euo pipefail/{/^#/p}' "$0"
    exit 2
    ;;
esac
