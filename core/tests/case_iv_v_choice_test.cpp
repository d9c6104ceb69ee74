// Case (iv)'s diagonal and case (v)'s quad diagonals are chosen without trying constructions that
// certainly do not tile (octahedron_may_tile, two_apex_masks_that_may_tile). Those rejections must
// be certain, or the choice would differ from the plain search (try every diagonal / every mask in
// order, take the first that tiles). Checked here against that search on random, integer,
// one-digit decimal and example cells, for every plan the case (iv)/(v) code can build.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "decomposition_builder.h"
#include "tptd/cube.h"
#include "tptd/example_cells.h"
#include "tptd/saddles.h"
#include "tptd/tptd.h"
#include "tptd_cases.h"
#include "two_apex_prisms.h"

namespace {

using namespace tptd;
using namespace tptd::detail;

// Uniform doubles, integers in [-9, 9] (ties) and one-digit decimals (inexact in binary), with
// s_f = 6, plus the example cells and the cells docs/decomposition.md names.
std::vector<Cell> six_face_saddle_cells() {
  std::vector<Cell> cells;
  for (const auto& e : example_cells()) cells.push_back(e.cell);
  for (Cell c :
       {Cell{{2, -6, -8, 6, -2, -1, 9, -3}}, Cell{{1, 5, 5, -7, 5, -7, -7, -1}},
        Cell{{-6.2, -1.8, -5.5, -5.6, -1.6, -3, -9.5, 8.4}}, Cell{{-1, -6, -7, 0, -4, -1, 9, -2}},
        Cell{{-0.6, -0.9, -0.8, 0, -0.7, 0.2, 0.1, -0.4}}})
    cells.push_back(c);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> digit(-9, 9);
  for (int dist = 0; dist < 3; ++dist) {
    for (int i = 0; i < 60000; ++i) {
      Cell c;
      for (double& v : c.values)
        v = dist == 0 ? u(rng) : dist == 1 ? digit(rng) : digit(rng) / 10.0;
      cells.push_back(c);
    }
  }
  std::vector<Cell> out;
  for (const Cell& c : cells)
    if (cell_saddles(c).face_count == 6) out.push_back(c);
  return out;
}

const std::vector<Cell>& cells() {
  static const std::vector<Cell> all = six_face_saddle_cells();
  return all;
}

// The plain search: the first mask whose construction tiles, or -1.
int first_tiling_mask_by_search(TwoApexPlan p, DecompositionBuilder& b) {
  for (unsigned m = 0; m < 16; ++m) {
    p.free_mask = m;
    b.result().tets.clear();
    build_two_apex_prisms(p, b);
    if (tets_tile_cube(b.result(), b.exact_positions())) return int(m);
  }
  return -1;
}

TEST(CaseIvDiagonal, ReferenceMatchDecidesTheTilingTestAsTheFullTest) {
  int rejected = 0, certain = 0, tiling = 0, unsure = 0;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    if (s.body.count != 0) continue;
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    for (int axis = 0; axis < 3; ++axis) {
      d.tets.clear();
      add_diamond(b, axis);
      const bool tiles = tets_tile_cube(d, b.exact_positions());
      const int match = diamond_reference_match(b, axis);
      if (match < 0) {
        EXPECT_FALSE(tiles) << "axis " << axis << " cell " << c.values[0] << ' ' << c.values[1];
      } else if (match > 0) {
        EXPECT_EQ(tiles, tets_positive_at_exact_positions(d, *b.exact_positions()));
      }
      rejected += match < 0;
      certain += match > 0;
      unsure += match == 0;
      tiling += tiles;
    }
  }
  // Not vacuous: both outcomes occur, and the cheap answer decides nearly every diamond.
  EXPECT_GT(tiling, 1000);
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(certain, 1000);
  EXPECT_GT(rejected + certain, 20 * unsure);
}

// The corner-star fallback skips corner apexes whose cone has a flat tet without a tiling test.
TEST(CaseIvCornerStars, FlatCornerConesDoNotTile) {
  int flat = 0, checked = 0;
  std::vector<std::array<int, 3>> rest;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    if (s.body.count != 0 || ++checked % 8 != 0) continue;  // every 8th case (iv) cell
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    for (unsigned set = 0; set < 256; set += 7) {
      d.tets.clear();
      add_corner_stars(b, set, rest);
      const std::vector<std::array<int, 4>> stars = d.tets;
      for (int apex = 0; apex < 8; ++apex) {
        if ((set >> apex) & 1 || !corner_cone_is_flat(b, rest, apex)) continue;
        d.tets = stars;
        cone_rest(b, rest, apex);
        EXPECT_FALSE(tets_tile_cube(d, b.exact_positions())) << "set " << set << " apex " << apex;
        ++flat;
      }
    }
  }
  EXPECT_GT(flat, 1000);
}

TEST(CaseVQuadDiagonals, FirstTilingMaskEqualsThePlainSearch) {
  std::mt19937_64 rng(3);
  int plans = 0, tiled = 0, pruned_masks = 0;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    const int k = int(rng() % 8);
    for (int f = 0; f < 6; ++f) {
      const int fb = opposite_face(f);
      std::vector<TwoApexPlan> variants;
      TwoApexPlan p;
      p.small_face = f;
      if (s.body.count == 2) {
        p.apex_small = b.body_saddle(0), p.apex_big = b.body_saddle(1);
        variants.push_back(p);
      } else if (s.body.count == 1) {
        p.apex_small = b.body_saddle(0), p.apex_big = b.face_saddle(fb), p.big_collapsed = true;
        variants.push_back(p);
        p = TwoApexPlan{};
        p.small_face = f;
        p.apex_small = b.face_saddle(f), p.apex_big = b.body_saddle(0), p.small_collapsed = true;
        variants.push_back(p);
      } else {
        p.apex_small = b.face_saddle(f), p.apex_big = b.face_saddle(fb);
        p.small_collapsed = p.big_collapsed = true;
        variants.push_back(p);
      }
      for (TwoApexPlan v : variants) {
        for (int corners = 0; corners < 2; ++corners) {
          v.small_corner = corners ? k : -1;
          v.big_corner = corners ? 7 - k : -1;
          const int want = first_tiling_mask_by_search(v, b);
          const std::vector<std::array<int, 4>> want_tets = d.tets;
          const int got = build_first_tiling_two_apex_prisms(v, b);
          ASSERT_EQ(got, want) << "face " << f << " cell " << c.values[0] << ' ' << c.values[1]
                               << ' ' << c.values[2] << ' ' << c.values[3];
          if (want >= 0) {
            EXPECT_EQ(d.tets, want_tets);
          }
          ++plans;
          tiled += want >= 0;
          pruned_masks += 16 - __builtin_popcount(two_apex_masks_that_may_tile(v, b));
        }
      }
    }
  }
  EXPECT_GT(tiled, 1000);
  EXPECT_GT(plans - tiled, 1000);
  EXPECT_GT(pruned_masks, plans);
}

}  // namespace
