#!/usr/bin/env bash
# Our own schemes certified globally (docs/audit.md, "Our schemes, certified globally"): for every
# synthetic volume and every real volume installed by benchmarks/install-benchmark-deps.sh (ch2,
# ch2better, the raw MR head), at 10 isovalues and 10 intervals (5 wide, 5 thin), `tptd certify`
# checks the isosurfaces of TPTD, STD, 5-fold and 6-fold and the interval volumes of TPTD, CTD,
# 5-fold and 6-fold against the exact trilinear topology (one trilinear computation per value for
# all schemes; a critical value is nudged up to the nearest regular one, and the table says so).
#
# usage: benchmarks/audit/certify_schemes.sh [--build DIR] [--out DIR] [--docs] [--quick]
#                                           [--only NAME[,NAME...]] [--crop N|NAME=N,...]
#   --build DIR  the build with the tptd program (default build/)
#   --out DIR    where results.jsonl (one certify JSON line per scheme and value) and table.md go
#                (default out/audit-schemes)
#   --docs       replace the generated section of docs/audit.md with the new table
#   --quick      small synthetic volumes and 3 values each (a smoke run; not for the docs)
#   --only       only these volumes (sphere dumbbell marschner-lobb tangle random ch2 ch2better
#                mr-head)
#   --proved-only  only the schemes that must certify (TPTD, STD; TPTD, CTD): half the time on
#                the largest volumes
#   --resume     keep DIR/results.jsonl and run only the values not in it yet
#   --crop N     the real volumes (ch2, ch2better, mr-head) as their centred N^3 blocks (made by
#                (NAME=N,...: per volume, the others whole)
#                crop_volume.py into DIR/volumes/, named ch2-N etc.): the whole volumes cost
#                one to three minutes of exact work per value
#   --table-only no runs: the table from an existing DIR/results.jsonl (e.g. runs of --only
#                subsets concatenated)
# Volumes that are not installed are listed as missing. Exit status 1 when a TPTD or STD
# isosurface or a TPTD or CTD interval volume fails to certify anywhere, else 0.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
out=$root/out/audit-schemes
docs=0
quick=0
only=""
table_only=0
proved_only=0
resume=0
crop=0
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --docs) docs=1; shift ;;
    --quick) quick=1; shift ;;
    --only) only=$2; shift 2 ;;
    --table-only) table_only=1; shift ;;
    --proved-only) proved_only=1; shift ;;
    --resume) resume=1; shift ;;
    --crop) crop=$2; shift 2 ;;
    *) echo "certify_schemes.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
tptd=$build/tptd
[ -x "$tptd" ] || { echo "certify_schemes.sh: no $tptd (build it first)" >&2; exit 2; }
mkdir -p "$out"
crop_of() {  # the block size of real volume $1 (0: whole)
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
if [ "$table_only" -eq 0 ]; then
  brain=/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109
  for v in ch2 ch2better mr-head; do
    n=$(crop_of "$v")
    [ "$n" -gt 0 ] || continue
    mkdir -p "$out/volumes"
    case $v in
      mr-head) src=("$brain" --dims 256,256,109 --type uint8) ;;
      *) src=("/usr/share/mricron/templates/$v.nii.gz") ;;
    esac
    [ -e "${src[0]}" ] || continue
    at=$(/usr/bin/python3 "$root/benchmarks/audit/crop_volume.py" "${src[@]}" --block "$n" \
      --dump "$build/benchmarks/audit/tptd_audit_dump_volume" -o "$out/volumes/$v-$n.nrrd")
    echo "$v: the ${n}^3 block at $at" >&2
  done
fi
exec /usr/bin/python3 - "$tptd" "$out" "$docs" "$quick" "$only" "$root" "$table_only" "$proved_only" "$resume" "$crop" <<'PY'
import gzip, json, math, os, platform, struct, subprocess, sys, time
import numpy as np

