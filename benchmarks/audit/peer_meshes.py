#!/usr/bin/python3
"""Isosurfaces of one volume by the peers (VTK 9.1, scikit-image) and by tptd's schemes, each as a
binary PLY in tptd's coordinates, with the time each method took. See README.md.

    peer_meshes.py VOLUME_ARGS --iso W[,W...] --out DIR [--methods LIST] [--threads N]
                   [--tptd PATH] [--dump PATH]
    peer_meshes.py VOLUME_ARGS --print-isovalues N [--dump PATH]

VOLUME_ARGS are tptd's: INPUT (.nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vti), or a raw INPUT with
--dims NX,NY,NZ --type T [--spacing SX,SY,SZ] [--big-endian] [--header-bytes B], or
--synthetic NAME [--size N] [--seed S]. The volume is read by tptd's own reader
(tptd_audit_dump_volume writes it as the .nrrd of doubles tptd writes), so every method sees
exactly the samples, spacing and origin `tptd isosurface` sees, and every mesh is written in the
coordinates `tptd isosurface` writes: origin + spacing * (grid index), x fastest.

Writes DIR/iso-<W>/<method>.ply and DIR/iso-<W>/meshes.json ({"iso", "volume", "dims", "spacing",
"origin", "versions": {"vtk", "skimage"}, "meshes": [{"method", "file", "seconds", "vertices",
"triangles", "threads"}]}). Methods: vtk-marching-cubes, vtk-flying-edges, vtk-contour-filter,
skimage-lewiner, skimage-lorensen (the peers, with their default options), and tptd-5fold,
tptd-6fold, tptd-std, tptd-tptd (`tptd isosurface --scheme`).
Seconds: the extraction alone (a peer's filter or function call; tptd's "extract" + "merge").
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PEERS = [
    "vtk-marching-cubes",
    "vtk-flying-edges",
    "vtk-contour-filter",
    "skimage-lewiner",
    "skimage-lorensen",
]
SCHEMES = ["tptd-5fold", "tptd-6fold", "tptd-std", "tptd-tptd"]


def add_volume_arguments(p):
    """tptd's volume arguments (VOLUME_ARGS) on the parser p; volume_args() turns them back."""
    p.add_argument("input", nargs="?")
    p.add_argument("--synthetic")
    p.add_argument("--size", type=int)
    p.add_argument("--seed", type=int)
    p.add_argument("--dims")
    p.add_argument("--type", default="uint8")
    p.add_argument("--spacing")
    p.add_argument("--big-endian", action="store_true")
    p.add_argument("--header-bytes", type=int, default=0)


def volume_args(a):
    """The volume arguments as tptd takes them."""
    if a.synthetic:
        out = ["--synthetic", a.synthetic]
        if a.size:
            out += ["--size", str(a.size)]
        if a.seed is not None:
            out += ["--seed", str(a.seed)]
        return out
    out = [a.input]
    if a.dims:
        out += ["--dims", a.dims, "--type", a.type]
        if a.spacing:
            out += ["--spacing", a.spacing]
        if a.big_endian:
            out += ["--big-endian"]
        if a.header_bytes:
            out += ["--header-bytes", str(a.header_bytes)]
    return out


