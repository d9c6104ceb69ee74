#!/usr/bin/env bash
# The audit driver (README.md): for each volume and each of its isovalues, every method's
# isosurface (peer_meshes.py), then each mesh certified by `tptd certify` when this build has it,
# then a summary table (audit_summary.py). Usage:
#   benchmarks/audit/run_audit.sh [--out DIR] [--volumes "ch2 brain sphere ..."] [--isovalues N]
#                                 [--methods LIST] [--keep-meshes] [--crop N|NAME=N,...]
#                                 [--stage all|meshes|certify] [--resume] [--docs]
# Volumes: ch2, ch2better (mricron-data), brain (tachyon-doc's raw MR head), and the synthetic
# sphere, dumbbell, marschner-lobb, tangle; default all of them, 10 isovalues each. Needs a built
# tree (build/tptd, build/benchmarks/audit/tptd_audit_dump_volume) and
# benchmarks/install-benchmark-deps.sh. The meshes are deleted after they are certified (they
# reach 200 MB each on ch2) unless --keep-meshes.
#   --crop N     the real volumes (ch2, ch2better, brain) as their centred N^3 blocks; or
#                NAME=N,... per volume (others whole)
#                (crop_volume.py, written to DIR/volumes/), named ch2-N etc.: the full volumes cost
#                about a minute of exact work per mesh
#   --stage      meshes: only make the meshes (kept; e.g. while VTK 9.1 is installed);
#                certify: only certify the meshes already in DIR; all (default): both
#   --resume     do not certify a mesh again that has its .certify.status already
#   --docs       audit_summary.py --docs: the table in docs/audit.md
set -euo pipefail
shopt -s nullglob
cd "$(dirname "$0")/../.."
out=out/audit
volumes="ch2 ch2better brain sphere dumbbell marschner-lobb tangle"
count=10
methods=""
keep=0
crop=0
stage=all
docs=""
resume=0
while [ $# -gt 0 ]; do
  case $1 in
    --out) out=$2; shift 2 ;;
    --volumes) volumes=$2; shift 2 ;;
    --isovalues) count=$2; shift 2 ;;
    --methods) methods=$2; shift 2 ;;
    --keep-meshes) keep=1; shift ;;
    --crop) crop=$2; shift 2 ;;
    --stage) stage=$2; shift 2 ;;
    --docs) docs=--docs; shift ;;
    --resume) resume=1; shift ;;
    *) echo "run_audit.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
tptd=${TPTD:-build/tptd}
py=/usr/bin/python3
templates=/usr/share/mricron/templates
brain=/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109

# The block size of a volume: --crop N for every real volume, or its NAME=N entry; 0: whole.
crop_of() {
  case $1 in ch2|ch2better|brain) ;; *) echo 0; return ;; esac
  case $crop in
    *=*)
      local e
      for e in ${crop//,/ }; do
        [ "${e%%=*}" = "$1" ] && { echo "${e#*=}"; return; }
      done
      echo 0 ;;
    *) echo "$crop" ;;
  esac
}

volume_args() {
  local n
  n=$(crop_of "$1")
  if [ "$n" -gt 0 ]; then
    echo "$out/volumes/$1-$n.nrrd"
    return
  fi
  case $1 in
    ch2|ch2better) echo "$templates/$1.nii.gz" ;;
    brain) echo "$brain --dims 256,256,109 --type uint8" ;;
    sphere|dumbbell|marschner-lobb|tangle) echo "--synthetic $1" ;;
    *) echo "run_audit.sh: unknown volume '$1'" >&2; return 2 ;;
  esac
}

# The certification step: `tptd certify` comes from the exact global topology work (issue 11,
# item 3). Until this build has it, the step is skipped with a message and the meshes are kept.
case $stage in
  all|meshes|certify) ;;
  *) echo "run_audit.sh: bad --stage '$stage'" >&2; exit 2 ;;