tptd, out, docs, quick, only, root = sys.argv[1], sys.argv[2], sys.argv[3] == "1", sys.argv[4] == "1", sys.argv[5], sys.argv[6]
table_only = sys.argv[7] == "1"
proved_only = sys.argv[8] == "1"
resume = sys.argv[9] == "1"
crop_arg = sys.argv[10]
if "=" in crop_arg:
    crop = {k: int(n) for k, n in (e.split("=") for e in crop_arg.split(","))}
else:
    crop = {k: int(crop_arg) for k in ("ch2", "ch2better", "mr-head")} if int(crop_arg) else {}
ISO_SCHEMES = ["tptd", "std"] + ([] if proved_only else ["5fold", "6fold"])
INTERVAL_SCHEMES = ["tptd", "ctd"] + ([] if proved_only else ["5fold", "6fold"])
PROVED = {("isosurface", "tptd"), ("isosurface", "std"), ("interval_volume", "tptd"), ("interval_volume", "ctd")}


def synthetic(name, n, seed=1):
    """The samples of tptd's built-in volume (volume/src/synthetic.cpp), to choose values from."""
    half = 3.0 if name == "tangle" else 1.0
    t = np.linspace(-half, half, n)
    z, y, x = np.meshgrid(t, t, t, indexing="ij")
    L = lambda a, b, c: np.sqrt(a * a + b * b + c * c)
    if name == "sphere":
        return L(x, y, z) - 0.6
    if name == "dumbbell":
        cx = np.clip(x, -0.55, 0.55)
        ring = L(L(y, z, 0) - 0.45, x, 0) - 0.04
        return np.minimum(np.minimum(L(x + 0.55, y, z) - 0.3, L(x - 0.55, y, z) - 0.3),
                          np.minimum(L(x - cx, y, z) - 0.05, ring))
    if name == "marschner-lobb":
        r = np.sqrt(x * x + y * y)
        rho = np.cos(2 * math.pi * 6 * np.cos(math.pi * r / 2))
        return (1 - np.sin(math.pi * z / 2) + 0.25 * (1 + rho)) / 2.5
    if name == "tangle":
        return x**4 - 5 * x**2 + y**4 - 5 * y**2 + z**4 - 5 * z**2 + 11.8
    return np.random.default_rng(seed).random(n**3)  # values differ from tptd's; only the range matters


def nifti(path):
    b = gzip.open(path).read() if path.endswith(".gz") else open(path, "rb").read()
    dims = struct.unpack("<8h", b[40:56])[1:4]
    dtype = {2: np.uint8, 4: np.int16, 8: np.int32, 16: np.float32, 64: np.float64, 512: np.uint16}[
        struct.unpack("<h", b[70:72])[0]]
    off = int(struct.unpack("<f", b[108:112])[0])
    slope, inter = struct.unpack("<ff", b[112:120])
    v = np.frombuffer(b, dtype=dtype, count=int(np.prod(dims)), offset=off).astype(np.float64)
    return v * slope + inter if slope not in (0.0, 1.0) or inter != 0.0 else v


