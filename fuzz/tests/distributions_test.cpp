// The distributions: deterministic, and each one reaches the region it is meant for.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_stream.h"
#include "tptd/cases/text.h"
#include "tptd/fuzz/distributions.h"
#include "tptd/verify/exact_analysis.h"

using namespace tptd;
using namespace tptd::fuzz;

TEST(Distributions, NamesRoundTrip) {
  for (Dist d : all_distributions()) {
    Dist e;
    ASSERT_TRUE(parse_distribution(to_string(d), e));
    EXPECT_EQ(e, d);
  }
  Dist e;
  EXPECT_FALSE(parse_distribution("gaussian", e));
}

TEST(Distributions, CellDependsOnlyOnSeedDistAndIndex) {
  for (Dist d : all_distributions()) {
    std::set<std::array<double, 8>> seen;
    for (std::uint64_t i = 0; i < 200; ++i) {
      const auto a = fuzz_cell(d, 5, i), b = fuzz_cell(d, 5, i);
      EXPECT_EQ(a.cell.values, b.cell.values);
      EXPECT_EQ(a.variant, b.variant);
      seen.insert(a.cell.values);
      for (double v : a.cell.values) EXPECT_TRUE(std::isfinite(v)) << to_string(d) << " #" << i;
    }
    EXPECT_GT(seen.size(), 150u) << to_string(d);  // not stuck (ints/1 repeats, rarely)
    int differ = 0;
    for (std::uint64_t i = 0; i < 50; ++i)
      differ += fuzz_cell(d, 5, i).cell.values != fuzz_cell(d, 6, i).cell.values;
    EXPECT_GT(differ, 40) << to_string(d);
  }
}

// One seeded cell stream: the fuzzer's uniform cells are `tptd prove --random`'s (and
// `tptd verify --fuzz`'s) for the same seed.
TEST(Distributions, UniformCellsAreTheProofRunsCells) {
  for (std::uint64_t seed : {1u, 5u})
    for (std::uint64_t i = 0; i < 100; ++i)
      EXPECT_EQ(fuzz_cell(Dist::uniform, seed, i).cell.values, cases::random_cell(seed, i).values)
          << seed << " #" << i;
}

TEST(Distributions, IntsHaveTiesAndPlateaus) {
  int ties = 0, zero_h = 0;
  const int n = 1000;
  for (int i = 0; i < n; ++i) {
    const Cell c = fuzz_cell(Dist::ints, 1, std::uint64_t(i)).cell;
    for (double v : c.values) ASSERT_EQ(v, std::round(v));
    bool tie = false;
    for (int k = 0; k < 8; ++k)
      for (int a = 0; a < 3; ++a)
        if (!(k >> a & 1)) tie |= c.values[size_t(k)] == c.values[size_t(k | 1 << a)];
    ties += tie;
    zero_h += trilinear_coefficients(c).cxyz == 0;
  }
  EXPECT_GT(ties, n / 2);     // an edge with equal ends: a face saddle on a face edge, a plateau
  EXPECT_GT(zero_h, n / 50);  // h = 0
}

TEST(Distributions, DecimalsHaveOneOrTwoDigits) {
  for (int i = 0; i < 500; ++i)
    for (double v : fuzz_cell(Dist::decimal, 1, std::uint64_t(i)).cell.values) {
      EXPECT_LE(cases::decimals_of(v), 2) << v;
      EXPECT_LE(std::fabs(v), 1);
    }
}

TEST(Distributions, PerturbedStayWithin1e3OfACatalogueCell) {
  int moved = 0;
  for (int i = 0; i < 300; ++i) {
    const auto fc = fuzz_cell(Dist::perturbed, 1, std::uint64_t(i));
    const std::string id = fc.variant.substr(10, fc.variant.find(' ') - 10);
    const cases::CatalogueCell* base = nullptr;
    for (const auto& e : cases::catalogue_cells())
      if (id == e.id) base = &e;
    ASSERT_NE(base, nullptr) << fc.variant;
    double scale = 0;
    for (double v : base->cell.values) scale = std::max(scale, std::fabs(v));
    bool differs = false;
    for (int k = 0; k < 8; ++k) {
      const double a = base->cell.values[size_t(k)], b = fc.cell.values[size_t(k)];
      EXPECT_LE(std::fabs(a - b), 1.0001e-3 * scale) << fc.variant;
      differs |= a != b;
    }
    moved += differs;
  }
  EXPECT_GT(moved, 250);
}

