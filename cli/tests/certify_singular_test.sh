#!/usr/bin/env bash
# Singular isovalues (issue 11; docs/volumes.md, "Critical values"; docs/certify.md): on a CT-like
# integer volume, isovalues and interval bounds at face saddle values k + 1/2 and at sample values
# k give clean meshes (no duplicate points, no degenerate elements, no non-manifold edges, vertices
# or triangles, no flat or inverted tets) of the side just below the value, and `tptd certify`
# certifies that side ("side": "below"): built in process, and read back from the files that
# `tptd isosurface` / `tptd intervol` write, certified at the regular value below.
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
# 14 x 13 x 12 uint8 samples: a smooth field 144..156 plus noise -1..1 (a fixed LCG).
python3 - "$dir/ct.raw" <<'EOF'
import math, sys
x, out = 2024, bytearray()
for k in range(12):
    for j in range(13):
        for i in range(14):
            x = (x * 6364136223846793005 + 1442695040888963407) % 2**64
            f = 150 + 4 * math.sin(i / 2.5) * math.cos(j / 3.0) + 2 * math.cos(k / 2.0)
            out.append(round(f) + (x >> 33) % 3 - 1)
open(sys.argv[1], "wb").write(out)
EOF
raw=("$dir/ct.raw" --dims 14,13,12 --type uint8)
check() {  # description want_exit want_match(1|0) json-file exit
  python3 - "$4" "$5" "$2" "$3" <<'EOF' && echo "ok: $1" || { echo "FAIL: $1"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))
assert sys.argv[2] == sys.argv[3], "exit %s, want %s" % (sys.argv[2], sys.argv[3])
assert all(t["side"] == "below" or t["infinite"] for t in d["thresholds"]), d["thresholds"]
assert any(t["side"] == "below" for t in d["thresholds"])
assert all(t["critical"]["kind"] in ("face saddle", "sample", "body saddle", "degenerate critical set")
           for t in d["thresholds"] if t["side"])
m = d["mesh"]
for k in ["duplicate_vertices", "degenerate_elements", "duplicate_elements", "non_manifold_edges",
          "non_manifold_triangles", "non_manifold_vertices", "inverted_tets", "flat_tets"]:
    assert m[k] == 0, (k, m)
assert m["betti_claimed"], m
if sys.argv[4] == "1":
    assert d["status"] == "match" and d["differs"] == [], d["differs"]
EOF
}
for w in 150.5 149.5 151.5 151; do
  for s in tptd std 5fold 6fold; do
    "$tptd" certify "${raw[@]}" --iso $w --scheme $s --json >"$dir/out.json"; e=$?
    case $s in tptd|std) check "isosurface $s at $w: clean, the side below certified" 0 1 "$dir/out.json" $e;;
      *) check "isosurface $s at $w: clean (its topology may differ)" $e 0 "$dir/out.json" $e;; esac
  done
done
for iv in "150.5 152.5" "147.5 150.5" "149.5 151" "-inf 150.5" "151 inf"; do
  set -- $iv
  for s in tptd ctd std 5fold; do
    "$tptd" certify "${raw[@]}" --alpha $1 --beta $2 --scheme $s --json >"$dir/out.json"; e=$?
    case $s in tptd|ctd) check "interval volume $s [$1, $2]: clean, the side below certified" 0 1 "$dir/out.json" $e;;
      *) check "interval volume $s [$1, $2]: clean" $e 0 "$dir/out.json" $e;; esac
  done
done
# The written files: clean, and the trilinear topology of the regular value below.
below() { python3 -c 'import json, sys; print(" ".join(t["value"] for t in json.load(open(sys.argv[1]))["thresholds"]))' "$1"; }
"$tptd" certify "${raw[@]}" --iso 150.5 --json >"$dir/side.json"
"$tptd" isosurface "${raw[@]}" --iso 150.5 -o "$dir/s.ply" --stats none
"$tptd" certify "${raw[@]}" --iso "$(below "$dir/side.json")" --mesh "$dir/s.ply" >"$dir/out.txt"; e=$?
[ $e = 0 ] && echo "ok: the written isosurface at 150.5 certifies at the regular value below" || { echo "FAIL: written isosurface: exit $e"; cat "$dir/out.txt"; fail=1; }
"$tptd" certify "${raw[@]}" --alpha 149.5 --beta 151 --scheme ctd --json >"$dir/side.json"
read -r a b <<<"$(below "$dir/side.json")"
"$tptd" intervol "${raw[@]}" --alpha 149.5 --beta 151 --scheme ctd -o "$dir/i.vtu" --stats none
"$tptd" certify "${raw[@]}" --alpha "$a" --beta "$b" --mesh "$dir/i.vtu" >"$dir/out.txt"; e=$?
[ $e = 0 ] && echo "ok: the written CTD interval volume [149.5, 151] certifies below both bounds" || { echo "FAIL: written interval volume: exit $e"; cat "$dir/out.txt"; fail=1; }
[ $fail = 0 ] && echo "all singular isovalue checks passed"
exit $fail
