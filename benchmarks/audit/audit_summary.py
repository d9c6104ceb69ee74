#!/usr/bin/python3
"""Gathers an audit directory (run_audit.sh) into DIR/summary.csv and prints it as a table.

    audit_summary.py DIR

One row per volume, isovalue and method: triangles, vertices, seconds, threads, and the
certification result where run_audit.sh ran `tptd certify` (its exit status: 0 match,
1 mismatch, 2 bad input, 3 non-regular isovalue; "not certified" otherwise).
"""
import csv
import glob
import json
import os
import sys

VERDICTS = {"0": "match", "1": "MISMATCH", "2": "bad input", "3": "non-regular isovalue"}


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().split("\n")[2].strip(), file=sys.stderr)
        return 2
    root = sys.argv[1]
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
                "certify": "not certified",
            }
            if "error" in m:
                row["certify"] = "no mesh: " + m["error"]
            status = os.path.join(where, m["method"] + ".certify.status")
            if os.path.exists(status):
                with open(status) as f:
                    code = f.read().strip()
                row["certify"] = VERDICTS.get(code, "exit " + code)
            rows.append(row)
    if not rows:
        print("audit_summary.py: no meshes.json under %s" % root, file=sys.stderr)
        return 1
    fields = list(rows[0])
    with open(os.path.join(root, "summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    widths = {k: max(len(k), *(len(str(r[k])) for r in rows)) for k in fields}
    print("  ".join(k.ljust(widths[k]) for k in fields))
    for r in rows:
        print("  ".join(str(r[k]).ljust(widths[k]) for k in fields))
    return 0


if __name__ == "__main__":
    sys.exit(main())
