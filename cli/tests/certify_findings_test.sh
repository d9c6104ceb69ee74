#!/usr/bin/env bash
# Findings C1 and C2 (docs/audit.md, "Findings"). C1: at a regular isovalue within rounding of a
# face saddle value, the TPTD and STD isosurfaces placed the face saddle and the cut points next to
# it at the same doubles: the mesh was pinched and did not certify. The one ch2 cell (159, 103, 26),
# values 80 79 83 92 81 88 74 97: face x = 0 has the saddle value 803/10 exactly, and the double
# nearest to 80.3 (5650610157466419/70368744177664) is regular but 1.4e-15 below it; the face
# saddle's double value is that double itself. Fixed by the lift off the levels
# (volume/src/level_lift.h): this cell now certifies, clean (and so does all of ch2 at that
# double, docs/audit.md). C2 (fixed): extreme magnitudes made the cut points NaN; below. C3 (fixed):
# below. C1's corner cell and C4 (fixed): at the end.
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
printf '\x50\x4f\x53\x5c\x51\x58\x4a\x61' >"$dir/cell.raw"
cell=("$dir/cell.raw" --dims 2,2,2 --type uint8)
w=5650610157466419/70368744177664
"$tptd" certify "${cell[@]}" --iso 80.3 >/dev/null; s=$?
[ $s = 3 ] && echo "ok: 80.3 itself (803/10) is the face saddle value: exit 3" || { echo "FAIL: 80.3: exit $s, want 3"; fail=1; }
for scheme in tptd std; do
  "$tptd" certify "${cell[@]}" --iso $w --scheme $scheme --json >"$dir/out.json"; s=$?
  python3 - "$dir/out.json" "$s" <<'PY' && echo "ok: $scheme: C1 cell fixed (clean, certified)" || { echo "FAIL: $scheme: C1 cell not fixed"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert sys.argv[2] == "0", "exit " + sys.argv[2]
assert d["thresholds"][0]["status"] == "certified" and d["thresholds"][0]["value"] == "5650610157466419/70368744177664"
assert d["thresholds"][0]["side"] is None
assert d["trilinear"]["betti"] == [2, 0, 0], d["trilinear"]
m = d["mesh"]
assert m["betti_claimed"] and m["betti"] == [2, 0, 0], m
assert m["duplicate_vertices"] == 0 and m["degenerate_elements"] == 0, m
assert m["non_manifold_edges"] == 0 and m["non_manifold_vertices"] == 0, m
assert d["differs"] == [], d
PY
done
"$tptd" certify "${cell[@]}" --iso $w --scheme 5fold >/dev/null; s=$?
[ $s = 0 ] && echo "ok: 5fold (no face saddle vertex) is clean there" || { echo "FAIL: 5fold: exit $s, want 0"; fail=1; }

# Finding C2 (fixed): values near +-DBL_MAX made the cut-point differences overflow, and the mesh
# had a NaN vertex (volume/src/edge_cut.h). The smallest reproducer now certifies, clean.
python3 -c 'import struct, sys; sys.stdout.buffer.write(struct.pack("<8d", 1.7976931348623157e+308, -2, -1,
    -1.7976931348623157e+308, -5e-324, -4.97342764e-316, 0, -6.63123685e-316))' >"$dir/extreme.raw"
