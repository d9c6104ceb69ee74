#!/usr/bin/env python3
"""The worked example of docs/python.md, and the one command that regenerates its picture:

    /usr/bin/python3 python/examples/make_picture.py [OUT.png]

Reads the ch2 MRI template (Debian package mricron-data, installed by
benchmarks/install-benchmark-deps.sh), extracts the interval volume of the grey-matter
intensities of a slab of it, checks the mesh, certifies every cell of TPTD case (iv) and (v)
exactly, compares the mesh's exact Betti numbers with the exact global topology of the trilinear
field, and draws a picture (default docs/python/ch2_interval_volume.png).
"""
import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "build" / "python"))  # the module as built by ./setup.sh
import tptd  # noqa: E402

CH2 = pathlib.Path("/usr/share/mricron/templates/ch2.nii.gz")
# About the grey matter of this T1 template (integer intensities 0..254). Not integers nor
# halves: those are sample values or face-saddle values, critical isovalues of the field.
ALPHA, BETA = 55.37, 85.37
SLAB = slice(70, 111)  # axial slices z = 70..110 of 181
PLANE = 20.37  # the cut drawn: z = origin_z + (70 + 20.37) mm, between two sample planes
ZOOM_X, ZOOM_Y = (-42.0, -28.0), (51.0, 65.0)  # the close-up (frontal cortex), mm


def check(mesh, a, spacing):
    """What any interval volume must satisfy, computed from the arrays alone."""
    q = mesh.points[mesh.tets]
    six_volumes = np.einsum("ij,ij->i", np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]),
                            q[:, 3] - q[:, 0])
    assert np.all(six_volumes > 0), "a tet is not positively oriented"
    assert mesh.values.min() >= ALPHA and mesh.values.max() <= BETA
    mesh_ml = six_volumes.sum() / 6 / 1000
    # For comparison: the voxels whose sample lies in the interval, 1 voxel = sx*sy*sz mm^3,
    # counting the slab's end planes and edges as half voxels (the mesh ends there).
    inside = ((a >= ALPHA) & (a <= BETA)).astype(float)
    for axis in range(3):
        inside = np.moveaxis(inside, axis, 0)
        inside[[0, -1]] *= 0.5
        inside = np.moveaxis(inside, 0, axis)
    voxel_ml = inside.sum() * np.prod(spacing) / 1000
    return mesh_ml, voxel_ml


def certify_hard_cells(mesh, a, spacing, origin):
    """The exact certificate of every cell whose tets came from TPTD case (iv) or (v)."""
    hard = np.isin(mesh.cases, [4, 5])
    centroids = mesh.points[mesh.tets[hard]].mean(axis=1)
    cells = np.unique(np.floor((centroids - origin) / spacing).astype(int), axis=0)  # (i, j, k)
    certified = 0
    for i, j, k in cells:
        values8 = a[k:k + 2, j:j + 2, i:i + 2]  # [z, y, x]: corner order x + 2y + 4z
        certified += tptd.verify_cell(values8)["certified"]
    return len(cells), certified


