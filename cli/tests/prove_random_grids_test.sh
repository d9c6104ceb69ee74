#!/usr/bin/env bash
# tptd prove --random-grids N: the validation against the brute-force reference runs N grids, its
# --json "random_grids" object holds a non-vacuous tally with no disagreement and nothing undecided
# (per-distribution rows adding up to the total), the text report prints the same table, and
# --random-grids with --shard, --merge or a bad count exits 2 with a one-line error.
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check_status() {  # expected-status description command...
  local want=$1 what=$2; shift 2
  "$@" >/dev/null 2>"$dir/err"
  local got=$?
  local lines; lines=$(wc -l <"$dir/err")
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, want $want"; cat "$dir/err"; fail=1
  elif [ "$want" = 2 ] && [ "$lines" != 1 ]; then
    echo "FAIL: $what: $lines lines on stderr, want one"; cat "$dir/err"; fail=1
  else
    echo "ok: $what ($(cat "$dir/err"))"
  fi
}

"$tptd" prove --random-grids 20 --seed 1 --no-catalogue --json >"$dir/g.json"
status=$?
[ "$status" = 0 ] && echo "ok: --json exit 0" || { echo "FAIL: --json exit $status"; fail=1; }
python3 - "$dir/g.json" <<'PY' && echo "ok: random_grids json" || { echo "FAIL: json"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
g = d["random_grids"]
keys = ["comparisons", "agreements", "disagreements", "discarded", "not_representable",
        "critical", "undecided"]
assert g["grids"] == 20 and g["seed"] == 1 and g["seconds"] >= 0, g
assert g["comparisons"] > 0, g
assert g["disagreements"] == 0 and g["undecided"] == 0 and g["failures"] == [], g
assert g["agreements"] == g["comparisons"], g
dists = g["distributions"]
assert list(dists) == ["uniform", "ints", "decimal", "perturbed", "boundary"], list(dists)
for k in keys:
    assert sum(v[k] for v in dists.values()) == g[k], k
assert d["exit_status"] == 0, d["exit_status"]
PY

"$tptd" prove --random-grids 3 --seed 2 --no-catalogue >"$dir/g.txt"
status=$?
if [ "$status" = 0 ] && grep -q "^validation .*: 3 random grids, seed 2" "$dir/g.txt" &&
   grep -Eq "^all +[0-9]+ " "$dir/g.txt" &&
   grep -Eq "^VALIDATED: [0-9]+ comparisons, 0 disagreements, 0 undecided$" "$dir/g.txt"; then
  echo "ok: text table"
else
  echo "FAIL: text table (exit $status)"; cat "$dir/g.txt"; fail=1
fi

check_status 2 "--random-grids with --shard" "$tptd" prove --random-grids 2 --shard 0/2
echo '{}' >"$dir/shard.json"
check_status 2 "--random-grids with --merge" "$tptd" prove --merge "$dir/shard.json" \
  --random-grids 2
check_status 2 "--random-grids without a count" "$tptd" prove --random-grids
check_status 2 "--random-grids with a bad count" "$tptd" prove --random-grids x
exit $fail
