#!/usr/bin/env bash
# Whole-process timings, runs alternated: each configuration once per round, ROUNDS rounds, then the
# median wall and CPU (user + system) seconds of each, and the load average before and after.
#
#   benchmarks/volume/whole_process.sh ROUNDS OUT.vtu -- LABEL CMD... -- LABEL CMD... [-- ...]
#
# Example (TPTD against the 6-fold on ch2, one thread):
#   benchmarks/volume/whole_process.sh 3 /tmp/x.vtu \
#     -- tptd build/tptd intervol ch2.nii.gz --alpha 83.37 --beta 101.37 --threads 1 \
#     -- 6fold build/tptd intervol ch2.nii.gz --alpha 83.37 --beta 101.37 --threads 1 --scheme 6fold
# Every command gets "-o OUT.vtu --stats none" appended. OUT is removed before each run, outside
# the timing: otherwise each run's rename frees the previous run's file (about 1 s per 3 GB on a
# discard-mounted ext4), a cost of the benchmark's reuse of one name, not of the run.
set -eu
rounds=$1
out=$2
shift 2
labels=()
cmds=()
while [ $# -gt 0 ]; do
  [ "$1" = "--" ] || { echo "expected --, got $1" >&2; exit 2; }
  shift
  labels+=("$1")
  shift
  cmd=""
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    cmd+=" $(printf '%q' "$1")"
    shift
  done
  cmds+=("$cmd")
done
times=$(mktemp)
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for ((r = 0; r < rounds; r++)); do
  for i in "${!cmds[@]}"; do
    rm -f "$out"
    /usr/bin/time -f "${labels[$i]} %e %U %S %M" -a -o "$times" \
      bash -c "${cmds[$i]} -o $(printf '%q' "$out") --stats none" > /dev/null
  done
done
echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$times" "${labels[@]}" <<'EOF'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1]) if l.strip()]
labels = sys.argv[2:]
med = {}
for lab in labels:
    r = [x for x in rows if x[0] == lab]
    wall = statistics.median(float(x[1]) for x in r)
    cpu = statistics.median(float(x[2]) + float(x[3]) for x in r)
    rss = max(int(x[4]) for x in r)
    med[lab] = (wall, cpu)
    print(f"{lab:>12}: wall {wall:7.2f} s  cpu {cpu:7.2f} s  (runs: "
          + ", ".join(f"{float(x[1]):.2f}/{float(x[2]) + float(x[3]):.2f}" for x in r)
          + f")  peak {rss / 1024:.0f} MB")
base = labels[-1]
for lab in labels[:-1]:
    wall, cpu = med[lab][0] / med[base][0], med[lab][1] / med[base][1]
    print(f"{lab} / {base}: wall {wall:.2f}x  cpu {cpu:.2f}x")
EOF
rm -f "$times"
