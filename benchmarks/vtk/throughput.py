#!/usr/bin/python3
"""Whole jobs, tptd against VTK: the interval volume of each benchmark volume, as tets/s.

Every job is a separate process timed as a whole (wall clock around the process, CPU and peak
memory from its rusage): `tptd intervol INPUT --scheme S --threads T -o out.vtu` for each scheme,
and VTK's two tets-only interval-volume pipelines (vtk_job.py: read the same file, clip, write
.vtu appended raw binary) with vtkSMPTools at T threads. Each job is repeated; the order of the
tools is reversed every other repeat. One CSV row per job run (plot_throughput.py draws the plot
and the table), plus CSV.json with the run's metadata (versions, load averages).

The synthetic volumes are written first to .vti files that both tools read: their samples are
taken from `tptd decompose --synthetic NAME --scheme 6fold` (whose vertices are exactly the
samples), so VTK gets the very values tptd computes; the 64^3 crop of ch2 is cut from the NIfTI
file with numpy. Needs Debian's python3-paraview (its Python bundles VTK) and python3-numpy.
"""
import argparse
import csv
import datetime
import gzip
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CH2 = "/usr/share/mricron/templates/ch2.nii.gz"
CH2BETTER = "/usr/share/mricron/templates/ch2better.nii.gz"
BRAIN = "/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109"
SCHEMES = ["tptd", "ctd", "6fold", "5fold"]
PIPELINES = ["A", "B"]
CSV_COLUMNS = ["volume", "input", "alpha", "beta", "tool", "method", "threads", "backend",
               "repeat", "order", "tets", "wall_s", "cpu_s", "max_rss_mib", "startup_s",
               "job_s", "load1"]

# name -> (how to make the input, alpha, beta, large); large volumes get --repeat-large runs.
VOLUMES = {
    "marschner-lobb 64^3": (("synthetic", "marschner-lobb", 64), 0.45, 0.55, False),
    "tangle 64^3": (("synthetic", "tangle", 64), -0.5, 0.5, False),
    "dumbbell 64^3": (("synthetic", "dumbbell", 64), -0.15, -0.01, False),
    "ch2 64^3 crop": (("crop", CH2, 64), 80.1, math.inf, False),
    "ch2 64^3 crop thin": (("crop", CH2, 64), 80.1, 89.5, False),
    "ch2 181x217x181": (("file", CH2), 80.1, math.inf, True),
    "ch2 181x217x181 thin": (("file", CH2), 80.1, 89.5, True),
    "ch2better 301x370x316": (("file", CH2BETTER), 80.1, math.inf, True),
    "MR head 256x256x109": (("raw", BRAIN, "256,256,109"), 80.1, math.inf, True),
}
DEFAULT_VOLUMES = ["marschner-lobb 64^3", "tangle 64^3", "dumbbell 64^3", "ch2 64^3 crop",
                   "ch2 64^3 crop thin", "ch2 181x217x181"]


def parse_args():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--tptd", default=os.path.join(REPO, "build", "tptd"),
                   help="the tptd binary (default: build/tptd of this checkout)")
    p.add_argument("--threads", default="1,2", help="thread counts, comma separated")
    p.add_argument("--schemes", default=",".join(SCHEMES), help="tptd schemes")
    p.add_argument("--pipelines", default=",".join(PIPELINES), help="VTK pipelines (A, B)")
    p.add_argument("--volumes", default=",".join(DEFAULT_VOLUMES),
                   help="comma separated, of: " + ", ".join(VOLUMES) + " (or 'all')")
    p.add_argument("--repeat", type=int, default=3, help="runs of each job (median)")
    p.add_argument("--repeat-large", type=int, default=1,
                   help="runs of each job on the large volumes (VTK takes minutes there)")
    p.add_argument("--vtk-backend", default="auto",
                   help="SMP backend for VTK: auto (Sequential at 1 thread, STDThread above),"
                        " or a name VTK knows")
    p.add_argument("--work", default="/tmp/tptd-vtk-throughput",
                   help="folder for the inputs and the (deleted) outputs")
    p.add_argument("-o", "--output", default=os.path.join(REPO, "docs", "results",
                                                          "throughput.csv"),
                   help="the CSV to write (and CSV.json with the metadata)")
    return p.parse_args()


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True, **kw).stdout


