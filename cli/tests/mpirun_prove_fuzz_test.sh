#!/usr/bin/env bash
# tptd prove and tptd fuzz under mpirun (a TPTD_MPI build, 2 ranks on this machine only): rank 0
# prints what one process prints (prove --json: "seconds" fields apart; fuzz --no-timing: byte for
# byte), also for a --shard i/n of the campaign, and every rank exits with the campaign's status.
set -u
tptd=$1
mpiexec=$2
mpirun=("$mpiexec" -n 2 --oversubscribe --allow-run-as-root --mca btl self,vader
  --mca oob_tcp_if_include lo)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
untimed_json() { sed -E 's/"seconds":[-0-9.e+]+/"seconds":T/g' "$1"; }
same() {  # description filter file1 file2
  if diff <($2 "$3") <($2 "$4") >"$dir/diff"; then
    echo "ok: $1"
  else
    echo "FAIL: $1"; head -20 "$dir/diff"; fail=1
  fi
}
status() {  # description expected-status got-status
  if [ "$2" = "$3" ]; then
    echo "ok: $1 (exit $3)"
  else
    echo "FAIL: $1: exit $3, want $2"; fail=1
  fi
}

"$tptd" prove --random 2000 --json >"$dir/one.json"
status "prove, one process" 0 $?
"${mpirun[@]}" "$tptd" prove --random 2000 --json >"$dir/mpi.json"
status "prove under mpirun" 0 $?
same "prove --random 2000 --json under mpirun" untimed_json "$dir/one.json" "$dir/mpi.json"

prove=(prove --no-catalogue --random 100 --seed 3 --require 6fold,tptd --shard 1/2 --json)
"$tptd" "${prove[@]}" >"$dir/one.json"
status "prove (failing), one process" 1 $?
"${mpirun[@]}" "$tptd" "${prove[@]}" >"$dir/mpi.json" 2>"$dir/err"
status "prove (failing) under mpirun" 1 $?
# One random cell (item 0, on which 6-fold fails): rank 1's shard is empty and would pass on its
# own; every rank exits with the campaign's 1. Each rank records its exit status and exits 0, so
# that mpirun does not stop the other rank before it has written its own.
one=(prove --no-catalogue --random 1 --seed 1 --require 6fold --no-std --no-ctd)
"$tptd" "${one[@]}" --shard 1/2 >/dev/null
status "prove: the empty shard alone" 0 $?
"${mpirun[@]}" bash -c '"$0" "$@" >/dev/null 2>&1; echo $? >"'"$dir"'/rank$OMPI_COMM_WORLD_RANK"' \
  "$tptd" "${one[@]}"
status "prove (failing) under mpirun, rank 0" 1 "$(cat "$dir/rank0")"
status "prove (failing) under mpirun, rank 1 (its shard empty)" 1 "$(cat "$dir/rank1")"
same "prove --shard 1/2 under mpirun (shards 1/4 and 3/4)" untimed_json "$dir/one.json" \
  "$dir/mpi.json"

"$tptd" fuzz --cells 1200 --json --no-timing >"$dir/one.json"
"${mpirun[@]}" "$tptd" fuzz --cells 1200 --json --no-timing >"$dir/mpi.json"
status "fuzz under mpirun" 0 $?
same "fuzz --cells 1200 --json --no-timing under mpirun" cat "$dir/one.json" "$dir/mpi.json"

fuzz=(fuzz --dist extreme --schemes tptd --start 1980 --cells 1320 --seed 1 --no-timing)
"$tptd" "${fuzz[@]}" >"$dir/one.txt"
"${mpirun[@]}" "$tptd" "${fuzz[@]}" >"$dir/mpi.txt" 2>"$dir/err"
status "fuzz (failing) under mpirun" 1 $?
same "fuzz with failures, text, under mpirun" cat "$dir/one.txt" "$dir/mpi.txt"
exit $fail
