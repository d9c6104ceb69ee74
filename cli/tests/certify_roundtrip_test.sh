#!/usr/bin/env bash
# `tptd certify --mesh` on meshes written by `tptd isosurface` and `tptd intervol` in every format
# our writers produce (.ply, .obj; .vtu, .msh 4.1, .msh 2.2, .mesh; and .pvtu, streamed in slabs of
# 2 layers, whose pieces repeat the vertices of the planes between them): each read back must certify
# (exit 0) with the same verdict and Betti numbers as the mesh certified in process; a 6-fold mesh
# written and read back must fail (exit 1) like the in-process one.
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
vol=(--synthetic random --size 7 --seed 3)
betti() { python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["status"], d["trilinear"]["betti"], d["mesh"]["betti"])' "$1"; }
run() {  # want description certify-args...
  local want=$1 what=$2; shift 2
  "$tptd" certify "${vol[@]}" "$@" --json >"$dir/out.json" 2>"$dir/err.txt"
  local got=$?
  if [ "$got" != "$want" ]; then echo "FAIL: $what: exit $got, want $want"; cat "$dir/err.txt"; fail=1; return 1; fi
  betti "$dir/out.json"
}
for scheme in tptd 6fold; do
  want=0; [ $scheme = 6fold ] && want=1
  ref=$(run $want "isosurface $scheme in process" --iso 0.5 --scheme $scheme)
  for ext in ply obj pvtu; do
    extra=(); [ $ext = pvtu ] && extra=(--slab-layers 2)
    "$tptd" isosurface "${vol[@]}" --iso 0.5 --scheme $scheme "${extra[@]}" -o "$dir/s.$ext" \
      --stats none || fail=1
    got=$(run $want "isosurface $scheme .$ext" --iso 0.5 --mesh "$dir/s.$ext")
    [ "$got" = "$ref" ] && echo "ok: isosurface $scheme .$ext: $got" || { echo "FAIL: isosurface $scheme .$ext: '$got', in process '$ref'"; fail=1; }
  done
  ref=$(run $want "interval volume $scheme in process" --alpha 0.3 --beta 0.55 --scheme $scheme)
  for out in t.vtu t.msh t22.msh t.mesh t.pvtu; do
    extra=(); [ $out = t22.msh ] && extra=(--msh22); [ $out = t.pvtu ] && extra=(--slab-layers 2)
    "$tptd" intervol "${vol[@]}" --alpha 0.3 --beta 0.55 --scheme $scheme -o "$dir/$out" "${extra[@]}" --stats none || fail=1
    got=$(run $want "interval volume $scheme $out" --alpha 0.3 --beta 0.55 --mesh "$dir/$out")
    [ "$got" = "$ref" ] && echo "ok: interval volume $scheme $out: $got" || { echo "FAIL: interval volume $scheme $out: '$got', in process '$ref'"; fail=1; }
  done
done
[ $fail = 0 ] && echo "all certify round trips passed"
exit $fail