def write_vti(path, values, spacing, origin):
    """values: array (nz, ny, nx); written uncompressed, appended raw (tptd reads it)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    nz, ny, nx = values.shape
    img = vtkImageData()
    img.SetDimensions(nx, ny, nz)
    img.SetSpacing(*spacing)
    img.SetOrigin(*origin)
    arr = numpy_to_vtk(np.ascontiguousarray(values).ravel(), deep=True)
    arr.SetName("value")
    img.GetPointData().SetScalars(arr)
    w = vtkXMLImageDataWriter()
    w.SetInputData(img)
    w.SetFileName(path)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetCompressorTypeToNone()
    if not w.Write():
        raise SystemExit(f"throughput: cannot write {path}")


def synthetic_vti(tptd, name, n, path, work):
    """The samples of tptd's synthetic volume, from its 6-fold decomposition's vertices."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    mesh = os.path.join(work, "synthetic-6fold.vtu")
    run([tptd, "decompose", "--synthetic", name, "--size", str(n), "--scheme", "6fold",
         "--stats", "none", "-o", mesh])
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(mesh)
    r.Update()
    g = r.GetOutput()
    pts = vtk_to_numpy(g.GetPoints().GetData()).astype(np.float64)
    val = vtk_to_numpy(g.GetPointData().GetArray("value"))
    os.remove(mesh)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    h = (hi - lo) / (n - 1)
    ijk = np.rint((pts - lo) / h).astype(np.int64)
    if len(pts) != n ** 3 or np.abs(ijk * h + lo - pts).max() > 1e-9 * np.abs(hi - lo).max():
        raise SystemExit(f"throughput: the 6-fold mesh of {name} is not the {n}^3 grid")
    grid = np.full((n, n, n), np.nan)
    grid[ijk[:, 2], ijk[:, 1], ijk[:, 0]] = val
    if np.isnan(grid).any():
        raise SystemExit(f"throughput: the 6-fold mesh of {name} misses samples")
    write_vti(path, grid, h, lo)


def read_nifti(path):
    """(array (nz, ny, nx), spacing) of an unscaled NIfTI-1 file (.nii or .nii.gz)."""
    data = (gzip.open if path.endswith(".gz") else open)(path, "rb").read()
    end = "<" if np.frombuffer(data[:4], "<i4")[0] == 348 else ">"
    dim = np.frombuffer(data[40:56], end + "i2")
    code = int(np.frombuffer(data[70:72], end + "i2")[0])
    pixdim = np.frombuffer(data[76:108], end + "f4")
    offset = int(np.frombuffer(data[108:112], end + "f4")[0])
    slope = float(np.frombuffer(data[112:116], end + "f4")[0])
    types = {2: "u1", 4: "i2", 8: "i4", 16: "f4", 64: "f8", 256: "i1", 512: "u2", 768: "u4"}
    if code not in types or slope not in (0.0, 1.0) or dim[0] < 3:
        raise SystemExit(f"throughput: {path}: unsupported NIfTI (datatype {code})")
    nx, ny, nz = (int(d) for d in dim[1:4])
    a = np.frombuffer(data, end + types[code], nx * ny * nz, offset).reshape(nz, ny, nx)
    return a, [float(s) for s in pixdim[1:4]]


