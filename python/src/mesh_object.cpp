#include "mesh_object.h"

#include <cstdint>
#include <limits>
#include <string>

#include "array_volume.h"
#include "bindings.h"
#include "tptd/io/write_mesh.h"

namespace tptd::python {
namespace {

using Index = std::int64_t;

template <std::size_t K>
py::array_t<Index> index_array(const std::vector<std::array<std::uint32_t, K>>& cells) {
  py::array_t<Index> out({py::ssize_t(cells.size()), py::ssize_t(K)});
  Index* dst = out.mutable_data();
  py::gil_scoped_release unlocked;
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::size_t k = 0; k < K; ++k) dst[c * K + k] = cells[c][k];
  return out;
}

// `obj` as a C-contiguous array of T with `columns` columns (0: one dimension) and, when
// `rows` >= 0, that many rows. ValueError naming `what` otherwise.
template <class T>
using Contiguous = py::array_t<T, py::array::c_style | py::array::forcecast>;

template <class T>
Contiguous<T> checked_array(py::handle obj, const char* what, py::ssize_t columns,
                            py::ssize_t rows = -1) {
  const py::array a = real_array(obj, what);
  const bool shape_ok = columns ? a.ndim() == 2 && a.shape(1) == columns : a.ndim() == 1;
  if (!shape_ok || (rows >= 0 && a.shape(0) != rows)) {
    std::string want = columns ? "(" + (rows >= 0 ? std::to_string(rows) : std::string("M")) +
                                     ", " + std::to_string(columns) + ")"
                               : "(" + std::to_string(rows) + ",)";
    throw py::value_error(std::string(what) + ": expected shape " + want + ", got " +
                          std::string(py::str(a.attr("shape"))));
  }
  if (std::is_integral_v<T> && a.dtype().kind() == 'f')
    throw py::type_error(std::string(what) + ": expected integers, got dtype " +
                         std::string(py::str(a.dtype())));
  return Contiguous<T>::ensure(a);
}

template <std::size_t K>
std::vector<std::array<std::uint32_t, K>> cells_from(const Indices& a, std::size_t point_count,
                                                     const char* what) {
  std::vector<std::array<std::uint32_t, K>> cells(std::size_t(a.shape(0)));
  const Index* src = a.data();
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::size_t k = 0; k < K; ++k) {
      const Index i = src[c * K + k];
      if (i < 0 || std::uint64_t(i) >= point_count)
        throw py::value_error(std::string(what) + ": index " + std::to_string(i) +
                              " out of range for " + std::to_string(point_count) + " points");
      cells[c][k] = std::uint32_t(i);
    }
  return cells;
}

std::vector<Point3> points_from(const Mesh& m) {
  const py::ssize_t n = m.points.shape(0);
  std::vector<Point3> points(static_cast<std::size_t>(n));
  const double* src = m.points.data();
  for (py::ssize_t i = 0; i < n; ++i) points[i] = {src[3 * i], src[3 * i + 1], src[3 * i + 2]};
  return points;
}

std::vector<double> values_from(const Mesh& m) {
  if (m.values.is_none()) return {};
  const auto v = m.values.cast<Doubles>();
  return std::vector<double>(v.data(), v.data() + v.size());
}

Mesh make_mesh(py::handle points, py::handle tets, py::handle triangles, py::handle values,
               py::handle cases) {
  Mesh m;
  m.points = checked_array<double>(points, "points", 3);
  const py::ssize_t n = m.points.shape(0);
  if (tets.is_none() == triangles.is_none())
    throw py::value_error("give exactly one of tets or triangles");
  if (!tets.is_none()) m.tets = checked_array<Index>(tets, "tets", 4);
  if (!triangles.is_none()) m.triangles = checked_array<Index>(triangles, "triangles", 3);
  const py::ssize_t cells = (tets.is_none() ? m.triangles : m.tets).cast<py::array>().shape(0);
  if (!values.is_none()) m.values = checked_array<double>(values, "values", 0, n);
  if (!cases.is_none()) {
    if (tets.is_none()) throw py::value_error("cases: only a tetrahedral mesh has cases");
    const auto c = checked_array<Index>(cases, "cases", 0, cells);
    py::array_t<std::uint8_t> codes(c.size());
    for (py::ssize_t i = 0; i < c.size(); ++i) {
      if (c.data()[i] < 0 || c.data()[i] > 255)
        throw py::value_error("cases: expected codes in 0..255, got " +
                              std::to_string(c.data()[i]));
      codes.mutable_data()[i] = std::uint8_t(c.data()[i]);
    }
    m.cases = codes;
  }
  // The indices are checked here so that a Mesh is always valid (write() relies on it).
  const std::size_t count = std::size_t(n);
  if (!tets.is_none())
    (void)cells_from<4>(m.tets.cast<Indices>(), count, "tets");
  else
    (void)cells_from<3>(m.triangles.cast<Indices>(), count, "triangles");
  return m;
}

