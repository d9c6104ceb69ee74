#include "tptd/cases/cell_checks.h"

#include <algorithm>
#include <exception>
#include <iterator>
#include <utility>
#include <vector>

#include "tptd/cases/homology.h"
#include "tptd/std_single.h"
#include "tptd/text/number.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::cases {
namespace {

constexpr std::string_view kKindNames[] = {
    "certified", "invalid", "wrong topology", "undecided", "mc disagreement", "exception", "error"};

CheckResult found(CheckKind kind, std::string detail) {
  return {kind, std::move(detail)};
}

// The STD certificate's interval that holds w, where w is the exact isovalue of interval j of
// `source` (an exact analysis of the same cell, with or without a decomposition): decided exactly
// from the numbers both analyses rank (corners, face saddles inside, body saddles), not from the
// rows' double approximations (finding FZ3: a level within an ulp of w matched no row). w lies
// above every shared number of source level < j and below every one of level >= j; when the STD
// decomposition adds no number of its own between those two (only its vertex values can), one row
// remains. Otherwise the row whose exact isovalue is w itself, if any; -1 when undecided.
int std_row_of(const verify::ExactAnalysis& source, int j, double w, const verify::Certificate& c) {
  const verify::ExactAnalysis& t = c.analysis;
  int lo = -1, hi = t.level_count;  // w is in one of the target intervals lo + 1 .. hi
  auto shared = [&](int s_level, int t_level) {
    if (s_level < 0 || t_level < 0) return;
    if (s_level < j)
      lo = std::max(lo, t_level);
    else
      hi = std::min(hi, t_level);
  };
  for (int k = 0; k < 8; ++k) shared(source.corner_level[k], t.corner_level[k]);
  for (int f = 0; f < 6; ++f)
    if (source.face[f].status == verify::FaceStatus::inside &&
        t.face[f].status == verify::FaceStatus::inside)
      shared(source.face[f].level, t.face[f].level);
  if (source.body_count == t.body_count)
    for (int b = 0; b < t.body_count; ++b) shared(source.body[b].level, t.body[b].level);
  if (lo + 1 == hi) return hi;
  for (int r = lo + 1; r <= hi && r < int(c.rows.size()); ++r)
    if (c.rows[r].isovalue_text.empty() && c.rows[r].isovalue == w) return r;
  return -1;
}

// The trilinear topology of interval j as the certificate takes it: method M, or method C where M
// is undecided (degenerate Morse data, e.g. a constant edge). `c` caches method C.
bool trilinear_topology(const verify::ExactAnalysis& a, const std::vector<verify::Topology>& m,
                        std::vector<verify::Topology>& c, int j, verify::Topology& out,
                        CheckResult* why) {
  out = m[j];
  if (!out.decided()) {
    if (c.empty()) c = verify::mc33_topology(a);
    out = c[j];
  }
  if (out.decided()) return true;
  *why = found(CheckKind::undecided, "undecided: trilinear topology undecided at interval " +
                                         std::to_string(j) + ": " + out.reason);
  return false;
}

// The cell's own exact levels, as std_check and ctd_check number the intervals.
verify::ExactAnalysis cell_levels(const Cell& cell) {
  return verify::analyze_exact(cell, nullptr, {false, false, false});
}

}  // namespace

std::string_view to_string(CheckKind kind) {
  return kKindNames[int(kind)];
}

bool parse_check_kind(std::string_view text, CheckKind& out) {
  for (size_t k = 0; k < std::size(kKindNames); ++k)
    if (kKindNames[k] == text) {
      out = CheckKind(k);
      return true;
    }
  return false;
}

std::string row_text(const verify::IntervalRow& r) {
  auto b = [](const verify::Topology& t) {
    return verify::format_betti(t.plus.betti) + verify::format_betti(t.minus.betti) +
           verify::format_betti(t.surface);
  };
  return std::to_string(r.index) + ": (" + text::format_double_fixed(r.lower) + ", " +
         text::format_double_fixed(r.upper) + ") trilinear " + b(r.trilinear) + " pl " + b(r.pl) +
         (r.mc33_configuration.empty() ? "" : " [" + r.mc33_configuration + "]");
}

