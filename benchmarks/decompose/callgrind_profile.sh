#!/usr/bin/env bash
# Instruction counts (valgrind callgrind, Ir: stable under machine load) per cell decomposition:
# the 6-fold, cell_saddles, and TPTD on the 4096 uniform random cells of tptd_bench_decompose
# (every case weighted as it occurs there) and per TPTD case (the same 256 cells of that case, each
# once per iteration: BM_AllCaseCells).
#   benchmarks/decompose/callgrind_profile.sh [BENCH_BINARY] [--top N]
# --top N also prints the N functions with the most inclusive Ir inside TPTD on the random cells.
set -euo pipefail
bench=${1:-build/benchmarks/decompose/tptd_bench_decompose}
top=0
if [[ ${2:-} == --top ]]; then top=${3:-20}; fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# profile NAME FILTER FUNCTION MIN_TIME: Ir collected inside FUNCTION, its calls, Ir per call.
profile() {
  local name=$1 filter=$2 fn=$3 min_time=$4
  valgrind --tool=callgrind --toggle-collect="*${fn}*" --callgrind-out-file="$dir/$name.cg" \
    "$bench" --benchmark_filter="$filter" --benchmark_min_time="$min_time" > /dev/null 2>&1
  local total calls
  total=$(callgrind_annotate "$dir/$name.cg" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
  calls=$(callgrind_annotate --inclusive=yes --tree=caller "$dir/$name.cg" 2>/dev/null |
          grep -B1 -E "\*  .*${fn}\(" | grep -oE '\([0-9,]+x\)' | tr -d '(),x' |
          awk '{s += $1} END {print s + 0}')
  printf '%-28s %14s Ir %9s calls %8d Ir/cell\n' "$name" "$total" "$calls" $((total / calls))
}

profile six_fold_random 'BM_AllRandomCells/tptd:0$' six_fold_one 0.01
profile cell_saddles_random 'BM_Saddles$' saddles_one 1
profile tptd_random 'BM_AllRandomCells/tptd:1$' tptd_one 0.01
for c in 1 2 3 4 5; do profile "tptd_case_$c" "BM_AllCaseCells/case:$c\$" tptd_one 0.01; done
if (( top > 0 )); then
  echo
  echo "inclusive Ir inside tptd_one on the random cells (top $top):"
  callgrind_annotate --inclusive=yes "$dir/tptd_random.cg" 2>/dev/null |
    sed -n '/file:function/,$p' | sed -n "3,$((top + 2))p" | cut -c1-160
fi
