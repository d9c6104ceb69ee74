// The comparisons of the validation against the brute-force reference (reference_comparison.h),
// moved from verify/tests/reference/ so that `tptd prove --random-grids` runs the same code.
#include "tptd/cases/reference_comparison.h"

#include <algorithm>
#include <cstdio>

namespace tptd::cases {
namespace {

using reference::RefBetti;
using namespace tptd::verify;

double grid_range(const Grid& g) {
  const auto [lo, hi] = std::minmax_element(g.values.begin(), g.values.end());
  return *hi - *lo;
}

RefBetti ref(const Betti& b) {
  return {b.b0, b.b1, b.b2};
}
std::string text(const RefBetti& b) {
  return "(" + std::to_string(b.b0) + "," + std::to_string(b.b1) + "," + std::to_string(b.b2) + ")";
}

std::string grid_text(const Grid& g) {
  std::string s = std::to_string(g.dims[0]) + "x" + std::to_string(g.dims[1]) + "x" +
                  std::to_string(g.dims[2]) + ":";
  char buf[40];
  for (double v : g.values) {
    std::snprintf(buf, sizeof buf, " %.17g", v);
    s += buf;
  }
  return s;
}

// A regular isovalue as a double: w itself when the method certifies it, else its regular
// neighbour above (when that is a double). nullopt: give up (counted).
std::optional<double> regular_double(const Grid& g, double w, ReferenceTally& t,
                                     GlobalTopology* out) {
  GlobalTopology m = global_topology(g, rational_from_double(w));
  if (m.status == GlobalStatus::critical) {
    ++t.critical;
    const std::string next = m.regular_above.empty() ? m.regular_below : m.regular_above;
    if (next.empty()) return std::nullopt;
    const double d = rational_approx(Rational{next});
    if (compare_rationals(rational_from_double(d), Rational{next}) != 0) return std::nullopt;
    m = global_topology(g, Rational{next});
    if (m.status == GlobalStatus::critical) {
      t.failures.push_back("the regular neighbour " + next + " is critical: " + grid_text(g));
      ++t.disagreements;
      return std::nullopt;
    }
    w = d;
  }
  if (m.status != GlobalStatus::certified) {
    ++t.undecided;
    t.failures.push_back(std::string("method ") + to_string(m.status) + " (" + m.message +
                         "): " + grid_text(g));
    return std::nullopt;
  }
  *out = m;
  return w;
}

}  // namespace

void ReferenceTally::add(const ReferenceTally& o) {
  comparisons += o.comparisons;
  agreements += o.agreements;
  disagreements += o.disagreements;
  discarded += o.discarded;
  not_representable += o.not_representable;
  critical += o.critical;
  undecided += o.undecided;
  failures.insert(failures.end(), o.failures.begin(), o.failures.end());
}

reference::RefGrid reference_grid(const Grid& g) {
  return {g.dims, g.values};
}

// A neck of U+ or U- at a saddle of value c is about sqrt(|w - c| / |F''|) wide; if some critical
// value lies within 2 delta of w, one of the shifted values is on its far side at least delta
// away, where the neck is resolved at r = 17, so the three results differ and the case is
// discarded.
std::optional<reference::RefLevel> converged_level(const Grid& g, double w, bool* representable) {
  const auto rg = reference_grid(g);
  const auto coarse = reference::reference_level(rg, w, kReferenceCoarse, representable);
  if (!*representable) return std::nullopt;
  const auto fine = reference::reference_level(rg, w, kReferenceFine, nullptr);
  if (!coarse.ok || !fine.ok || !(coarse == fine)) return std::nullopt;
  const double delta = grid_range(g) / 128;
  for (double shifted : {w - 2 * delta, w + 2 * delta}) {
    const auto s = reference::reference_level(rg, shifted, kReferenceFine, nullptr);
    if (!s.ok || !(s == fine)) return std::nullopt;
  }
  return fine;
}

void compare_level(const Grid& g, double w0, ReferenceTally& t) {
  GlobalTopology m;
  const std::optional<double> w = regular_double(g, w0, t, &m);
  if (!w) return;
  bool representable = true;
  const auto conv = converged_level(g, *w, &representable);
  if (!representable) {
    ++t.not_representable;
    return;
  }
  if (!conv) {
    ++t.discarded;
    return;
  }
  const reference::RefLevel& fine = *conv;
  ++t.comparisons;
  if (ref(m.plus) == fine.plus && ref(m.minus) == fine.minus && ref(m.surface) == fine.surface) {
    ++t.agreements;
  } else {
    ++t.disagreements;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", *w);
    t.failures.push_back("w = " + std::string(buf) + ": method U+ " + text(ref(m.plus)) + " U- " +
                         text(ref(m.minus)) + " S " + text(ref(m.surface)) + ", reference " +
                         text(fine.plus) + " " + text(fine.minus) + " " + text(fine.surface) +
                         " on " + grid_text(g));
  }
}

void compare_interval(const Grid& g, double a0, double b0, ReferenceTally& t) {
  GlobalTopology ma, mb;
  const std::optional<double> a = regular_double(g, a0, t, &ma);
  const std::optional<double> b = regular_double(g, b0, t, &mb);
  if (!a || !b || !(*a < *b)) return;
  const GlobalIntervalTopology m =
      global_interval_topology(g, rational_from_double(*a), rational_from_double(*b));
  if (m.status != GlobalStatus::certified) {
    ++t.undecided;
    t.failures.push_back("interval: " + m.message);
    return;
  }
  const auto rg = reference_grid(g);
  bool representable = true;
  const auto coarse = reference::reference_interval(rg, *a, *b, kReferenceCoarse, &representable);
  if (!representable) {
    ++t.not_representable;
    return;
  }
  const auto fine = reference::reference_interval(rg, *a, *b, kReferenceFine, nullptr);
  bool stable = true;
  if (!converged_level(g, *a, &representable) || !converged_level(g, *b, &representable))
    stable = false;
  if (!stable || !coarse.ok || !fine.ok || !(coarse == fine)) {
    ++t.discarded;
    return;
  }
  ++t.comparisons;
  if (ref(m.interval) == fine.interval) {
    ++t.agreements;
  } else {
    ++t.disagreements;
    char buf[96];
    std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", *a, *b);
    t.failures.push_back("I" + std::string(buf) + ": method " + text(ref(m.interval)) +
                         ", reference " + text(fine.interval) + " on " + grid_text(g));
  }
}

}  // namespace tptd::cases
