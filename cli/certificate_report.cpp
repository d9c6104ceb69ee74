#include "certificate_report.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <vector>

#include "tptd/text/json_writer.h"

namespace tptd::cli {
namespace {

using text::JsonWriter;
using verify::Betti;
using verify::CornerPartition;
using verify::ExactValidity;
using verify::IntervalRow;
using verify::Topology;

std::string iso_text(const IntervalRow& r) {
  return r.isovalue_text.empty() ? verify::rational_text(r.isovalue) : r.isovalue_text;
}

void write_strings(JsonWriter& j, std::string_view key, const std::vector<std::string>& items) {
  j.key(key).begin_array();
  for (const auto& s : items) j.value(s);
  j.end_array();
}

void write_betti(JsonWriter& j, std::string_view key, const Betti& b) {
  j.key(key).begin_array().value(b.b0).value(b.b1).value(b.b2).end_array();
}

void write_partition(JsonWriter& j, std::string_view key, const CornerPartition& p) {
  j.key(key).begin_array();
  for (int k = 0; k < 8; ++k) j.value(int(p[k]));
  j.end_array();
}

void write_topology(JsonWriter& j, std::string_view key, const Topology& t) {
  j.key(key).begin_object().key("decided").value(t.decided());
  write_betti(j, "plus", t.plus.betti);
  write_betti(j, "minus", t.minus.betti);
  write_betti(j, "surface", t.surface);
  write_partition(j, "plus_corners", t.plus.corners);
  write_partition(j, "minus_corners", t.minus.corners);
  j.end_object();
}

void write_validity(JsonWriter& j, std::string_view key, const ExactValidity& v) {
  j.key(key).begin_object();
  j.key("all_positive").value(v.all_positive);
  j.key("non_positive_tets").value(v.non_positive_tets);
  j.key("volume_is_one").value(v.volume_is_one);
  j.key("volume").value(v.volume_text);
  j.end_object();
}

void write_saddle(JsonWriter& j, std::string_view index_key, int index, const std::string& value,
                  double value_approx, const std::array<std::string, 3>& position) {
  j.begin_object().key(index_key).value(index).key("value").value(value);
  j.key("value_approx").value(value_approx);
  j.key("position").begin_array();
  for (const auto& p : position) j.value(p);
  j.end_array().end_object();
}

std::string topology_columns(const Topology& t) {
  return verify::format_betti(t.plus.betti) + verify::format_betti(t.minus.betti) +
         verify::format_betti(t.surface);
}

std::string approx8(double x) {
  std::ostringstream os;
  os << std::setprecision(8) << x;
  return os.str();
}

std::string volume_text(const ExactValidity& v) {
  return v.volume_text.empty() ? "not computed" : v.volume_text;
}

void print_decomposition(std::ostringstream& os, const Decomposition& dec) {
  os.precision(17);
  for (size_t i = 0; i < dec.vertices.size(); ++i) {
    const Vertex& v = dec.vertices[i];
    os << "vertex " << i << ": " << to_string(v.kind) << " " << v.index << " at (" << v.position[0]
       << ", " << v.position[1] << ", " << v.position[2] << ") value " << v.value << "\n";
  }
  for (const auto& t : dec.tets)
    os << "tet " << t[0] << " " << t[1] << " " << t[2] << " " << t[3] << "\n";
  const auto& d = dec.decisions;
  os << "decisions: case " << to_string(d.tptd_case) << " apex_face " << d.apex_face
     << " small/big pyramid face " << d.small_pyramid_face << "/" << d.big_pyramid_face
     << " collapsed " << d.collapsed_face << " small/big corner " << d.small_corner << "/"
     << d.big_corner << " diamond_axis " << d.diamond_axis << "\n";
  os.precision(6);
}

void print_saddles(std::ostringstream& os, const verify::ExactTexts& t) {
  char buf[256];
  for (int f = 0; f < 6; ++f)
    if (!t.face_value[f].empty()) {
      std::snprintf(buf, sizeof buf, "face saddle %d: value %.17g at (%.17g, %.17g, %.17g)\n", f,
                    t.face_value_approx[f], t.face_position_approx[f][0],
                    t.face_position_approx[f][1], t.face_position_approx[f][2]);
      os << buf;
    }
  for (int b = 0; b < t.body_count; ++b) {
    std::snprintf(buf, sizeof buf, "body saddle %d: value %.17g at (%.17g, %.17g, %.17g)\n", b,
                  t.body_value_approx[b], t.body_position_approx[b][0],
                  t.body_position_approx[b][1], t.body_position_approx[b][2]);
    os << buf;
  }
}

void print_row(std::ostringstream& os, const IntervalRow& r) {
  const std::string interval =
      "(" + (std::isinf(r.lower) ? std::string("-inf") : approx8(r.lower)) + ", " +
      (std::isinf(r.upper) ? std::string("inf") : approx8(r.upper)) + ")";
  char line[512];
  std::snprintf(line, sizeof line, "%3d %-40s %-22s %-29s %-28s %-6s %s%s", r.index,
                interval.c_str(), iso_text(r).c_str(), topology_columns(r.trilinear).c_str(),
                topology_columns(r.pl).c_str(), !r.decided ? "?" : (r.match ? "yes" : "NO"),
                r.mc33_configuration.c_str(), r.mc33_agrees ? "" : " (C != M!)");
  os << line << "\n";
  if (!r.note.empty()) os << "      " << r.note << "\n";
}

}  // namespace

std::string certificate_json(const verify::Certificate& c) {
  JsonWriter j;
  j.begin_object();
  j.key("values").begin_array();
  for (double v : c.cell.values) j.value(v);
  j.end_array();
  j.key("scheme").value(to_string(c.scheme));
  j.key("exact_case").value(c.exact_case);
  j.key("certified").value(c.certified());
  j.key("valid").value(c.validity.ok());
  j.key("validity").begin_object().key("combinatorial").value(c.validity.combinatorial);
  write_validity(j, "exact_positions", c.validity.exact_positions);
  write_validity(j, "double_positions", c.validity.double_positions);
  write_strings(j, "problems", c.validity.problems);
  j.end_object();
  write_strings(j, "disagreements", c.disagreements);
  j.key("degeneracies").begin_array();
  for (const auto& d : c.analysis.degeneracies) j.value(d.reason);
  j.end_array();
  write_strings(j, "notes", c.analysis.notes);
  // The exact critical values (and positions) of F.
  const verify::ExactTexts t = verify::exact_texts(c.cell);
  j.key("face_saddles").begin_array();
  for (int f = 0; f < 6; ++f)
    if (!t.face_value[f].empty())
      write_saddle(j, "face", f, t.face_value[f], t.face_value_approx[f], t.face_position[f]);
  j.end_array();
  j.key("body_saddles").begin_array();
  for (int b = 0; b < t.body_count; ++b)
    write_saddle(j, "index", b, t.body_value[b], t.body_value_approx[b], t.body_position[b]);
  j.end_array();
  j.key("sqrt_radicand").value(t.discriminant);
  j.key("filtered").value(c.analysis.filtered);
  j.key("mc33_agrees").value(c.mc33_agrees);
  j.key("intervals").begin_array();
  for (const IntervalRow& r : c.rows) {
    j.begin_object().key("index").value(r.index);
    j.key("lower").value(r.lower).key("upper").value(r.upper);
    j.key("isovalue").value(iso_text(r));
    write_topology(j, "trilinear", r.trilinear);
    write_topology(j, "pl", r.pl);
    j.key("decided").value(r.decided).key("match").value(r.match);
    j.key("mc33").value(r.mc33_configuration).key("mc33_agrees").value(r.mc33_agrees);
    j.key("note").value(r.note);
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str();
}

std::string certificate_text(const verify::Certificate& c, bool with_decomposition) {
  std::ostringstream os;
  if (with_decomposition) print_decomposition(os, c.decomposition);
  const auto& v = c.validity;
  os << "scheme " << to_string(c.scheme) << ", exact case (" << c.exact_case << "), "
     << c.analysis.face_count << " face saddles, " << c.analysis.body_count << " body saddles"
     << (c.analysis.filtered ? "" : " [exact path]") << "\n";
  os << "validity: " << (v.ok() ? "valid" : "INVALID") << " (combinatorial "
     << (v.combinatorial ? "ok" : "FAIL") << "; exact positions: "
     << (v.exact_positions.all_positive ? "all tets positive" : "NON-POSITIVE TETS") << ", volume "
     << volume_text(v.exact_positions) << "; double positions: "
     << (v.double_positions.all_positive ? "all tets positive" : "NON-POSITIVE TETS") << ", volume "
     << volume_text(v.double_positions) << ")\n";
  print_saddles(os, verify::exact_texts(c.cell));
  for (const auto& p : v.problems) os << "  problem: " << p << "\n";
  for (const auto& d : c.disagreements) os << "disagreement: " << d << "\n";
  for (const auto& d : c.analysis.degeneracies) os << "degenerate: " << d.reason << "\n";
  for (const auto& n : c.analysis.notes) os << "note: " << n << "\n";
  os << "  # interval                                   isovalue               "
        "trilinear U+ U- S            PL U+ U- S                   match  MC33\n";
  for (const IntervalRow& r : c.rows) print_row(os, r);
  os << (c.certified() ? "CERTIFIED" : "NOT CERTIFIED") << ": " << c.rows.size() << " intervals, "
     << c.failing_rows().size() << " failing\n";
  return os.str();
}

}  // namespace tptd::cli
