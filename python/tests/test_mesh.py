"""The Mesh object: arrays, meshio, building one from arrays, threads and the GIL."""
import threading
import time

import meshio
import numpy as np
import pytest

import tptd


def field(n=24):
    z, y, x = np.meshgrid(*[np.linspace(-1, 1, n)] * 3, indexing="ij")
    return np.sin(3 * x) * np.cos(2 * y) + z * z


def test_arrays_have_the_documented_shapes_and_dtypes():
    m = tptd.interval_volume(field(), -0.2, 0.3)
    n, k = m.stats["vertices"], m.stats["tets"]
    assert n > 0 and k > 0
    assert m.points.shape == (n, 3) and m.points.dtype == np.float64
    assert m.tets.shape == (k, 4) and m.tets.dtype == np.int64
    assert m.values.shape == (n,) and m.values.dtype == np.float64
    assert m.cases.shape == (k,) and m.cases.dtype == np.uint8
    assert m.triangles is None
    assert m.tets.min() == 0 and m.tets.max() == n - 1
    assert m.values.min() == -0.2 and m.values.max() == 0.3
    # Every tet positively oriented.
    q = m.points[m.tets]
    det = np.einsum("ij,ij->i", np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]), q[:, 3] - q[:, 0])
    assert np.all(det > 0)
    assert set(np.unique(m.cases)) <= {0, 1, 2, 3, 4, 5}



def test_docstrings_give_signatures_shapes_and_dtypes():
    docs = {
        tptd.interval_volume: ["a[z, y, x]", "(N, 3) float64", "(M, 4) int64", "(N,) float64"],
        tptd.isosurface: ["a[z, y, x]", "(N, 3) float64", "(M, 3) int64"],
        tptd.decompose: ["a[z, y, x]", "(N, 3) float64", "(M, 4) int64"],
        tptd.read_volume: ["float64 array of shape (nz, ny, nx)", "(sx, sy, sz)"],
        tptd.cell: ["shape (8,)", "(2, 2, 2) indexed [z, y, x]"],
        tptd.verify_cell: ["shape (8,)", "tptd verify --json"],
        tptd.write: [".vtu", ".msh", ".mesh", ".ply", ".obj"],
    }
    for f, phrases in docs.items():
        assert f.__doc__.lstrip().startswith(f.__name__ + "("), f.__doc__[:80]
        for phrase in phrases:
            assert phrase in f.__doc__, (f.__name__, phrase)
    for phrase in ["(N, 3) float64", "(M, 4) int64", "(M, 3) int64", "(M,) uint8", "meshio.Mesh"]:
        assert phrase in tptd.Mesh.__doc__ + tptd.Mesh.to_meshio.__doc__, phrase


def test_to_meshio_carries_points_cells_and_data(tmp_path):
    m = tptd.interval_volume(field(), -0.2, 0.3, scheme="ctd")
    mm = m.to_meshio()
    assert isinstance(mm, meshio.Mesh)
    assert np.array_equal(mm.points, m.points)
    assert mm.cells[0].type == "tetra" and np.array_equal(mm.cells[0].data, m.tets)
    assert np.array_equal(mm.point_data["value"], m.values)
    assert np.array_equal(mm.cell_data["case"][0], m.cases)
    # ... and meshio reads back what write() wrote.
    tptd.write(m, tmp_path / "m.vtu")
    back = meshio.read(tmp_path / "m.vtu")
    assert np.array_equal(back.points, m.points)
    assert np.array_equal(back.cells_dict["tetra"], m.tets)
    s = tptd.isosurface(field(), 0.1).to_meshio()
    assert s.cells[0].type == "triangle"


def test_a_mesh_built_from_arrays_writes_the_same_file(tmp_path):
    m = tptd.interval_volume(field(), -0.2, 0.3)
    copy = tptd.Mesh(m.points.tolist(), tets=m.tets.astype(np.int32), values=m.values,
                     cases=m.cases.astype(np.int64))
    tptd.write(m, tmp_path / "a.vtu")
    tptd.write(copy, tmp_path / "b.vtu")
    assert (tmp_path / "a.vtu").read_bytes() == (tmp_path / "b.vtu").read_bytes()
    s = tptd.isosurface(field(), 0.1)
    tptd.write(s, tmp_path / "a.ply")
    tptd.write(tptd.Mesh(s.points, triangles=s.triangles, values=s.values), tmp_path / "b.ply")
    assert (tmp_path / "a.ply").read_bytes() == (tmp_path / "b.ply").read_bytes()


@pytest.mark.parametrize("kwargs, error, message", [
    ({"tets": [[0, 1, 2, 3]]}, ValueError, "tets: index 3 out of range for 3 points"),
    ({"tets": [[0, 1, 2, -1]]}, ValueError, "tets: index -1 out of range for 3 points"),
    ({"tets": [[0, 1, 2]]}, ValueError, "tets: expected shape (M, 4), got (1, 3)"),
    ({"tets": [[0.0, 1, 2, 2]]}, TypeError, "tets: expected integers, got dtype float64"),
    ({}, ValueError, "give exactly one of tets or triangles"),
    ({"triangles": [[0, 1, 2]], "values": [1, 2]}, ValueError,
     "values: expected shape (3,), got (2,)"),
    ({"tets": [[0, 1, 2, 2]], "cases": [300]}, ValueError,
     "cases: expected codes in 0..255, got 300"),
])
def test_a_bad_mesh_is_refused(kwargs, error, message):
    with pytest.raises(error) as e:
        tptd.Mesh(np.zeros((3, 3)), **kwargs)
    assert str(e.value) == message


def test_bool_and_integer_arrays_are_their_values_as_float64(tmp_path):
    mask = field() > 0.3
    for a in (mask, mask.astype(np.uint8), mask.astype(np.float64)):
        tptd.write(tptd.isosurface(a, 0.5), tmp_path / f"{a.dtype}.ply")
    reference = (tmp_path / "float64.ply").read_bytes()
    assert len(reference) > 1000
    assert (tmp_path / "bool.ply").read_bytes() == reference
    assert (tmp_path / "uint8.ply").read_bytes() == reference


def test_the_result_does_not_depend_on_threads(tmp_path):
    a = field(30)
    for t in (1, 2, 5):
        tptd.write(tptd.interval_volume(a, -0.2, 0.3, threads=t), tmp_path / f"t{t}.vtu")
    assert (tmp_path / "t1.vtu").read_bytes() == (tmp_path / "t2.vtu").read_bytes()
    assert (tmp_path / "t1.vtu").read_bytes() == (tmp_path / "t5.vtu").read_bytes()


def test_the_gil_is_released_while_the_mesh_is_built():
    a = field(64)
    times = {}

    def work():
        times["start"] = time.perf_counter()
        tptd.interval_volume(a, -0.5, 0.5, threads=1)
        times["end"] = time.perf_counter()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    during = [t for t in ticks if times["start"] < t < times["end"]]
    took = times["end"] - times["start"]
    assert took > 0.05, "the volume is too small to tell"
    # With the GIL held the main thread could not run at all while the worker is in C++.
    gaps = np.diff([times["start"], *during, times["end"]])
    assert len(during) > 10 and gaps.max() < took / 2, (took, len(during), gaps.max())