CheckResult std_check_at(const Cell& cell, const verify::ExactAnalysis& source, int j,
                         std::array<long, 2>* faces) {
  const double w = source.isovalue[j];
  Decomposition d;
  try {
    d = decompose_std(cell, w);
  } catch (const std::exception& e) {
    return found(CheckKind::invalid, std::string("invalid: decompose_std threw: ") + e.what());
  }
  verify::CertifyOptions opt;
  opt.exact_volume = true;
  opt.std_isovalue = w;
  const auto c = verify::certify(cell, d, Scheme::std_single, opt);
  if (faces) {
    (*faces)[0] += 6;
    for (char r : c.validity.face_rule) (*faces)[1] += r == 'a';
  }
  const auto& ve = c.validity.exact_positions;
  const auto& vd = c.validity.double_positions;
  if (!c.validity.combinatorial) {
    std::string p;
    for (const auto& x : c.validity.problems) p += (p.empty() ? "" : "; ") + x;
    return found(CheckKind::invalid, "invalid: face rule / tiling: " + p);
  }
  if (!ve.all_positive || !vd.all_positive || !ve.volume_is_one)
    return found(
        CheckKind::invalid,
        "invalid: " +
            std::string(!ve.all_positive ? "non-positive tets at the exact positions; " : "") +
            (!vd.all_positive ? "non-positive tets at the emitted positions; " : "") +
            (!ve.volume_is_one ? "exact volume " + ve.volume_text : ""));
  const int row = std_row_of(source, j, w, c);
  if (row < 0 || row >= int(c.rows.size()))
    return found(CheckKind::undecided,
                 "undecided: an STD vertex value is next to the isovalue (no interval holds it "
                 "for certain)");
  const auto& r = c.rows[row];
  if (!r.decided) return found(CheckKind::undecided, "undecided: " + r.note);
  if (!r.match) return found(CheckKind::wrong_topology, "wrong topology: " + row_text(r));
  return {};
}

CheckResult ctd_check_at(const Cell& cell, double a, double b, const verify::Topology& ta,
                         const verify::Topology& tb) {
  Volume v;
  v.dims = {2, 2, 2};
  // index i + 2 (j + 2 k) = corner x + 2y + 4z
  v.values.assign(cell.values.begin(), cell.values.end());
  volume::VolumeOptions vo;
  vo.scheme = Scheme::ctd;
  TetMesh m;
  try {
    m = volume::interval_volume(v, a, b, vo);
  } catch (const std::exception& e) {
    return found(CheckKind::exception, std::string("interval_volume threw: ") + e.what());
  }
  const MeshBetti got = tet_mesh_homology(m.points.size(), m.tets);
  const verify::Betti want = verify::interval_volume_from(ta, tb);
  if (got.b0 == want.b0 && got.b1 == want.b1 && got.b2 == want.b2 && got.b3 == 0) return {};
  return found(CheckKind::wrong_topology,
               "interval-volume tets have Betti (" + std::to_string(got.b0) + "," +
                   std::to_string(got.b1) + "," + std::to_string(got.b2) + "), trilinear V " +
                   verify::format_betti(want) + " (" + std::to_string(m.tets.size()) + " tets)");
}

CheckResult std_check(const Cell& cell, int j) {
  const auto a = cell_levels(cell);
  if (j < 0 || j > a.level_count || !a.isovalue_text[j].empty())
    return found(CheckKind::error, "no such interval");
  return std_check_at(cell, a, j);
}

CheckResult ctd_check(const Cell& cell, int j1, int j2) {
  const auto a = cell_levels(cell);
  if (j1 < 0 || j2 <= j1 || j2 > a.level_count || !a.isovalue_text[j1].empty() ||
      !a.isovalue_text[j2].empty())
    return found(CheckKind::error, "no such intervals");
  // As `tptd prove` (the certificate's rows): method M, method C where M is undecided (FZ-H).
  const auto m = verify::morse_topology(a);
  std::vector<verify::Topology> c;
  verify::Topology t1, t2;
  CheckResult why;
  if (!trilinear_topology(a, m, c, j1, t1, &why) || !trilinear_topology(a, m, c, j2, t2, &why))
    return why;
  return ctd_check_at(cell, a.isovalue[j1], a.isovalue[j2], t1, t2);
}

}  // namespace tptd::cases
