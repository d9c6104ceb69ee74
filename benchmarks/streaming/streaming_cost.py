#!/usr/bin/python3
"""Streamed against in-memory runs of the same command, whole process, in paired runs (issue 13:
streaming costs at most 1.1x the in-memory path). Each pair runs both variants back to back in
alternating order; the ratio is the median over the pairs of streamed / in-memory wall time. The
two outputs must be byte-identical (checked). Peak RSS from /usr/bin/time.

usage: benchmarks/streaming/streaming_cost.py [--tptd build/tptd] [--pairs 5] [--slab-layers 16]
       [--threads 1] [--volume PATH --alpha A --beta B | --synthetic NAME --size N] [--ext msh]
       [--isosurface W]  (tptd isosurface --iso W instead of intervol: --ext ply or obj)
"""
import argparse
import filecmp
import os
import statistics
import subprocess
import sys
import tempfile


def timed(cmd):
    out = subprocess.run(["/usr/bin/time", "-f", "%e %M"] + cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + out.stderr)
    seconds, kib = out.stderr.strip().splitlines()[-1].split()
    return float(seconds), int(kib) / 1024.0


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--tptd", default="build/tptd")
    p.add_argument("--pairs", type=int, default=5)
    p.add_argument("--slab-layers", type=int, default=16)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--volume", default="/usr/share/mricron/templates/ch2better.nii.gz")
    p.add_argument("--alpha", default="80.1")
    p.add_argument("--beta", default="inf")
    p.add_argument("--synthetic")
    p.add_argument("--size", default="128")
    p.add_argument("--isosurface", metavar="W", help="run tptd isosurface --iso W (a surface: "
                   "--ext ply or obj) instead of tptd intervol")
    p.add_argument("--ext", default="msh", help="the output: msh, mesh, vtu (in memory only), "
                   "none (no -o)")
    p.add_argument("--stream-ext", help="the streamed run's output when it differs (pvtu: "
                   "against an in-memory vtu; not compared)")
    a = p.parse_args()
    src = ["--synthetic", a.synthetic, "--size", a.size] if a.synthetic else [a.volume]
    what = (["isosurface"] + src + ["--iso", a.isosurface] if a.isosurface else
            ["intervol"] + src + ["--alpha", a.alpha, "--beta", a.beta])
    base = [a.tptd] + what + ["--threads", str(a.threads), "--stats", "none"]
    with tempfile.TemporaryDirectory(dir=".") as d:
        sext = a.stream_ext or a.ext
        mem_out, str_out = os.path.join(d, "mem." + a.ext), os.path.join(d, "str." + sext)
        mem = base + ([] if a.ext == "none" else ["-o", mem_out])
        streamed = base + ["--slab-layers", str(a.slab_layers)] + (
            [] if sext == "none" else ["-o", str_out])
        ratios, rows = [], []
        for i in range(a.pairs):
            order = [("memory", mem), ("stream", streamed)]
            if i % 2:
                order.reverse()
            t = {}
            for name, cmd in order:
                t[name] = timed(cmd)
            ratios.append(t["stream"][0] / t["memory"][0])
            rows.append(t)
            print(f"pair {i}: in memory {t['memory'][0]:.2f} s {t['memory'][1]:.0f} MiB, "
                  f"streamed {t['stream'][0]:.2f} s {t['stream'][1]:.0f} MiB, "
                  f"ratio {ratios[-1]:.3f}", flush=True)
        if sext == a.ext and a.ext != "none":
            same = filecmp.cmp(mem_out, str_out, shallow=False)
            print("outputs byte-identical:", same)
            if not same:
                sys.exit(1)
        print(f"median ratio streamed / in memory: {statistics.median(ratios):.3f} "
              f"(min {min(ratios):.3f}, max {max(ratios):.3f}, {a.pairs} pairs); peak RSS "
              f"median {statistics.median(r['memory'][1] for r in rows):.0f} MiB in memory, "
              f"{statistics.median(r['stream'][1] for r in rows):.0f} MiB streamed")


if __name__ == "__main__":
    main()
