// Every reported saddle is a critical point: the gradient of F, computed here from the corner
// values by central differences of the trilinear formula written out independently, is ~0 there,
// and the reported value is F at the reported point.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tptd/cube.h"
#include "tptd/saddles.h"

namespace {

double F(const std::array<double, 8>& f, double x, double y, double z) {
  double sum = 0;
  for (int k = 0; k < 8; ++k) {
    const double wx = (k & 1) ? x : 1 - x, wy = (k & 2) ? y : 1 - y, wz = (k & 4) ? z : 1 - z;
    sum += f[k] * wx * wy * wz;
  }
  return sum;
}

// F is trilinear, so a central difference is exact up to rounding.
std::array<double, 3> gradient(const std::array<double, 8>& f, const tptd::Point3& p) {
  const double h = 1e-3;
  return {(F(f, p[0] + h, p[1], p[2]) - F(f, p[0] - h, p[1], p[2])) / (2 * h),
          (F(f, p[0], p[1] + h, p[2]) - F(f, p[0], p[1] - h, p[2])) / (2 * h),
          (F(f, p[0], p[1], p[2] + h) - F(f, p[0], p[1], p[2] - h)) / (2 * h)};
}

TEST(Saddles, FaceAndBodySaddlesAreCriticalPointsWithTheirReportedValues) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  int faces_seen = 0, bodies_seen = 0, clamped_seen = 0;
  for (int n = 0; n < 20000; ++n) {
    tptd::Cell c;
    for (auto& v : c.values) v = u(rng);
    const auto s = tptd::cell_saddles(c);
    for (int f = 0; f < 6; ++f) {
      if (!s.face[f].inside()) continue;
      ++faces_seen;
      const auto& p = s.face[f].position;
      EXPECT_DOUBLE_EQ(p[tptd::face_axis(f)], tptd::face_side(f));
      const auto [ua, va] = tptd::face_free_axes(f);
      const double lo = tptd::kFaceSaddleInset, hi = 1 - tptd::kFaceSaddleInset;
      EXPECT_GE(p[ua], lo);
      EXPECT_LE(p[ua], hi);
      EXPECT_GE(p[va], lo);
      EXPECT_LE(p[va], hi);
      // Inside the inset band the vertex is the critical point; a clamped one is checked below.
      if (p[ua] == lo || p[ua] == hi || p[va] == lo || p[va] == hi) {
        ++clamped_seen;
        continue;
      }
      const auto g = gradient(c.values, p);
      EXPECT_NEAR(g[ua], 0, 1e-9);
      EXPECT_NEAR(g[va], 0, 1e-9);
      EXPECT_NEAR(s.face[f].value, F(c.values, p[0], p[1], p[2]), 1e-12);
    }
    for (int b = 0; b < s.body.count; ++b) {
      ++bodies_seen;
      const auto& p = s.body.position[b];
      for (int i = 0; i < 3; ++i) {
        EXPECT_GT(p[i], 0);
        EXPECT_LT(p[i], 1);
      }
      const auto g = gradient(c.values, p);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(g[i], 0, 1e-8) << "cell " << n << " saddle " << b;
      EXPECT_NEAR(s.body.value[b], F(c.values, p[0], p[1], p[2]), 1e-12);
    }
    if (s.body.count == 2) {
      EXPECT_LE(s.body.value[0], s.body.value[1]);
    }
  }
  EXPECT_GT(faces_seen, 1000);
  EXPECT_GT(bodies_seen, 100);
  EXPECT_LT(clamped_seen, faces_seen / 50);  // the clamp is rare on uniform random cells
}

// A face saddle near a corner (finding C1's cell, corner values within ulps of each other): its
// vertex is the critical point clamped kFaceSaddleInset into the face, on both coordinates, and it
// keeps the saddle's value, G(u*, v*), computed here from the corners.
TEST(Saddles, FaceSaddleNearACornerIsPlacedTheInsetInside) {
  const tptd::Cell c{{-1.0000000000000004, 0.9999999999999999, -0.9999999999999999, -1, -1,
                      -0.9999999999496196, 3.000000000000001, 8.000000000000004}};
  const auto s = tptd::face_saddle(c, 4);  // z = 0: g00 = f0, g10 = f1, g01 = f2, g11 = f3
  ASSERT_TRUE(s.inside());
  EXPECT_FALSE(s.on_boundary_by_ties);
  const double g00 = c.values[0], g10 = c.values[1], g01 = c.values[2], g11 = c.values[3];
  const double d = g00 + g11 - g10 - g01;
  EXPECT_LT((g00 - g01) / d, 1e-15);      // u* ~ 2e-16: next to corner 2's edge
  EXPECT_GT((g00 - g10) / d, 1 - 1e-15);  // v* ~ 1
  EXPECT_EQ(s.u, tptd::kFaceSaddleInset);
  EXPECT_EQ(s.v, 1 - tptd::kFaceSaddleInset);
  EXPECT_DOUBLE_EQ(s.value, (g00 * g11 - g10 * g01) / d);
}

