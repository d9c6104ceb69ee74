#!/usr/bin/env bash
# End-to-end checks of the whole-volume commands: bad input is a one-line error with exit status 2
# and nothing is written; good runs write the file, are byte-identical across thread counts, and
# --stats json is one JSON object.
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
    echo "FAIL: $what: exit $got, want $want"; cat "$dir/err.txt"; fail=1
  elif [ "$want" = 2 ] && [ "$(wc -l <"$dir/err.txt")" != 1 ]; then
    echo "FAIL: $what: error is not one line:"; cat "$dir/err.txt"; fail=1
  else
    echo "ok: $what"
  fi
}
nothing_written() {
  local left
  left=$(ls -A "$dir/o" 2>/dev/null)
  [ -z "$left" ] || { echo "FAIL: $1 left files behind: $left"; fail=1; }
}
mkdir -p "$dir/o"
for cmd in intervol isosurface decompose; do
  expect 0 "$cmd --help" "$tptd" $cmd --help
  head -n 1 "$dir/out.txt" | grep -q "^usage: tptd $cmd " \
    || { echo "FAIL: $cmd --help does not start with its usage"; fail=1; }
done

# The three commands share one flow (cli/volume_run.h): every bad input gives each of them the same
# one-line error (up to the command's name and the output's extension), exit status 2 and no file.
printf 'abc' >"$dir/short.raw"
# Seven float32 zeros, then a NaN (little-endian 0x7fc00000).
printf '\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\0\xc0\x7f' >"$dir/nan.raw"
mkdir -p "$dir/d/dir.vtu" "$dir/d/dir.ply"
# same_error [--tets-only] description arguments...: OUT.EXT stands for the output file with the
# command's extension (.vtu, or .ply for isosurface); --tets-only compares the message only between
# intervol and decompose (isosurface names the surface formats instead).
same_error() {
  local compare="intervol isosurface decompose"
  [ "$1" = --tets-only ] && { compare="intervol decompose"; shift; }
  local what=$1; shift
  local cmd ext arg first="" msg
  for cmd in intervol isosurface decompose; do
    ext=vtu; [ $cmd = isosurface ] && ext=ply
    local argv=()
    # isosurface needs --iso for a file input; the others take their defaults.
    [ $cmd = isosurface ] && argv+=(--iso 0)
    for arg in "$@"; do arg=${arg//OUT/$dir/o/m}; argv+=("${arg//.EXT/.$ext}"); done
    expect 2 "$cmd: $what" "$tptd" $cmd "${argv[@]}"
    case " $compare " in *" $cmd "*) ;; *) continue ;; esac
    msg=$(sed -e "s/tptd $cmd/tptd CMD/g" -e "s/\.$ext/.EXT/g" "$dir/err.txt")
    if [ -z "$first" ]; then
      first=$msg
    elif [ "$msg" != "$first" ]; then
      echo "FAIL: $what: $cmd says '$msg', intervol '$first'"; fail=1
    fi
  done
  nothing_written "$what"
}
sphere=(--synthetic sphere --size 8)
same_error "unknown option" "${sphere[@]}" --bogus -o OUT.EXT
same_error "option without its value" "${sphere[@]}" -o
same_error "unknown scheme" "${sphere[@]}" --scheme 7fold -o OUT.EXT
same_error "unknown stats format" "${sphere[@]}" --stats xml -o OUT.EXT
same_error "size out of range" --synthetic sphere --size 1 -o OUT.EXT
same_error "size not a number" --synthetic sphere --size 8.5 -o OUT.EXT
same_error "unknown synthetic volume" --synthetic nope -o OUT.EXT
same_error "no input" -o OUT.EXT
same_error "input file and synthetic volume" "$dir/a.nii" "${sphere[@]}" -o OUT.EXT
same_error "two input files" "$dir/a.nii" "$dir/b.nii" -o OUT.EXT
same_error "raw input without --dims" "$dir/short.raw" --type uint8 -o OUT.EXT
same_error "missing input file" "$dir/none.nii" -o OUT.EXT
same_error "unknown input extension" "$dir/short.raw" -o OUT.EXT
same_error "truncated raw data" "$dir/short.raw" --dims 4,4,4 --type uint8 -o OUT.EXT
same_error "NaN sample" "$dir/nan.raw" --dims 2,2,2 --type float32 -o OUT.EXT
same_error "unwritable output directory" "${sphere[@]}" -o "$dir/no/such/m.EXT"
same_error --tets-only "unknown output extension" "${sphere[@]}" -o OUT.xyz
same_error "output is a directory" "${sphere[@]}" -o "$dir/d/dir.EXT"

