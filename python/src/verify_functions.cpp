// verify_cell(values8): the exact certificate of one cell and scheme (verify/), built into a dict
// from the library's Certificate struct with the content of `tptd verify --json`.
#include <string>
#include <vector>

#include "array_volume.h"
#include "bindings.h"
#include "tptd/verify/certificate.h"

namespace tptd::python {
namespace {

py::list strings(const std::vector<std::string>& texts) {
  py::list out;
  for (const auto& t : texts) out.append(t);
  return out;
}

py::list betti(const verify::Betti& b) {
  return py::list(py::make_tuple(b.b0, b.b1, b.b2));
}

py::list partition(const verify::CornerPartition& p) {
  py::list out;
  for (auto label : p) out.append(int(label));
  return out;
}

py::dict topology(const verify::Topology& t) {
  py::dict d;
  d["decided"] = t.decided();
  d["plus"] = betti(t.plus.betti);
  d["minus"] = betti(t.minus.betti);
  d["surface"] = betti(t.surface);
  d["plus_corners"] = partition(t.plus.corners);
  d["minus_corners"] = partition(t.minus.corners);
  return d;
}

py::dict validity(const verify::ExactValidity& v) {
  py::dict d;
  d["all_positive"] = v.all_positive;
  d["non_positive_tets"] = v.non_positive_tets;
  d["volume_is_one"] = v.volume_is_one;
  d["volume"] = v.volume_text;
  return d;
}

py::list exact_point(const std::array<std::string, 3>& p) {
  return py::list(py::make_tuple(p[0], p[1], p[2]));
}

py::dict certificate_dict(const verify::Certificate& c) {
  py::dict d;
  py::list values;
  for (double v : c.cell.values) values.append(v);
  d["values"] = values;
  d["scheme"] = std::string(to_string(c.scheme));
  d["exact_case"] = c.exact_case;
  d["certified"] = c.certified();
  d["valid"] = c.validity.ok();
  py::dict valid;
  valid["combinatorial"] = c.validity.combinatorial;
  valid["exact_positions"] = validity(c.validity.exact_positions);
  valid["double_positions"] = validity(c.validity.double_positions);
  valid["problems"] = strings(c.validity.problems);
  d["validity"] = valid;
  d["disagreements"] = strings(c.disagreements);
  py::list degeneracies;
  for (const auto& g : c.analysis.degeneracies) degeneracies.append(g.reason);
  d["degeneracies"] = degeneracies;
  d["notes"] = strings(c.analysis.notes);
  // The exact critical values (and positions) of F.
  const verify::ExactTexts t = verify::exact_texts(c.cell);
  py::list faces;
  for (int f = 0; f < 6; ++f) {
    if (t.face_value[f].empty()) continue;
    py::dict face;
    face["face"] = f;
    face["value"] = t.face_value[f];
    face["value_approx"] = t.face_value_approx[f];
    face["position"] = exact_point(t.face_position[f]);
    faces.append(face);
  }
  d["face_saddles"] = faces;
  py::list bodies;
  for (int b = 0; b < t.body_count; ++b) {
    py::dict body;
    body["index"] = b;
    body["value"] = t.body_value[b];
    body["value_approx"] = t.body_value_approx[b];
    body["position"] = exact_point(t.body_position[b]);
    bodies.append(body);
  }
  d["body_saddles"] = bodies;
  d["sqrt_radicand"] = t.discriminant;
  d["filtered"] = c.analysis.filtered;
  d["mc33_agrees"] = c.mc33_agrees;
  py::list rows;
  for (const verify::IntervalRow& r : c.rows) {
    py::dict row;
    row["index"] = r.index;
    row["lower"] = r.lower;
    row["upper"] = r.upper;
    row["isovalue"] = r.isovalue_text.empty() ? verify::rational_text(r.isovalue) : r.isovalue_text;
    row["trilinear"] = topology(r.trilinear);
    row["pl"] = topology(r.pl);
    row["decided"] = r.decided;
    row["match"] = r.match;
    row["mc33"] = r.mc33_configuration;
    row["mc33_agrees"] = r.mc33_agrees;
    row["note"] = r.note;
    rows.append(row);
  }
  d["intervals"] = rows;
  return d;
}

py::dict verify_cell(py::handle values8, const std::string& scheme_name, int parity, bool exact) {
  Scheme scheme;
  if (!parse_scheme(scheme_name, scheme) ||
      !(scheme == Scheme::five_fold || scheme == Scheme::six_fold || scheme == Scheme::tptd))
    throw py::value_error("scheme: expected 5fold, 6fold or tptd, got '" + scheme_name + "'");
  if (parity != 0 && parity != 1) throw py::value_error("parity: expected 0 or 1");
  const Cell cell = cell_from_values(values8, "value");
  verify::CertifyOptions opt;  // as `tptd verify`
  opt.force_exact = exact;
  opt.exact_volume = true;
  opt.five_fold_parity = parity;
  verify::Certificate cert;
  {
    py::gil_scoped_release unlocked;
    cert = verify::certify(cell, scheme, opt);
  }
  return certificate_dict(cert);
}

}  // namespace

void bind_verify_functions(py::module_& m) {
  m.def("verify_cell", &verify_cell, py::arg("values8"), py::arg("scheme") = "tptd",
        py::arg("parity") = 0, py::arg("exact") = false, R"doc(
verify_cell(values8, scheme="tptd", parity=0, exact=False) -> dict

The exact certificate of one cell and scheme, as `tptd verify --json` (the same keys and
values, except that the unbounded ends of the first and last interval are float("-inf") and
float("inf") where the JSON has the strings "-inf" and "inf"). On every open interval between
consecutive exact critical values, the Betti numbers of U+ = {F > w}, U- = {F < w} and S = {F = w}
of the trilinear F are compared with those of the decomposition's PL interpolant.
d["certified"] is True when the decomposition is valid and every interval decided and matching.

  values8    8 corner values (shape (8,), corner k = x + 2y + 4z, or (2, 2, 2) indexed [z, y, x])
  scheme     "tptd" (default), "6fold" or "5fold"
  parity     the 5-fold pattern, 0 or 1
  exact      skip the interval filter (exact arithmetic only), as --exact

Keys: values, scheme, exact_case, certified, valid, validity, disagreements, degeneracies,
notes, face_saddles, body_saddles, sqrt_radicand, filtered, mc33_agrees, intervals (index,
lower, upper, isovalue (exact "p/q"), trilinear, pl, decided, match, mc33, mc33_agrees,
note).)doc");
}

}  // namespace tptd::python
