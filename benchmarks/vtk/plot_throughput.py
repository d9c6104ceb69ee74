#!/usr/bin/python3
"""Plot and tabulate a throughput.py CSV: M tets/s per volume, per scheme, tptd next to VTK.

Each bar is the median over the repeats of one job (volume, tool, scheme or pipeline, threads).
tptd's rate is its tets over the wall time of the whole process. VTK's rate is its tets over the
wall time of the whole process less the Python start-up and imports before the job's first VTK
call (column job_s; a C++ program would not pay them), which favours VTK. The ratio is TPTD's
rate over the better of VTK's two pipelines, at the same thread count; the target is 20x.
"""
import argparse
import csv
import math
import statistics
from collections import OrderedDict

TARGET = 20.0
OURS = [("tptd", "TPTD"), ("ctd", "CTD"), ("6fold", "6-fold"), ("5fold", "5-fold")]
VTKS = [("A", "VTK A"), ("B", "VTK B")]
COLOURS = {"tptd": "#08306b", "ctd": "#2171b5", "6fold": "#6baed6", "5fold": "#c6dbef",
           "A": "#d94801", "B": "#fdae6b"}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv", help="the CSV of benchmarks/vtk/throughput.py")
    p.add_argument("-o", "--output", help="the plot (.svg or .png)")
    p.add_argument("--markdown", help="also write the markdown table to this file ('-': stdout)")
    return p.parse_args()


def load(path):
    """{(volume, tool, method, threads): median row} and the volumes in file order."""
    runs, volumes, bounds = OrderedDict(), [], {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            key = (r["volume"], r["tool"], r["method"], int(r["threads"]))
            runs.setdefault(key, []).append(r)
            if r["volume"] not in volumes:
                volumes.append(r["volume"])
                bounds[r["volume"]] = (r["alpha"], r["beta"])
    med = {}
    for key, rs in runs.items():
        tets = {int(r["tets"]) for r in rs}
        if len(tets) != 1:
            raise SystemExit(f"plot_throughput: {key}: tet counts differ between runs: {tets}")
        med[key] = {"tets": tets.pop(), "runs": len(rs),
                    "wall_s": statistics.median(float(r["wall_s"]) for r in rs),
                    "cpu_s": statistics.median(float(r["cpu_s"]) for r in rs),
                    "job_s": statistics.median(float(r["job_s"]) for r in rs),
                    "backend": rs[0]["backend"]}
        m = med[key]
        m["rate"] = m["tets"] / (m["job_s"] if key[1] == "vtk" else m["wall_s"])
    return med, volumes, bounds


def threads_of(med):
    return sorted({k[3] for k in med})


def best_vtk(med, vol, t):
    rates = [(med[(vol, "vtk", p, t)]["rate"], p) for p, _ in VTKS if (vol, "vtk", p, t) in med]
    return max(rates) if rates else (math.nan, "")


def ratio(med, vol, t, scheme="tptd"):
    ours = med.get((vol, "tptd", scheme, t))
    vtk, _ = best_vtk(med, vol, t)
    return ours["rate"] / vtk if ours and vtk == vtk else math.nan


def cpu_ratio(med, vol, t):
    """TPTD's tets per CPU second over the better VTK pipeline's (whole process, start-up in)."""
    ours = med.get((vol, "tptd", "tptd", t))
    vtk = [med[(vol, "vtk", p, t)] for p, _ in VTKS if (vol, "vtk", p, t) in med]
    if not ours or not vtk:
        return math.nan
    return (ours["tets"] / ours["cpu_s"]) / max(m["tets"] / m["cpu_s"] for m in vtk)


def plot(med, volumes, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    plt.rcParams["svg.hashsalt"] = "tptd-throughput"
    ts = threads_of(med)
    methods = [("tptd", m, label) for m, label in OURS] + [("vtk", m, label) for m, label in VTKS]
    fig, axes = plt.subplots(len(ts), 1, figsize=(11, 3.6 * len(ts)), squeeze=False)
    width = 0.8 / len(methods)
    for ax, t in zip(axes[:, 0], ts):
        for i, (tool, m, label) in enumerate(methods):
            xs, ys = [], []
            for x, vol in enumerate(volumes):
                if (vol, tool, m, t) in med:
                    xs.append(x + (i - (len(methods) - 1) / 2) * width)
                    ys.append(med[(vol, tool, m, t)]["rate"] / 1e6)
            ax.bar(xs, ys, width, label=label, color=COLOURS[m], edgecolor="black",
                   linewidth=0.4)
        top = max(med[k]["rate"] for k in med if k[3] == t) / 1e6
        for x, vol in enumerate(volumes):
            r = ratio(med, vol, t)
            if r == r:
                ax.text(x, top * 2.2, f"{r:.0f}x", ha="center", va="bottom", fontsize=9,
                        color="black" if r >= TARGET else "#a50f15")
        ax.set_yscale("log")
        ax.set_ylim(top=top * 6)
        ax.set_xticks(range(len(volumes)))
        ax.set_xticklabels(volumes, fontsize=8)
        ax.set_ylabel("M output tets / s")
        ax.set_title(f"{t} thread{'s' if t > 1 else ''}: whole jobs (read, extract, write .vtu);"
                     f" above each group TPTD / best VTK (target {TARGET:.0f}x)", fontsize=9)
        ax.grid(axis="y", which="both", linewidth=0.3, alpha=0.5)
        ax.set_axisbelow(True)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, ncol=len(methods), fontsize=8, loc="lower center")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(path, metadata={"Date": None} if path.endswith(".svg") else None)


def cell(m):
    return f"{m['wall_s']:.2f} s ({m['rate'] / 1e6:.2f})" if m else "-"


def vtk_cell(m):
    return (f"{m['tets']:,} in {m['job_s']:.1f} s ({m['rate'] / 1e6:.3f})" if m else "-")


def markdown(med, volumes, bounds):
    lines = ["| data | alpha, beta | threads | TPTD tets | TPTD | CTD | 6-fold | 5-fold "
             "| VTK A tets in s (M/s) | VTK B tets in s (M/s) | TPTD / best VTK | 20x "
             "| same by CPU time |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for vol in volumes:
        for t in threads_of(med):
            ours = {s: med.get((vol, "tptd", s, t)) for s, _ in OURS}
            vt = {p: med.get((vol, "vtk", p, t)) for p, _ in VTKS}
            if not any(ours.values()) and not any(vt.values()):
                continue  # not run at this thread count
            r = ratio(med, vol, t)
            tets = f"{ours['tptd']['tets']:,}" if ours["tptd"] else "-"
            lines.append(
                f"| {vol} | {bounds[vol][0]}, {bounds[vol][1]} | {t} | {tets} | "
                + " | ".join(cell(ours[s]) for s, _ in OURS) + " | "
                + " | ".join(vtk_cell(vt[p]) for p, _ in VTKS)
                + f" | {r:.1f}x | {'met' if r >= TARGET else '**not met**'} | "
                + f"{cpu_ratio(med, vol, t):.1f}x |")
    return "\n".join(lines) + "\n"


def main():
    a = parse_args()
    med, volumes, bounds = load(a.csv)
    if a.output:
        plot(med, volumes, a.output)
    if a.markdown:
        text = markdown(med, volumes, bounds)
        if a.markdown == "-":
            print(text, end="")
        else:
            with open(a.markdown, "w") as f:
                f.write(text)


if __name__ == "__main__":
    main()