void write(const Mesh& m, py::handle path_like, bool msh22, bool compress, int threads,
           bool fsync) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
  if (threads < 0) throw py::value_error("threads: expected a non-negative integer");
  io::WriteOptions options;
  options.threads = unsigned(threads);
  options.compress = compress;
  options.fsync = fsync;
  const std::size_t n = std::size_t(m.points.shape(0));
  if (!m.tets.is_none()) {
    io::TetFormat format;
    try {
      format = io::tet_format_for(path, msh22);
    } catch (const io::OutputError& e) {
      throw py::value_error(e.what());
    }
    if (compress && format != io::TetFormat::vtu)
      throw py::value_error("compress needs a .vtu output");
    TetMesh t;
    t.points = points_from(m);
    t.point_values = values_from(m);
    t.tets = cells_from<4>(m.tets.cast<Indices>(), n, "tets");
    if (!m.cases.is_none()) {
      const auto c = m.cases.cast<py::array_t<std::uint8_t, py::array::c_style>>();
      t.tet_case.assign(c.data(), c.data() + c.size());
    }
    py::gil_scoped_release unlocked;
    io::write_tet_mesh(path, t, format, options);
  } else {
    io::SurfaceFormat format;
    try {
      format = io::surface_format_for(path);
    } catch (const io::OutputError& e) {
      throw py::value_error(e.what());
    }
    if (compress) throw py::value_error("compress needs a .vtu output");
    TriMesh t;
    t.points = points_from(m);
    t.point_values = values_from(m);
    t.triangles = cells_from<3>(m.triangles.cast<Indices>(), n, "triangles");
    py::gil_scoped_release unlocked;
    io::write_tri_mesh(path, t, format, options);
  }
}

py::object to_meshio(const Mesh& m) {
  const py::module_ meshio = py::module_::import("meshio");
  py::list cells;
  cells.append(m.tets.is_none() ? py::make_tuple("triangle", m.triangles)
                                : py::make_tuple("tetra", m.tets));
  py::dict point_data, cell_data;
  if (!m.values.is_none()) point_data["value"] = m.values;
  if (!m.cases.is_none()) cell_data["case"] = py::list(py::make_tuple(m.cases));
  return meshio.attr("Mesh")(m.points, cells, py::arg("point_data") = point_data,
                             py::arg("cell_data") = cell_data);
}

std::string repr(const Mesh& m) {
  const bool tet = !m.tets.is_none();
  const py::ssize_t cells = (tet ? m.tets : m.triangles).cast<py::array>().shape(0);
  return "tptd.Mesh(" + std::to_string(m.points.shape(0)) + " points, " + std::to_string(cells) +
         (tet ? " tets)" : " triangles)");
}

}  // namespace

Mesh mesh_from(TetMesh&& mesh, py::dict stats) {
  Mesh m;
  const auto n = py::ssize_t(mesh.points.size());
  m.tets = index_array(mesh.tets);
  m.cases = array_owning<std::uint8_t>(std::move(mesh.tet_case), {py::ssize_t(mesh.tets.size())});
  m.points = array_owning<double>(std::move(mesh.points), {n, 3});
  m.values = array_owning<double>(std::move(mesh.point_values), {n});
  m.stats = std::move(stats);
  return m;
}

Mesh mesh_from(TriMesh&& mesh, py::dict stats) {
  Mesh m;
  const auto n = py::ssize_t(mesh.points.size());
  m.triangles = index_array(mesh.triangles);
  m.points = array_owning<double>(std::move(mesh.points), {n, 3});
  m.values = array_owning<double>(std::move(mesh.point_values), {n});
  m.stats = std::move(stats);
  return m;
}

void bind_mesh(py::module_& m) {
  py::class_<Mesh>(m, "Mesh", R"doc(
A tetrahedral mesh (interval_volume, decompose) or a triangle surface (isosurface) as numpy arrays.

Attributes:
  points     (N, 3) float64   world coordinates, columns x, y, z
  values     (N,) float64     the scalar field at each point (or None)
  tets       (M, 4) int64     indices into points, each tet positively oriented (or None)
  triangles  (M, 3) int64     indices into points, normals towards larger values (or None)
  cases      (M,) uint8       case code of each tet's cell, as the "case" array of the CLI's
                              .vtu (0 5-fold/6-fold, 1..5 TPTD (i)..(v), 11..14 STD (i)..(iv))
  stats      dict             the run's stats, the keys of `tptd intervol --stats json`

Mesh(points, tets=None, triangles=None, values=None, cases=None) builds one from arrays (exactly
one of tets and triangles), e.g. to write() it.)doc")
      .def(py::init(&make_mesh), py::arg("points"), py::arg("tets") = py::none(),
           py::arg("triangles") = py::none(), py::arg("values") = py::none(),
           py::arg("cases") = py::none())
      .def_readonly("points", &Mesh::points)
      .def_readonly("values", &Mesh::values)
      .def_readonly("tets", &Mesh::tets)
      .def_readonly("triangles", &Mesh::triangles)
      .def_readonly("cases", &Mesh::cases)
      .def_readonly("stats", &Mesh::stats)
      .def("to_meshio", &to_meshio, R"doc(
The mesh as a meshio.Mesh: cells "tetra" or "triangle", point data "value", cell data "case"
(tet meshes). Needs the meshio package (Debian: python3-meshio).)doc")
      .def("__repr__", &repr);

  m.def("write", &write, py::arg("mesh"), py::arg("path"), py::arg("msh22") = false,
        py::arg("compress") = false, py::arg("threads") = 0, py::arg("fsync") = true, R"doc(
write(mesh, path, msh22=False, compress=False, threads=0, fsync=True) -> None

Writes a Mesh as the CLI does (byte for byte the same file), chosen by the extension:
tetrahedral meshes .vtu (VTK XML, binary; zlib-compressed blocks with compress=True, as
--compress), .msh (Gmsh 4.1; 2.2 with msh22=True), .mesh (Medit); surfaces .ply (binary), .obj.
threads encode in parallel (0 = all cores); the file does not depend on it. Atomic: on failure
nothing is left behind. fsync=False renames the file into place without waiting for the disk
(as --no-fsync): faster, but a power loss soon after may leave it incomplete.
Raises ValueError for an extension that does not fit the mesh, OSError when writing fails.)doc");
}

}  // namespace tptd::python
