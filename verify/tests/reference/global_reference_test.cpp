// Validation of the exact global topology (global_topology.h) against the independent brute-force
// reference (brute_force_reference.h): random grids from the fuzzer's value distributions, the case
// catalogue's cells as 2x2x2 grids, and hand-built grids with a tunnel or a cavity across several
// cells. Every comparison covers U+, U-, S at one isovalue, or one interval volume.
//
// Convergence criterion (cases::converged_level): the reference's results at r = 9 and r = 17
// refinements per cell edge agree, and at r = 17 they do not change when w moves by
// +-2 (value range)/128 (and no refined sample may equal the isovalue); otherwise the case is
// discarded and counted. Isovalues: the midpoint of two random samples (or the catalogue cell's
// interval representatives); when that is critical the method must say so, and the comparison is
// made at the regular rational it names above it instead.
//
// The comparisons and the random grids are library code (cases/reference_comparison.h,
// fuzz/reference_grids.h), shared with `tptd prove --random-grids N`.
// Budget: TPTD_REFERENCE_GRIDS random grids (default 60 in ctest; the full validation in
// docs/verification.md runs 1,000+). Seed: TPTD_REFERENCE_SEED (default 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "tptd/cases/brute_force_reference.h"
#include "tptd/cases/catalogue.h"
#include "tptd/cases/reference_comparison.h"
#include "tptd/fuzz/reference_grids.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/global_topology.h"

using namespace tptd;
using namespace tptd::verify;
using tptd::cases::reference::RefBetti;
namespace reference = tptd::cases::reference;

namespace {

using cases::compare_interval;
using cases::compare_level;
using cases::kReferenceFine;
using Tally = cases::ReferenceTally;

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

void print(const Tally& t, const std::string& what) {
  std::printf(
      "%s: %ld comparisons, %ld agreements, %ld disagreements, %ld discarded (not converged), "
      "%ld not representable, %ld critical isovalues moved to their regular neighbour, %ld "
      "undecided\n",
      what.c_str(), t.comparisons, t.agreements, t.disagreements, t.discarded, t.not_representable,
      t.critical, t.undecided);
}

void report(const Tally& t, const char* what) {
  print(t, what);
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
    return reference::reference_level(cases::reference_grid(g), w, kReferenceFine, nullptr);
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
  const fuzz::RandomGridsValidation v = fuzz::validate_random_grids(grids, seed);
  ASSERT_EQ(v.per_distribution.size(), 5u);  // every distribution but `extreme`
  for (const auto& d : v.per_distribution) print(d.second, std::string(fuzz::to_string(d.first)));
  std::printf("%ld random grids (seed %llu)\n", grids, (unsigned long long)seed);
  report(v.total, "random grids, all distributions");
  EXPECT_GE(v.total.comparisons, grids / 4);  // not vacuous (discards are counted and printed)
}
