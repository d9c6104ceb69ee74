// interval_volume, isosurface and decompose of a numpy array: the CLI's intervol, isosurface and
// decompose commands without the files (same checks, messages, meshes and stats keys).
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <pybind11/stl.h>

#include "array_volume.h"
#include "bindings.h"
#include "mesh_object.h"
#include "tptd/text/number.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::python {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Scheme volume_scheme(const std::string& name) {
  Scheme s;
  if (!parse_scheme(name, s))
    throw py::value_error("scheme: expected tptd, ctd, std, 6fold or 5fold, got '" + name + "'");
  return s;
}

volume::VolumeOptions options(const std::string& scheme, int threads) {
  if (threads < 0) throw py::value_error("threads: expected a non-negative integer");
  volume::VolumeOptions o;
  o.scheme = volume_scheme(scheme);
  o.threads = unsigned(threads);  // 0: all cores, as the CLI
  return o;
}

// What is common to the three functions: the volume from the array (timed as "read").
struct Input {
  Volume volume;
  double seconds = 0;
};

Input input(py::handle a, py::handle spacing, py::handle origin) {
  const double t0 = now();
  Input in{volume_from_array(a, xyz_triple(spacing, "spacing"), xyz_triple(origin, "origin")), 0};
  in.seconds = now() - t0;
  return in;
}

// The keys and order of `tptd <command> --stats json`, for an array input: "input" is "array",
// infinite bounds are float("inf") rather than the string "inf", nothing is written.
py::dict stats_dict(const char* command, const Volume& v, const volume::VolumeOptions& o,
                    const volume::VolumeStats& s, double seconds_read, double alpha, double beta,
                    const double* iso) {
  py::dict d;
  d["command"] = command;
  d["input"] = "array";
  d["dims"] = py::list(py::make_tuple(v.dims[0], v.dims[1], v.dims[2]));
  d["scheme"] = std::string(to_string(o.scheme));
  if (std::string(command) == "intervol") {
    d["alpha"] = alpha;
    d["beta"] = beta;
  }
  if (iso) d["iso"] = *iso;
  d["threads"] = s.threads;
  d["cells"] = s.cells;
  d["cells_met"] = s.cells_met;
  py::dict per_case;
  for (int c = 0; c < volume::kCaseCodes; ++c)
    if (!volume::case_code_name(c).empty() && s.cells_per_case[c] != 0)
      per_case[py::str(volume::case_code_name(c))] = s.cells_per_case[c];
  d["cells_per_case"] = per_case;
  d["tets"] = s.tets;
  d["triangles"] = s.triangles;
  d["vertices"] = s.vertices;
  d["tptd_fallbacks"] = s.tptd_fallbacks;
  d["std_unmatched"] = s.std_unmatched;
  d["pyramid_fixes"] = s.pyramid_fixes;
  d["cells_no_surface"] = s.cells_no_surface;
  d["std_forced_apex"] = s.std_forced_apex;
  py::dict seconds;
  seconds["read"] = seconds_read;
  seconds["extract"] = s.seconds_extract;
  seconds["merge"] = s.seconds_merge;
  seconds["write"] = 0.0;
  d["seconds"] = seconds;
  return d;
}

void warn_fallbacks(const volume::VolumeStats& s) {
  if (!s.tptd_fallbacks) return;
  const std::string msg =
      "TPTD failed in " + std::to_string(s.tptd_fallbacks) + " cells (centre fallback)";
  py::module_::import("warnings").attr("warn")(msg, py::handle(PyExc_RuntimeWarning));
}

Mesh interval_volume(py::handle a, double alpha, double beta, const std::string& scheme,
                     py::handle spacing, py::handle origin, int threads) {
  if (std::isnan(alpha) || std::isnan(beta)) throw py::value_error("alpha or beta is NaN");
  if (alpha > beta)
    throw py::value_error("alpha " + text::format_double(alpha) + " is greater than beta " +
                          text::format_double(beta));
  const volume::VolumeOptions o = options(scheme, threads);
  const Input in = input(a, spacing, origin);
  volume::VolumeStats s;
  TetMesh mesh;
  {
    py::gil_scoped_release unlocked;
    volume::check_volume(in.volume);
    mesh = volume::interval_volume(in.volume, alpha, beta, o, &s);
  }
  warn_fallbacks(s);
  return mesh_from(std::move(mesh),
                   stats_dict("intervol", in.volume, o, s, in.seconds, alpha, beta, nullptr));
}

Mesh isosurface(py::handle a, double iso, const std::string& scheme, py::handle spacing,
                py::handle origin, int threads) {
  if (!std::isfinite(iso))
    throw py::value_error("iso: must be finite, got '" + text::format_double(iso) + "'");
  const volume::VolumeOptions o = options(scheme, threads);
  const Input in = input(a, spacing, origin);
  volume::VolumeStats s;
  TriMesh mesh;
  {
    py::gil_scoped_release unlocked;
    volume::check_volume(in.volume);
    mesh = volume::isosurface(in.volume, iso, o, &s);
  }
  return mesh_from(std::move(mesh),
                   stats_dict("isosurface", in.volume, o, s, in.seconds, 0, 0, &iso));
}

