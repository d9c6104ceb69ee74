#pragma once
// tptd.Mesh: a tetrahedral mesh or a triangle surface as numpy arrays, plus the stats of the run
// that made it. Converts from and to core's TetMesh / TriMesh.
#include <cstdint>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tptd/mesh.h"

namespace tptd::python {

namespace py = pybind11;

// C-contiguous arrays of double and of int64 (numpy converts anything else on the way in).
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

struct Mesh {
  Doubles points;                     // (N, 3) float64, world coordinates x, y, z
  py::object values = py::none();     // (N,) float64, the scalar at each point, or None
  py::object tets = py::none();       // (M, 4) int64 (a tetrahedral mesh), or None
  py::object triangles = py::none();  // (M, 3) int64 (a surface), or None
  py::object cases = py::none();      // (M,) uint8, the case code of each tet's cell, or None
  py::dict stats;                     // the run's stats (the keys of `tptd intervol --stats json`)
};

// Move the library's meshes into arrays (points and values without a copy).
Mesh mesh_from(TetMesh&& mesh, py::dict stats);
Mesh mesh_from(TriMesh&& mesh, py::dict stats);

}  // namespace tptd::python
