#!/usr/bin/python3
"""One grid cell: the trilinear isosurface next to a mesh's triangles in that cell, as an SVG.

    draw_cell.py VOLUME_ARGS --cell I,J,K --iso W --mesh FILE.ply [--label TEXT] -o OUT.svg

VOLUME_ARGS are tptd's (see peer_meshes.py); the volume is read by tptd's reader. FILE.ply is a
binary PLY as peer_meshes.py writes it (double x y z, triangles) in world coordinates. Left: the
trilinear isosurface F = W of the cell, sampled on a 64^3 grid inside the cell (scikit-image's
marching cubes of the trilinear interpolant: a picture of the exact surface, not a proof). Right:
the mesh's triangles whose three vertices lie in the cell's closed box (within 1e-4 of a cell, the
rule `tptd certify` uses to assign elements to cells). Corners: filled if F >= W, with values.
The Betti numbers on each side come from `tptd certify --cells` (give them with --label).
"""
import argparse
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer_meshes  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

CORNERS = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]  # x fastest


def read_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    nv = int(next(h for h in header if h.startswith("element vertex")).split()[2])
    nf = int(next(h for h in header if h.startswith("element face")).split()[2])
    props = [h for h in header if h.startswith("property double")]
    pts = np.frombuffer(data, dtype="<f8", count=nv * len(props), offset=end).reshape(nv, -1)
    faces = np.frombuffer(
        data, dtype=[("n", "u1"), ("v", "<i4", (3,))], count=nf, offset=end + nv * len(props) * 8
    )
    if np.any(faces["n"] != 3):
        raise ValueError("%s: not a triangle mesh" % path)
    return pts[:, :3], faces["v"]


def trilinear(c, x, y, z):
    out = 0.0
    for (cx, cy, cz), v in zip(CORNERS, c):
        out = out + v * (x if cx else 1 - x) * (y if cy else 1 - y) * (z if cz else 1 - z)
    return out


def draw_cube(ax, c, iso):
    for a in CORNERS:
        for b in CORNERS:
            if sum(abs(p - q) for p, q in zip(a, b)) == 1 and a < b:
                ax.plot(*zip(a, b), color="0.6", lw=0.8)
    for (x, y, z), v in zip(CORNERS, c):
        above = v >= iso
        ax.scatter([x], [y], [z], s=40, c="black" if above else "white", edgecolors="black")
        ax.text(x, y, z + 0.06, "%g" % v, fontsize=7, ha="center")


def panel(ax, title):
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_zlim(0, 1)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    ax.view_init(elev=22, azim=-58)
    ax.set_title(title, fontsize=9)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    peer_meshes.add_volume_arguments(p)
    p.add_argument("--dump")
    p.add_argument("--cell", required=True)
    p.add_argument("--iso", type=float, required=True)
    p.add_argument("--mesh", required=True)
    p.add_argument("--label", nargs=2, default=["trilinear", "mesh"], metavar=("LEFT", "RIGHT"))
    p.add_argument("-o", dest="out", required=True)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as work:
        dims, spacing, origin, values = peer_meshes.dump_volume(a, work)
    i, j, k = (int(x) for x in a.cell.split(","))
    grid = values.reshape(dims[2], dims[1], dims[0])
    c = [grid[k + z, j + y, i + x] for x, y, z in CORNERS]

    # The peer's triangles in the cell, in cell coordinates.
    pts, tri = read_ply(a.mesh)
    local = (pts - np.asarray(origin)) / np.asarray(spacing) - np.array([i, j, k])
    inside = np.all((local >= -1e-4) & (local <= 1 + 1e-4), axis=1)
    mine = tri[np.all(inside[tri], axis=1)]

    # The trilinear surface, sampled finely.
    from skimage import measure

    n = 64
    t = np.linspace(0.0, 1.0, n)
    x, y, z = np.meshgrid(t, t, t, indexing="ij")
    verts, faces, _, _ = measure.marching_cubes(trilinear(c, x, y, z), level=a.iso)
    verts = verts / (n - 1)

    fig = plt.figure(figsize=(8, 4.2))
    left = fig.add_subplot(1, 2, 1, projection="3d")
    right = fig.add_subplot(1, 2, 2, projection="3d")
    for ax in (left, right):
        draw_cube(ax, c, a.iso)
    left.add_collection3d(
        Poly3DCollection(
            verts[faces], facecolor="#6fa8dc", edgecolor="none", alpha=0.85, rasterized=True
        )
    )
    right.add_collection3d(
        Poly3DCollection(local[mine], facecolor="#e69138", edgecolor="black", lw=0.5, alpha=0.85)
    )
    panel(left, a.label[0])
    panel(right, a.label[1])
    fig.suptitle(
        "cell (%d, %d, %d) at w = %r (filled corners: F >= w)" % (i, j, k, a.iso), fontsize=10
    )
    plt.rcParams["svg.hashsalt"] = "tptd"  # stable ids: the SVG depends only on the inputs
    fig.savefig(a.out, dpi=150, metadata={"Date": None, "Creator": None})
    print("%s: %d peer triangles in the cell" % (a.out, len(mine)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