def crop_vti(src, n, path):
    """The central n^3 crop of src, as benchmarks/vtk/vtk_benchmark.cpp cut it."""
    a, spacing = read_nifti(src)
    k0, j0, i0 = ((s - n) // 2 for s in a.shape)
    write_vti(path, a[k0:k0 + n, j0:j0 + n, i0:i0 + n], spacing, [0.0, 0.0, 0.0])


def prepare(tptd, name, work):
    """The input file of a volume and its extra arguments (raw dims), made if needed."""
    how = VOLUMES[name][0]
    if how[0] in ("file", "raw"):
        if not os.access(how[1], os.R_OK):
            return None
        return how[1], (how[2] if how[0] == "raw" else None)
    if how[0] == "crop" and not os.access(how[1], os.R_OK):
        return None
    path = os.path.join(work, f"{how[1].split('/')[-1].split('.')[0]}-{how[2]}.vti")
    if not os.path.exists(path):
        if how[0] == "synthetic":
            synthetic_vti(tptd, how[1], how[2], path, work)
        else:
            crop_vti(how[1], how[2], path)
    return path, None


def timed(cmd):
    """(stdout, wall seconds, CPU seconds, peak RSS MiB) of one process."""
    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise SystemExit(f"throughput: {' '.join(cmd)} failed ({p.returncode})")
    return out, wall, ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024.0


def tptd_job(a, inp, dims, alpha, beta, scheme, threads, out):
    cmd = [a.tptd, "intervol", inp, "--alpha", repr(alpha), "--beta", repr(beta), "--scheme",
           scheme, "--threads", str(threads), "-o", out, "--stats", "json"]
    if dims:
        cmd += ["--dims", dims, "--type", "uint8"]
    text, wall, cpu, rss = timed(cmd)
    stats = json.loads(text)
    inside = sum(stats["seconds"].values())
    return {"tool": "tptd", "method": scheme, "backend": "", "tets": stats["tets"],
            "wall_s": wall, "cpu_s": cpu, "max_rss_mib": rss, "startup_s": wall - inside,
            "job_s": wall}


def vtk_backend(a, threads):
    if a.vtk_backend != "auto":
        return a.vtk_backend
    return "Sequential" if threads == 1 else "STDThread"


def vtk_job(a, inp, dims, alpha, beta, pipeline, threads, out):
    cmd = [sys.executable, os.path.join(HERE, "vtk_job.py"), inp, "--alpha", repr(alpha),
           "--beta", repr(beta), "--pipeline", pipeline, "--threads", str(threads),
           "--backend", vtk_backend(a, threads), "-o", out]
    if dims:
        cmd += ["--dims", dims]
    text, wall, cpu, rss = timed(cmd)
    res = json.loads(text)
    # Time before the job's first VTK call: interpreter start-up and the imports.
    startup = wall - res["seconds"]["after_import"]
    return {"tool": "vtk", "method": pipeline, "backend": res["backend"], "tets": res["tets"],
            "wall_s": wall, "cpu_s": cpu, "max_rss_mib": rss, "startup_s": startup,
            "job_s": wall - startup, "_vtk": res}


def fmt(v):
    if isinstance(v, float):
        return "inf" if v == math.inf else "-inf" if v == -math.inf else f"{v:.6g}"
    return str(v)


def main():
    a = parse_args()
    a.tptd = os.path.abspath(a.tptd)
    os.makedirs(a.work, exist_ok=True)
    os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
    names = list(VOLUMES) if a.volumes == "all" else [v.strip() for v in a.volumes.split(",")]
    for n in names:
        if n not in VOLUMES:
            raise SystemExit(f"throughput: unknown volume '{n}' (see --help)")
    threads = [int(t) for t in a.threads.split(",")]
    schemes = [s for s in a.schemes.split(",") if s]
    pipelines = [p for p in a.pipelines.split(",") if p]
    inputs = {}
    for n in names:
        got = prepare(a.tptd, n, a.work)
        if got is None:
            print(f"throughput: {n}: input missing, skipped", file=sys.stderr)
        else:
            inputs[n] = got
    out = os.path.join(a.work, "out.vtu")
    meta = {"started": datetime.datetime.utcnow().isoformat(timespec="seconds") + "Z",
            "command": " ".join(sys.argv), "host": platform.node(), "cpus": os.cpu_count(),
            "tptd": a.tptd, "tptd_commit": git_commit(), "python": sys.version.split()[0],
            "load_start": os.getloadavg(), "repeat": a.repeat, "repeat_large": a.repeat_large}
    rows, loads, stages = [], [], {}
    with open(a.output, "w", newline="") as f:
        w = csv.DictWriter(f, CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        reps = max(a.repeat, a.repeat_large)
        for rep in range(reps):
            for n in inputs:
                (inp, dims), alpha, beta, large = inputs[n], *VOLUMES[n][1:]
                if rep >= (a.repeat_large if large else a.repeat):
                    continue
                for t in threads:
                    jobs = [("tptd", s) for s in schemes] + [("vtk", p) for p in pipelines]
                    if rep % 2:
                        jobs.reverse()
                    for order, (tool, method) in enumerate(jobs):
                        if os.path.exists(out):
                            os.remove(out)
                        load1 = os.getloadavg()[0]
                        job = tptd_job if tool == "tptd" else vtk_job
                        r = job(a, inp, dims, alpha, beta, method, t, out)
                        if "_vtk" in r:
                            meta["vtk_version"] = r["_vtk"]["vtk_version"]
                            stages.setdefault(f"{n} | {method} | {t}", []).append(
                                r["_vtk"]["stages"])
                        r.update(volume=n, input=inp, alpha=alpha, beta=beta, threads=t,
                                 repeat=rep, order=order, load1=load1)
                        loads.append(load1)
                        w.writerow({k: fmt(v) for k, v in r.items()})
                        f.flush()
                        rows.append(r)
                        print(f"{n} [{fmt(alpha)}, {fmt(beta)}] {tool} {method} T={t} "
                              f"rep {rep}: {r['tets']} tets, wall {r['wall_s']:.3f} s, "
                              f"cpu {r['cpu_s']:.3f} s, load {load1:.2f}", flush=True)
    if os.path.exists(out):
        os.remove(out)
    meta.update(finished=datetime.datetime.utcnow().isoformat(timespec="seconds") + "Z",
                load_end=os.getloadavg(), load1_min=min(loads, default=None),
                load1_median=statistics.median(loads) if loads else None,
                load1_max=max(loads, default=None), vtk_stages=stages)
    with open(a.output + ".json", "w") as f:
        json.dump(meta, f, indent=1)
        f.write("\n")
    print(f"throughput: {len(rows)} jobs -> {a.output}")


def git_commit():
    try:
        return run(["git", "-C", REPO, "describe", "--always", "--dirty"],
                   stderr=subprocess.DEVNULL).strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


if __name__ == "__main__":
    main()