TEST(Distributions, ExtremeReachesHugeTinyAndSubnormal) {
  int huge = 0, subnormal = 0, tiny = 0, max = 0;
  for (int i = 0; i < 500; ++i)
    for (double v : fuzz_cell(Dist::extreme, 1, std::uint64_t(i)).cell.values) {
      const double a = std::fabs(v);
      huge += a > 1e299;
      max += a == std::numeric_limits<double>::max();
      tiny += a > 0 && a < 1e-290;
      subnormal += a > 0 && a < std::numeric_limits<double>::min();
    }
  EXPECT_GT(huge, 100);
  EXPECT_GT(max, 50);
  EXPECT_GT(tiny, 100);
  EXPECT_GT(subnormal, 100);
}

// A boundary cell is near a case boundary when (exactly, by the oracle's approximations) a body
// saddle lies within 1e-6 of a face, a face saddle within 1e-6 of a face edge, two saddle values
// within 1e-9 of each other, or the xyz coefficient is below 1e-9 (relative to the cell's scale),
// or exactly on the boundary (a face's critical point on its edge).
TEST(Distributions, BoundaryCellsAreNearACaseBoundary) {
  const int n = 400;
  int near = 0;
  std::map<std::string, std::array<int, 2>> by_mode;
  for (int i = 0; i < n; ++i) {
    const auto fc = fuzz_cell(Dist::boundary, 1, std::uint64_t(i));
    const Cell& c = fc.cell;
    double scale = 0;
    for (double v : c.values) scale = std::max(scale, std::fabs(v));
    const auto t = verify::exact_texts(c);
    bool is_near = std::fabs(trilinear_coefficients(c).cxyz) <= 1e-9 * scale;
    const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
    for (const auto& f : a.face)
      is_near |= f.status == verify::FaceStatus::on_boundary;  // exactly on an edge
    std::vector<double> values;
    for (int f = 0; f < 6; ++f) {
      if (t.face_value[size_t(f)].empty()) continue;
      values.push_back(t.face_value_approx[size_t(f)]);
      for (double p : t.face_position_approx[size_t(f)])
        is_near |= std::min(std::fabs(p), std::fabs(1 - p)) < 1e-6 && p != 0 && p != 1;
    }
    for (int b = 0; b < t.body_count; ++b) {
      values.push_back(t.body_value_approx[size_t(b)]);
      for (double p : t.body_position_approx[size_t(b)])
        is_near |= std::min(std::fabs(p), std::fabs(1 - p)) < 1e-6;
    }
    for (size_t a = 0; a < values.size(); ++a)
      for (size_t b = a + 1; b < values.size(); ++b)
        is_near |= std::fabs(values[a] - values[b]) <= 1e-9 * scale;
    near += is_near;
    const std::string mode = fc.variant.substr(0, fc.variant.find(' '));
    ++by_mode[mode][0];
    by_mode[mode][1] += is_near;
  }
  for (const auto& [m, v] : by_mode)
    std::printf("  %-22s %4d cells, %4d near a boundary\n", m.c_str(), v[0], v[1]);
  // Offsets are 10^-1 .. 10^-17 (and 0): those above 1e-6 / 1e-9 are near but not that near, and
  // a body saddle pushed outside the cube is no longer reported. Most are within the bounds.
  EXPECT_GT(near, 2 * n / 5);
  for (const auto& [m, v] : by_mode)
    if (m != "boundary/none") {
      EXPECT_GT(v[1], v[0] / 4) << m;
    }
}