# The TPTD fallback warning (VolumeStats::tptd_fallbacks) is printed by the shared flow for every
# command (tested in cli/tests/volume_run_test.cpp with a library call that reports fallbacks). No
# finite volume is known to reach it: decompose_tptd throws only for saddle counts the paper rules
# out, and core counts saddles exactly (docs/volumes.md).

# What only one command checks.
expect 2 "alpha > beta" "$tptd" intervol "${sphere[@]}" --alpha 1 --beta 0 -o "$dir/o/m.vtu"
expect 2 "alpha is NaN" "$tptd" intervol "${sphere[@]}" --alpha nan --beta 0 -o "$dir/o/m.vtu"
expect 2 "intervol rejects --iso" "$tptd" intervol "${sphere[@]}" --iso 0
expect 2 "isosurface rejects --alpha" "$tptd" isosurface "${sphere[@]}" --alpha 0
expect 2 "isosurface without --iso value" "$tptd" isosurface "${sphere[@]}" --iso -o "$dir/o/s.ply"
expect 2 "isosurface of a file without --iso" \
  "$tptd" isosurface "$dir/nan.raw" --dims 2,2,2 --type float32
grep -q -- "--iso W is required" "$dir/err.txt" \
  || { echo "FAIL: no '--iso W is required'"; fail=1; }
expect 2 "decompose --scheme std without --iso" "$tptd" decompose "${sphere[@]}" --scheme std
expect 2 "isosurface rejects --compress" "$tptd" isosurface "${sphere[@]}" --compress
for cmd in intervol decompose; do
  expect 2 "$cmd --compress into .msh" "$tptd" $cmd "${sphere[@]}" --compress -o "$dir/o/m.msh"
  grep -q -- "--compress needs a .vtu output" "$dir/err.txt" \
    || { echo "FAIL: $cmd: no '--compress needs a .vtu output'"; fail=1; }
done
nothing_written "one command's checks"

expect 0 "intervol, 1 thread" "$tptd" intervol --synthetic tangle --size 12 --threads 1 -o "$dir/o/t1.vtu" --stats none
expect 0 "intervol, 2 threads" "$tptd" intervol --synthetic tangle --size 12 --threads 2 -o "$dir/o/t2.vtu" --stats none
cmp -s "$dir/o/t1.vtu" "$dir/o/t2.vtu" && echo "ok: 1 and 2 threads write identical files" \
  || { echo "FAIL: files differ between thread counts"; fail=1; }
expect 0 "intervol --no-fsync" "$tptd" intervol --synthetic tangle --size 12 --threads 2 --no-fsync -o "$dir/o/t3.vtu" --stats none
cmp -s "$dir/o/t1.vtu" "$dir/o/t3.vtu" && echo "ok: --no-fsync writes the same file" \
  || { echo "FAIL: --no-fsync changes the file"; fail=1; }
for cmd in intervol isosurface decompose; do
  "$tptd" $cmd --help | grep -q -- "--no-fsync:" && echo "ok: $cmd --help has --no-fsync" \
    || { echo "FAIL: $cmd --help lacks --no-fsync"; fail=1; }
done
for cmd in intervol decompose; do
  "$tptd" $cmd --help | grep -q -- "--compress:" && echo "ok: $cmd --help has --compress" \
    || { echo "FAIL: $cmd --help lacks --compress"; fail=1; }
done
expect 0 "isosurface" "$tptd" isosurface --synthetic sphere --size 12 --iso 0 -o "$dir/o/s.ply" --stats none
[ -s "$dir/o/s.ply" ] || { echo "FAIL: no PLY written"; fail=1; }
expect 0 "stats json" "$tptd" decompose --synthetic random --size 6 --stats json
python3 -c 'import json,sys; json.load(open(sys.argv[1]))' "$dir/out.txt" 2>/dev/null \
  && echo "ok: --stats json parses" || { echo "FAIL: --stats json is not JSON"; head -c 300 "$dir/out.txt"; fail=1; }
[ $fail = 0 ] && echo "all volume cli checks passed"
exit $fail
