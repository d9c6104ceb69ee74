#!/usr/bin/env bash
# End-to-end checks of streaming (issue 13; cli/volume_stream.h): a run streamed by slabs writes
# the same file, byte for byte, as the in-memory run, for every streamable format and command; a
# .pvtu is one piece per slab, the same for any thread count; a run that cannot fit is refused at
# once with a one-line error naming the option, exit status 2, and nothing written.
# Usage: stream_cli_test.sh TPTD [MPIRUN]   (with MPIRUN: the 2-rank .pvtu equals the 1-process one)
set -u
tptd=$1
mpirun=${2:-}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
note() { echo "$1"; }
bad() { echo "FAIL: $1"; fail=1; }
run() {  # description command...: must exit 0
  local what=$1; shift
  if "$@" >"$dir/out.txt" 2>"$dir/err.txt"; then note "ok: $what"; else
    bad "$what: exit $?"; cat "$dir/err.txt"; fi
}
same() {  # description a b
  if cmp -s "$2" "$3"; then note "ok: $1"; else bad "$1: $2 and $3 differ"; fi
}
refused() {  # description pattern command...: exit 2, one line matching pattern, nothing in o/
  local what=$1 pattern=$2; shift 2
  rm -rf "$dir/o"; mkdir -p "$dir/o"
  "$@" >"$dir/out.txt" 2>"$dir/err.txt"
  local got=$?
  if [ "$got" != 2 ]; then bad "$what: exit $got, want 2"; cat "$dir/err.txt"
  elif [ "$(wc -l <"$dir/err.txt")" != 1 ] || ! grep -q -- "$pattern" "$dir/err.txt"; then
    bad "$what: message"; cat "$dir/err.txt"
  elif [ -n "$(ls -A "$dir/o")" ]; then bad "$what: left $(ls -A "$dir/o")"
  else note "ok: $what"; fi
}

vol=(--synthetic random --size 14 --seed 5)
# Every streamable single-file format: streamed in slabs of 1, 3 and 20 layers = in memory.
for cmd_ext in "intervol msh" "intervol mesh" "decompose msh" "isosurface ply" "isosurface obj"; do
  set -- $cmd_ext
  cmd=$1 ext=$2
  extra=()
  [ "$cmd" = isosurface ] && extra=(--iso 0.5)
  [ "$cmd" = intervol ] && extra=(--alpha 0.35 --beta 0.6 --scheme ctd)
  run "$cmd .$ext in memory" "$tptd" $cmd "${vol[@]}" "${extra[@]}" -o "$dir/mem.$ext" --stats none
  for h in 1 3 20; do
    run "$cmd .$ext streamed, $h layers" "$tptd" $cmd "${vol[@]}" "${extra[@]}" \
      --slab-layers $h --threads 2 -o "$dir/s$h.$ext" --stats json
    grep -q '"stream": {"slabs"' "$dir/out.txt" || bad "$cmd: the stats do not say streamed"
    same "$cmd .$ext streamed ($h layers) = in memory" "$dir/mem.$ext" "$dir/s$h.$ext"
  done
done
run "msh22 in memory" "$tptd" intervol "${vol[@]}" --msh22 -o "$dir/m22.msh" --stats none
run "msh22 streamed" "$tptd" intervol "${vol[@]}" --msh22 --slab-layers 4 -o "$dir/s22.msh" \
  --stats none
same "msh22 streamed = in memory" "$dir/m22.msh" "$dir/s22.msh"

# Meshes large enough to be padded (>= 2^16 points + cells; docs/file-formats.md): streamed in
# place where the directory's file system allows (ext4, XFS: /tmp here) and by copying on tmpfs
# (/dev/shm), in slabs of 3 and 17 layers, the in-memory file; tptd certify reads each.
shm=""
if [ "$(stat -f -c %T /dev/shm 2>/dev/null)" = tmpfs ]; then shm=$(mktemp -d /dev/shm/tptd-XXXXXX)
  trap 'rm -rf "$dir" "$shm"' EXIT; fi