MR_HEAD = "/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109"
n_syn = 12 if quick else None
# Hand-picked values for the synthetic volumes (their features), shared with the peer audit.
sys.path.insert(0, os.path.join(root, "benchmarks", "audit"))
from peer_meshes import PICKED, read_tptd_nrrd  # noqa: E402
VOLUMES = [
    ("sphere", ["--synthetic", "sphere", "--size", str(n_syn or 32)], lambda: synthetic("sphere", n_syn or 32)),
    ("dumbbell", ["--synthetic", "dumbbell", "--size", str(n_syn or 48)], lambda: synthetic("dumbbell", n_syn or 48)),
    ("marschner-lobb", ["--synthetic", "marschner-lobb", "--size", str(n_syn or 41)],
     lambda: synthetic("marschner-lobb", n_syn or 41)),
    ("tangle", ["--synthetic", "tangle", "--size", str(n_syn or 48)], lambda: synthetic("tangle", n_syn or 48)),
    ("random", ["--synthetic", "random", "--size", str(n_syn or 16), "--seed", "1"],
     lambda: synthetic("random", n_syn or 16)),
    ("ch2", ["/usr/share/mricron/templates/ch2.nii.gz"], lambda: nifti("/usr/share/mricron/templates/ch2.nii.gz")),
    ("ch2better", ["/usr/share/mricron/templates/ch2better.nii.gz"],
     lambda: nifti("/usr/share/mricron/templates/ch2better.nii.gz")),
    ("mr-head", [MR_HEAD, "--dims", "256,256,109", "--type", "uint8"],
     lambda: np.fromfile(MR_HEAD, dtype=np.uint8).astype(np.float64)),
]
def cropped(name):
    path = os.path.join(out, "volumes", f"{name}-{crop[name]}.nrrd")
    return (f"{name}-{crop[name]}", [path], lambda: read_tptd_nrrd(path)[3])


VOLUMES = [cropped(v[0]) if crop.get(v[0]) else v for v in VOLUMES]
if quick:
    VOLUMES = VOLUMES[:5]
if only:
    VOLUMES = [v for v in VOLUMES if v[0] in only.split(",") or v[0].rsplit("-", 1)[0] in only.split(",")]


def short(x):
    return float(f"{x:.4g}")


