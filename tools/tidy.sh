#!/usr/bin/env bash
# clang-tidy-14 with the checks of .clang-tidy on every library and program source (not the tests,
# not the benchmarks), using the compile commands of a gcc build tree (default build/, made by
# ./setup.sh build). Exit 0 when every file passes. About 10 minutes of CPU on 2 cores (the CGAL
# units dominate); not part of CI's time budget.
#   tools/tidy.sh [BUILD_DIR] [-j N]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
jobs=$(nproc)
[ "${2:-}" = "-j" ] && jobs=${3:-$jobs}
[ -f "$dir/compile_commands.json" ] || { echo "tidy: no $dir/compile_commands.json (run ./setup.sh build)" >&2; exit 2; }
mapfile -t files < <(git ls-files 'core/src/*.cpp' 'volume/src/*.cpp' 'io/src/*.cpp' \
  'text/src/*.cpp' 'verify/src/*.cpp' 'cases/src/*.cpp' 'fuzz/src/*.cpp' 'cli/*.cpp')
echo "tidy: ${#files[@]} files, $jobs jobs" >&2
# GCC-only flags in the compile commands (-Wno-restrict) are unknown to clang: not a finding.
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
run-clang-tidy-14 -quiet -p "$dir" -j "$jobs" -extra-arg=-Wno-unknown-warning-option \
  "${files[@]/#/$PWD/}" >"$log" 2>&1 || status=$?
grep -E 'error:|warning:' "$log" | sort -u || true
if [ "$status" -ne 0 ]; then echo "tidy: findings (exit $status)" >&2; else echo "tidy: clean" >&2; fi
exit "$status"
