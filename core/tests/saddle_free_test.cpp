// The cheap saddle tests of saddles.h against the saddles themselves: face_saddle_inside is
// face_saddle(...).inside() and cell_has_no_saddles is "cell_saddles gives s_f = s_b = 0", on
// cells of every kind (uniform doubles, small integers full of ties, constant faces, magnitudes
// from subnormal to near overflow).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "tptd/saddles.h"

namespace {

using tptd::Cell;

Cell random_cell(std::mt19937_64& rng, int kind) {
  Cell c;
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> small(0, 3), byte(0, 255);
  for (auto& v : c.values) {
    switch (kind) {
      case 0:
        v = u(rng);
        break;
      case 1:
        v = small(rng);  // ties everywhere
        break;
      case 2:
        v = byte(rng) / 8 * 8;  // 8-bit data with plateaus
        break;
      case 3:
        v = std::ldexp(u(rng), int(rng() % 2000) - 1070);  // every magnitude in one cell
        break;
      default:
        v = std::ldexp(double(small(rng)) - 1.5, kind == 4 ? -1074 + 4 : 1020);  // extremes
    }
  }
  return c;
}

void expect_agree(const Cell& c) {
  const tptd::CellSaddles s = tptd::cell_saddles(c);
  for (int f = 0; f < 6; ++f)
    ASSERT_EQ(tptd::face_saddle_inside(c, f), s.face[f].inside()) << "face " << f;
  ASSERT_EQ(tptd::cell_has_no_saddles(c), s.face_count == 0 && s.body.count == 0);
}

TEST(SaddleFree, AgreesWithCellSaddlesOnCellsOfEveryKind) {
  std::mt19937_64 rng(2024);
  int none = 0, some = 0;
  for (int kind = 0; kind < 6; ++kind)
    for (int n = 0; n < 12000; ++n) {
      const Cell c = random_cell(rng, kind);
      expect_agree(c);
      (tptd::cell_has_no_saddles(c) ? none : some) += 1;
    }
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(none, 5000);
  EXPECT_GT(some, 30000);
}

TEST(SaddleFree, TiesOnAFaceAreBrokenByCornerNumber) {
  // Face 4 (z = 0) holds corners 0, 1, 2, 3; (u, v) = (0,0), (1,0), (0,1), (1,1).
  Cell c;
  c.values = {1, 0, 0, 0, 5, 5, 5, 5};  // main diagonal 0-3 = (1, 0), anti 1-2 = (0, 0)
  expect_agree(c);
  c.values = {0, 0, 0, 1, 5, 5, 5, 5};  // corner 3 above: anti 1-2 lies between corners 0 and 3
  expect_agree(c);
  EXPECT_FALSE(tptd::face_saddle_inside(c, 4));
  c.values = {1, 1, 1, 0, 5, 5, 5, 5};  // anti (1, 1) after main's 1 at corner 0: separated by ties
  expect_agree(c);
  EXPECT_TRUE(tptd::face_saddle_inside(c, 4));
  c.values = {0, 0, 0, 0, 5, 5, 5, 5};  // a constant face: no saddle
  expect_agree(c);
  EXPECT_FALSE(tptd::face_saddle_inside(c, 4));
}

}  // namespace
