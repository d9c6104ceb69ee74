#include "tptd/fuzz/check.h"

#include <exception>
#include <utility>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_checks.h"
#include "tptd/verify/certificate.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::fuzz {
namespace {

using cases::CheckKind;

bool degenerate_cell(const Cell& cell) {
  try {
    return !verify::analyze_exact(cell, nullptr, {false, false, false}).degeneracies.empty();
  } catch (const std::exception&) {
    return true;
  }
}

}  // namespace

Outcome check_tptd(const Cell& cell) {
  Outcome o;
  o.scheme = Scheme::tptd;
  try {
    const auto c = verify::certify(cell, Scheme::tptd);
    o.disagreements = c.disagreements;
    o.degenerate = !c.analysis.degeneracies.empty();
    o.exact_case = c.exact_case;
    o.intervals = c.failing_rows();
    if (!c.validity.ok()) {
      o.kind = CheckKind::invalid;
      for (const auto& p : c.validity.problems) o.detail += (o.detail.empty() ? "" : "; ") + p;
      if (!c.validity.double_positions.all_positive)
        o.detail += " [non-positive at the emitted positions]";
      if (!c.validity.exact_positions.all_positive)
        o.detail += " [non-positive at the exact positions]";
    } else if (!o.intervals.empty()) {
      o.kind = CheckKind::wrong_topology;
      for (int j : o.intervals) {
        const auto& r = c.rows[size_t(j)];
        o.detail += (o.detail.empty() ? "" : "; ") + std::to_string(j) + ": trilinear U+ " +
                    verify::format_betti(r.trilinear.plus.betti) + " U- " +
                    verify::format_betti(r.trilinear.minus.betti) + ", pl U+ " +
                    verify::format_betti(r.pl.plus.betti) + " U- " +
                    verify::format_betti(r.pl.minus.betti);
      }
    } else if (!c.all_decided) {
      o.kind = CheckKind::undecided;
      for (const auto& r : c.rows)
        if (!r.decided) {
          o.intervals.push_back(r.index);
          if (o.detail.empty()) o.detail = r.note;
        }
    } else if (!c.mc33_agrees) {
      o.kind = CheckKind::mc_disagreement;
      o.detail = "methods M and C of the oracle differ";
    }
  } catch (const std::exception& e) {
    o.kind = CheckKind::exception;
    o.detail = e.what();
  }
  return o;
}

std::vector<int> checkable_intervals(const Cell& cell, std::vector<double>* isovalues) {
  std::vector<int> out;
  if (isovalues) isovalues->clear();
  try {
    const auto a = verify::analyze_exact(cell, nullptr, {false, false, false});
    for (int j = 0; j <= a.level_count; ++j)
      if (a.isovalue_text[size_t(j)].empty()) {
        out.push_back(j);
        if (isovalues) isovalues->push_back(a.isovalue[size_t(j)]);
      }
  } catch (const std::exception&) {
    out.clear();
    if (isovalues) isovalues->clear();
  }
  return out;
}

namespace {

void fill_isovalues(const Cell& cell, Outcome* o) {
  std::vector<double> w;
  const auto js = checkable_intervals(cell, &w);
  for (int j : o->intervals)
    for (size_t k = 0; k < js.size(); ++k)
      if (js[k] == j) o->isovalues.push_back(w[k]);
}

}  // namespace

Outcome check_std(const Cell& cell, int j) {
  Outcome o;
  o.scheme = Scheme::std_single;
  o.intervals = {j};
  try {
    fill_isovalues(cell, &o);
    cases::CheckResult r = cases::std_check(cell, j);
    o.kind = r.kind;
    o.detail = std::move(r.detail);
  } catch (const std::exception& e) {
    o.kind = CheckKind::exception;
    o.detail = e.what();
  }
  if (o.failed()) o.degenerate = degenerate_cell(cell);
  return o;
}

// CTD + Nielson-Sung on a one-cell volume: cases::ctd_check, as `tptd prove` does it (the
// interval-volume tets' own Z/2 homology against the trilinear V(a, b), with method M's topology,
// or method C's where M is undecided: a degenerate cell, e.g. a constant edge).
Outcome check_ctd(const Cell& cell, int j1, int j2) {
  Outcome o;
  o.scheme = Scheme::ctd;
  o.intervals = {j1, j2};
  try {
    const auto a = verify::analyze_exact(cell, nullptr, {false, false, false});
    o.degenerate = !a.degeneracies.empty();
    if (j1 < 0 || j2 <= j1 || j2 > a.level_count || !a.isovalue_text[size_t(j1)].empty() ||
        !a.isovalue_text[size_t(j2)].empty()) {
      o.kind = CheckKind::error;
      o.detail = "no such intervals";
      return o;
    }
    o.isovalues = {a.isovalue[size_t(j1)], a.isovalue[size_t(j2)]};
    cases::CheckResult r = cases::ctd_check(cell, j1, j2);
    o.kind = r.kind;
    o.detail = std::move(r.detail);
  } catch (const std::exception& e) {
    o.kind = CheckKind::exception;
    o.detail = e.what();
  }
  return o;
}

Cell shrink_failure(const Cell& cell, const Outcome& failure, Outcome* out) {
  auto check = [&](const Cell& t) {
    switch (failure.scheme) {
      case Scheme::std_single:
        return check_std(t, failure.intervals.at(0));
      case Scheme::ctd:
        return check_ctd(t, failure.intervals.at(0), failure.intervals.at(1));
      default:
        return check_tptd(t);
    }
  };
  const Cell small = cases::shrink(cell, [&](const Cell& t) {
    const Outcome o = check(t);
    if (o.kind != failure.kind) return false;
    if (o.degenerate && !failure.degenerate) return false;
    return true;
  });
  if (out) *out = check(small);
  return small;
}

}  // namespace tptd::fuzz