esac
[ "$stage" = meshes ] && keep=1
certify_available=0
if [ "$stage" = meshes ]; then
  :
elif "$tptd" certify --help >/dev/null 2>&1; then
  certify_available=1
else
  echo "run_audit.sh: '$tptd certify --help' does not work in this build: skipping the" \
       "certification step (meshes and timings only)" >&2
fi

mkdir -p "$out"
for name in $volumes; do
  dir=$out/$name
  n=$(crop_of "$name")
  if [ "$n" -gt 0 ]; then
    dir=$out/$name-$n
    if [ "$stage" != certify ]; then
      mkdir -p "$out/volumes"
      read -r -a full <<<"$(crop=0; volume_args "$name")"
      at=$("$py" benchmarks/audit/crop_volume.py "${full[@]}" --block "$n" \
        -o "$out/volumes/$name-$n.nrrd")
      echo "== $name: the ${n}^3 block at $at"
    fi
  fi
  read -r -a args <<<"$(volume_args "$name")"
  isos=$("$py" benchmarks/audit/peer_meshes.py "${args[@]}" --print-isovalues "$count")
  echo "== $name: isovalues $isos"
  for iso in $isos; do
    if [ "$stage" != certify ]; then
      "$py" benchmarks/audit/peer_meshes.py "${args[@]}" --iso "$iso" --out "$dir" \
        ${methods:+--methods "$methods"}
    fi
    where="$dir/iso-$("$py" -c "print(repr(float('$iso')))")"  # as peer_meshes.py names it
    # ---- certification: each mesh's exit status (0 match, 1 mismatch, 2 bad input, 3
    # ---- non-regular isovalue) and --json report are kept next to it. One `tptd certify --mesh
    # ---- A,B,...` per isovalue (one exact trilinear computation for all methods); a mesh it
    # ---- gave no report for (bad input stops the run: exit 2) is certified alone.
    if [ "$certify_available" -eq 1 ]; then
      # The meshes were made at the double nearest to $iso: certify that double, as "p/q".
      exact=$("$py" -c "print('%d/%d' % float('$iso').as_integer_ratio())")
      todo=()
      for mesh in "$where"/*.ply; do
        [ -e "$mesh" ] || continue
        [ "$resume" -eq 1 ] && [ -e "${mesh%.ply}.certify.status" ] && continue
        rm -f "${mesh%.ply}.certify.json" "${mesh%.ply}.certify.status"
        todo+=("$mesh")
      done
      if [ "${#todo[@]}" -gt 0 ]; then
        list=$(IFS=,; echo "${todo[*]}")
        "$tptd" certify "${args[@]}" --iso "$exact" --threads 1 --mesh "$list" --cells --json \
          >"$where/certify.jsonl" 2>"$where/certify.log" || true
        # Each report line to its mesh (by mesh_file), with its exit status.
        "$py" -c '
import json, sys
for line in open(sys.argv[1]):
    r = json.loads(line)
    stem = r["mesh_file"][: -len(".ply")]
    open(stem + ".certify.json", "w").write(line)
    open(stem + ".certify.status", "w").write("%d\n" % r["exit"])
' "$where/certify.jsonl"
        for mesh in "${todo[@]}"; do
          if [ ! -s "${mesh%.ply}.certify.json" ]; then
            status=0
            "$tptd" certify "${args[@]}" --iso "$exact" --threads 1 --mesh "$mesh" --cells --json \
              >"${mesh%.ply}.certify.json" 2>"${mesh%.ply}.certify.log" || status=$?
            echo "$status" >"${mesh%.ply}.certify.status"
          else
            cp "$where/certify.log" "${mesh%.ply}.certify.log"
          fi
          [ "$keep" -eq 1 ] || rm -f "$mesh"
        done
      fi
    fi
  done
done
[ "$stage" = meshes ] || "$py" benchmarks/audit/audit_summary.py "$out" $docs
