// cell(values8): one cell's saddles, TPTD case, decisions, vertices and tets, the content of
// `tptd cell --json` as a dict.
#include <string>

#include "array_volume.h"
#include "bindings.h"
#include "tptd/five_fold.h"
#include "tptd/saddles.h"
#include "tptd/six_fold.h"
#include "tptd/tiling_check.h"
#include "tptd/tptd.h"

namespace tptd::python {
namespace {

py::list point(const Point3& p) {
  return py::list(py::make_tuple(p[0], p[1], p[2]));
}

py::dict cell(py::handle values8, const std::string& scheme_name, int parity) {
  Scheme scheme;
  if (!parse_scheme(scheme_name, scheme) || scheme == Scheme::std_single || scheme == Scheme::ctd)
    throw py::value_error("scheme must be 5fold, 6fold or tptd, got '" + scheme_name + "'");
  if (parity != 0 && parity != 1)
    throw py::value_error("parity must be 0 or 1, got '" + std::to_string(parity) + "'");
  const Cell c = cell_from_values(values8, "corner value");
  CellSaddles s;
  TptdCase tcase;
  Decomposition d;
  TilingReport check;
  {
    py::gil_scoped_release unlocked;
    s = cell_saddles(c);
    tcase = classify_tptd(s.face_count, s.body.count);
    switch (scheme) {
      case Scheme::five_fold:
        decompose_five_fold(c, parity, d);
        break;
      case Scheme::six_fold:
        decompose_six_fold(c, d);
        break;
      default:
        decompose_tptd(c, s, d);
        break;
    }
    check = check_tiling(d, face_split_of(scheme, parity), &s);
  }
  py::dict out;
  py::list values;
  for (double v : c.values) values.append(v);
  out["values"] = values;
  out["scheme"] = std::string(to_string(scheme));
  if (scheme == Scheme::five_fold) out["parity"] = parity;
  out["case"] = std::string(to_string(tcase));
  out["s_f"] = s.face_count;
  out["s_b"] = s.body.count;
  py::list faces;
  for (int f = 0; f < 6; ++f) {
    py::dict face;
    face["face"] = f;
    face["status"] = to_string(s.face[f].status);
    if (s.face[f].status != FaceSaddleStatus::no_critical_point) {
      face["position"] = point(s.face[f].position);
      face["value"] = s.face[f].value;
    }
    faces.append(face);
  }
  out["face_saddles"] = faces;
  py::list bodies;
  for (int b = 0; b < s.body.count; ++b) {
    py::dict body;
    body["index"] = b;
    body["position"] = point(s.body.position[b]);
    body["value"] = s.body.value[b];
    bodies.append(body);
  }
  out["body_saddles"] = bodies;
  out["body_saddle_note"] = to_string(s.body.note);
  const TptdDecisions& dec = d.decisions;
  py::dict decisions;
  decisions["apex_face"] = dec.apex_face;
  decisions["small_pyramid_face"] = dec.small_pyramid_face;
  decisions["big_pyramid_face"] = dec.big_pyramid_face;
  decisions["collapsed_face"] = dec.collapsed_face;
  decisions["small_corner"] = dec.small_corner;
  decisions["big_corner"] = dec.big_corner;
  decisions["diamond_axis"] = dec.diamond_axis;
  decisions["fallback"] = dec.fallback;
  decisions["fallback_matches_reference"] = dec.fallback_matches_reference;
  out["decisions"] = decisions;
  py::list vertices;
  for (const Vertex& v : d.vertices) {
    py::dict vertex;
    vertex["kind"] = std::string(to_string(v.kind));
    vertex["index"] = v.index;
    vertex["position"] = point(v.position);
    vertex["value"] = v.value;
    vertices.append(vertex);
  }
  out["vertices"] = vertices;
  py::list tets;
  for (const auto& t : d.tets) tets.append(py::list(py::make_tuple(t[0], t[1], t[2], t[3])));
  out["tets"] = tets;
  py::dict report;
  report["ok"] = check.problem.empty();
  report["min_volume"] = check.min_volume;
  report["problem"] = check.problem;
  out["check"] = report;
  return out;
}

}  // namespace

void bind_cell_functions(py::module_& m) {
  m.def("cell", &cell, py::arg("values8"), py::arg("scheme") = "tptd", py::arg("parity") = 0,
        R"doc(
cell(values8, scheme="tptd", parity=0) -> dict

Decomposes one trilinear cell, as `tptd cell --json` (the same keys and values): values,
scheme, (parity), case, s_f, s_b, face_saddles, body_saddles, body_saddle_note, decisions,
vertices ([{kind, index, position, value}]), tets (lists of 4 vertex indices), check.

  values8    8 corner values, shape (8,) with corner k = x + 2y + 4z at (k&1, (k>>1)&1, (k>>2)&1),
             or shape (2, 2, 2) indexed [z, y, x] (the same order); any real dtype, finite
  scheme     "tptd" (default), "6fold" or "5fold"
  parity     the 5-fold pattern: 0 (central tet {1,2,4,7}) or 1 ({0,3,5,6})

Raises ValueError with the CLI's messages for a bad count, a non-finite value or scheme.)doc");
}

}  // namespace tptd::python
