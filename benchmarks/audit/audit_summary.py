#!/usr/bin/python3
"""Gathers an audit directory (run_audit.sh) into DIR/summary.csv and DIR/table.md.

    audit_summary.py DIR [--docs]

summary.csv: one row per volume, isovalue and method: triangles, vertices, extraction seconds,
threads, and the certification result where run_audit.sh ran `tptd certify` (the exit status:
0 match, 1 mismatch, 2 bad input, 3 non-regular isovalue; "not certified" otherwise), the exact
trilinear and the mesh's Betti numbers, the cells compared / wrong / skipped, non-manifold edges
and vertices, degenerate elements. table.md: per method over all volumes, and the wrong global
verdicts per method and volume. --docs: table.md replaces the generated section of docs/audit.md.
"""
import csv
import glob
import json
import os
import sys
import time

VERDICTS = {"0": "match", "1": "MISMATCH", "2": "bad input", "3": "non-regular isovalue"}
ORDER = [
    "vtk-marching-cubes",
    "vtk-flying-edges",
    "vtk-contour-filter",
    "skimage-lewiner",
    "skimage-lorensen",
    "tptd-5fold",
    "tptd-6fold",
    "tptd-std",
    "tptd-tptd",
]
BEGIN, END = "<!-- audit_summary.py: begin -->\n", "<!-- audit_summary.py: end -->"


def betti(b):
    return "(%d, %d, %d)" % tuple(b) if b else ""


def certify_fields(where, method):
    """The certification of one mesh: its status file and --json report (empty when not run)."""
    out = {"certify": "not certified"}
    status = os.path.join(where, method + ".certify.status")
    if not os.path.exists(status):
        return out
    with open(status) as f:
        code = f.read().strip()
    out["certify"] = VERDICTS.get(code, "exit " + code)
    report = os.path.join(where, method + ".certify.json")
    if code in ("0", "1") and os.path.getsize(report):
        with open(report) as f:
            r = json.loads(f.readline())
        m, c = r["mesh"], r["cells"] or {}
        out.update(
            {
                "differs": " ".join(r["differs"]),
                "trilinear_betti": betti(r["trilinear"]["betti"]),
                "mesh_betti": betti(m["betti"]),
                "cells_compared": c.get("compared", ""),
                "cells_wrong": c.get("wrong", ""),
                "cells_skipped": c.get("skipped", ""),
                "non_manifold_edges": m["non_manifold_edges"],
                "non_manifold_vertices": m["non_manifold_vertices"],
                "degenerate_elements": m["degenerate_elements"],
                "duplicate_vertices": m["duplicate_vertices"],
                "certify_seconds": "%.2f" % sum(r["seconds"].values()),
            }
        )
    return out


def gather(root):
    rows = []
    for meshes in sorted(glob.glob(os.path.join(root, "*", "iso-*", "meshes.json"))):
        where = os.path.dirname(meshes)
        volume = os.path.basename(os.path.dirname(where))
        with open(meshes) as f:
            run = json.load(f)
        for m in run["meshes"]:
            row = {
                "volume": volume,
                "iso": repr(run["iso"]),
                "method": m["method"],
                "triangles": m.get("triangles", ""),
                "vertices": m.get("vertices", ""),
                "seconds": "%.4f" % m["seconds"] if "seconds" in m else "",
                "threads": m.get("threads", ""),
                "versions": " ".join("%s %s" % kv for kv in sorted(run["versions"].items())),
            }
            row.update(certify_fields(where, m["method"]))
            if "error" in m:
                row["certify"] = "no mesh: " + m["error"]
            rows.append(row)
    return rows


def tables(rows):
    methods = [m for m in ORDER if any(r["method"] == m for r in rows)]
    volumes = list(dict.fromkeys(r["volume"] for r in rows))
    md = [
        "| method | isovalues | certified | wrong global Betti numbers | of which not a manifold | "
        "not certified (critical / no mesh) | wrong cells / cells compared | cells skipped | "
        "non-manifold edges | extraction s (sum) | certify s (sum) |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for m in methods:
        rs = [r for r in rows if r["method"] == m]
        done = [r for r in rs if r["certify"] in ("match", "MISMATCH")]
        wrong = [r for r in done if r["certify"] == "MISMATCH"]
        not_manifold = [r for r in wrong if r["differs"] == "not_manifold"]

        def total(key):
            return sum(int(r[key]) for r in done if r.get(key, "") != "")

        compared, bad = total("cells_compared"), total("cells_wrong")
        rate = " (%.2f%%)" % (100.0 * bad / compared) if compared else ""
        md.append(
            "| %s | %d | %d | %d | %d | %d | %d / %d%s | %d | %d | %.2f | %.1f |"
            % (
                m,
                len(rs),
                len(done),
                len(wrong),
                len(not_manifold),
                len(rs) - len(done),
                bad,
                compared,
                rate,
                total("cells_skipped"),
                total("non_manifold_edges"),
                sum(float(r["seconds"]) for r in rs if r["seconds"]),
                sum(float(r["certify_seconds"]) for r in done if r.get("certify_seconds")),
            )
        )
    md += [
        "",
        "Isovalues with the wrong global Betti numbers, per volume (of the isovalues certified):",
        "",
        "| method | " + " | ".join(volumes) + " |",
        "|---|" + "---|" * len(volumes),
    ]
    for m in methods:
        cells = []
        for v in volumes:
            done = [
                r
                for r in rows
                if r["method"] == m and r["volume"] == v and r["certify"] in ("match", "MISMATCH")
            ]
            cells.append("%d/%d" % (sum(r["certify"] == "MISMATCH" for r in done), len(done)))
        md.append("| %s | %s |" % (m, " | ".join(cells)))
    md += ["", "Isovalues per volume:", ""]
    for v in volumes:
        isos = sorted({float(r["iso"]) for r in rows if r["volume"] == v})
        md.append("- %s: %s" % (v, ", ".join("%r" % w for w in isos)))
    versions = sorted({r["versions"] for r in rows if r["versions"]})
    md += [
        "",
        "Peer versions: %s. Generated by `benchmarks/audit/audit_summary.py` on %s;"
        " one row per mesh: `summary.csv`."
        % ("; ".join(versions) or "-", time.strftime("%Y-%m-%d")),
    ]
    return "\n".join(md) + "\n"


def main():
    args = [a for a in sys.argv[1:] if a != "--docs"]
    if len(args) != 1:
        print("usage: audit_summary.py DIR [--docs]", file=sys.stderr)
        return 2
    root = args[0]
    rows = gather(root)
    if not rows:
        print("audit_summary.py: no meshes.json under %s" % root, file=sys.stderr)
        return 1
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    with open(os.path.join(root, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, restval="")
        w.writeheader()
        w.writerows(rows)
    table = tables(rows)
    with open(os.path.join(root, "table.md"), "w") as f:
        f.write(table)
    print(table)
    if "--docs" in sys.argv[1:]:
        here = os.path.dirname(os.path.abspath(__file__))
        path = os.path.join(here, "..", "..", "docs", "audit.md")
        with open(path) as f:
            text = f.read()
        a, b = text.index(BEGIN) + len(BEGIN), text.index(END)
        with open(path, "w") as f:
            f.write(text[:a] + table + text[b:])
        print("updated %s" % os.path.normpath(path), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
