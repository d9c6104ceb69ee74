"""Tests of throughput.py and plot_throughput.py (pytest; needs python3-paraview's VTK).

    TPTD_BIN=build/tptd /usr/bin/python3 -m pytest -q benchmarks/vtk
"""
import csv
import gzip
import os
import subprocess
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_throughput  # noqa: E402
import throughput  # noqa: E402

TPTD = os.environ.get("TPTD_BIN", os.path.join(throughput.REPO, "build", "tptd"))


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, throughput.CSV_COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({c: r.get(c, "") for c in throughput.CSV_COLUMNS})


def row(tool, method, tets, wall, job, cpu=1.0, threads=1):
    return {"volume": "v", "alpha": "0", "beta": "inf", "tool": tool, "method": method,
            "threads": threads, "tets": tets, "wall_s": wall, "job_s": job, "cpu_s": cpu}


def test_ratio_is_tptd_median_rate_over_the_better_vtk_pipeline(tmp_path):
    # tptd: 1e6 tets, median wall 2 s -> 0.5 M/s. VTK A: 5e5 tets, median job 20 s -> 0.025 M/s;
    # VTK B: 4e5 tets in 8 s -> 0.05 M/s (its wall, 100 s, is not what counts). 0.5 / 0.05 = 10.
    p = tmp_path / "t.csv"
    write_csv(p, [row("tptd", "tptd", 1000000, w, w) for w in (3.0, 1.0, 2.0)]
              + [row("vtk", "A", 500000, 99.0, j) for j in (10.0, 30.0, 20.0)]
              + [row("vtk", "B", 400000, 100.0, 8.0)])
    med, volumes, _ = plot_throughput.load(str(p))
    assert volumes == ["v"]
    assert med[("v", "tptd", "tptd", 1)]["rate"] == pytest.approx(5e5)
    assert plot_throughput.best_vtk(med, "v", 1) == (pytest.approx(5e4), "B")
    assert plot_throughput.ratio(med, "v", 1) == pytest.approx(10.0)
    assert "| 10.0x | **not met** |" in plot_throughput.markdown(med, volumes, {"v": ("0", "inf")})


def test_a_volume_not_run_at_a_thread_count_gets_no_row_there(tmp_path):
    # v at 1 and 2 threads, w at 1 thread only: three rows, none for w at 2 threads.
    p = tmp_path / "t.csv"
    rows = [row("tptd", "tptd", 100, 1.0, 1.0, threads=t) for t in (1, 2)]
    rows += [row("vtk", "B", 50, 10.0, 10.0, threads=t) for t in (1, 2)]
    rows += [dict(r, volume="w") for r in rows if r["threads"] == 1]
    write_csv(p, rows)
    med, volumes, _ = plot_throughput.load(str(p))
    table = plot_throughput.markdown(med, volumes, {"v": ("0", "inf"), "w": ("0", "inf")})
    body = [line for line in table.splitlines()[2:] if line]
    assert [line.split(" | ")[0] + " | " + line.split(" | ")[2] for line in body] == [
        "| v | 1", "| v | 2", "| w | 1"]
    assert "nan" not in table


def test_runs_of_one_job_with_different_tet_counts_are_refused(tmp_path):
    p = tmp_path / "t.csv"
    write_csv(p, [row("tptd", "tptd", 10, 1.0, 1.0), row("tptd", "tptd", 11, 1.0, 1.0)])
    with pytest.raises(SystemExit, match="tet counts differ"):
        plot_throughput.load(str(p))


def test_read_nifti_reads_samples_in_file_order(tmp_path):
    a = np.arange(2 * 3 * 4, dtype=np.uint8).reshape(4, 3, 2)  # nz=4, ny=3, nx=2
    hdr = np.zeros(348, np.uint8)
    hdr[0:4] = np.frombuffer(np.int32(348).tobytes(), np.uint8)
    hdr[40:56] = np.frombuffer(np.array([3, 2, 3, 4, 1, 1, 1, 1], "<i2").tobytes(), np.uint8)
    hdr[70:72] = np.frombuffer(np.int16(2).tobytes(), np.uint8)
    hdr[76:108] = np.frombuffer(np.array([1, 0.5, 2, 3, 0, 0, 0, 0], "<f4").tobytes(), np.uint8)
    hdr[108:112] = np.frombuffer(np.float32(352).tobytes(), np.uint8)
    path = tmp_path / "t.nii.gz"
    with gzip.open(path, "wb") as f:
        f.write(hdr.tobytes() + bytes(4) + a.tobytes())
    got, spacing = throughput.read_nifti(str(path))
    assert spacing == [0.5, 2.0, 3.0]
    assert np.array_equal(got, a)


@pytest.mark.skipif(not os.access(TPTD, os.X_OK), reason="no tptd binary (TPTD_BIN)")
def test_synthetic_vti_gives_tptd_the_same_interval_volume_as_synthetic(tmp_path):
    vti = tmp_path / "dumbbell-16.vti"
    throughput.synthetic_vti(TPTD, "dumbbell", 16, str(vti), str(tmp_path))
    common = ["--alpha", "-0.15", "--beta", "-0.01", "--threads", "1", "--stats", "none"]
    subprocess.run([TPTD, "intervol", str(vti), "-o", str(tmp_path / "a.vtu")] + common,
                   check=True)
    subprocess.run([TPTD, "intervol", "--synthetic", "dumbbell", "--size", "16", "-o",
                    str(tmp_path / "b.vtu")] + common, check=True)
    assert (tmp_path / "a.vtu").read_bytes() == (tmp_path / "b.vtu").read_bytes()
