// The tptd Python module: numpy in, numpy out (docs/python.md).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "tptd/io/errors.h"

PYBIND11_MODULE(tptd, m) {
  namespace py = pybind11;
  using namespace tptd::python;
  m.doc() = R"doc(
tptd: topology preserving tetrahedral decomposition (TPTD) of trilinear voxel cells and volumes.

Volumes are numpy arrays indexed a[z, y, x] (shape (nz, ny, nx)): x is the last axis, the one
that is fastest in the files the CLI reads, and mesh points are (x, y, z) world coordinates.

  read_volume(path, **raw_options) -> (a, spacing, origin)
  interval_volume(a, alpha, beta, ...) -> Mesh      (tets)
  isosurface(a, iso, ...) -> Mesh                   (triangles)
  decompose(a, ...) -> Mesh                         (tets)
  write(mesh, path)          .vtu .msh .mesh / .ply .obj, as the CLI writes them
  Mesh.to_meshio()
  cell(values8, ...) -> dict          as `tptd cell --json`
  verify_cell(values8, ...) -> dict   as `tptd verify --json` (the exact certificate)
  global_interval_topology(a, alpha, beta) -> dict, global_topology(a, w) -> dict,
  mesh_topology(mesh) -> dict         the exact Betti numbers of the field / of a mesh

Bad input raises TypeError, ValueError or OSError with the CLI's message.)doc";
  // Every docstring starts with its own signature, in Python's terms.
  py::options options;
  options.disable_function_signatures();
  m.attr("__version__") = TPTD_VERSION;
  // The file layer's errors carry "<path>: <problem>", as the CLI prints them.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tptd::io::InputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const tptd::io::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  bind_mesh(m);
  bind_volume_functions(m);
  bind_read_functions(m);
  bind_cell_functions(m);
#ifdef TPTD_PYTHON_VERIFY
  bind_verify_functions(m);
  bind_global_functions(m);
#endif
}
