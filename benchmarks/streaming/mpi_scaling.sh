#!/usr/bin/env bash
# P = 1 and 2 MPI ranks on this machine (docs/scaling.md): the same interval volume into a .pvtu,
# paired runs in alternating order, wall time of the whole mpirun and the per-rank stats (rank 0
# prints the sums; "extract" is the largest of the ranks'). The pieces of every run are compared
# with the first run's (they must be identical: they depend on the slab height only).
# MPI stays on this machine: shared memory and loopback only.
# usage: benchmarks/streaming/mpi_scaling.sh [TPTD] [PAIRS] [INPUT ARGS...]
set -eu
tptd=${1:-build/tptd}
pairs=${2:-3}
shift $(( $# > 2 ? 2 : $# ))
input=("$@")
[ ${#input[@]} -gt 0 ] || input=(/usr/share/mricron/templates/ch2better.nii.gz --alpha 80.1 --beta inf)
mpirun=(mpirun --oversubscribe --allow-run-as-root --mca btl self,vader --mca oob_tcp_if_include lo)
dir=$(mktemp -d ./mpi_scaling.XXXXXX)
trap 'rm -rf "$dir"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((i = 0; i < pairs; ++i)); do
  order="1 2"; ((i % 2)) && order="2 1"
  for P in $order; do
    rm -rf "$dir/r" "$dir/r.pvtu"
    t0=$(date +%s.%N)
    "${mpirun[@]}" -n "$P" "$tptd" intervol "${input[@]}" --slab-layers 16 --threads 1 \
      -o "$dir/r.pvtu" --stats json >"$dir/stats.json"
    t1=$(date +%s.%N)
    echo "pair $i P=$P wall $(echo "$t1 - $t0" | bc) s; $(grep -o '"seconds": {[^}]*}' "$dir/stats.json")"
    if [ -d "$dir/first" ]; then
      diff -r "$dir/first" "$dir/r" >/dev/null || { echo "pieces differ"; exit 1; }
    else
      cp -r "$dir/r" "$dir/first"
    fi
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