def choose_values(samples, count, picked=None):
    """count isovalues at evenly spaced quantiles of the samples above the minimum (MRI background
    excluded); on integer data k + 0.37 (rarely a critical value: face saddle values of integer
    corners are p/d with |d| <= 4 max|sample|), else 4 significant digits. Thin intervals: one
    sample step wide on integer data (k + 0.37, k + 0.63: no sample inside), else 0.2% of the range."""
    lo, hi = float(samples.min()), float(samples.max())
    above = samples[samples > lo]
    qs = np.quantile(above if above.size else samples, np.linspace(0.05, 0.95, count))
    integer = bool(np.all(samples == np.round(samples)))
    if picked:
        picked = [v for v in picked if lo < v < hi]  # values outside the samples are bad input
        values = picked[::max(1, len(picked) // count)][:count] if quick else picked
        thin = [(v, short(v + 0.002 * (hi - lo))) for v in values]
    elif integer:
        values = sorted({math.floor(q) + 0.37 for q in qs})
        thin = [(math.floor(v) + 0.37, math.floor(v) + 0.63) for v in values]
    else:
        values = sorted({short(q) for q in qs})
        thin = [(v, short(v + 0.002 * (hi - lo))) for v in values]
    n = len(values)
    wide = sorted({(values[i], values[min(i + max(1, n // 3), n - 1)]) for i in range(0, n - 1, 2)})
    thin = thin[1::2]
    return values, (wide + thin)[:count] if quick else wide + thin, integer


def run(args):
    t0 = time.time()
    p = subprocess.run([tptd, "certify"] + args + ["--nudge", "up", "--json", "--threads", "1"],
                       capture_output=True, text=True)
    lines = [json.loads(l) for l in p.stdout.splitlines() if l.strip()]
    return p.returncode, lines, p.stderr.strip(), time.time() - t0


results = []
missing = []
count = 3 if quick else 10
results_path = os.path.join(out, "results.jsonl")
if table_only or (resume and os.path.exists(results_path)):
    results = [json.loads(l) for l in open(results_path)]
if table_only:
    seen = {r["volume"] for r in results}
    missing = [v[0] for v in VOLUMES if v[0] not in seen]
done = {(r["volume"], r["kind"], r["value"]) for r in results}
jsonl = open(os.devnull if table_only else results_path, "a" if resume else "w")
for name, vargs, load in ([] if table_only else VOLUMES):
    if not os.path.exists(vargs[0]) and not vargs[0].startswith("--"):
        missing.append(name)
        print(f"{name}: not installed ({vargs[0]})", file=sys.stderr)
        continue
    samples = load()
    values, intervals, integer = choose_values(samples, count, PICKED.get(name))
    jobs = [("isosurface", f"{v:g}", ["--iso", f"{v:g}", "--scheme", ",".join(ISO_SCHEMES)]) for v in values[:count]]
    jobs += [("interval_volume", f"[{a:g}, {b:g}]",
              ["--alpha", f"{a:g}", "--beta", f"{b:g}", "--scheme", ",".join(INTERVAL_SCHEMES)])
             for a, b in intervals[:count]]
    for kind, label, args in jobs:
        if (name, kind, label) in done:
            continue
        code, lines, err, seconds = run(vargs + args)
        print(f"{name} {kind} {label}: exit {code} ({seconds:.0f} s)", file=sys.stderr, flush=True)
        rec = {"volume": name, "kind": kind, "value": label, "exit": code, "error": err if code in (2, 4) else "",
               "seconds": seconds, "reports": lines, "args": vargs}
        jsonl.write(json.dumps(rec) + "\n")
        jsonl.flush()
        results.append(rec)
jsonl.close()

# Tables.
def nudged(rep):
    return any(t["nudged"] for t in rep["thresholds"])

rows = {}   # (volume, kind, scheme) -> stats
failures = []
for rec in results:
    for rep in rec["reports"]:
        key = (rec["volume"], rec["kind"], rep["scheme"] if rep["status"] in ("match", "mismatch") else "?")
        s = rows.setdefault(key, {"values": 0, "match": 0, "mismatch": 0, "wrong_cells": 0, "degenerate": 0,
                                  "nonmanifold": 0, "inverted": 0, "nudged": 0, "other": 0, "failed": [],
                                  "seconds": 0.0})
        if rep["status"] not in ("match", "mismatch"):
            s["other"] += 1
            continue
        s["values"] += 1
        s["nudged"] += nudged(rep)
        s["seconds"] += rep["seconds"]["mesh"] + rep["seconds"]["mesh_topology"] + rep["seconds"]["cells"]
        s[rep["status"]] += 1
        m = rep["mesh"]
        s["nonmanifold"] += m["non_manifold_edges"] + m["non_manifold_triangles"]
        s["inverted"] += m["inverted_tets"]
        if rep["cells"]:
            s["wrong_cells"] += rep["cells"]["wrong"]
            s["degenerate"] += rep["cells"]["degenerate"]
        if rep["status"] == "mismatch":
            s["failed"].append(rec["value"])
            if (rec["kind"], rep["scheme"]) in PROVED:
                failures.append((rec["volume"], rec["kind"], rep["scheme"], rec["value"], rep["differs"],
                                 rep["trilinear"]["betti"], rep["mesh"]["betti"]))
    if rec["exit"] in (2, 4) or not rec["reports"]:
        failures.append((rec["volume"], rec["kind"], "-", rec["value"], [f"exit {rec['exit']}: {rec['error']}"], None, None))

def volume_line(name, vargs):
    text = ' '.join(os.path.relpath(x, root) if x.startswith(root) else x for x in vargs)
    return f"`{text.replace('/usr/share/mricron/templates/', '').replace(MR_HEAD, 'brain.256x256x109')}`"

md = []
md.append("| volume | set | scheme | values | certified | failed | wrong cells (in failed) | cells with degenerate elements | non-manifold edges / triangles | inverted tets | values nudged | build + check s |")
md.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
for (vol, kind, scheme), s in rows.items():
    if scheme == "?":
        continue
    md.append(f"| {vol} | {'S' if kind == 'isosurface' else 'I'} | {scheme} | {s['values']} | {s['match']} | "
              f"{s['mismatch']} | {s['wrong_cells']} | {s['degenerate']} | {s['nonmanifold']} | "
              f"{s['inverted'] if kind != 'isosurface' else '-'} | {s['nudged']} | {s['seconds']:.1f} |")
md.append("")
md.append("Values per volume (isosurfaces; intervals):")
md.append("")
# The volumes of the results (runs of other --only / --crop subsets concatenated), then those missing.
known = {v[0]: v[1] for v in VOLUMES}
for rec in results:
    known.setdefault(rec["volume"], rec.get("args", [rec["volume"]]))
order = list(dict.fromkeys([r["volume"] for r in results] + [v[0] for v in VOLUMES]))
for name in order:
    vargs = known[name]
    if name in missing or not any(r["volume"] == name for r in results):
        md.append(f"- {name}: not run (not installed, or not in the results)")
        continue
    iso = [r["value"] for r in results if r["volume"] == name and r["kind"] == "isosurface"]
    iv = [r["value"] for r in results if r["volume"] == name and r["kind"] == "interval_volume"]
    secs = sum(r["seconds"] for r in results if r["volume"] == name)
    tri = sum(r["reports"][0]["seconds"]["trilinear"] for r in results if r["volume"] == name and r["reports"])
    md.append(f"- {name} ({volume_line(name, vargs)}; {secs:.0f} s in all, exact trilinear topology "
              f"{tri:.0f} s): {', '.join(iso)}; {', '.join(iv)}")
md.append("")
if failures:
    md.append("Failures of a proved scheme (TPTD/STD isosurfaces, TPTD/CTD interval volumes):")
    md.append("")
    for f in failures:
        md.append(f"- {f[0]} {f[1]} {f[2]} at {f[3]}: {', '.join(f[4])}; trilinear {f[5]}, mesh {f[6]}")
else:
    md.append("Failures of a proved scheme (TPTD/STD isosurfaces, TPTD/CTD interval volumes): none.")
md.append("")
flags = (" --quick" if quick else "") + (f" --crop {crop_arg}" if crop else "")
md.append(f"Generated by `benchmarks/audit/certify_schemes.sh{flags}` on {platform.node()}, "
          f"{time.strftime('%Y-%m-%d')}; raw results: `{os.path.relpath(out, root)}/results.jsonl`.")
table = "\n".join(md) + "\n"
open(os.path.join(out, "table.md"), "w").write(table)
# One row per volume, value and scheme (the small file the docs keep; results.jsonl has it all).
import csv
with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["volume", "set", "value", "scheme", "status", "certified_value", "nudged", "differs",
                "trilinear_betti", "mesh_betti", "cells_wrong", "cells_degenerate",
                "non_manifold_edges", "inverted_tets", "seconds"])
    for rec in results:
        for rep in rec["reports"]:
            ok = rep["status"] in ("match", "mismatch")
            m, c = rep["mesh"] or {}, rep["cells"] or {}
            w.writerow([rec["volume"], "S" if rec["kind"] == "isosurface" else "I", rec["value"],
                        rep["scheme"], rep["status"],
                        " ".join(t["value"] for t in rep["thresholds"]), int(ok and nudged(rep)),
                        " ".join(rep["differs"]),
                        " ".join(map(str, rep["trilinear"]["betti"])) if rep["trilinear"] else "",
                        " ".join(map(str, m["betti"])) if m.get("betti") else "",
                        c.get("wrong", ""), c.get("degenerate", ""),
                        m.get("non_manifold_edges", ""), m.get("inverted_tets", ""),
                        "%.2f" % sum(rep["seconds"].values())])
print(table)
if docs:
    path = os.path.join(root, "docs", "audit.md")
    text = open(path).read()
    begin, end = "<!-- certify_schemes.sh: begin -->\n", "<!-- certify_schemes.sh: end -->"
    a, b = text.index(begin) + len(begin), text.index(end)
    open(path, "w").write(text[:a] + table + text[b:])
    print(f"updated {path}", file=sys.stderr)
sys.exit(1 if failures else 0)
PY