Mesh decompose(py::handle a, const std::string& scheme, std::optional<double> iso,
               py::handle spacing, py::handle origin, int threads) {
  const volume::VolumeOptions o = options(scheme, threads);
  if ((o.scheme == Scheme::std_single || o.scheme == Scheme::ctd) && !iso)
    throw py::value_error("scheme std/ctd needs iso");
  if (iso && !std::isfinite(*iso))
    throw py::value_error("iso: must be finite, got '" + text::format_double(*iso) + "'");
  const Input in = input(a, spacing, origin);
  volume::VolumeStats s;
  TetMesh mesh;
  {
    py::gil_scoped_release unlocked;
    volume::check_volume(in.volume);
    mesh = volume::decompose_volume(in.volume, o, iso ? *iso : NAN, &s);
  }
  warn_fallbacks(s);
  return mesh_from(std::move(mesh), stats_dict("decompose", in.volume, o, s, in.seconds, 0, 0,
                                               iso ? &*iso : nullptr));
}

constexpr const char* kArrayDoc = R"doc(
  a          3-d array indexed a[z, y, x] (shape (nz, ny, nx)), any real dtype (converted to
             float64), C or Fortran order, any strides (views such as a[::2] are fine). Sample
             a[k, j, i] sits at origin + (i*sx, j*sy, k*sz): x is the LAST axis, as in a
             file the CLI reads (x fastest). At least 2 samples per axis, all finite.)doc";

constexpr const char* kPlacementDoc = R"doc(
  spacing    (sx, sy, sz), in x, y, z order like the points (read_volume returns it so)
  origin     (ox, oy, oz), the position of a[0, 0, 0]
  threads    worker threads, 0 = all cores; the result does not depend on it. The GIL is
             released while the mesh is built.)doc";

}  // namespace

void bind_volume_functions(py::module_& m) {
  const py::tuple unit = py::make_tuple(1.0, 1.0, 1.0), zero = py::make_tuple(0.0, 0.0, 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  const std::string interval_doc = std::string(R"doc(
interval_volume(a, alpha=-inf, beta=inf, scheme="tptd", spacing=(1, 1, 1), origin=(0, 0, 0),
                threads=0) -> Mesh

The interval volume {alpha <= F <= beta} of the trilinear field of `a` as one conforming
tetrahedral mesh, as `tptd intervol`: the same mesh, point for point and tet for tet.
)doc") + kArrayDoc + R"doc(
  alpha, beta  the interval (alpha may be -inf, beta inf; alpha <= beta)
  scheme     "tptd" (default), "ctd", "std", "6fold" or "5fold")doc" +
                                   kPlacementDoc + R"doc(

Returns a Mesh: points (N, 3) float64, tets (M, 4) int64, values (N,) float64 (points on the
boundary surfaces have value exactly alpha or beta), cases (M,) uint8, stats (dict, the keys of
`tptd intervol --stats json`; "dims" is [nx, ny, nz], "input" is "array").
Raises TypeError for a non-numeric array, ValueError for a bad array (ndim != 3, fewer than 2
samples along an axis, NaN or Inf samples; "sample i" is a.flat[i] of a C-order a) or
arguments, with the CLI's messages.)doc";
  m.def("interval_volume", &interval_volume, py::arg("a"), py::arg("alpha") = -inf,
        py::arg("beta") = inf, py::arg("scheme") = "tptd", py::arg("spacing") = unit,
        py::arg("origin") = zero, py::arg("threads") = 0, interval_doc.c_str());

  const std::string isosurface_doc = std::string(R"doc(
isosurface(a, iso, scheme="tptd", spacing=(1, 1, 1), origin=(0, 0, 0), threads=0) -> Mesh

The isosurface F = iso by marching tetrahedra over the chosen decomposition, as
`tptd isosurface`.
)doc") + kArrayDoc + R"doc(
  iso        the isovalue (finite)
  scheme     "tptd" (default), "ctd", "std", "6fold" or "5fold" (std and ctd: STD at iso))doc" +
                                     kPlacementDoc + R"doc(

Returns a Mesh: points (N, 3) float64, triangles (M, 3) int64 (normals towards larger values),
values (N,) float64, stats (dict, the keys of `tptd isosurface --stats json`).)doc";
  m.def("isosurface", &isosurface, py::arg("a"), py::arg("iso"), py::arg("scheme") = "tptd",
        py::arg("spacing") = unit, py::arg("origin") = zero, py::arg("threads") = 0,
        isosurface_doc.c_str());

  const std::string decompose_doc = std::string(R"doc(
decompose(a, scheme="tptd", iso=None, spacing=(1, 1, 1), origin=(0, 0, 0), threads=0) -> Mesh

Every cell of the volume decomposed by the scheme into one conforming tetrahedral mesh, as
`tptd decompose`.
)doc") + kArrayDoc + R"doc(
  scheme     "tptd" (default), "6fold", "5fold", or "std" / "ctd" (these need iso)
  iso        the isovalue STD/CTD preserve (None: none))doc" +
                                    kPlacementDoc + R"doc(

Returns a Mesh: points (N, 3) float64, tets (M, 4) int64, values (N,) float64, cases (M,)
uint8, stats (dict, the keys of `tptd decompose --stats json`).)doc";
  m.def("decompose", &decompose, py::arg("a"), py::arg("scheme") = "tptd",
        py::arg("iso") = py::none(), py::arg("spacing") = unit, py::arg("origin") = zero,
        py::arg("threads") = 0, decompose_doc.c_str());
}

}  // namespace tptd::python
