// Assembling a certificate: the decomposition under test, its validity (combinatorial_validity.cpp
// and the exact orientations of exact_analysis.cpp), the exact TPTD decisions
// (tptd_decisions.cpp), and one row per isovalue interval comparing the PL topology with the
// trilinear one (method M, cross-checked by method C).
#include "tptd/verify/certificate.h"

#include <cmath>
#include <string>

#include "certificate_parts.h"
#include "tptd/decompose.h"
#include "tptd/five_fold.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"

namespace tptd::verify {

using detail::check_combinatorics;
using detail::check_decisions;
using detail::exact_case_of;

std::vector<int> Certificate::failing_rows() const {
  std::vector<int> r;
  for (const auto& row : rows)
    if (row.decided && !row.match) r.push_back(row.index);
  return r;
}

Certificate certify(const Cell& cell, Scheme scheme, const CertifyOptions& options) {
  Decomposition d;
  try {
    if (scheme == Scheme::five_fold)
      d = decompose_five_fold(cell, options.five_fold_parity);
    else if (scheme == Scheme::std_single)
      decompose_std(cell, cell_saddles(cell), options.std_isovalue, d, &options.std_forced);
    else
      d = decompose(cell, scheme);
  } catch (const std::exception& e) {
    Certificate c;
    c.cell = cell;
    c.scheme = scheme;
    c.disagreements.push_back(std::string("decomposer failed: ") + e.what());
    c.analysis = analyze_exact(cell, nullptr, {options.force_exact, false, false});
    c.exact_case = exact_case_of(c.analysis.face_count, c.analysis.body_count);
    c.validity.problems.push_back("no decomposition");
    c.all_match = false;
    return c;
  }
  return certify(cell, d, scheme, options);
}

Certificate certify(const Cell& cell, const Decomposition& d, Scheme scheme,
                    const CertifyOptions& options) {
  Certificate c;
  c.cell = cell;
  c.scheme = scheme;
  c.decomposition = d;
  // Non-finite coordinates cannot be read exactly (GMP raises SIGFPE on NaN): the decomposition
  // is invalid; report the trilinear side alone.
  for (size_t i = 0; i < d.vertices.size(); ++i) {
    const auto& p = d.vertices[i].position;
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    c.validity.problems.push_back("vertex " + std::to_string(i) + " has a non-finite position");
  }
  if (!c.validity.problems.empty()) {
    c.analysis = analyze_exact(cell, nullptr, {options.force_exact, false, false});
    c.exact_case = exact_case_of(c.analysis.face_count, c.analysis.body_count);
    c.disagreements.push_back("the decomposition has non-finite vertex positions");
    const auto tri = morse_topology(c.analysis);
    const auto mc = mc33_topology(c.analysis);
    for (int j = 0; j <= c.analysis.level_count; ++j) {
      IntervalRow r;
      r.index = j;
      r.lower = j > 0 ? c.analysis.level_approx[j - 1] : -INFINITY;
      r.upper = j < c.analysis.level_count ? c.analysis.level_approx[j] : INFINITY;
      r.isovalue = c.analysis.isovalue[j];
      r.isovalue_text = c.analysis.isovalue_text[j];
      r.trilinear = tri[j].decided() ? tri[j] : mc[j];
      r.trilinear_by_c = !tri[j].decided();
      r.pl.plus.decided = r.pl.minus.decided = false;
      r.decided = r.trilinear.decided();
      r.match = false;
      r.note = "no PL topology: invalid decomposition";
      c.rows.push_back(r);
    }
    c.all_match = false;
    return c;
  }
  AnalysisOptions ao;
  ao.force_exact = options.force_exact;
  ao.exact_volume = options.exact_volume;
  c.analysis = analyze_exact(cell, &d, ao);
  const ExactAnalysis& a = c.analysis;
  c.exact_case = exact_case_of(a.face_count, a.body_count);
  c.validity.exact_positions = a.valid_exact;
  c.validity.double_positions = a.valid_double;
  check_combinatorics(d, scheme, options, a, c.validity);
  for (ExactValidity* ev : {&c.validity.exact_positions, &c.validity.double_positions}) {
    if (ev->volume_text.empty() && c.validity.problems.empty()) {
      // Implied: positive tets glued in pairs along interior triangles with the cube's faces tiled
      // on the boundary have degree 1 everywhere, so their volumes sum to exactly 1.
      ev->volume_is_one = c.validity.combinatorial && ev->all_positive;
      ev->volume_text =
          ev->volume_is_one ? "1 (implied by the exact tiling checks)" : "not implied";
    }
  }
  if (scheme == Scheme::tptd) check_decisions(d, a, c);

  const PlMesh mesh = build_pl_mesh(d);
  for (int v = 0; v < mesh.vertex_count; ++v)
    if (!(mesh.used_vertices >> v & 1))
      c.analysis.notes.push_back("vertex " + std::to_string(v) + " (" +
                                 std::string(to_string(d.vertices[v].kind)) + " " +
                                 std::to_string(d.vertices[v].index) + ") is in no tet");
  const std::vector<Topology> tri = morse_topology(a);
  bool m_complete = true;
  for (const auto& t : tri) m_complete &= t.decided();
  // Method C also decides where M cannot (degenerate Morse data): every degenerate critical set's
  // value is a level, so each interval's isovalue is regular and C's answer is exact there.
  std::vector<Topology> mc;
  if (options.method_c || !m_complete) mc = mc33_topology(a);
  const int L = a.level_count;
  c.rows.resize(L + 1);
  for (int j = 0; j <= L; ++j) {
    IntervalRow& r = c.rows[j];
    r.index = j;
    r.lower = j > 0 ? a.level_approx[j - 1] : -INFINITY;
    r.upper = j < L ? a.level_approx[j] : INFINITY;
    r.isovalue = a.isovalue[j];
    r.isovalue_text = a.isovalue_text[j];
    std::uint32_t up = 0;
    for (int v = 0; v < int(a.vertex_level.size()); ++v)
      if (a.vertex_level[v] >= j) up |= 1u << v;
    r.pl = pl_topology(mesh, up);
    r.trilinear = tri[j];
    if (!r.trilinear.decided() && j < int(mc.size()) && mc[j].decided()) {
      // cross-check the half M did decide, then take C's answer
      const Topology& m = tri[j];
      if ((m.plus.decided && !(m.plus == mc[j].plus)) ||
          (m.minus.decided && !(m.minus == mc[j].minus))) {
        r.mc33_agrees = false;
        c.mc33_agrees = false;
      }
      r.trilinear = mc[j];
      r.trilinear_by_c = true;
      r.note = "trilinear by method C (method M undecided: " + tri[j].reason + "); ";
    }
    r.decided = r.trilinear.decided();
    if (!r.decided) {
      r.note = "undecided: " + r.trilinear.reason;
      c.all_decided = false;
    } else {
      r.match = r.pl.same_as(r.trilinear);
      if (!r.match) {
        c.all_match = false;
        if (!(r.pl.plus.betti == r.trilinear.plus.betti))
          r.note += "U+ Betti differ; ";
        else if (r.pl.plus.corners != r.trilinear.plus.corners)
          r.note += "U+ corner partition differs; ";
        if (!(r.pl.minus.betti == r.trilinear.minus.betti))
          r.note += "U- Betti differ; ";
        else if (r.pl.minus.corners != r.trilinear.minus.corners)
          r.note += "U- corner partition differs; ";
        if (!(r.pl.surface == r.trilinear.surface)) r.note += "S Betti differ; ";
      }
    }
    if (options.method_c && j < int(mc.size())) {
      r.mc33_checked = true;
      if (mc[j].decided() && r.trilinear.decided() && !r.trilinear_by_c) {
        r.mc33_agrees = mc[j].same_as(r.trilinear);
        if (!r.mc33_agrees) c.mc33_agrees = false;
      }
      r.mc33_configuration = mc33_configuration(a, j, mc[j]).name;
    }
  }
  return c;
}

}  // namespace tptd::verify
