// Validation of the exact global topology (global_topology.h) against the independent brute-force
// reference (brute_force_reference.h): random grids from the fuzzer's value distributions, the case
// catalogue's cells as 2x2x2 grids, and hand-built grids with a tunnel or a cavity across several
// cells. Every comparison covers U+, U-, S at one isovalue, or one interval volume.
//
// Convergence criterion (converged_level below): the reference's results at r = 9 and r = 17
// refinements per cell edge agree, and at r = 17 they do not change when w moves by
// +-2 (value range)/128 (and no refined sample may equal the isovalue); otherwise the case is
// discarded and counted. Isovalues: the midpoint of two random samples (or the catalogue cell's
// interval representatives); when that is critical the method must say so, and the comparison is
// made at the regular rational it names above it instead.
//
// Budget: TPTD_REFERENCE_GRIDS random grids (default 60 in ctest; the full validation in
// docs/verification.md runs 1,000+). Seed: TPTD_REFERENCE_SEED (default 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "brute_force_reference.h"
#include "tptd/cases/catalogue.h"
#include "tptd/fuzz/distributions.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/global_topology.h"

using namespace tptd;
using namespace tptd::verify;
using tptd::reference::RefBetti;

namespace {

// Nested odd refinements (each grid contains the previous one; an odd r puts no sample at the
// midpoint of a grid edge, where symmetric data would hit a dyadic isovalue exactly).
constexpr int kCoarse = 9, kFine = 17;

reference::RefGrid to_ref(const Grid& g) {
  return {g.dims, g.values};
}

double grid_range(const Grid& g) {
  const auto [lo, hi] = std::minmax_element(g.values.begin(), g.values.end());
  return *hi - *lo;
}

// The reference's convergence criterion at w: the same Betti numbers at r = 9 and r = 17, and at
// r = 17 also at w - 2 delta and w + 2 delta, delta = (value range) / 128. A neck of U+ or U- at a
// saddle of value c is about sqrt(|w - c| / |F''|) wide; if some critical value lies within 2 delta
// of w, one of the shifted values is on its far side at least delta away, where the neck is
// resolved at r = 17, so the three results differ and the case is discarded. Returns the r = 17
// result, or nullopt (discarded).
std::optional<reference::RefLevel> converged_level(const Grid& g, double w, bool* representable) {
  const auto coarse = reference::reference_level(to_ref(g), w, kCoarse, representable);
  if (!*representable) return std::nullopt;
  const auto fine = reference::reference_level(to_ref(g), w, kFine, nullptr);
  if (!coarse.ok || !fine.ok || !(coarse == fine)) return std::nullopt;
  const double delta = grid_range(g) / 128;
  for (double shifted : {w - 2 * delta, w + 2 * delta}) {
    const auto s = reference::reference_level(to_ref(g), shifted, kFine, nullptr);
    if (!s.ok || !(s == fine)) return std::nullopt;
  }
  return fine;
}

long env_or(const char* name, long fallback) {
  const char* s = std::getenv(name);
  return s ? std::atol(s) : fallback;
}

// The sanitizer run (./setup.sh sanitize sets TPTD_SANITIZER_RUN, ~10-20x slower) takes a reduced
// budget of every test below; it says so in its output.
bool sanitizer_run() {
  const bool reduced = std::getenv("TPTD_SANITIZER_RUN") != nullptr;
  if (reduced) std::printf("TPTD_SANITIZER_RUN: reduced budget\n");
  return reduced;
}

struct Tally {
  long comparisons = 0, agreements = 0, disagreements = 0;
  long discarded = 0;          // the reference did not converge (r = 8 vs 16) or hit w exactly
  long not_representable = 0;  // values the reference cannot scale to integers
  long critical = 0;   // isovalues the method reported critical (compared at its regular neighbour)
  long undecided = 0;  // the method certified nothing (a failure of the method)
  std::vector<std::string> failures;
  void print(const char* what) const {
    std::printf(
        "%s: %ld comparisons, %ld agreements, %ld disagreements, %ld discarded (not converged), "
        "%ld not representable, %ld critical isovalues moved to their regular neighbour, %ld "
        "undecided\n",
        what, comparisons, agreements, disagreements, discarded, not_representable, critical,
        undecided);
  }
};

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
std::optional<double> regular_double(const Grid& g, double w, Tally& t, GlobalTopology* out) {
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

void compare_level(const Grid& g, double w0, Tally& t) {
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

void compare_interval(const Grid& g, double a0, double b0, Tally& t) {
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
  bool representable = true;
  const auto coarse = reference::reference_interval(to_ref(g), *a, *b, kCoarse, &representable);
  if (!representable) {
    ++t.not_representable;
    return;
  }
  const auto fine = reference::reference_interval(to_ref(g), *a, *b, kFine, nullptr);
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

void report(const Tally& t, const char* what) {
  t.print(what);
  EXPECT_EQ(t.disagreements, 0);
  EXPECT_EQ(t.undecided, 0);
  for (std::size_t i = 0; i < t.failures.size() && i < 10; ++i) ADD_FAILURE() << t.failures[i];
}

Grid make_grid(std::size_t nx, std::size_t ny, std::size_t nz,
               const std::function<double(std::size_t, std::size_t, std::size_t)>& f) {
  Grid g;
  g.dims = {nx, ny, nz};
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) g.values.push_back(f(i, j, k));
  return g;
}

// Hand-built grids (re-stated here, not shared with global_topology_test.cpp).
Grid ring() {
  return make_grid(5, 5, 3, [](std::size_t i, std::size_t j, std::size_t k) {
    return (k == 1 && i >= 1 && i <= 3 && j >= 1 && j <= 3 && !(i == 2 && j == 2)) ? 1.0 : -1.0;
  });
}
Grid cavity() {
  return make_grid(4, 4, 4, [](std::size_t i, std::size_t j, std::size_t k) {
    return (i >= 1 && i <= 2 && j >= 1 && j <= 2 && k >= 1 && k <= 2) ? -1.0 : 1.0;
  });
}
// A cavity in U+ shaped as a thick ring (a solid torus of negative samples inside positive ones,
// 7x7x4): U+ has b1 = 1 and b2 = 1.
Grid torus_cavity() {
  return make_grid(7, 7, 4, [](std::size_t i, std::size_t j, std::size_t k) {
    auto d = [](std::size_t x) { return x > 3 ? x - 3 : 3 - x; };
    const std::size_t c = std::max(d(i), d(j));
    const bool band = (k == 1 || k == 2) && (c == 1 || c == 2);
    return band ? -1.0 - 0.1 * double(i) : 1.0 + 0.05 * double(j + k);
  });
}
// A smooth field whose level sets have several handles across many cells.
Grid wavy(std::size_t n) {
  return make_grid(n, n, n, [](std::size_t i, std::size_t j, std::size_t k) {
    return std::sin(1.3 * double(i)) + std::cos(1.1 * double(j)) + std::sin(0.9 * double(k) + 0.4);
  });
}

}  // namespace

TEST(GlobalReference, ReferenceSeesTheHandDerivedTopology) {
  // The reference itself, on grids whose topology is derived by hand (global_topology_test.cpp).
  auto lvl = [](const Grid& g, double w) {
    return reference::reference_level(to_ref(g), w, kFine, nullptr);
  };
  const auto r = lvl(ring(), 0);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.plus, (RefBetti{1, 1, 0}));
  EXPECT_EQ(r.minus, (RefBetti{1, 1, 1}));
  EXPECT_EQ(r.surface, (RefBetti{1, 2, 1}));
  const auto c = lvl(cavity(), 0);
  EXPECT_EQ(c.plus, (RefBetti{1, 0, 1}));
  EXPECT_EQ(c.minus, (RefBetti{1, 0, 0}));
  EXPECT_EQ(c.surface, (RefBetti{1, 0, 1}));
  // The MC33 tunnel cell: U- a solid torus, S an annulus.
  Grid tunnel = make_grid(2, 2, 2, [](std::size_t i, std::size_t j, std::size_t k) {
    const double v[8] = {10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5};
    return v[i + 2 * j + 4 * k];
  });
  const auto t = lvl(tunnel, 0);
  EXPECT_EQ(t.minus, (RefBetti{1, 1, 0}));
  EXPECT_EQ(t.surface, (RefBetti{1, 1, 0}));
}

TEST(GlobalReference, HandBuiltTunnelAndCavityGridsAgree) {
  Tally t;
  const bool reduced = sanitizer_run();
  std::vector<Grid> grids{ring(), cavity()};
  if (!reduced) {
    grids.push_back(torus_cavity());
    grids.push_back(wavy(5));
  }
  for (const Grid& g : grids) {
    for (double w : {0.1, -0.3, 0.7, -1.05, 1.2}) compare_level(g, w, t);
    compare_interval(g, -0.5, 0.5, t);
    compare_interval(g, -1.2, 0.1, t);
  }
  report(t, "hand-built grids");
  EXPECT_GE(t.comparisons, reduced ? 8 : 20);  // not vacuous (the rest is discarded, counted above)
}

TEST(GlobalReference, CatalogueCellsAsSingleCellGridsAgree) {
  Tally t;
  const std::size_t stride = sanitizer_run() ? 4 : 1;
  std::size_t index = 0;
  for (const auto& entry : cases::catalogue_cells()) {
    if (index++ % stride != 0) continue;
    Grid g;
    g.dims = {2, 2, 2};
    g.values.assign(entry.cell.values.begin(), entry.cell.values.end());
    const ExactAnalysis a = analyze_exact(entry.cell, nullptr);
    for (int j = 0; j <= a.level_count; ++j) {
      if (!a.isovalue_text[j].empty()) continue;  // not a double
      compare_level(g, a.isovalue[j], t);
      if (j + 1 <= a.level_count && a.isovalue_text[j + 1].empty())
        compare_interval(g, a.isovalue[j], a.isovalue[j + 1], t);
    }
  }
  report(t, "catalogue cells");
  EXPECT_GE(t.comparisons,
            300 / long(stride));  // not vacuous: thin slivers are discarded, counted above
}

TEST(GlobalReference, RandomGridsFromTheFuzzerDistributionsAgree) {
  const long grids = env_or("TPTD_REFERENCE_GRIDS", sanitizer_run() ? 10 : 60);
  const std::uint64_t seed = std::uint64_t(env_or("TPTD_REFERENCE_SEED", 1));
  // Every distribution of the cell fuzzer except `extreme` (magnitudes the reference's integer
  // scaling cannot hold). Grid samples are the fuzzer's cell values, eight per cell, in order.
  const std::vector<fuzz::Dist> dists{fuzz::Dist::uniform, fuzz::Dist::ints, fuzz::Dist::decimal,
                                      fuzz::Dist::perturbed, fuzz::Dist::boundary};
  std::vector<Tally> per(dists.size());
  std::mt19937_64 rng(seed);
  for (long gi = 0; gi < grids; ++gi) {
    const std::size_t di = std::size_t(gi) % dists.size();
    std::uniform_int_distribution<int> size(2, 6);
    Grid g;
    g.dims = {std::size_t(size(rng)), std::size_t(size(rng)), std::size_t(size(rng))};
    const std::size_t n = g.dims[0] * g.dims[1] * g.dims[2];
    for (std::size_t s = 0; s < n; ++s)
      g.values.push_back(
          fuzz::fuzz_cell(dists[di], seed, std::uint64_t(gi) * 64 + s / 8).cell.values[s % 8]);
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    auto mid = [&]() { return (g.values[pick(rng)] + g.values[pick(rng)]) / 2; };
    compare_level(g, mid(), per[di]);
    const double a = mid(), b = mid();
    if (a != b) compare_interval(g, std::min(a, b), std::max(a, b), per[di]);
  }
  Tally total;
  for (std::size_t d = 0; d < dists.size(); ++d) {
    per[d].print(std::string(fuzz::to_string(dists[d])).c_str());
    total.comparisons += per[d].comparisons;
    total.agreements += per[d].agreements;
    total.disagreements += per[d].disagreements;
    total.discarded += per[d].discarded;
    total.not_representable += per[d].not_representable;
    total.critical += per[d].critical;
    total.undecided += per[d].undecided;
    total.failures.insert(total.failures.end(), per[d].failures.begin(), per[d].failures.end());
  }
  std::printf("%ld random grids (seed %llu)\n", grids, (unsigned long long)seed);
  report(total, "random grids, all distributions");
  EXPECT_GE(total.comparisons, grids / 4);  // not vacuous (discards are counted and printed)
}
