"""The axis convention on its own terms: a[z, y, x], x the last axis; points are (x, y, z)."""
import numpy as np

import tptd


def test_the_last_array_axis_is_x():
    nz, ny, nx = 3, 4, 6
    spacing, origin = (0.5, 2.0, 3.0), (10.0, 20.0, 30.0)
    # F = the index along the last axis: the isosurface F = 2.5 is the plane x = 10 + 2.5 * 0.5.
    a = np.broadcast_to(np.arange(nx, dtype=np.float64), (nz, ny, nx))
    s = tptd.isosurface(a, 2.5, spacing=spacing, origin=origin)
    assert len(s.points) > 0
    assert np.all(s.points[:, 0] == 10.0 + 2.5 * 0.5)
    assert s.points[:, 1].min() == 20.0 and s.points[:, 1].max() == 20.0 + (ny - 1) * 2.0
    assert s.points[:, 2].min() == 30.0 and s.points[:, 2].max() == 30.0 + (nz - 1) * 3.0
    assert s.stats["dims"] == [nx, ny, nz]
    # Normals point towards larger F, i.e. +x.
    p = s.points[s.triangles]
    normals = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    assert np.all(normals[:, 0] > 0)


def test_the_first_array_axis_is_z():
    a = np.broadcast_to(np.arange(5, dtype=np.float64)[:, None, None], (5, 3, 2))
    # Regular bounds (sample values would be realized as 1 - eps, 3 - eps, docs/volumes.md).
    m = tptd.interval_volume(a, 1.5, 3.5, scheme="6fold")
    assert m.points[:, 2].min() == 1.5 and m.points[:, 2].max() == 3.5
    assert m.points[:, 0].max() == 1.0 and m.points[:, 1].max() == 2.0
    # Boundary points carry exactly alpha or beta; the tets fill the slab 1.5 <= z <= 3.5.
    q = m.points[m.tets]
    volume = np.abs(np.einsum("ij,ij->i", np.cross(q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]),
                              q[:, 3] - q[:, 0])).sum() / 6
    assert volume == 1.0 * 2.0 * 2.0
