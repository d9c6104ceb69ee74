// The small integer path of core's exact decisions (core/src/small_integer_cell.h): which cells
// take it, and that body saddle roots and the face saddle order it decides are those of the
// exact-only (Dyadic) evaluation, on 8-bit, 16-bit and extreme (+-2^16) integer cells.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exact_predicates.h"
#include "small_integer_cell.h"
#include "tptd/saddles.h"

namespace {

using namespace tptd;
using namespace tptd::detail;

TEST(SmallIntegerCell, TakesIntegersUpTo2To16Only) {
  EXPECT_TRUE(is_small_integer_cell(Cell{{0, 1, 255, -3, 7, 65536, -65536, 12}}));
  EXPECT_FALSE(is_small_integer_cell(Cell{{0, 1, 255, -3, 7, 65537, 0, 12}}));
  EXPECT_FALSE(is_small_integer_cell(Cell{{0, 1, 255, -3, 7, -65537, 0, 12}}));
  EXPECT_FALSE(is_small_integer_cell(Cell{{0, 1, 2.5, -3, 7, 5, 0, 12}}));
  EXPECT_FALSE(is_small_integer_cell(Cell{{0, 1, 1e300, -3, 7, 5, 0, 12}}));
  EXPECT_FALSE(is_small_integer_cell(Cell{{0, 1, NAN, -3, 7, 5, 0, 12}}));
  EXPECT_FALSE(is_small_integer_cell(Cell{{0, 1, 0x1p-30, -3, 7, 5, 0, 12}}));
}

TEST(SmallIntegerCell, Int128IsExactWhereDoubleRounds) {
  // (2^53 + 1) - 2^53 in __int128 from doubles that are exact: 2^40 * 2^13 + 1.
  const Int128 a(0x1p40), b(0x1p13), one(1.0);
  EXPECT_EQ((a * b + one - a * b).sign(), 1);
  EXPECT_EQ((a * b * a - a * a * b).sign(), 0);
  EXPECT_EQ((-(a * a * a) + a * a * a - one).sign(), -1);
}

// kind 0: 8-bit values, 1: 16-bit signed, 2: only -2^16, 0 and 2^16 (the largest polynomials),
// 3: [-3, 3] (exact ties: roots on faces, equal saddle values, zero discriminants).
Cell random_integer_cell(std::mt19937_64& rng, int kind) {
  Cell c;
  std::uniform_int_distribution<int> byte(0, 255), word(-32768, 32767), pick(0, 2), small(-3, 3);
  for (auto& v : c.values) {
    switch (kind) {
      case 0:
        v = byte(rng);
        break;
      case 1:
        v = word(rng);
        break;
      case 2:
        v = (pick(rng) - 1) * 0x1p16;
        break;
      default:
        v = small(rng);
        break;
    }
  }
  return c;
}

TEST(SmallIntegerCell, BodySaddleRootsEqualTheExactOnlyPath) {
  std::mt19937_64 rng(2026);
  int inside = 0;
  for (int kind = 0; kind < 4; ++kind) {
    for (int n = 0; n < 4000; ++n) {
      const Cell cell = random_integer_cell(rng, kind);
      ASSERT_TRUE(is_small_integer_cell(cell));
      const BodySaddleRoots f = body_saddle_roots(cell), e = body_saddle_roots_exact_only(cell);
      ASSERT_EQ(f.h_sign, e.h_sign);
      ASSERT_EQ(f.e_sign, e.e_sign);
      ASSERT_EQ(f.root, e.root);
      inside += f.root[0] == RootPlace::inside || f.root[1] == RootPlace::inside;
    }
  }
  EXPECT_GT(inside, 100);  // the cells exercise roots inside the cube, not only rejections
}

// body_saddles takes a small integer cell's A, B, C in double instead of body_saddle_abc: the same
// doubles.
TEST(SmallIntegerCell, DoubleABCAreTheFilteredOnes) {
  std::mt19937_64 rng(2028);
  for (int kind = 0; kind < 4; ++kind) {
    for (int n = 0; n < 4000; ++n) {
      const Cell cell = random_integer_cell(rng, kind);
      int exponent = 0;
      const Cell normalized = normalized_cell(cell, &exponent);
      const TrilinearCoefficients c = trilinear_coefficients(normalized);
      const double h = c.cxyz;
      const std::array<double, 3> abc = body_saddle_abc(normalized);
      ASSERT_EQ(abc[0], c.cx * h - c.cxy * c.cxz);
      ASSERT_EQ(abc[1], c.cy * h - c.cxy * c.cyz);
      ASSERT_EQ(abc[2], c.cz * h - c.cxz * c.cyz);
    }
  }
}

TEST(SmallIntegerCell, FaceSaddleOrderEqualsTheExactOnlyPath) {
  std::mt19937_64 rng(2027);
  int ordered = 0, ties = 0;
  for (int kind = 0; kind < 4; ++kind) {
    for (int n = 0; n < 4000; ++n) {
      const Cell cell = random_integer_cell(rng, kind);
      const CellSaddles s = cell_saddles(cell);
      const FaceSaddleOrder order(cell);
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
          if (s.face[a].status == FaceSaddleStatus::no_critical_point ||
              s.face[b].status == FaceSaddleStatus::no_critical_point)
            continue;
          const int want = compare_face_saddle_values(cell, a, b, /*exact_only=*/true);
          ASSERT_EQ(order.compare(a, b), want) << kind << " " << n << " " << a << " " << b;
          ++ordered;
          ties += a != b && want == 0;
        }
    }
  }
  EXPECT_GT(ordered, 10000);
  EXPECT_GT(ties, 100);  // exact ties, which a rounded comparison could get wrong
}

}  // namespace
