#!/usr/bin/env bash
# Runs every libFuzzer harness for a bounded time (docs/sanitizers-and-libfuzzer.md):
#   libfuzzer/run.sh [SECONDS]        (default 20 s per harness)
# Builds the clang ASan+UBSan+libFuzzer tree first if needed (./setup.sh asan-build, directory
# ${TPTD_ASAN_BUILD_DIR:-build-asan}). Each harness starts from its committed seed corpus
# libfuzzer/corpus/<harness>/ (read only) plus a working corpus in <build>/libfuzzer-work/<harness>/
# where libFuzzer keeps what it finds (kept between runs). Crashing inputs are written to
# <build>/libfuzzer-crashes/<harness>-crash-<sha1> (also leak-, timeout-, oom-). Prints the
# executions and executions per second of each harness; exits non-zero if any harness found
# anything. TPTD_FUZZ_HARNESSES="a b" runs only those.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build=${TPTD_ASAN_BUILD_DIR:-build-asan}
harnesses=${TPTD_FUZZ_HARNESSES:-fuzz_cell_oracle fuzz_read_nifti fuzz_read_nrrd fuzz_read_metaimage fuzz_read_vti
  fuzz_read_mesh}

./setup.sh asan-build

crashes=$build/libfuzzer-crashes
mkdir -p "$crashes"
# Sanitizer reports end the run (libFuzzer then saves the input); UBSan aborts on the first report.
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# llvm-14 installs the symbolizer there (/usr/bin/llvm-symbolizer only comes with package llvm).
[ -n "${ASAN_SYMBOLIZER_PATH:-}" ] || [ ! -x /usr/lib/llvm-14/bin/llvm-symbolizer ] ||
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer

failed=0
printf '%-22s %10s %10s %8s  %s\n' harness executions exec/s seconds result
for h in $harnesses; do
  bin=$build/libfuzzer/$h
  seeds=libfuzzer/corpus/$h
  work=$build/libfuzzer-work/$h
  log=$build/libfuzzer-work/$h.log
  mkdir -p "$work"
  case $h in
    fuzz_cell_oracle) max_len=128 ;;
    *) max_len=8192 ;;
  esac
  dict=()
  [ -f "libfuzzer/dict/$h.dict" ] && dict=(-dict="libfuzzer/dict/$h.dict")
  rc=0
  # -timeout: one input taking longer than 10 s is a hang; -rss_limit_mb / -malloc_limit_mb: a
  # reader that allocates more than 1 GiB at once (or grows past 2 GiB) for an input of at most
  # max_len bytes is a bug ("allocate absurd sizes").
  nice "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$crashes/$h-" "${dict[@]}" \
    "$work" "$seeds" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^#[0-9]*[[:space:]]*DONE .*exec\/s: \([0-9]*\).*/\1/p' "$log" | tail -1)
  took=$(sed -n 's/^stat::total_time_s\?: *//p' "$log" | tail -1)
  [ -n "$execs" ] || execs=?
  [ -n "$rate" ] || rate=?
  if [ "$rc" -eq 0 ]; then
    result=ok
  else
    result="FAILED (exit $rc, log $log)"
    failed=1
  fi
  printf '%-22s %10s %10s %8s  %s\n' "$h" "$execs" "$rate" "$seconds" "$result"
  if [ "$rc" -ne 0 ]; then
    grep -E 'ERROR|runtime error|SUMMARY|fuzz_cell_oracle:|Test unit written|deadly signal' "$log" | head -20 >&2 || true
  fi
done
if [ "$failed" -ne 0 ]; then
  echo "libfuzzer/run.sh: a harness failed; inputs in $crashes/" >&2
  exit 1
fi
