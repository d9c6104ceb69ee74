// The cheap body-saddle answers (core/src/body_saddle_quick.cpp) against the exact-only roots
// (Dyadic arithmetic, no filter): wherever the quick filter answers it says what the exact roots
// say, the edge-difference rejection never hides a critical point in the closed cube, and the
// quick path does answer for most cells of every distribution (else it would be no shortcut).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exact_predicates.h"
#include "tptd/body_saddle.h"

namespace {

using namespace tptd;
using namespace tptd::detail;

Cell draw(std::mt19937_64& rng, int dist) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> small(-3, 3), byte(0, 255);
  Cell c;
  for (int k = 0; k < 8; ++k) {
    double& v = c.values[k];
    switch (dist) {
      case 0:
        v = u(rng);
        break;  // uniform
      case 1:
        v = small(rng);
        break;  // integers with many ties
      case 2:
        v = byte(rng);
        break;  // 8-bit data
      case 3:
        v = std::round(u(rng) * 10) / 10;
        break;  // one decimal
      case 4:
        v = u(rng) * std::ldexp(1.0, int(u(rng) * 500));
        break;    // mixed magnitudes
      default: {  // smooth: linear + small
        const double x = k & 1, y = (k >> 1) & 1, z = (k >> 2) & 1;
        v = 0.3 * x - 0.7 * y + 0.2 * z + 0.02 * u(rng);
      }
    }
  }
  return c;
}

TEST(QuickBodySaddle, AgreesWithTheExactRootsWhereverItAnswers) {
  for (int dist = 0; dist < 6; ++dist) {
    std::mt19937_64 rng(100 + dist);
    int answered = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
      const Cell c = draw(rng, dist);
      const BodySaddleRoots r = body_saddle_roots_exact_only(c);
      const QuickBodyNote q = quick_body_saddle_note(c);
      SCOPED_TRACE(testing::Message() << "dist " << dist << " cell " << i);
      switch (q) {
        case QuickBodyNote::singular_linear:
          EXPECT_TRUE(r.h_sign == 0 && r.root[0] == RootPlace::none);
          break;
        case QuickBodyNote::negative_discriminant:
          EXPECT_TRUE(r.h_sign != 0 && r.e_sign < 0);
          break;
        case QuickBodyNote::zero_discriminant:
          EXPECT_TRUE(r.h_sign != 0 && r.e_sign == 0);
          break;
        case QuickBodyNote::critical_point:
          EXPECT_TRUE(r.h_sign == 0 ? r.root[0] != RootPlace::none : r.e_sign > 0);
          break;
        case QuickBodyNote::undecided:
          break;
      }
      answered += q != QuickBodyNote::undecided;
      if (no_critical_point_in_closed_cube(c)) {
        for (RootPlace p : r.root) EXPECT_TRUE(p == RootPlace::none || p == RootPlace::outside);
      }
    }
    // Mixed magnitudes mostly leave it to the filtered path (M beyond 2^400, or small entries
    // under the bound 256 u M^2): about 3% answered there.
    EXPECT_GT(answered, dist == 4 ? n / 100 : n * 9 / 10) << "dist " << dist;
  }
}

TEST(QuickBodySaddle, RejectionIsExactAtTheBoundary) {
  // -3 -3 3 -7 3 -7 -5 4 has a critical point exactly on the face x = 0 (at (0.6, 0, 0)): the
  // edge test must not reject it, and body_saddles reports it on the boundary as before.
  const Cell on_face{{-3, -3, 3, -7, 3, -7, -5, 4}};
  EXPECT_FALSE(no_critical_point_in_closed_cube(on_face));
  EXPECT_EQ(body_saddles(on_face).note, BodySaddleNote::on_boundary);
  // A cell increasing along x everywhere has no critical point at all.
  const Cell ramp{{0, 1, 0.5, 2, -1, 0.1, 3, 3.5}};
  EXPECT_TRUE(no_critical_point_in_closed_cube(ramp));
  EXPECT_EQ(body_saddles(ramp).count, 0);
}

}  // namespace
