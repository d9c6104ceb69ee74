#!/usr/bin/env bash
# tptd fuzz end to end: --help, usage errors (exit 2, one line), a short seeded run (deterministic
# bytes with --no-timing), shards, and the replay of the committed corpus. Writes only into a temp dir.
set -u
tptd=$1
corpus=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check_status() {  # expected-status description command...
  local want=$1 what=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, want $want"; head -c 600 "$tmp/err"; head -c 600 "$tmp/out"; fail=1
  else
    echo "ok: $what"
  fi
}
check_status 0 "fuzz --help" "$tptd" fuzz --help
for bad in "--dist gaussian" "--dist uniform,uniform" "--schemes 6fold" "--cells x" "--cells -3" "--seconds 0" \
           "--shard 3/3" "--shard 1" "--frob" "--seed" "--replay /nonexistent/x.cell" "--replay $corpus --cells 3"; do
  # shellcheck disable=SC2086
  check_status 2 "usage error: $bad" "$tptd" fuzz $bad
  if [ "$(wc -l <"$tmp/err")" != 1 ] || ! grep -q '^tptd fuzz: ' "$tmp/err"; then
    echo "FAIL: usage error '$bad' is not one 'tptd fuzz:' line"; cat "$tmp/err"; fail=1
  fi
done

# A short seeded run over every distribution: the same bytes twice, JSON keys in a stable order.
"$tptd" fuzz --cells 300 --seed 1 --json --no-timing --no-progress --max-shrink 2 >"$tmp/a.json" 2>"$tmp/a.err"
st=$?
"$tptd" fuzz --cells 300 --seed 1 --json --no-timing --no-progress --max-shrink 2 >"$tmp/b.json" 2>/dev/null
if [ $st -gt 1 ]; then echo "FAIL: fuzz run exit $st"; cat "$tmp/a.err"; fail=1; fi
cmp -s "$tmp/a.json" "$tmp/b.json" && echo "ok: deterministic json" || { echo "FAIL: json differs"; fail=1; }
case "$(cat "$tmp/a.json")" in
  '{"seed":1,"schemes":"tptd,std,ctd","shard":"0/1","dists":"uniform,ints,decimal,perturbed,extreme,boundary","cells_limit":300,"seconds_limit":-1,"max_shrink":2,"max_listed":50,"start":0,"last_item":299,"cells":300,"failures":'*'"distributions":[{"name":"uniform","cells":50,'*) echo "ok: json summary" ;;
  *) echo "FAIL: json summary: $(head -c 300 "$tmp/a.json")"; fail=1 ;;
esac
[ -s "$tmp/a.err" ] && { echo "FAIL: stderr not empty without --progress"; head -c 300 "$tmp/a.err"; fail=1; }
[ -z "$(ls -A "$tmp" | grep -v -e '^a\.' -e '^b\.' -e '^out$' -e '^err$')" ] || { echo "FAIL: files written"; ls "$tmp"; fail=1; }

# --progress writes the live line to stderr; the text summary has the table.
"$tptd" fuzz --cells 60 --dist uniform --progress >"$tmp/p.out" 2>"$tmp/p.err"
grep -q 'cells/s' "$tmp/p.err" && echo "ok: progress line" || { echo "FAIL: no progress line"; fail=1; }
grep -q '^uniform    tptd' "$tmp/p.out" && echo "ok: text table" || { echo "FAIL: text table"; head "$tmp/p.out"; fail=1; }

# Failures go to --corpus DIR and replay as recorded.
"$tptd" fuzz --dist decimal --schemes tptd --cells 3000 --seed 1 --corpus "$tmp/corpus" --max-shrink 1 --no-progress >"$tmp/c.out" 2>&1
if ls "$tmp/corpus"/*.cell >/dev/null 2>&1; then
  check_status 0 "replay of fresh failures" "$tptd" fuzz --replay "$tmp/corpus"
  grep -q 'reproduce: tptd verify' "$tmp/c.out" && echo "ok: reproducer printed" || { echo "FAIL: no reproducer"; fail=1; }
else
  echo "note: no failure in 3000 decimal cells (the near-tie findings are fixed?)"
fi

# The committed corpus behaves as recorded.
check_status 0 "replay of the committed corpus" "$tptd" fuzz --replay "$corpus"
[ $fail = 0 ] && echo "all fuzz cli checks passed"
exit $fail