TEST(Saddles, FaceWithoutIsolatedCriticalPointHasNoSaddle) {
  tptd::Cell c{{0, 1, 0, 1, 0, 1, 0, 1}};  // F = x: every face bilinear term is zero
  const auto s = tptd::cell_saddles(c);
  EXPECT_EQ(s.face_count, 0);
  for (int f = 0; f < 6; ++f)
    EXPECT_EQ(s.face[f].status, tptd::FaceSaddleStatus::no_critical_point);
  EXPECT_EQ(s.body.count, 0);
}

TEST(Saddles, CriticalPointOnTheFaceBoundaryCountsOnlyWhenTheTieBreakSeparatesTheDiagonals) {
  // Face z=0 (face 4, u = x, v = y): g00 = f0, g10 = f1, g01 = f2, g11 = f3. With f0 == f1 the
  // critical point has v* = 0: on the edge 0-1. Diagonals (f0, f3) and (f1, f2).
  // 1 1 0 2: main (1@0, 2@3), anti (1@1, 0@2): the diagonals touch at value 1 and stay
  // interleaved with ties broken (0@2 < 1@0 < 1@1 < 2@3): no face saddle.
  tptd::Cell touching{{1, 1, 0, 2, 5, 5, 5, 5}};
  EXPECT_EQ(tptd::face_saddle(touching, 4).status, tptd::FaceSaddleStatus::on_boundary);
  // 2 2 3 0: main (2@0, 0@3), anti (2@1, 3@2): with 2@0 < 2@1 the main diagonal lies below the
  // anti-diagonal: separated by the tie-break; u* = 1/3, v* = 0.
  tptd::Cell tie{{2, 2, 3, 0, 5, 5, 5, 5}};
  const auto s = tptd::face_saddle(tie, 4);
  ASSERT_EQ(s.status, tptd::FaceSaddleStatus::inside);
  EXPECT_TRUE(s.on_boundary_by_ties);
  EXPECT_EQ(s.v, tptd::kFaceSaddleInset);  // moved off the edge v = 0, along the level line u = u*
  EXPECT_DOUBLE_EQ(tptd::trilinear_value(tie, s.position), s.value);
}

TEST(Saddles, ZeroXyzCoefficientGivesAtMostOneBodySaddle) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int seen = 0;
  for (int n = 0; n < 20000; ++n) {
    tptd::Cell c;
    for (int k = 0; k < 7; ++k) c.values[k] = u(rng);
    // Choose f7 so that the xyz coefficient is exactly zero (small integers keep it exact).
    for (auto& v : c.values) v = std::round(v * 8);
    const auto& f = c.values;
    c.values[7] = f[0] - f[1] - f[2] + f[3] - f[4] + f[5] + f[6];
    ASSERT_EQ(tptd::trilinear_coefficients(c).cxyz, 0);
    const auto b = tptd::body_saddles(c);
    EXPECT_LE(b.count, 1);
    if (b.count == 1) {
      ++seen;
      const auto g = gradient(c.values, b.position[0]);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(g[i], 0, 1e-8);
    }
  }
  EXPECT_GT(seen, 10);
}

}  // namespace

namespace {

// Saddle positions do not depend on the scale of the values, even at the ends of the double range
// (the saddle code works on a copy scaled by a power of two).
TEST(Saddles, PositionsAreScaleInvariantDownToSubnormalsAndUpToOverflow) {
  const tptd::Cell base{{7, -4, -1, 5, -8, 0, 8, -8}};  // case (v): 6 face saddles, 2 body saddles
  const auto reference = tptd::cell_saddles(base);
  for (int e : {-1060, -1000, -300, 300, 1000}) {
    tptd::Cell scaled;
    for (int k = 0; k < 8; ++k) scaled.values[k] = std::ldexp(base.values[k], e);
    const auto s = tptd::cell_saddles(scaled);
    ASSERT_EQ(s.face_count, reference.face_count) << e;
    ASSERT_EQ(s.body.count, reference.body.count) << e;
    for (int f = 0; f < 6; ++f) {
      EXPECT_EQ(s.face[f].position, reference.face[f].position) << e;
      EXPECT_EQ(s.face[f].value, std::ldexp(reference.face[f].value, e)) << e;
    }
    for (int b = 0; b < s.body.count; ++b)
      EXPECT_EQ(s.body.position[b], reference.body.position[b]) << e;
  }
}

}  // namespace
