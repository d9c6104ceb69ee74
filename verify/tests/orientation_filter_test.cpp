// The double filter in front of orient3d_exact (verify/src/orientation_filter.h) gives the exact
// sign: on random points, on coplanar points moved by a unit in the last place, and on huge, tiny
// and mixed magnitudes (which it leaves to the exact code).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../src/global_exact.h"
#include "../src/orientation_filter.h"

using tptd::verify::detail::orient3d_exact;
using tptd::verify::detail::orient3d_filtered;
using P = std::array<double, 3>;

namespace {

int expect_same(const P& a, const P& b, const P& c, const P& d) {
  const int exact = orient3d_exact(a, b, c, d);
  EXPECT_EQ(orient3d_filtered(a, b, c, d), exact)
      << a[0] << " " << a[1] << " " << a[2] << " | " << b[0] << " " << b[1] << " " << b[2] << " | "
      << c[0] << " " << c[1] << " " << c[2] << " | " << d[0] << " " << d[1] << " " << d[2];
  return exact;
}

TEST(OrientationFilter, RandomPointsGiveTheExactSign) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  int signs[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    P p[4];
    for (P& x : p) x = {u(rng), u(rng), u(rng)};
    ++signs[expect_same(p[0], p[1], p[2], p[3]) + 1];
  }
  EXPECT_GT(signs[0], 0);
  EXPECT_GT(signs[2], 0);
}

TEST(OrientationFilter, NearlyCoplanarPointsGiveTheExactSign) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1, 1), t(0, 1);
  std::uniform_int_distribution<int> which(0, 3), axis(0, 2), steps(-3, 3);
  int signs[3] = {0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    // d on the plane of a, b, c (as nearly as doubles allow), then moved by a few ulps.
    P p[4];
    for (int k = 0; k < 3; ++k) p[k] = {u(rng), u(rng), u(rng)};
    const double s = t(rng), r = t(rng);
    for (int k = 0; k < 3; ++k)
      p[3][k] = p[0][k] + s * (p[1][k] - p[0][k]) + r * (p[2][k] - p[0][k]);
    double& x = p[which(rng)][axis(rng)];
    for (int n = steps(rng); n != 0; n += n > 0 ? -1 : 1)
      x = std::nextafter(x, n > 0 ? INFINITY : -INFINITY);
    ++signs[expect_same(p[0], p[1], p[2], p[3]) + 1];
  }
  EXPECT_GT(signs[0], 0);
  EXPECT_GT(signs[2], 0);
}

TEST(OrientationFilter, GridPointsFlatAndNot) {
  // Integer points (coplanar ones are exactly flat) on grids of several scales.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> c(0, 3);
  int flat = 0;
  for (double scale : {1.0, 0x1p-310, 0x1p-290, 0x1p290, 0x1p310, 1e-320, 1e300}) {
    for (int i = 0; i < 3000; ++i) {
      P p[4];
      for (P& x : p) x = {scale * c(rng), scale * c(rng), scale * c(rng)};
      flat += expect_same(p[0], p[1], p[2], p[3]) == 0;
    }
  }
  EXPECT_GT(flat, 100);
}

TEST(OrientationFilter, MixedMagnitudesGiveTheExactSign) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> e(-600, 600);
  for (int i = 0; i < 20000; ++i) {
    P p[4];
    for (P& x : p)
      for (double& v : x) v = std::ldexp(u(rng), e(rng));
    expect_same(p[0], p[1], p[2], p[3]);
    // Tiny differences on top of a large offset, and the other way round.
    for (P& x : p)
      for (double& v : x) v = 1e6 + std::ldexp(u(rng), -20);
    expect_same(p[0], p[1], p[2], p[3]);
  }
}

}  // namespace
