#!/usr/bin/python3
"""One whole VTK interval-volume job: read a volume, clip it to [alpha, beta] into tetrahedra
only, write the mesh as .vtu (appended raw binary, like `tptd intervol -o`), print a JSON line.

Run by throughput.py as a separate process, so that it is timed as a whole job; it also reports
its own phases (import, read, pipeline, write, count) so that the Python start-up can be told
apart from VTK's work.

Pipelines (the tets-only interval volumes of VTK; an infinite bound drops its clip):
  A  vtkTableBasedClipDataSet (>= alpha) -> vtkTableBasedClipDataSet (<= beta)
     -> vtkDataSetTriangleFilter (TetrahedraOnly)
  B  vtkClipVolume (>= alpha, Mixed3DCellGenerationOff) -> vtkClipDataSet (<= beta)
     -> vtkDataSetTriangleFilter (TetrahedraOnly)
"""
import time

T_START = time.perf_counter()

import argparse  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402

import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkCommonCore import vtkSMPTools, vtkVersion  # noqa: E402
from vtkmodules.vtkCommonDataModel import VTK_TETRA  # noqa: E402
from vtkmodules.vtkFiltersGeneral import (  # noqa: E402
    vtkClipDataSet, vtkClipVolume, vtkDataSetTriangleFilter, vtkTableBasedClipDataSet)
from vtkmodules.vtkIOImage import (  # noqa: E402
    vtkImageReader2, vtkNIFTIImageReader, vtkNrrdReader)
from vtkmodules.vtkIOXML import (  # noqa: E402
    vtkXMLImageDataReader, vtkXMLUnstructuredGridWriter)

T_IMPORTED = time.perf_counter()


def parse_args():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("input", help=".vti, .nii, .nii.gz, .nrrd, or raw with --dims")
    p.add_argument("--alpha", type=float, required=True, help="lower bound (may be -inf)")
    p.add_argument("--beta", type=float, required=True, help="upper bound (may be inf)")
    p.add_argument("--pipeline", choices=["A", "B"], required=True)
    p.add_argument("--threads", type=int, default=1, help="vtkSMPTools.Initialize(N)")
    p.add_argument("--backend", default=None,
                   help="SMP backend (Sequential, STDThread, ...; default: VTK's)")
    p.add_argument("--dims", default=None, help="raw input: NX,NY,NZ (uint8 samples)")
    p.add_argument("-o", "--output", default=None, help="the .vtu to write (default: none)")
    return p.parse_args()


def make_reader(path, dims):
    if dims:
        nx, ny, nz = (int(d) for d in dims.split(","))
        r = vtkImageReader2()
        r.SetFileName(path)
        r.SetFileDimensionality(3)
        r.SetDataScalarTypeToUnsignedChar()
        r.SetDataExtent(0, nx - 1, 0, ny - 1, 0, nz - 1)
        r.SetDataByteOrderToLittleEndian()
        r.FileLowerLeftOn()  # samples in file order, x fastest (else rows are flipped in y)
        return r
    if path.endswith(".vti"):
        r = vtkXMLImageDataReader()
    elif path.endswith(".nii") or path.endswith(".nii.gz"):
        r = vtkNIFTIImageReader()
    elif path.endswith(".nrrd") or path.endswith(".nhdr"):
        r = vtkNrrdReader()
    else:
        raise SystemExit(f"vtk_job: no reader for {path}")
    r.SetFileName(path)
    return r


def clip_table(port, value, keep_above):
    f = vtkTableBasedClipDataSet()
    f.SetInputConnection(port)
    f.SetValue(value)
    f.SetInsideOut(not keep_above)  # InsideOut off keeps values >= value
    return f


# Each builder returns its filters, first to last (a port does not keep its filter alive).
def pipeline_a(port, alpha, beta):
    filters = []
    if math.isfinite(alpha):
        filters.append(clip_table(port, alpha, True))
        port = filters[-1].GetOutputPort()
    if math.isfinite(beta):
        filters.append(clip_table(port, beta, False))
    return filters


def pipeline_b(port, alpha, beta):
    vol = vtkClipVolume()
    vol.SetInputConnection(port)
    vol.Mixed3DCellGenerationOff()
    if not math.isfinite(alpha):
        vol.SetValue(beta)
        vol.InsideOutOn()
        return [vol]
    vol.SetValue(alpha)
    if not math.isfinite(beta):
        return [vol]
    up = vtkClipDataSet()
    up.SetInputConnection(vol.GetOutputPort())
    up.SetValue(beta)
    up.InsideOutOn()
    return [vol, up]


def main():
    a = parse_args()
    if a.backend:
        vtkSMPTools.SetBackend(a.backend)
    vtkSMPTools.Initialize(a.threads)
    t0 = time.perf_counter()
    reader = make_reader(a.input, a.dims)
    reader.Update()
    t1 = time.perf_counter()
    build = pipeline_a if a.pipeline == "A" else pipeline_b
    filters = build(reader.GetOutputPort(), a.alpha, a.beta)
    tri = vtkDataSetTriangleFilter()
    tri.SetInputConnection(filters[-1].GetOutputPort())
    tri.TetrahedraOnlyOn()
    filters.append(tri)
    stages = []  # each filter updated in turn: the time of each (every filter runs once)
    for f in filters:
        ts = time.perf_counter()
        f.Update()
        stages.append([f.GetClassName(), time.perf_counter() - ts])
    grid = tri.GetOutput()
    t2 = time.perf_counter()
    if a.output:
        w = vtkXMLUnstructuredGridWriter()
        w.SetInputData(grid)
        w.SetFileName(a.output)
        w.SetDataModeToAppended()
        w.EncodeAppendedDataOff()
        w.SetCompressorTypeToNone()
        w.SetHeaderTypeToUInt64()
        w.SetIdTypeToInt32()
        if not w.Write():
            raise SystemExit(f"vtk_job: cannot write {a.output}")
    t3 = time.perf_counter()
    types = grid.GetCellTypesArray()
    tets = int(np.count_nonzero(vtk_to_numpy(types) == VTK_TETRA)) if types is not None else 0
    t4 = time.perf_counter()
    print(json.dumps({
        "tets": tets,
        "cells": grid.GetNumberOfCells(),
        "points": grid.GetNumberOfPoints(),
        "vtk_version": vtkVersion.GetVTKVersion(),
        "backend": vtkSMPTools.GetBackend(),
        "threads": vtkSMPTools.GetEstimatedNumberOfThreads(),
        "seconds": {"import": T_IMPORTED - T_START, "read": t1 - t0, "pipeline": t2 - t1,
                    "write": t3 - t2, "count": t4 - t3, "after_import": t4 - T_IMPORTED},
        "stages": stages,
    }))


if __name__ == "__main__":
    main()
