#pragma once
// The pieces of the tptd module: each source file binds one group of functions into the module.
#include <pybind11/pybind11.h>

namespace tptd::python {

namespace py = pybind11;

void bind_mesh(py::module_& m);              // mesh_object.cpp: Mesh, write
void bind_volume_functions(py::module_& m);  // volume_functions.cpp: interval_volume, ...
void bind_cell_functions(py::module_& m);    // cell_functions.cpp: cell
void bind_read_functions(py::module_& m);    // read_functions.cpp: read_volume
void bind_verify_functions(py::module_& m);  // verify_functions.cpp: verify_cell
void bind_global_functions(py::module_& m);  // global_functions.cpp: global_topology, ...

}  // namespace tptd::python