def cross_section(mesh, z):
    """The polygons (T, 4, 2) where the plane at height z cuts the tets (a triangle repeats its
    first corner), and the mean of the PL field over each polygon's corners."""
    d = mesh.points[:, 2] - z
    tets = mesh.tets[(d[mesh.tets].min(axis=1) < 0) & (d[mesh.tets].max(axis=1) > 0)]
    u, v = np.array([(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]).T
    a, b = tets[:, u], tets[:, v]  # (T, 6): the edges' ends
    crossing = (d[a] < 0) != (d[b] < 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(crossing, d[a] / (d[a] - d[b]), 0)[..., None]
    pts = mesh.points[a, :2] + t * (mesh.points[b, :2] - mesh.points[a, :2])  # (T, 6, 2)
    field = mesh.values[a] + t[..., 0] * (mesh.values[b] - mesh.values[a])
    count = crossing.sum(axis=1, keepdims=True)  # 3 or 4
    centre = (pts * crossing[..., None]).sum(axis=1) / count
    angle = np.arctan2(pts[..., 1] - centre[:, None, 1], pts[..., 0] - centre[:, None, 0])
    order = np.argsort(np.where(crossing, angle, np.inf), axis=1)[:, :4]
    order[:, 3] = np.where(count[:, 0] == 4, order[:, 3], order[:, 0])
    polygons = np.take_along_axis(pts, order[..., None], axis=1)
    values = (field * crossing).sum(axis=1) / count[:, 0]
    return polygons, values


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else (
        REPO / "docs" / "python" / "ch2_interval_volume.png")
    head, spacing, origin = tptd.read_volume(CH2)
    a = head[SLAB]  # a view: no copy needed
    origin = np.array(origin) + np.array([0, 0, SLAB.start * spacing[2]])
    t0 = time.perf_counter()
    mesh = tptd.interval_volume(a, ALPHA, BETA, spacing=spacing, origin=origin)
    seconds = time.perf_counter() - t0
    print(f"{CH2.name} {head.shape} -> slab {a.shape}: {mesh}, {seconds:.1f} s")
    print("cells per case:", mesh.stats["cells_per_case"])
    mesh_ml, voxel_ml = check(mesh, a, spacing)
    print(f"all tets positive, values in [{ALPHA:g}, {BETA:g}]; "
          f"volume {mesh_ml:.2f} ml (voxel count {voxel_ml:.2f} ml)")
    cells, certified = certify_hard_cells(mesh, a, spacing, origin)
    print(f"TPTD case (iv)/(v) cells: {certified} of {cells} certified exactly")
    assert certified == cells
    t0 = time.perf_counter()
    exact = tptd.global_interval_topology(a, ALPHA, BETA)
    topology = tptd.mesh_topology(mesh)
    print(f"Betti numbers: trilinear field (exact) {exact['interval']} ({exact['status']}), "
          f"mesh {topology['betti']}, {time.perf_counter() - t0:.0f} s")
    assert exact["status"] == "certified" and topology["betti"] == exact["interval"]

    z = origin[2] + PLANE * spacing[2]
    polygons, values = cross_section(mesh, z)
    fig, (left, right, close) = plt.subplots(1, 3, figsize=(17, 6.2),
                                             gridspec_kw={"width_ratios": [1, 1, 1.15]})
    k = round(PLANE)
    extent = [origin[0], origin[0] + (a.shape[2] - 1) * spacing[0],
              origin[1], origin[1] + (a.shape[1] - 1) * spacing[1]]
    left.imshow(a[k], origin="lower", cmap="gray", extent=extent)
    left.set_title(f"ch2 T1, axial slice z = {origin[2] + k * spacing[2]:g} mm")
    section = PolyCollection(polygons, array=values, cmap="viridis", edgecolors="none")
    section.set_clim(ALPHA, BETA)
    right.add_collection(section)
    right.set_facecolor("black")
    right.set_title(f"interval volume {ALPHA:g} <= F <= {BETA:g}\n"
                    f"its {len(polygons)} tets cut by the plane z = {z:g} mm", fontsize=10)
    for ax in (left, right):
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
    # A close-up with the edges of the cut tets.
    zoom = PolyCollection(polygons, array=values, cmap="viridis", edgecolors="white",
                          linewidths=0.3)
    zoom.set_clim(ALPHA, BETA)
    close.add_collection(zoom)
    close.set_facecolor("black")
    close.set_xlim(*ZOOM_X)
    close.set_ylim(*ZOOM_Y)
    close.set_title("close-up: the cut tets' edges\n(the PL field's mean on each)", fontsize=10)
    right.indicate_inset_zoom(close, edgecolor="white")
    for ax in (left, right, close):
        ax.set_aspect("equal")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
    fig.colorbar(zoom, ax=close, shrink=0.8, label="F (T1 intensity) at the cut")
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    print("wrote", out)


if __name__ == "__main__":
    main()