def read_tptd_nrrd(path):
    """The .nrrd tptd's write_volume writes: doubles, raw, little endian, spacings, space origin."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"\n\n")
    fields = {}
    for line in data[:end].decode().split("\n")[1:]:
        key, _, value = line.partition(":")
        fields[key.strip()] = value.strip()
    if (
        fields.get("type") != "double"
        or fields.get("encoding") != "raw"
        or fields.get("endian") != "little"
    ):
        raise ValueError("%s: not a volume written by tptd" % path)
    dims = [int(x) for x in fields["sizes"].split()]
    spacing = [float(x) for x in fields["spacings"].split()]
    origin = [float(x) for x in fields["space origin"].strip("()").split(",")]
    values = np.frombuffer(data, dtype="<f8", offset=end + 2)
    if values.size != dims[0] * dims[1] * dims[2]:
        raise ValueError("%s: %d samples for dims %s" % (path, values.size, dims))
    return dims, spacing, origin, values


def dump_volume(a, work):
    dump = a.dump or os.path.join(ROOT, "build", "benchmarks", "audit", "tptd_audit_dump_volume")
    path = os.path.join(work, "volume.nrrd")
    subprocess.run([dump] + volume_args(a) + ["-o", path], check=True, stdout=subprocess.DEVNULL)
    return read_tptd_nrrd(path)


def write_ply(path, points, polys):
    """Binary little-endian PLY: double x y z; faces as lists (uchar count, int indices)."""
    points = np.ascontiguousarray(points, dtype="<f8").reshape(-1, 3)
    sizes = np.array([len(p) for p in polys], dtype=np.int64) if isinstance(polys, list) else None
    if sizes is None:  # an (m, 3) array of triangles
        tri = np.asarray(polys, dtype="<i4").reshape(-1, 3)
        faces = np.zeros(len(tri), dtype=[("n", "u1"), ("v", "<i4", (3,))])
        faces["n"] = 3
        faces["v"] = tri
        face_bytes, nfaces = faces.tobytes(), len(tri)
    else:
        face_bytes = b"".join(
            np.uint8(len(p)).tobytes() + np.asarray(p, dtype="<i4").tobytes() for p in polys
        )
        nfaces = len(polys)
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment written by benchmarks/audit/peer_meshes.py\n"
        "element vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
        "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
        % (len(points), nfaces)
    )
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(header.encode())
        f.write(points.tobytes())
        f.write(face_bytes)
    os.replace(tmp, path)
    return len(points), nfaces


def vtk_image(dims, spacing, origin, values):
    import vtk
    from vtk.util import numpy_support

    image = vtk.vtkImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    scalars = numpy_support.numpy_to_vtk(values, deep=1, array_type=vtk.VTK_DOUBLE)
    scalars.SetName("value")
    image.GetPointData().SetScalars(scalars)
    return image


def run_vtk(method, image, iso):
    import vtk
    from vtk.util import numpy_support

    make = {
        "vtk-marching-cubes": vtk.vtkMarchingCubes,
        "vtk-flying-edges": vtk.vtkFlyingEdges3D,
        "vtk-contour-filter": vtk.vtkContourFilter,
    }[method]
    f = make()
    f.SetInputData(image)
    f.SetValue(0, iso)
    for off in ("ComputeNormalsOff", "ComputeGradientsOff", "ComputeScalarsOff"):
        if hasattr(f, off):
            getattr(f, off)()
    start = time.perf_counter()
    f.Update()
    seconds = time.perf_counter() - start
    out = f.GetOutput()
    points = (
        numpy_support.vtk_to_numpy(out.GetPoints().GetData())
        if out.GetNumberOfPoints()
        else np.zeros((0, 3))
    )
    cells = out.GetPolys()
    offsets = numpy_support.vtk_to_numpy(cells.GetOffsetsArray())
    conn = numpy_support.vtk_to_numpy(cells.GetConnectivityArray())
    if np.all(np.diff(offsets) == 3):
        polys = conn.reshape(-1, 3)
    else:
        polys = [conn[offsets[i] : offsets[i + 1]] for i in range(len(offsets) - 1)]
    return points.astype(np.float64), polys, seconds


def run_skimage(method, dims, spacing, origin, values, iso):
    from skimage import measure

    grid = np.ascontiguousarray(values.reshape(dims[2], dims[1], dims[0]).transpose(2, 1, 0))
    start = time.perf_counter()
    verts, faces, _, _ = measure.marching_cubes(
        grid, level=iso, spacing=tuple(spacing), method=method.split("-")[1]
    )
    seconds = time.perf_counter() - start
    return verts.astype(np.float64) + np.asarray(origin), faces, seconds


def run_tptd(a, scheme, iso, path):
    tptd = a.tptd or os.path.join(ROOT, "build", "tptd")
    cmd = (
        [tptd, "isosurface"]
        + volume_args(a)
        + [
            "--iso",
            repr(iso),
            "--scheme",
            scheme,
            "--threads",
            str(a.threads),
            "-o",
            path,
            "--stats",
            "json",
        ]
    )
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    stats = json.loads(out)
    return (
        stats["seconds"]["extract"] + stats["seconds"]["merge"],
        stats["vertices"],
        stats["triangles"],
    )


def peer_versions(methods):
    """The versions of the peer libraries used (Debian's VTK 9.1 and scikit-image 0.19 are the
    ones benchmarks/install-benchmark-deps.sh installs; another `vtk` module may shadow them)."""
    out = {}
    if any(m.startswith("vtk") for m in methods):
        import vtk

        out["vtk"] = vtk.vtkVersion.GetVTKVersion()
    if any(m.startswith("skimage") for m in methods):
        import skimage

        out["skimage"] = skimage.__version__
    return out


# Hand-picked isovalues for the synthetic volumes at their default sizes, around their features
# (the sphere's radius; the dumbbell's thin rod (radius 0.05) and ring (0.04), which vanish near
# -0.05 and -0.04; the tangle's saddles). certify_schemes.sh uses the same ones.
PICKED = {
    "sphere": [-0.5, -0.35, -0.2, -0.05, 0.0, 0.1, 0.25, 0.4, 0.6, 0.9],
    "dumbbell": [-0.25, -0.15, -0.1, -0.06, -0.035, -0.02, -0.01, 0.005, 0.03, 0.1],
    "marschner-lobb": [0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.85],
    "tangle": [-6, -4, -2, -0.5, 0, 0.5, 2, 4, 8, 15],
}


def isovalue_list(values, n, picked=None):
    """n isovalues: a synthetic volume's PICKED ones (every (len/n)-th) when given, else at the
    5th..95th percentiles of the samples above the lowest one (the background; n = 1: the
    median). Integer data: each percentile's floor plus 0.37, as certify_schemes.sh takes them:
    far from every sample (a peer's float32 vertices keep the cut points off the corners) and
    rarely a face saddle value (p/d with d = a + c - b - d, a multiple of 100 here). Other data:
    the percentile to 4 significant digits. Values are distinct and inside the samples' range."""
    lo, hi = float(values.min()), float(values.max())
    if picked:
        inside = [w for w in picked if lo < w < hi]
        return [float(w) for w in inside[:: max(1, len(inside) // n)][:n]]
    above = values[values > lo]
    qs = np.percentile(above if above.size else values, np.linspace(5, 95, n) if n > 1 else [50])
    if np.all(values == np.floor(values)):
        return sorted({float(np.floor(q)) + 0.37 for q in qs})
    return sorted({float("%.4g" % q) for q in qs})


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    add_volume_arguments(p)
    p.add_argument("--iso", help="isovalue(s), comma-separated")
    p.add_argument("--print-isovalues", type=int, metavar="N")
    p.add_argument("--out")
    p.add_argument("--methods", default=",".join(PEERS + SCHEMES))
    p.add_argument("--threads", type=int, default=1, help="threads of tptd isosurface (default 1)")
    p.add_argument("--tptd", help="the tptd program (default build/tptd)")
    p.add_argument("--dump", help="tptd_audit_dump_volume (default build/benchmarks/audit/)")
    a = p.parse_args()
    if bool(a.input) == bool(a.synthetic):
        p.error("give exactly one of INPUT or --synthetic NAME")
    methods = a.methods.split(",")
    for m in methods:
        if m not in PEERS + SCHEMES:
            p.error("unknown method %r (choose from %s)" % (m, ", ".join(PEERS + SCHEMES)))
    if a.print_isovalues:
        import tempfile

        with tempfile.TemporaryDirectory() as work:
            _, _, _, values = dump_volume(a, work)
        picked = PICKED.get(a.synthetic) if a.synthetic and not a.size else None
        print(" ".join("%r" % w for w in isovalue_list(values, a.print_isovalues, picked)))
        return 0
    if not a.iso or not a.out:
        p.error("--iso and --out are required")
    os.makedirs(a.out, exist_ok=True)
    dims, spacing, origin, values = dump_volume(a, a.out)
    image = (
        vtk_image(dims, spacing, origin, values)
        if any(m.startswith("vtk") for m in methods)
        else None
    )
    for iso in [float(w) for w in a.iso.split(",")]:
        where = os.path.join(a.out, "iso-%r" % iso)
        os.makedirs(where, exist_ok=True)
        meshes = []
        for m in methods:
            path = os.path.join(where, m + ".ply")
            threads = 1
            try:
                if m.startswith("vtk"):
                    points, polys, seconds = run_vtk(m, image, iso)
                elif m.startswith("skimage"):
                    points, polys, seconds = run_skimage(m, dims, spacing, origin, values, iso)
                else:
                    threads = a.threads
                    seconds, nv, nt = run_tptd(a, m.split("-")[1], iso, path)
                if not m.startswith("tptd"):
                    nv, nt = write_ply(path, points, polys)
                meshes.append(
                    {
                        "method": m,
                        "file": os.path.basename(path),
                        "seconds": seconds,
                        "vertices": nv,
                        "triangles": nt,
                        "threads": threads,
                    }
                )
            except (ValueError, RuntimeError, subprocess.CalledProcessError) as e:
                detail = getattr(e, "stderr", None) or str(e)
                meshes.append({"method": m, "error": str(detail).strip()})
            r = meshes[-1]
            print(
                "%-20s iso %-24r %s"
                % (
                    m,
                    iso,
                    "error: " + r["error"]
                    if "error" in r
                    else "%9d triangles %8.3f s" % (r["triangles"], r["seconds"]),
                )
            )
        with open(os.path.join(where, "meshes.json"), "w") as f:
            json.dump(
                {
                    "iso": iso,
                    "volume": volume_args(a),
                    "dims": dims,
                    "spacing": spacing,
                    "origin": origin,
                    "versions": peer_versions(methods),
                    "meshes": meshes,
                },
                f,
                indent=1,
            )
            f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
