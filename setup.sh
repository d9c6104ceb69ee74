#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine (root) or an existing checkout:
#   ./setup.sh run    install dependencies, build, run the main job on a built-in default
#   ./setup.sh test   install dependencies, build, run the whole test suite
#   ./setup.sh build  install dependencies and build only
#   ./setup.sh sanitize   clang ASan+UBSan build in build-asan/ (with the libFuzzer harnesses) and
#                         the whole test suite under it (docs/sanitizers-and-libfuzzer.md)
#   ./setup.sh asan-build that build only (libfuzzer/run.sh uses it)
# Re-running is fast: installed packages are skipped and the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake ninja-build g++ make pkg-config python3 libgtest-dev libgmock-dev libbenchmark-dev
          libcgal-dev libgmp-dev libmpfr-dev libboost-dev zlib1g-dev
          clang-14 libclang-rt-14-dev llvm-14
          pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest python3-meshio
          python3-matplotlib libopenmpi-dev openmpi-bin
          tachyon-doc)  # tachyon-doc: the raw MR head, whose crops verify's GlobalFastPath tests use

install_dependencies() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}" >&2
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
  fi
}

build() {
  local dir=${TPTD_BUILD_DIR:-build}
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTPTD_WERROR=ON -DTPTD_MPI=ON
  fi
  cmake --build "$dir" -j "$(nproc)"
}

# One clang tree serves both the sanitizer test run and the fuzzers: everything is built with
# ASan+UBSan and libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link), the harnesses
# in libfuzzer/ are linked with -fsanitize=fuzzer. -gline-tables-only: file:line in reports.
asan_build() {
  local dir=${TPTD_ASAN_BUILD_DIR:-build-asan}
  if [ ! -f "$dir/build.ninja" ]; then
    CC=clang-14 CXX=clang++-14 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS=-gline-tables-only -DTPTD_SANITIZE=address,undefined -DTPTD_LIBFUZZER=ON \
      -DTPTD_BUILD_BENCHMARKS=OFF -DTPTD_WERROR=ON
  fi
  cmake --build "$dir" -j "$(nproc)"
}

# The test suite under ASan+UBSan. TPTD_SANITIZER_RUN=1 lets the few tests that run large fixed
# budgets take a reduced one (they print that they do; docs/sanitizers-and-libfuzzer.md).
asan_test() {
  local dir=${TPTD_ASAN_BUILD_DIR:-build-asan}
  # Symbolized reports (llvm-14 puts llvm-symbolizer there; /usr/bin/llvm-symbolizer is package llvm).
  [ -n "${ASAN_SYMBOLIZER_PATH:-}" ] || [ ! -x /usr/lib/llvm-14/bin/llvm-symbolizer ] ||
    export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  TPTD_SANITIZER_RUN=1 ctest --test-dir "$dir" --output-on-failure -j "$(nproc)"
}

mode=${1:-run}
case "$mode" in
  run)   install_dependencies; build
         mkdir -p out
         "${TPTD_BUILD_DIR:-build}/tptd" intervol --synthetic dumbbell --alpha -0.15 --beta -0.01 \
           -o out/dumbbell.vtu --stats table ;;
  test)  install_dependencies; build; ctest --test-dir "${TPTD_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" ;;
  build) install_dependencies; build ;;
  sanitize)   install_dependencies; asan_build; asan_test ;;
  asan-build) install_dependencies; asan_build ;;
  *) echo "usage: ./setup.sh [run|test|build|sanitize|asan-build]" >&2; exit 2 ;;
esac
