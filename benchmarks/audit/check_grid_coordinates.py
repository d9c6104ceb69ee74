#!/usr/bin/python3
"""Checks that every mesh peer_meshes.py writes is in the coordinates `tptd isosurface` writes.

    check_grid_coordinates.py [--keep DIR]

Writes a small volume with unequal spacings (0.5, 1.25, 2), a non-zero origin (10, -5, 3) and an
off-centre ellipsoid that touches no boundary, as NRRD (tptd's reader takes spacing and origin
from it) and as raw float32 (spacing from --spacing, origin 0), runs every method of
peer_meshes.py on both, and compares each mesh's vertex bounding box with the bounding box of
tptd's TPTD isosurface: every coordinate must agree to within 8 float32 rounding units of the
largest coordinate (the methods place their vertices on the same grid edges by linear
interpolation, so the extreme vertices coincide up to VTK's and scikit-image's float32 rounding;
a swapped axis, a missing origin or spacing is off by a spacing or more). Prints the largest
difference per method; exit status 1 on any disagreement.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DIMS = (23, 17, 11)
SPACING = (0.5, 1.25, 2.0)
ORIGIN = (10.0, -5.0, 3.0)


def field():
    """x fastest: f = 1 - ((x-cx)/rx)^2 - ((y-cy)/ry)^2 - ((z-cz)/rz)^2 in grid index units."""
    i, j, k = np.meshgrid(*[np.arange(n, dtype=np.float64) for n in DIMS], indexing="ij")
    f = 1 - ((i - 9.3) / 7.1) ** 2 - ((j - 7.6) / 5.2) ** 2 - ((k - 4.7) / 3.4) ** 2
    return np.ascontiguousarray(f.transpose(2, 1, 0)).astype(np.float32)  # (z, y, x): x fastest


def read_ply_points(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    nv = next(int(l.split()[2]) for l in header if l.startswith("element vertex"))
    props = []
    in_vertex = False
    for l in header:
        if l.startswith("element"):
            in_vertex = l.startswith("element vertex")
        elif l.startswith("property") and in_vertex:
            props.append(l.split()[1])
    if any(p != "double" for p in props):
        raise ValueError("%s: expected double vertex properties" % path)
    return np.frombuffer(data, dtype="<f8", count=nv * len(props), offset=end).reshape(
        nv, len(props)
    )[:, :3]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--keep", help="write the volumes and meshes here and keep them")
    a = p.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="tptd-audit-coords-")
    os.makedirs(work, exist_ok=True)
    f = field()
    nrrd = os.path.join(work, "ellipsoid.nrrd")
    with open(nrrd, "wb") as out:
        out.write(
            (
                "NRRD0004\ntype: float\ndimension: 3\nsizes: %d %d %d\nencoding: raw\n"
                "endian: little\nspacings: %r %r %r\nspace dimension: 3\n"
                "space origin: (%r,%r,%r)\n\n"
                % (DIMS + SPACING + ORIGIN)
            ).encode()
        )
        out.write(f.astype("<f4").tobytes())
    raw = os.path.join(work, "ellipsoid.raw")
    f.astype("<f4").tofile(raw)
    inputs = {
        "nrrd": ([nrrd], np.array(ORIGIN)),
        "raw": (
            [
                raw,
                "--dims",
                "%d,%d,%d" % DIMS,
                "--type",
                "float32",
                "--spacing",
                "%r,%r,%r" % SPACING,
            ],
            np.zeros(3),
        ),
    }
    failed = False
    for name, (args, origin) in inputs.items():
        out = os.path.join(work, name)
        subprocess.run(
            [sys.executable, os.path.join(HERE, "peer_meshes.py")]
            + args
            + ["--iso", "0", "--out", out],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        with open(os.path.join(out, "iso-0.0", "meshes.json")) as fj:
            meshes = json.load(fj)["meshes"]
        boxes = {}
        for m in meshes:
            if "error" in m:
                print("%s %-20s error: %s" % (name, m["method"], m["error"]))
                failed = True
                continue
            pts = read_ply_points(os.path.join(out, "iso-0.0", m["file"]))
            boxes[m["method"]] = (pts.min(axis=0), pts.max(axis=0))
        ref_lo, ref_hi = boxes["tptd-tptd"]
        tolerance = 8 * 2.0**-24 * max(np.abs(ref_lo).max(), np.abs(ref_hi).max())
        # the ellipsoid's own extent (centre -+ radii, in world coordinates), for the record
        centre, radii = np.array([9.3, 7.6, 4.7]), np.array([7.1, 5.2, 3.4])
        world = lambda ijk: np.round(origin + np.array(SPACING) * ijk, 3)
        print(
            "%s: tptd box %s .. %s, ellipsoid %s .. %s, tolerance %.3g"
            % (
                name,
                np.round(ref_lo, 3),
                np.round(ref_hi, 3),
                world(centre - radii),
                world(centre + radii),
                tolerance,
            )
        )
        for method, (lo, hi) in boxes.items():
            diff = max(np.abs(lo - ref_lo).max(), np.abs(hi - ref_hi).max())
            ok = diff <= tolerance
            failed |= not ok
            print(
                "  %-20s largest difference %.3g %s" % (method, diff, "ok" if ok else "DISAGREES")
            )
    if not a.keep:
        import shutil

        shutil.rmtree(work)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
