"""Headless check of the TPTDFilters plugin (ctest paraview.plugin_against_cli):

    pvpython paraview/tests/check_plugin.py PLUGIN.so TPTD_CLI WORKDIR

Loads the plugin, applies "TPTD Interval Volume" and "TPTD Isosurface" to a Wavelet source and
to files read by ParaView's own readers, and checks each output against the CLI's mesh of the
same data, read back by ParaView: the same points, cells (all tetrahedra / triangles, the same
connectivity), point values and case codes. Exits non-zero on the first difference.
"""
import os
import subprocess
import sys

import numpy as np
from paraview import servermanager as sm
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy

VTK_TRIANGLE, VTK_TETRA = 5, 10


def arrays(dataset, value_name):
    """Points, cell types, connectivity, point values and (tets) case codes as numpy arrays."""
    if dataset.IsA("vtkUnstructuredGrid"):
        cells, types = dataset.GetCells(), vtk_to_numpy(dataset.GetCellTypesArray())
    else:
        cells = dataset.GetPolys()
        types = np.full(cells.GetNumberOfCells(), VTK_TRIANGLE)
    out = {
        "points": vtk_to_numpy(dataset.GetPoints().GetData()).astype(np.float64),
        "types": types,
        "connectivity": vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64),
        "offsets": vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64),
        "values": vtk_to_numpy(dataset.GetPointData().GetArray(value_name)),
    }
    case = dataset.GetCellData().GetArray("case")
    if case is not None:
        out["case"] = vtk_to_numpy(case)
    return out


def fetch(proxy):
    proxy.UpdatePipeline()
    return sm.Fetch(proxy)


def read_ply(path):
    """The CLI's binary PLY (double x y z value, faces as uchar 3 + int32 indices): ParaView's
    PLY reader keeps neither the doubles nor the values."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    n = int(next(h for h in header if h.startswith("element vertex")).split()[2])
    m = int(next(h for h in header if h.startswith("element face")).split()[2])
    vertices = np.frombuffer(data, "<f8", 4 * n, end).reshape(n, 4)
    faces = np.frombuffer(data, np.dtype([("k", "u1"), ("i", "<i4", 3)]), m, end + 32 * n)
    assert np.all(faces["k"] == 3)
    return {"points": vertices[:, :3], "types": np.full(m, VTK_TRIANGLE),
            "connectivity": faces["i"].astype(np.int64).ravel(),
            "offsets": np.arange(0, 3 * m + 1, 3), "values": vertices[:, 3]}


def cli_output(cli, work, name, command, data_file, *args):
    """The CLI's mesh of data_file: a .vtu read back with ParaView's reader, or a .ply."""
    out = os.path.join(work, name)
    subprocess.run([cli, command, data_file, *map(str, args), "-o", out, "--stats", "none"],
                   check=True)
    return read_ply(out) if out.endswith(".ply") else arrays(fetch(pv.OpenDataFile(out)), "value")


def same(label, ours, b, value_name, cell_type):
    a = arrays(ours, value_name)
    assert len(a["types"]) > 100, f"{label}: only {len(a['types'])} cells"
    assert np.all(a["types"] == cell_type), f"{label}: cells other than type {cell_type}"
    for key in ("points", "connectivity", "offsets", "values", "case"):
        if key == "case" and cell_type == VTK_TRIANGLE:
            continue
        assert a[key].shape == b[key].shape, f"{label}: {key} {a[key].shape} vs {b[key].shape}"
        assert np.array_equal(a[key], b[key]), f"{label}: {key} differ"
    print(f"{label}: {len(a['points'])} points, {len(a['types'])} cells, identical to the CLI's")


def check(source, data_file, label, cli, work):
    alpha, beta, iso = 120.0, 160.0, 150.0
    volume = TPTDIntervalVolume(Input=source, Scalars=["POINTS", "RTData"])  # noqa: F821
    volume.Alpha, volume.Beta = alpha, beta
    same(f"{label}, TPTD Interval Volume", fetch(volume),
         cli_output(cli, work, "iv.vtu", "intervol", data_file, "--alpha", alpha, "--beta", beta),
         "RTData", VTK_TETRA)
    volume.Scheme = "CTD"
    same(f"{label}, TPTD Interval Volume (CTD)", fetch(volume),
         cli_output(cli, work, "iv_ctd.vtu", "intervol", data_file, "--alpha", alpha, "--beta",
                    beta, "--scheme", "ctd"), "RTData", VTK_TETRA)
    surface = TPTDIsosurface(Input=source, Scalars=["POINTS", "RTData"])  # noqa: F821
    surface.Isovalue = iso
    same(f"{label}, TPTD Isosurface", fetch(surface),
         cli_output(cli, work, "iso.ply", "isosurface", data_file, "--iso", iso),
         "RTData", VTK_TRIANGLE)


def main():
    plugin, cli, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    pv.LoadPlugin(plugin, remote=False, ns=globals())
    # The names the Filters menu shows.
    for name, label in (("TPTDIntervalVolume", "TPTD Interval Volume"),
                        ("TPTDIsosurface", "TPTD Isosurface")):
        prototype = sm.ProxyManager().SMProxyManager.GetPrototypeProxy("filters", name)
        assert prototype is not None and prototype.GetXMLLabel() == label, name
    wavelet = pv.Wavelet()
    wavelet_file = os.path.join(work, "wavelet.vti")
    pv.SaveData(wavelet_file, proxy=wavelet)
    check(wavelet, wavelet_file, "Wavelet source", cli, work)
    check(pv.OpenDataFile(wavelet_file), wavelet_file, "wavelet.vti (ParaView's reader)", cli,
          work)
    # A MetaImage file with spacing and origin, read by ParaView's MetaImage reader: seeded
    # random samples in the Wavelet's range, rich in saddles (every TPTD case).
    values = np.random.default_rng(1).uniform(40, 280, 16 * 17 * 18).astype("<f4")
    mha = os.path.join(work, "random.mha")
    with open(mha, "wb") as f:
        f.write(b"ObjectType = Image\nNDims = 3\nDimSize = 18 17 16\n"
                b"ElementSpacing = 0.5 1.5 2\nOffset = -3 4 0.25\nElementType = MET_FLOAT\n"
                b"BinaryDataByteOrderMSB = False\nElementDataFile = LOCAL\n" + values.tobytes())
    reader = pv.OpenDataFile(mha)
    reader.UpdatePipeline()
    array_names = reader.PointData.keys()
    assert array_names, "ParaView's MetaImage reader gave no point array"
    # ParaView's MetaImage reader names the array itself; give the filters that name.
    reader = pv.PassArrays(Input=reader)
    renamed = pv.Calculator(Input=reader, ResultArrayName="RTData", Function=array_names[0],
                            ResultArrayType="Float")
    check(renamed, mha, "random.mha (ParaView's MetaImage reader)", cli, work)
    # Bad input is an error message and an empty output, not a crash.
    bad = TPTDIntervalVolume(Input=wavelet, Scalars=["POINTS", "RTData"])  # noqa: F821
    bad.Alpha, bad.Beta = 200.0, 100.0
    assert (bad.Alpha, bad.Beta) == (200.0, 100.0)
    assert fetch(bad).GetNumberOfCells() == 0
    bad.Beta = 250.0
    assert fetch(bad).GetNumberOfCells() > 0  # the same filter, now a good interval
    print("plugin: all outputs identical to the CLI's")


if __name__ == "__main__":
    main()