for scheme in tptd std; do
  "$tptd" certify "$dir/extreme.raw" --dims 2,2,2 --type float64 --iso -7.11008579585075e+299 \
    --scheme $scheme --json >"$dir/out.json"; s=$?
  python3 - "$dir/out.json" "$s" <<'PY' && echo "ok: $scheme: C2 cell finite, certified" || { echo "FAIL: $scheme: C2 cell"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert sys.argv[2] == "0", "exit " + sys.argv[2]
assert d["trilinear"]["betti"] == [1, 0, 0], d["trilinear"]
m = d["mesh"]
assert m["non_finite_points"] == 0 and m["betti_claimed"] and m["betti"] == [1, 0, 0], m
assert d["differs"] == [], d
PY
done
# C3: TPTD at a regular isovalue 2^-20 above a value three corners share (ch2 cell (79, 94, 60),
# found by the peer audit): two interior vertices got the same doubles, the mesh was not a
# manifold. Fixed by the same lift; origin and spacing as in ch2, since the rounding depends on them.
{ printf 'NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 2\nencoding: raw\nendian: little\n'
  printf 'spacings: 1.0 1.0 1.0\nspace dimension: 3\nspace origin: (-11.0,-31.0,-11.0)\n\n'
  python3 -c 'import struct, sys; sys.stdout.buffer.write(struct.pack("<8d", 37, 39, 35, 50, 35, 38, 35, 49))'
} >"$dir/c3.nrrd"
for scheme in tptd std; do
  "$tptd" certify "$dir/c3.nrrd" --iso 36700161/1048576 --scheme $scheme --json >"$dir/out.json"; s=$?
  python3 - "$dir/out.json" "$s" <<'PY' && echo "ok: $scheme: C3 cell clean, certified" || { echo "FAIL: $scheme: C3 cell"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert sys.argv[2] == "0", "exit " + sys.argv[2]
assert d["thresholds"][0]["status"] == "certified" and d["thresholds"][0]["side"] is None
m = d["mesh"]
assert m["betti_claimed"] and m["betti"] == d["trilinear"]["betti"], (m, d["trilinear"])
assert m["duplicate_vertices"] == 0 and m["degenerate_elements"] == 0, m
assert d["differs"] == [], d
PY
done
# C1, the corner cell (fuzz corpus volume-tptd-2488b70d): a face saddle 2e-16 from a corner, so
# the cut points on the edges from it and from the corner to corner 7 rounded to the same doubles.
# Fixed by placing face saddle vertices 1/1024 inside their face (core/include/tptd/face_saddle.h).
c1_values='-1.0000000000000004 0.9999999999999999 -0.9999999999999999 -1 -1 -0.9999999999496196 3.000000000000001 8.000000000000004'
printf 'NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\nspace dimension: 3\nspace origin: (1,3,2)\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n\n%s\n' \
  "$c1_values" >"$dir/c1corner.nrrd"
# C4: STD and CTD on configuration 4.1.1 (corners 0 and 7 above w) with no body saddle and the
# cell centre above w: every candidate joined the two corners (fuzz --volumes, extreme seed 2
# volume 49, scaled here by 2^963 to ordinary magnitudes; the unscaled cell is the corpus entry
# volume-ctd-3a18462b). Fixed by Steiner points at the octant centres (core/src/std_single.cpp).
c4_values='0.37146544380180924 -0.22340481626947495 -3.697785493223493e-32 -9.860761315262648e-32 -0.000207602302591492 -0.00011746571924595324 -0.0013739565467858752 0.0006100115094343135'
printf 'NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n\n%s\n' "$c4_values" >"$dir/c4.nrrd"
c4_w=0.00020120460342141073
check_clean() {  # label json exit-status betti
  python3 - "$2" "$3" "$4" <<'PY' && echo "ok: $1" || { echo "FAIL: $1"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert sys.argv[2] == "0", "exit " + sys.argv[2]
want = json.loads(sys.argv[3])
assert d["trilinear"]["betti"] == want, d["trilinear"]
m = d["mesh"]
assert m["betti_claimed"] and m["betti"] == want, m
assert m["duplicate_vertices"] == 0 and m["degenerate_elements"] == 0, m
assert d["differs"] == [], d
PY
}
for scheme in tptd std; do
  "$tptd" certify "$dir/c1corner.nrrd" --iso 5.5 --scheme $scheme --json >"$dir/out.json"; s=$?
  check_clean "$scheme: C1 corner cell clean, certified" "$dir/out.json" $s '[1, 0, 0]'
done
"$tptd" certify "$dir/c4.nrrd" --iso $c4_w --scheme std --json >"$dir/out.json"; s=$?
check_clean "std: C4 cell: two pieces, certified" "$dir/out.json" $s '[2, 0, 0]'
for scheme in ctd tptd; do
  "$tptd" certify "$dir/c4.nrrd" --alpha $c4_w --beta 1 --scheme $scheme --json >"$dir/out.json"; s=$?
  check_clean "$scheme: C4 cell interval volume: two pieces, certified" "$dir/out.json" $s '[2, 0, 0]'
done
"$tptd" certify "$dir/c4.nrrd" --iso $c4_w --scheme 6fold >/dev/null; s=$?
[ $s = 1 ] && echo "ok: 6fold joins C4's two corners (mismatch)" || { echo "FAIL: 6fold on C4: exit $s, want 1"; fail=1; }
# The warning for an interval the doubles cannot resolve (in memory and streamed), none otherwise.
for slabs in "" "--slab-layers 1"; do
  "$tptd" intervol "$dir/c4.nrrd" --alpha 0.1 --beta 0.1000000000000001 --stats none $slabs \
    2>"$dir/err.txt"
  grep -q "warning: the interval \[0.1, 0.1000000000000001\] is narrower than 2^-40" "$dir/err.txt" \
    && echo "ok: thin interval warned ${slabs:-in memory}" \
    || { echo "FAIL: no thin-interval warning ${slabs:-in memory}"; cat "$dir/err.txt"; fail=1; }
  "$tptd" intervol "$dir/c4.nrrd" --alpha 0.1 --beta 0.2 --stats none $slabs 2>"$dir/err.txt"
  [ ! -s "$dir/err.txt" ] && echo "ok: no warning for [0.1, 0.2] ${slabs:-in memory}" \
    || { echo "FAIL: warning for [0.1, 0.2]"; cat "$dir/err.txt"; fail=1; }
done
exit $fail
