#!/usr/bin/env bash
# The whole-process runs behind docs/results.md "Against the targets" (issue 12): TPTD against the
# 6-fold, 2 threads against 1 (with and without fsync), and against an older binary OLD, each by
# whole_process.sh (medians of alternated rounds). Needs mricron-data and tachyon-doc
# (benchmarks/install-benchmark-deps.sh). Takes about 15 minutes; run it on a quiet machine.
#   benchmarks/volume/speed_targets.sh NEW_TPTD OLD_TPTD OUTDIR
set -u
NEW=$1; OLD=$2; O=$3; mkdir -p $O
WP="$(cd "$(dirname "$0")" && pwd)/whole_process.sh"
CH2=/usr/share/mricron/templates/ch2.nii.gz
CH2B=/usr/share/mricron/templates/ch2better.nii.gz
HEAD="/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109 --dims 256,256,109 --type uint8"
for V in CH2B CH2; do
  F=${!V}
  $WP 3 $O/out.vtu -- new1 $NEW intervol $F --alpha 80.1 --beta inf --threads 1 \
    -- new2 $NEW intervol $F --alpha 80.1 --beta inf --threads 2 \
    -- nofs1 $NEW intervol $F --alpha 80.1 --beta inf --threads 1 --no-fsync \
    -- nofs2 $NEW intervol $F --alpha 80.1 --beta inf --threads 2 --no-fsync \
    -- old1 $OLD intervol $F --alpha 80.1 --beta inf --threads 1 \
    -- old2 $OLD intervol $F --alpha 80.1 --beta inf --threads 2 \
    -- sixfold1 $NEW intervol $F --alpha 80.1 --beta inf --threads 1 --scheme 6fold > $O/threads_$V.txt 2>&1
done
$WP 3 $O/out.vtu -- tptd $NEW intervol $CH2 --alpha 83.37 --beta 101.37 --threads 1 \
  -- old_tptd $OLD intervol $CH2 --alpha 83.37 --beta 101.37 --threads 1 \
  -- sixfold $NEW intervol $CH2 --alpha 83.37 --beta 101.37 --threads 1 --scheme 6fold > $O/ch2_mid.txt 2>&1
$WP 3 $O/out.vtu -- tptd $NEW intervol $CH2B --alpha 83.37 --beta 101.37 --threads 1 \
  -- sixfold $NEW intervol $CH2B --alpha 83.37 --beta 101.37 --threads 1 --scheme 6fold > $O/ch2b_mid.txt 2>&1
$WP 3 $O/out.vtu -- tptd $NEW intervol $HEAD --alpha 80.1 --beta inf --threads 1 \
  -- old_tptd $OLD intervol $HEAD --alpha 80.1 --beta inf --threads 1 \
  -- sixfold $NEW intervol $HEAD --alpha 80.1 --beta inf --threads 1 --scheme 6fold > $O/head.txt 2>&1
$WP 3 $O/out.vtu -- tptd $NEW intervol --synthetic random --size 48 --alpha 0.45 --beta 0.55 --threads 1 \
  -- old_tptd $OLD intervol --synthetic random --size 48 --alpha 0.45 --beta 0.55 --threads 1 \
  -- sixfold $NEW intervol --synthetic random --size 48 --alpha 0.45 --beta 0.55 --threads 1 --scheme 6fold > $O/random.txt 2>&1
$WP 3 $O/out.vtu -- tptd $NEW intervol --synthetic marschner-lobb --size 160 --alpha 0.3 --beta 0.7 --threads 1 \
  -- sixfold $NEW intervol --synthetic marschner-lobb --size 160 --alpha 0.3 --beta 0.7 --threads 1 --scheme 6fold > $O/ml160.txt 2>&1
$WP 3 $O/out.ply -- tptd $NEW isosurface $CH2 --iso 90.5 --threads 1 \
  -- old_tptd $OLD isosurface $CH2 --iso 90.5 --threads 1 \
  -- sixfold $NEW isosurface $CH2 --iso 90.5 --threads 1 --scheme 6fold > $O/iso.txt 2>&1
$WP 2 $O/out.msh -- new1 $NEW intervol $CH2B --alpha 80.1 --beta inf --threads 1 \
  -- new2 $NEW intervol $CH2B --alpha 80.1 --beta inf --threads 2 \
  -- old2 $OLD intervol $CH2B --alpha 80.1 --beta inf --threads 2 > $O/msh.txt 2>&1
rm -f $O/out.vtu $O/out.ply $O/out.msh
