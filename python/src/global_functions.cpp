// The whole-volume certificate pieces of verify/: the exact global topology of a numpy array's
// trilinear field (global_topology, global_interval_topology) and the exact topology of a Mesh
// (mesh_topology); an interval volume is right when the two sets of Betti numbers agree.
#include <cmath>
#include <string>

#include "array_volume.h"
#include "bindings.h"
#include "mesh_object.h"
#include "tptd/verify/global_topology.h"
#include "tptd/verify/mesh_topology.h"

namespace tptd::python {
namespace {

verify::Rational rational(py::handle value, const char* what) {
  // A str is an exact rational ("p/q", "150.5" read as the decimal it spells); a number is the
  // exact value of its double.
  if (py::isinstance<py::str>(value)) {
    try {
      return verify::parse_rational(value.cast<std::string>());
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string(what) + ": " + e.what());
    }
  }
  const double v = py::float_(py::reinterpret_borrow<py::object>(value));
  if (!std::isfinite(v)) throw py::value_error(std::string(what) + ": must be finite");
  return verify::rational_from_double(v);
}

verify::GlobalOptions options(py::handle nudge, bool exact) {
  verify::GlobalOptions o;
  o.force_exact = exact;
  if (nudge.is_none()) return o;
  const std::string n = py::str(nudge);
  if (n == "up")
    o.nudge = verify::Nudge::up;
  else if (n == "down")
    o.nudge = verify::Nudge::down;
  else
    throw py::value_error("nudge: expected None, 'up' or 'down', got '" + n + "'");
  return o;
}

py::list betti(const verify::Betti& b) {
  return py::list(py::make_tuple(b.b0, b.b1, b.b2));
}

py::dict topology_dict(const verify::GlobalTopology& t) {
  py::dict d;
  d["status"] = verify::to_string(t.status);
  d["message"] = t.message;
  d["isovalue"] = t.isovalue.text;
  d["requested"] = t.requested.text;
  d["nudged"] = t.nudged;
  d["plus"] = betti(t.plus);
  d["minus"] = betti(t.minus);
  d["surface"] = betti(t.surface);
  if (t.status == verify::GlobalStatus::critical) {
    py::dict w;
    w["kind"] = t.witness.kind;
    const auto [i, j, k] = t.witness.where;
    w["where"] = py::make_tuple(i, j, k);        // x, y, z
    w["array_index"] = py::make_tuple(k, j, i);  // a[z, y, x]
    w["face"] = t.witness.face;
    d["witness"] = w;
    d["regular_below"] = t.regular_below;
    d["regular_above"] = t.regular_above;
  }
  d["cells"] = t.cells;
  d["crossing_cells"] = t.crossing_cells;
  d["exact_cells"] = t.exact_cells;
  d["method_c_cells"] = t.method_c_cells;
  d["alternating_faces"] = t.alternating_faces;
  return d;
}

Volume grid(py::handle a) {
  return volume_from_array(a, {1, 1, 1}, {0, 0, 0});
}

// Bad input (too few samples, NaN, alpha >= beta) is an exception, as everywhere in the module.
void raise_bad_input(verify::GlobalStatus status, const std::string& message) {
  if (status == verify::GlobalStatus::bad_input) throw py::value_error(message);
}

py::dict global_topology(py::handle a, py::handle w, py::handle nudge, bool exact) {
  const verify::Rational value = rational(w, "w");
  const verify::GlobalOptions o = options(nudge, exact);
  const Volume v = grid(a);
  verify::GlobalTopology t;
  {
    py::gil_scoped_release unlocked;
    t = verify::global_topology(v, value, o);
  }
  raise_bad_input(t.status, t.message);
  return topology_dict(t);
}

py::dict global_interval_topology(py::handle a, py::handle alpha, py::handle beta, py::handle nudge,
                                  bool exact) {
  const verify::Rational lo = rational(alpha, "alpha"), hi = rational(beta, "beta");
  const verify::GlobalOptions o = options(nudge, exact);
  const Volume v = grid(a);
  verify::GlobalIntervalTopology t;
  {
    py::gil_scoped_release unlocked;
    t = verify::global_interval_topology(v, lo, hi, o);
  }
  raise_bad_input(t.status, t.message);
  py::dict d;
  d["status"] = verify::to_string(t.status);
  d["message"] = t.message;
  d["interval"] = betti(t.interval);
  d["at_alpha"] = topology_dict(t.at_a);
  d["at_beta"] = topology_dict(t.at_b);
  return d;
}

py::dict mesh_topology(const Mesh& m) {
  const TetMesh* tets = nullptr;
  TetMesh t;
  TriMesh s;
  const bool tet = !m.tets.is_none();
  const auto points = m.points.unchecked<2>();
  auto fill_points = [&](std::vector<Point3>& out) {
    out.resize(std::size_t(m.points.shape(0)));
    for (py::ssize_t i = 0; i < m.points.shape(0); ++i)
      out[i] = {points(i, 0), points(i, 1), points(i, 2)};
  };
  // A Mesh's indices are checked when it is made, so they fit.
  if (tet) {
    fill_points(t.points);
    const auto c = m.tets.cast<Indices>().unchecked<2>();
    t.tets.resize(std::size_t(c.shape(0)));
    for (py::ssize_t i = 0; i < c.shape(0); ++i)
      for (int k = 0; k < 4; ++k) t.tets[i][k] = std::uint32_t(c(i, k));
    tets = &t;
  } else {
    fill_points(s.points);
    const auto c = m.triangles.cast<Indices>().unchecked<2>();
    s.triangles.resize(std::size_t(c.shape(0)));
    for (py::ssize_t i = 0; i < c.shape(0); ++i)
      for (int k = 0; k < 3; ++k) s.triangles[i][k] = std::uint32_t(c(i, k));
  }
  verify::MeshTopology r;
  {
    py::gil_scoped_release unlocked;
    r = tets ? verify::mesh_topology(*tets) : verify::mesh_topology(s);
  }
  py::dict d;
  d["betti_claimed"] = r.betti_claimed;
  d["why_not"] = r.why_not;
  d["betti"] = betti(r.betti);
  d["chi"] = r.chi;
  d["vertices"] = r.vertices;
  d["duplicate_vertices"] = r.duplicate_vertices;
  d["unused_vertices"] = r.unused_vertices;
  d["edges"] = r.edges;
  d["triangles"] = r.triangles;
  d["tets"] = r.tets;
  d["degenerate_elements"] = r.degenerate_elements;
  d["duplicate_elements"] = r.duplicate_elements;
  d["boundary_edges"] = r.boundary_edges;
  d["non_manifold_edges"] = r.non_manifold_edges;
  d["boundary_triangles"] = r.boundary_triangles;
  d["non_manifold_triangles"] = r.non_manifold_triangles;
  d["non_manifold_vertices"] = r.non_manifold_vertices;
  d["inverted_tets"] = r.inverted_tets;
  d["flat_tets"] = r.flat_tets;
  d["bad_indices"] = r.bad_indices;
  d["non_finite_points"] = r.non_finite_points;
  return d;
}

constexpr const char* kGridDoc = R"doc(
  a          3-d array a[z, y, x] as for interval_volume (spacing and origin do not change the
             topology); every sample is taken as the exact rational its float64 is
  nudge      None: a critical isovalue is reported (status "critical", with a witness and the
             nearest regular rationals regular_below / regular_above) and nothing certified;
             "up" / "down": replaced by the nearest regular rational above / below it
  exact      skip the interval filters (exact arithmetic only))doc";

}  // namespace

