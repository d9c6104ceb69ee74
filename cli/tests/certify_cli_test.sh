#!/usr/bin/env bash
# End-to-end checks of `tptd certify`: exit status 0 (match), 1 (mismatch, with the wrong cells
# listed), 2 (each kind of bad input: one line on stderr), 3 (a critical value with a mesh file: a
# sample value, and the face-saddle value k + 1/2 of an integer volume, with the nearest regular
# values named), 0 at a critical value for a mesh built here (the side below it, "certified for
# w-"), --nudge, and the --json keys (docs/certify.md).
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
expect() {  # status description command...
  local want=$1 what=$2; shift 2
  "$@" >"$dir/out.txt" 2>"$dir/err.txt"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, want $want"; cat "$dir/err.txt"; head -c 2000 "$dir/out.txt"; fail=1
  elif [ "$want" = 2 ] && [ "$(wc -l <"$dir/err.txt")" != 1 ]; then
    echo "FAIL: $what: error is not one line:"; cat "$dir/err.txt"; fail=1
  else
    echo "ok: $what"
  fi
}
contains() {  # description pattern (in the last stdout)
  if grep -qE -- "$2" "$dir/out.txt"; then echo "ok: $1"; else
    echo "FAIL: $1: no match for '$2' in:"; head -c 2000 "$dir/out.txt"; fail=1; fi
}

expect 0 "certify --help" "$tptd" certify --help
# 0: our schemes where they are proved.
expect 0 "tptd isosurface of the sphere" "$tptd" certify --synthetic sphere --size 12 --iso 0.1
contains "verdict printed" "verdict: match"
expect 0 "tptd isosurface of a random volume" "$tptd" certify --synthetic random --size 10 --iso 0.5
expect 0 "std isosurface of a random volume" "$tptd" certify --synthetic random --size 10 --iso 0.5 --scheme std
expect 0 "ctd interval volume, thin" "$tptd" certify --synthetic random --size 8 --alpha 0.5 --beta 0.51 --scheme ctd
expect 0 "half-infinite interval" "$tptd" certify --synthetic tangle --size 10 --alpha -inf --beta 0
# 1: 6-fold and 5-fold on a random volume (rich in ambiguous faces) are wrong; cells localized.
expect 1 "6fold isosurface mismatch" "$tptd" certify --synthetic random --size 10 --iso 0.5 --scheme 6fold
contains "6fold: wrong cells listed" "cell \([0-9]+, [0-9]+, [0-9]+\): trilinear \([0-9, ]+\), mesh"
expect 1 "5fold interval volume mismatch" "$tptd" certify --synthetic random --size 10 --alpha 0.4 --beta 0.45 --scheme 5fold
contains "5fold: verdict" "verdict: MISMATCH \((b[012](, )?)+\)"
# Several mesh files against one exact computation: one report each, in order, the worst exit.
"$tptd" isosurface --synthetic random --size 10 --iso 0.5 -o "$dir/r.ply" --stats none
"$tptd" isosurface --synthetic random --size 10 --iso 0.5 --scheme 6fold -o "$dir/r6.ply" --stats none
expect 1 "two meshes, one wrong" "$tptd" certify --synthetic random --size 10 --iso 0.5 --mesh "$dir/r.ply,$dir/r6.ply" --json
if [ "$(wc -l <"$dir/out.txt")" = 2 ]; then echo "ok: two reports"; else
  echo "FAIL: two reports: got $(wc -l <"$dir/out.txt") lines"; fail=1; fi