for case in "intervol msh" "intervol mesh" "intervol22 msh" "isosurface ply" "isosurface obj"; do
  set -- $case
  cmd=$1 ext=$2 extra=()
  src=(--synthetic sphere --size 48)  # 22926 vertices, 100934 tets
  check=(--alpha -inf --beta 0)
  [ "$cmd" = intervol22 ] && cmd=intervol extra=(--msh22)
  [ "$cmd" = isosurface ] && src=(--synthetic sphere --size 80) check=(--iso 0)  # 63432 faces
  run "padded $case in memory" "$tptd" $cmd "${src[@]}" "${extra[@]}" -o "$dir/pm.$ext" \
    --stats none
  grep -aq "padding" "$dir/pm.$ext" && note "ok: padded $case has a pad" || bad "$case: no pad"
  for h in 3 17; do
    for where in "$dir" $shm; do
      run "padded $case streamed ($h layers, $where)" "$tptd" $cmd "${src[@]}" "${extra[@]}" \
        --slab-layers $h --threads 2 -o "$where/ps.$ext" --stats none
      same "padded $case streamed ($h layers, $where) = in memory" "$dir/pm.$ext" "$where/ps.$ext"
      [ "$(ls -A "$where" | grep -c tmp)" = 0 ] || bad "padded $case: a temporary is left"
      rm -f "$where/ps.$ext"
    done
  done
  run "certify reads the padded $case" "$tptd" certify "${src[@]}" "${check[@]}" \
    --mesh "$dir/pm.$ext"
  grep -q "verdict: match" "$dir/out.txt" \
    || bad "certify padded $case: $(grep verdict "$dir/out.txt")"
done

# The stats of a streamed run count what the in-memory run counts (tets, cells per case).
"$tptd" intervol "${vol[@]}" --stats json >"$dir/a.json"
"$tptd" intervol "${vol[@]}" --slab-layers 5 --stats json >"$dir/b.json"
strip() { sed -E 's/"seconds": \{[^}]*\}//; s/, "stream": \{[^}]*\}//' "$1"; }
if [ "$(strip "$dir/a.json")" = "$(strip "$dir/b.json")" ]; then note "ok: same stats streamed"
else bad "stats differ"; cat "$dir/a.json" "$dir/b.json"; fi

# .pvtu: one .vtu piece per slab (13 cell layers / 4 = 4 slabs), the same bytes for 1 and 2 threads.
mkdir -p "$dir/p1" "$dir/p2" "$dir/p3" "$dir/pm"
run "pvtu, 1 thread" "$tptd" intervol "${vol[@]}" --slab-layers 4 --threads 1 -o "$dir/p1/v.pvtu"
run "pvtu, 2 threads" "$tptd" intervol "${vol[@]}" --slab-layers 4 --threads 2 -o "$dir/p2/v.pvtu"
n=$(ls "$dir/p1/v" 2>/dev/null | grep -c '\.vtu$')
[ "$n" = 4 ] && note "ok: 4 pieces" || bad "pvtu: $n pieces, want 4"
if diff -r "$dir/p1" "$dir/p2" >/dev/null; then note "ok: pvtu identical for 1 and 2 threads"
else bad "pvtu differs between thread counts"; fi
grep -c '<Piece Source="v/v_0000[0-3].vtu"/>' "$dir/p1/v.pvtu" | grep -q '^4$' \
  && note "ok: the index names the 4 pieces" || bad "pvtu index"
