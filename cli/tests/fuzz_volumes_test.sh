#!/usr/bin/env bash
# tptd fuzz --volumes, short runs: the uniform and small-integer distributions certify everywhere;
# over all distributions every failure is an interval volume whose interval is narrower than the
# doubles resolve (beta - alpha < 2^-40 of the largest magnitude; the volume commands warn there),
# never a manifold mesh with other Betti numbers (docs/audit.md, "Findings", "Whole-volume
# fuzzing"). When those become clean too the second check fails on `failures > 0`: then expect 0.
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
"$tptd" fuzz --volumes --count 60 --seed 1 --dist uniform,ints >"$dir/clean.txt"; s=$?
[ $s = 0 ] && echo "ok: uniform and ints certify: $(head -1 "$dir/clean.txt")" \
  || { echo "FAIL: uniform,ints: exit $s"; cat "$dir/clean.txt"; fail=1; }
"$tptd" fuzz --volumes --count 60 --seed 1 --dist all --json --max-shrink 2 --no-timing >"$dir/all.json"; s=$?
python3 - "$dir/all.json" "$s" <<'PY' && echo "ok: all distributions: only too-thin intervals fail" || { echo "FAIL: all distributions"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
print(" ", {k: d[k] for k in ["volumes", "checks", "certified", "failures", "failed_non_finite",
                               "failed_not_manifold", "failed_betti", "failed_thin_interval"]})
assert d["volumes"] == 60 and d["checks"] > 150
assert d["failed_betti"] == 0, "a manifold mesh with other Betti numbers"
assert d["failures"] == d["failed_non_finite"] + d["failed_not_manifold"] > 0
assert d["failures"] == d["failed_thin_interval"], "a failure other than a too-thin interval"
assert sys.argv[2] == "1"
assert d["dists"]["uniform"]["failures"] == 0 and d["dists"]["ints"]["failures"] == 0
PY
exit $fail