void bind_global_functions(py::module_& m) {
  m.def("global_topology", &global_topology, py::arg("a"), py::arg("w"),
        py::arg("nudge") = py::none(), py::arg("exact") = false,
        (std::string(R"doc(
global_topology(a, w, nudge=None, exact=False) -> dict

The exact Betti numbers [b0, b1, b2] of U+ = {F >= w}, U- = {F <= w} and S = {F = w} of the
piecewise trilinear field of the whole array (verify/, docs/verification.md "Whole grids").

  w          the isovalue: a float (its exact value) or a str, an exact rational "p/q" or a
             decimal literal read as the decimal it spells ("150.5" is 301/2))doc") +
         kGridDoc + R"doc(

Keys: status ("certified", "critical" or "undecided"; bad input raises ValueError), message,
isovalue (exact "p/q", after a nudge), requested, nudged, plus, minus, surface, witness and
regular_below / regular_above (when critical; witness "where" is (i, j, k) in x, y, z order,
"array_index" the same sample as a[z, y, x]), cells, crossing_cells, exact_cells,
method_c_cells, alternating_faces.)doc")
            .c_str());
  m.def("global_interval_topology", &global_interval_topology, py::arg("a"), py::arg("alpha"),
        py::arg("beta"), py::arg("nudge") = py::none(), py::arg("exact") = false,
        (std::string(R"doc(
global_interval_topology(a, alpha, beta, nudge=None, exact=False) -> dict

The exact Betti numbers of the interval volume I = {alpha <= F <= beta} of the piecewise
trilinear field (alpha < beta, both finite: floats or exact rationals as str, as for
global_topology).)doc") +
         kGridDoc + R"doc(

Keys: status, message, interval ([b0, b1, b2] of I, when status is "certified"), at_alpha,
at_beta (the global_topology dicts of the two thresholds).
The whole-volume check of an interval volume: with both certified,
mesh_topology(interval_volume(a, alpha, beta))["betti"] == d["interval"].)doc")
            .c_str());
  m.def("mesh_topology", &mesh_topology, py::arg("mesh"), R"doc(
mesh_topology(mesh) -> dict

The exact topology of a Mesh (tets or triangles): points merged by exact coordinates,
orientation signs exact; Betti numbers [b0, b1, b2] (over Z/2) only for a manifold complex
(betti_claimed; else why_not and the counts of what is not manifold).

Keys: betti_claimed, why_not, betti, chi, vertices, duplicate_vertices, unused_vertices, edges,
triangles, tets, degenerate_elements, duplicate_elements, boundary_edges, non_manifold_edges,
boundary_triangles, non_manifold_triangles, non_manifold_vertices, inverted_tets, flat_tets,
bad_indices, non_finite_points.)doc");
}

}  // namespace tptd::python