# A shorter run under the same name leaves only its own pieces (the older ones are removed).
mkdir -p "$dir/p4"
run "pvtu, 4 layers per slab" "$tptd" intervol "${vol[@]}" --slab-layers 4 -o "$dir/p4/v.pvtu"
run "pvtu again, 7 layers per slab" "$tptd" intervol "${vol[@]}" --slab-layers 7 -o "$dir/p4/v.pvtu"
n=$(ls "$dir/p4/v" | grep -c '\.vtu$')
[ "$n" = 2 ] && note "ok: 2 pieces after the shorter run" || bad "pvtu rerun: $n pieces, want 2"
run "pvtu isosurface" "$tptd" isosurface "${vol[@]}" --iso 0.5 --slab-layers 6 -o "$dir/p3/s.pvtu"
if [ -n "$mpirun" ]; then
  run "mpirun -n 2 pvtu" $mpirun -n 2 "$tptd" intervol "${vol[@]}" --slab-layers 4 --threads 1 \
    -o "$dir/pm/v.pvtu"
  if diff -r "$dir/p1" "$dir/pm" >/dev/null; then note "ok: 2 ranks write the 1-process pvtu"
  else bad "2-rank pvtu differs"; diff -r "$dir/p1" "$dir/pm" | head -5; fi
  grep -q "2 ranks" "$dir/out.txt" && note "ok: rank 0 reports 2 ranks" || bad "ranks in stats"
  [ "$(grep -c 'tptd intervol:' "$dir/out.txt")" = 1 ] && note "ok: one report" \
    || bad "stats printed by more than rank 0"
  # 3 ranks for 4 slabs (shares of 1, 1 and 2 slabs), every scheme: the 1-process pieces.
  for scheme in tptd ctd std 6fold 5fold; do
    rm -rf "$dir/q1" "$dir/q3"; mkdir -p "$dir/q1" "$dir/q3"
    "$tptd" intervol "${vol[@]}" --scheme $scheme --slab-layers 4 -o "$dir/q1/v.pvtu" \
      --stats none 2>"$dir/err.txt" || bad "$scheme: 1 process failed"
    $mpirun -n 3 "$tptd" intervol "${vol[@]}" --scheme $scheme --slab-layers 4 \
      -o "$dir/q3/v.pvtu" --stats none 2>"$dir/err.txt" || bad "$scheme: 3 ranks failed"
    if diff -r "$dir/q1" "$dir/q3" >/dev/null; then note "ok: 3 ranks = 1 process ($scheme)"
    else bad "3-rank pvtu differs ($scheme)"; fi
  done
  # Every rank refuses (mpirun adds its own report): a non-zero exit, the message, no file.
  rm -rf "$dir/o"; mkdir -p "$dir/o"
  if $mpirun -n 2 "$tptd" intervol "${vol[@]}" -o "$dir/o/x.vtu" >"$dir/out.txt" 2>"$dir/err.txt"
  then bad "mpirun with a .vtu output: exit 0"
  elif ! grep -q "must be a .pvtu" "$dir/err.txt"; then bad "mpirun .vtu: message"
  elif [ -n "$(ls -A "$dir/o")" ]; then bad "mpirun .vtu: left files"
  else note "ok: mpirun with a .vtu output is refused"; fi
fi

# Refusals before any work: too big for memory with a .vtu output; not even one slab fits; a raw
# header bigger than its file.
refused ".vtu over --memory" "stream it in slabs" \
  "$tptd" intervol "${vol[@]}" --memory 10K -o "$dir/o/x.vtu"
refused "one slab over --memory" "raise --memory" \
  "$tptd" intervol "${vol[@]}" --memory 2K -o "$dir/o/x.msh"
refused "--slab-layers with .vtu" "streamed output" \
  "$tptd" intervol "${vol[@]}" --slab-layers 2 -o "$dir/o/x.vtu"
printf 'abcdefgh' >"$dir/tiny.raw"
refused "raw dims larger than the file" "tiny.raw" \
  "$tptd" intervol "$dir/tiny.raw" --dims 100000,100000,100000 -o "$dir/o/x.msh"
refused "bad --memory" "--memory" "$tptd" intervol "${vol[@]}" --memory lots

# Over the memory limit with a streamable output: streamed by itself, same file.
# (40^3 samples: about 1.9 MB in memory by the estimate, a slab of 1 layer about 0.6 MB.)
big=(--synthetic random --size 40 --seed 2)
run "auto-streamed" "$tptd" intervol "${big[@]}" --memory 1M -o "$dir/auto.msh"
grep -q "streamed:" "$dir/out.txt" && note "ok: says streamed" || bad "not streamed"
run "in memory (.msh)" "$tptd" intervol "${big[@]}" -o "$dir/mem2.msh" --stats none
same "auto-streamed = in memory" "$dir/mem2.msh" "$dir/auto.msh"

exit $fail