first=$(head -n 1 "$dir/out.txt")
if [[ "$first" =~ \"mesh_file\":\"[^\"]*/r\.ply\",\"status\":\"match\" ]]; then
  echo "ok: first report: the tptd mesh matches"; else
  echo "FAIL: first report: $first"; fail=1; fi
second=$(sed -n 2p "$dir/out.txt")
if [[ "$second" =~ \"mesh_file\":\"[^\"]*/r6\.ply\",\"status\":\"mismatch\",\"exit\":1 ]]; then
  echo "ok: second report: the 6fold mesh does not match"; else
  echo "FAIL: second report: $second"; fail=1; fi
expect 0 "--mesh repeated" "$tptd" certify --synthetic random --size 10 --iso 0.5 --mesh "$dir/r.ply" --mesh "$dir/r.ply"
if [ "$(grep -c "verdict: match" "$dir/out.txt")" = 2 ]; then echo "ok: two text reports"; else
  echo "FAIL: two text reports:"; cat "$dir/out.txt"; fail=1; fi

# 2: bad input, one line, exit 2.
expect 2 "neither --iso nor an interval" "$tptd" certify --synthetic sphere
expect 2 "--mesh and --scheme together" "$tptd" certify --synthetic sphere --iso 0 --mesh "$dir/x.ply" --scheme 6fold
expect 2 "isovalue not a number" "$tptd" certify --synthetic sphere --iso abc
expect 2 "isovalue outside the data range" "$tptd" certify --synthetic sphere --size 8 --iso 5
expect 2 "interval outside the data range" "$tptd" certify --synthetic sphere --size 8 --alpha 5 --beta 6
expect 2 "alpha not below beta" "$tptd" certify --synthetic sphere --size 8 --alpha 0.2 --beta 0.1
expect 2 "missing mesh file" "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/none.ply"
expect 2 "an empty name in --mesh A," "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/none.ply,"
printf 'v 0 0 0\nv 5 5 5\nv 0 1 0\nf 1 2 3\n' >"$dir/far.obj"
expect 2 "mesh bounds do not fit the grid" "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/far.obj"
printf 'v 0 0 0\nv nan 0 0\nv 0 0.5 0\nf 1 2 3\n' >"$dir/nan.obj"
expect 2 "NaN coordinate" "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/nan.obj"
printf 'v 0 0 0\nv 0.5 0 0\nv 0 0.5 0\nf 1 2 9\n' >"$dir/index.obj"
expect 2 "index out of range" "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/index.obj"
printf 'v 0 0 0\nv 0.5 0 0\nv 0 0.5 0\n' >"$dir/empty.obj"
expect 2 "empty mesh" "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/empty.obj"
"$tptd" isosurface --synthetic sphere --size 8 --iso 0 -o "$dir/s.ply" --stats none
head -c "$(( $(wc -c <"$dir/s.ply") / 2 ))" "$dir/s.ply" >"$dir/short.ply"
expect 2 "truncated PLY" "$tptd" certify --synthetic sphere --size 8 --iso 0 --mesh "$dir/short.ply"
"$tptd" intervol --synthetic sphere --size 8 --alpha -0.2 --beta 0 -o "$dir/t.vtu" --stats none
head -c "$(( $(wc -c <"$dir/t.vtu") / 2 ))" "$dir/t.vtu" >"$dir/short.vtu"
expect 2 "truncated VTU" "$tptd" certify --synthetic sphere --size 8 --alpha -0.2 --beta 0 --mesh "$dir/short.vtu"
expect 2 "a surface given for an interval volume" "$tptd" certify --synthetic sphere --size 8 --alpha -0.2 --beta 0 --mesh "$dir/s.ply"

# 3: critical values of an integer volume (2x2x2, uint8). Face z = 0 has corners 151, 150, 151, 150
# around its cycle (corner k at (k&1, (k>>1)&1, 0): values 151 150 150 151): its bilinear saddle is
# at the centre with value (151*151 - 150*150) / 2 = 150.5 = k + 1/2. The top corners are 10..40.
printf '\x97\x96\x96\x97\x0a\x14\x1e\x28' >"$dir/cell.raw"
raw=("$dir/cell.raw" --dims 2,2,2 --type uint8)
# A mesh read from a file at a critical value: nothing certified, exit 3.
"$tptd" isosurface "${raw[@]}" --iso 150.5 -o "$dir/cell.ply" --stats none
expect 3 "a mesh file at a sample value" "$tptd" certify "${raw[@]}" --iso 150 --mesh "$dir/cell.ply"
contains "sample named" "critical value of the trilinear field: sample"
contains "regular values named" "below [-0-9/]+ .*above [-0-9/]+"
expect 3 "a mesh file at the face saddle value k + 1/2" "$tptd" certify "${raw[@]}" --iso 150.5 --mesh "$dir/cell.ply"
contains "face saddle named" "face saddle at cell \(0, 0, 0\), face 4"
# A mesh built here at a critical value realizes the side just below it: certified there.
expect 0 "built at the face saddle value: the side below certified" "$tptd" certify "${raw[@]}" --iso 150.5 --scheme tptd,std
contains "side said" "is critical \(face saddle at \(0, 0, 0\)\); the mesh realizes the side w- "
contains "verdict names the side" "verdict: match: .*\(certified for w-\)"
expect 0 "built at a sample value" "$tptd" certify "${raw[@]}" --iso 150
expect 0 "interval bound at the face saddle value, ctd" "$tptd" certify "${raw[@]}" --alpha 25 --beta 150.5 --scheme ctd
contains "B's side" "certified for B-"
expect 0 "--nudge up certifies the regular value above" "$tptd" certify "${raw[@]}" --iso 150.5 --nudge up
contains "nudge said" "is critical \(face saddle\); nudged to exact"
expect 0 "--nudge down, std" "$tptd" certify "${raw[@]}" --iso 150.5 --nudge down --scheme std
expect 3 "json at a critical value (a mesh file)" "$tptd" certify "${raw[@]}" --iso 150.5 --mesh "$dir/cell.ply" --json
python3 - "$dir/out.txt" <<'EOF' && echo "ok: critical json" || { echo "FAIL: critical json"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
t = d["thresholds"][0]
assert d["status"] == "critical" and d["exit"] == 3, d
assert t["status"] == "critical" and t["critical"]["kind"] == "face saddle", t
assert t["critical"]["regular_below"] and t["critical"]["regular_above"], t
assert t["side"] is None, t
assert d["trilinear"] is None and d["mesh"] is None
EOF
expect 0 "json of the side below (built here)" "$tptd" certify "${raw[@]}" --alpha 25 --beta 150.5 --scheme tptd --json
python3 - "$dir/out.txt" <<'EOF' && echo "ok: side json" || { echo "FAIL: side json"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
a, b = d["thresholds"]
assert d["status"] == "match" and d["exit"] == 0, d
assert a["side"] is None and a["critical"] is None and a["value"] == "25/1", a
assert b["side"] == "below" and b["status"] == "certified" and not b["nudged"], b
assert b["critical"]["kind"] == "face saddle" and b["value"] == b["critical"]["regular_below"], b
m = d["mesh"]
assert m["duplicate_vertices"] == 0 and m["degenerate_elements"] == 0 and m["flat_tets"] == 0, m
EOF

# JSON keys on a mismatch (docs/certify.md).
expect 1 "json on a mismatch" "$tptd" certify --synthetic random --size 8 --iso 0.5 --scheme 6fold --json
python3 - "$dir/out.txt" <<'EOF' && echo "ok: mismatch json keys" || { echo "FAIL: mismatch json keys"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
for k in ["command", "input", "dims", "kind", "mesh_source", "scheme", "mesh_file", "status", "exit",
          "message", "thresholds", "trilinear", "mesh", "differs", "cells", "seconds"]:
    assert k in d, k
assert d["status"] == "mismatch" and d["exit"] == 1 and d["kind"] == "isosurface"
assert d["differs"] and set(d["differs"]) <= {"b0", "b1", "b2", "not_manifold"}
assert len(d["trilinear"]["betti"]) == 3 and len(d["trilinear"]["plus"]) == 3
for k in ["betti_claimed", "betti", "vertices", "triangles", "non_manifold_edges", "boundary_edges"]:
    assert k in d["mesh"], k
c = d["cells"]
assert c["wrong"] > 0 and c["compared"] >= c["wrong"] and len(c["first"]) == min(10, c["wrong"])
p = c["first"][0]
assert len(p["cell"]) == 3 and p["trilinear"] != p["mesh"] and p["configuration"], p
EOF
expect 0 "json on a match, --cells" "$tptd" certify --synthetic random --size 8 --alpha 0.3 --beta 0.6 --json --cells
python3 - "$dir/out.txt" <<'EOF' && echo "ok: match json with --cells" || { echo "FAIL: match json with --cells"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert d["status"] == "match" and d["differs"] == [] and d["kind"] == "interval_volume"
assert d["trilinear"]["betti"] == d["mesh"]["betti"]
assert d["cells"]["wrong"] == 0 and d["cells"]["compared"] > 0 and d["cells"]["first"] == []
assert [t["name"] for t in d["thresholds"]] == ["A", "B"]
EOF
[ $fail = 0 ] && echo "all certify cli checks passed"
exit $fail
