#!/usr/bin/env bash
# tptd prove --merge and tptd fuzz --merge: the shards' --json outputs added up print exactly what
# the unsharded run prints (--json, text, --markdown), timing fields apart, for 2 and 3 shards;
# shards that are not exactly one campaign (a missing shard, a duplicate, mixed seeds, a malformed
# or unreadable file, campaign options given with --merge) exit 2 with a one-line error.
# Timing fields: prove --json "seconds" (top level and per scheme), the text's and Markdown's
# "N s" of the first line and their cells/s column; fuzz: none with --no-timing.
set -u
tptd=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
untimed_json() { sed -E 's/"seconds":[-0-9.e+]+/"seconds":T/g' "$1"; }
# The first line's "N s" and the last column (cells/s) of the table rows.
untimed_text() { sed -E 's/[0-9.]+ s(\.?)$/T s\1/; s/ [0-9]+ \|$/ R |/; s/ +[0-9]+$/ R/' "$1"; }
same() {  # description filter file1 file2
  if diff <($2 "$3") <($2 "$4") >"$dir/diff"; then
    echo "ok: $1"
  else
    echo "FAIL: $1"; head -20 "$dir/diff"; fail=1
  fi
}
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

# prove: more 6-fold failures than the shrink budget (20), so the merge has to spend it as one run.
prove=(prove --no-catalogue --random 100 --seed 3 --require 6fold,tptd)
"$tptd" "${prove[@]}" --json >"$dir/p.json"
"$tptd" "${prove[@]}" >"$dir/p.txt"
"$tptd" "${prove[@]}" --markdown >"$dir/p.md"
grep -q '"failures":[0-9][0-9]' "$dir/p.json" ||
  { echo "FAIL: the prove campaign fails too little"; fail=1; }
for n in 2 3; do
  files=()
  for ((i = n - 1; i >= 0; i--)); do
    "$tptd" "${prove[@]}" --shard $i/$n --json >"$dir/p$i-$n.json"
    files+=("$dir/p$i-$n.json")
  done
  "$tptd" prove --merge "${files[@]}" --json >"$dir/m.json"
  same "prove: $n shards merged, --json" untimed_json "$dir/p.json" "$dir/m.json"
  "$tptd" prove --merge "${files[@]}" >"$dir/m.txt"
  same "prove: $n shards merged, text" untimed_text "$dir/p.txt" "$dir/m.txt"
  "$tptd" prove --merge "${files[@]}" --markdown >"$dir/m.md"
  same "prove: $n shards merged, --markdown" untimed_text "$dir/p.md" "$dir/m.md"
done
check_status 1 "prove --merge: the campaign's exit status" "$tptd" prove --merge "$dir"/p?-3.json
"$tptd" prove --no-catalogue --random 100 --seed 4 --require 6fold,tptd --shard 1/3 --json \
  >"$dir/seed4.json"
echo '{"random":160,"seed":3' >"$dir/cut.json"
check_status 2 "prove --merge: a missing shard" \
  "$tptd" prove --merge "$dir/p0-3.json" "$dir/p1-3.json"
check_status 2 "prove --merge: a duplicate shard" \
  "$tptd" prove --merge "$dir/p0-3.json" "$dir/p1-3.json" "$dir/p1-3.json" "$dir/p2-3.json"
check_status 2 "prove --merge: mixed seeds" \
  "$tptd" prove --merge "$dir/p0-3.json" "$dir/seed4.json" "$dir/p2-3.json"
check_status 2 "prove --merge: shards of 2 and of 3" \
  "$tptd" prove --merge "$dir/p0-3.json" "$dir/p1-2.json" "$dir/p2-3.json"
check_status 2 "prove --merge: a malformed file" \
  "$tptd" prove --merge "$dir/p0-3.json" "$dir/cut.json" "$dir/p2-3.json"
check_status 2 "prove --merge: fuzz output" "$tptd" prove --merge "$dir/p0-3.json" "$dir/p.txt"
check_status 2 "prove --merge: an unreadable file" "$tptd" prove --merge "$dir/none.json"
check_status 2 "prove --merge: no file" "$tptd" prove --merge --json
check_status 2 "prove --merge with a campaign option" \
  "$tptd" prove --merge "$dir"/p?-3.json --seed 3

# fuzz, 2 shards: every distribution, no failure.
fuzz=(fuzz --cells 600 --seed 5)
"$tptd" "${fuzz[@]}" --json --no-timing >"$dir/f.json"
"$tptd" "${fuzz[@]}" --no-timing >"$dir/f.txt"
"$tptd" "${fuzz[@]}" --shard 1/2 --json >"$dir/f1.json"
"$tptd" "${fuzz[@]}" --shard 0/2 --json --no-timing >"$dir/f0.json"
"$tptd" fuzz --merge "$dir/f1.json" "$dir/f0.json" --json --no-timing >"$dir/fm.json"
same "fuzz: 2 shards merged, --json --no-timing" cat "$dir/f.json" "$dir/fm.json"
"$tptd" fuzz --merge "$dir/f1.json" "$dir/f0.json" --no-timing >"$dir/fm.txt"
same "fuzz: 2 shards merged, text --no-timing" cat "$dir/f.txt" "$dir/fm.txt"
# fuzz, 3 shards: three TPTD failures of one kind (open F10 cells of seed 2, items 2360, 2945,
# 3477); one run shrinks the first two, shard 0 (3477 alone) shrinks its one: the merge lists it
# unshrunk, as one run does. (Seed 1's items 1989, 2235, 3299 were used until 3299 was fixed.)
fuzz=(fuzz --dist extreme --schemes tptd --start 2358 --cells 1120 --seed 2)
"$tptd" "${fuzz[@]}" --json --no-timing >"$dir/e.json"
"$tptd" "${fuzz[@]}" --no-timing >"$dir/e.txt"
for i in 0 1 2; do "$tptd" "${fuzz[@]}" --shard $i/3 --json >"$dir/e$i.json"; done
grep -q '"failures":3,"shrunk":2' "$dir/e.json" || { echo "FAIL: not the 3 failures"; fail=1; }
grep -q '"failures":1,"shrunk":1' "$dir/e0.json" || { echo "FAIL: shard 0 not shrinking"; fail=1; }
"$tptd" fuzz --merge "$dir/e2.json" "$dir/e0.json" "$dir/e1.json" --json --no-timing >"$dir/em.json"
same "fuzz: 3 shards merged, --json --no-timing" cat "$dir/e.json" "$dir/em.json"
"$tptd" fuzz --merge "$dir"/e[0-9].json --no-timing >"$dir/em.txt"
same "fuzz: 3 shards merged, text --no-timing" cat "$dir/e.txt" "$dir/em.txt"
check_status 1 "fuzz --merge: the campaign's exit status" "$tptd" fuzz --merge "$dir"/e[0-9].json
"$tptd" fuzz --dist extreme --schemes tptd --start 2358 --cells 1120 --seed 3 --shard 1/3 --json \
  >"$dir/es2.json"
check_status 2 "fuzz --merge: a missing shard" "$tptd" fuzz --merge "$dir/e0.json" "$dir/e2.json"
check_status 2 "fuzz --merge: a duplicate shard" \
  "$tptd" fuzz --merge "$dir/e0.json" "$dir/e1.json" "$dir/e2.json" "$dir/e0.json"
check_status 2 "fuzz --merge: mixed seeds" \
  "$tptd" fuzz --merge "$dir/e0.json" "$dir/es2.json" "$dir/e2.json"
check_status 2 "fuzz --merge: a malformed file" "$tptd" fuzz --merge "$dir/e0.json" "$dir/cut.json"
check_status 2 "fuzz --merge: prove output" "$tptd" fuzz --merge "$dir/p.json"
check_status 2 "fuzz --merge with a campaign option" \
  "$tptd" fuzz --merge "$dir"/e[0-9].json --cells 5
exit $fail
