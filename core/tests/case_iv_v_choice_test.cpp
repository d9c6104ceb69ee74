// Case (iv)'s diagonal and case (v)'s quad diagonals are chosen without trying constructions that
// certainly do not tile (octahedron_may_tile, two_apex_masks_that_may_tile). Those rejections must
// be certain, or the choice would differ from the plain search (try every diagonal / every mask in
// order, take the first that tiles). Checked here against that search on random, integer,
// one-digit decimal and example cells, for every plan the case (iv)/(v) code can build.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "decomposition_builder.h"
#include "exact_orientation_memo.h"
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

TEST(CaseIvDiagonal, ReferenceSignsGiveTheTetsOfAddTet) {
  int certain = 0;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    if (s.body.count != 0) continue;
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    for (int axis = 0; axis < 3; ++axis) {
      if (diamond_reference_match(b, axis) <= 0) continue;
      d.tets.clear();
      add_diamond(b, axis);
      const std::vector<std::array<int, 4>> want = d.tets;
      d.tets.clear();
      add_diamond_with_reference_signs(b, axis);
      ASSERT_EQ(d.tets, want) << "axis " << axis << " cell " << c.values[0] << ' ' << c.values[1];
      ++certain;
    }
  }
  EXPECT_GT(certain, 1000);
}

// Is vertex v of d on cube face f (by identity)?
bool on_face(const Decomposition& d, int v, int f) {
  const Vertex& x = d.vertices[v];
  if (x.kind == VertexKind::corner) return ((x.index >> face_axis(f)) & 1) == face_side(f);
  return x.kind == VertexKind::face_saddle && x.index == f;
}

// The rest of the cube after a corner set's stars, from a map of the stars' triangles: those in
// one star tet and not on a cube face (in the map's order, with that tet's fourth vertex), then
// the face triangles of the edges with no corner in the set (-1).
TEST(CaseIvCornerStars, RestIsTheStarsBoundaryCountedInAMap) {
  int checked = 0;
  std::vector<std::array<int, 3>> rest;
  std::vector<int> opposite;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    if (s.body.count != 0 || ++checked % 16 != 0) continue;
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    for (unsigned set = 0; set < 256; ++set) {
      d.tets.clear();
      add_corner_stars(b, set, rest, &opposite);
      std::map<std::array<int, 3>, std::pair<int, int>> count;  // triangle: tets, fourth vertex
      for (const auto& t : d.tets) {
        for (int skip = 0; skip < 4; ++skip) {
          std::array<int, 3> tri;
          for (int i = 0, n = 0; i < 4; ++i)
            if (i != skip) tri[n++] = t[i];
          std::sort(tri.begin(), tri.end());
          auto& e = count[tri];
          ++e.first;
          e.second = t[skip];
        }
      }
      std::vector<std::array<int, 3>> want;
      std::vector<int> want_opposite;
      for (const auto& [tri, e] : count) {
        bool on_cube_face = false;
        for (int f = 0; f < 6; ++f)
          on_cube_face = on_cube_face ||
                         (on_face(d, tri[0], f) && on_face(d, tri[1], f) && on_face(d, tri[2], f));
        if (e.first != 1 || on_cube_face) continue;
        want.push_back(tri);
        want_opposite.push_back(e.second);
      }
      for (int e = 0; e < 12; ++e) {
        const auto ends = cube_edge(e);
        if (((set >> ends[0]) & 1) || ((set >> ends[1]) & 1)) continue;
        for (int g : edge_faces(e)) {
          want.push_back({ends[0], ends[1], b.face_saddle(g)});
          want_opposite.push_back(-1);
        }
      }
      ASSERT_EQ(rest, want) << "set " << set;
      ASSERT_EQ(opposite, want_opposite) << "set " << set;
    }
  }
  EXPECT_GT(checked, 1000);
}

// The side test skips cones without a tiling test: each skip must be certain.
TEST(CaseIvCornerStars, SideTestRejectsOnlyConesThatDoNotTile) {
  int rejected = 0, kept = 0, kept_tiling = 0, checked = 0;
  std::vector<std::array<int, 3>> rest;
  std::vector<int> opposite;
  std::vector<signed char> sides, cone_signs;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    if (s.body.count != 0 || ++checked % 8 != 0) continue;
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    for (unsigned set = 0; set < 256; set += 5) {
      d.tets.clear();
      add_corner_stars(b, set, rest, &opposite);
      star_sides(b, rest, opposite, sides);
      const std::vector<std::array<int, 4>> stars = d.tets;
      for (int r = 0; r < 14; ++r) {
        const int apex = r < 6 ? b.face_saddle(r) : r - 6;
        if (r >= 6 && ((set >> apex) & 1)) continue;
        d.tets = stars;
        cone_rest(b, rest, apex);
        const bool tiles = tets_tile_cube(d, b.exact_positions());
        const bool may_tile = cone_sides_may_tile(b, rest, opposite, apex);
        ASSERT_EQ(cone_sides_may_tile(b, rest, opposite, sides, apex, cone_signs), may_tile);
        if (!may_tile) {
          EXPECT_FALSE(tiles) << "set " << set << " apex " << apex;
          ++rejected;
        } else {
          ++kept;
          kept_tiling += tiles;
          // The signs the side test found give cone_rest's tets.
          const std::vector<std::array<int, 4>> want = d.tets;
          d.tets = stars;
          cone_rest_with_signs(b, rest, apex, cone_signs);
          ASSERT_EQ(d.tets, want) << "set " << set << " apex " << apex;
        }
      }
    }
  }
  EXPECT_GT(rejected, 10000);
  EXPECT_GT(kept_tiling, 1000);
  EXPECT_GE(kept, kept_tiling);
}

// The memo's orientation of every ordering of a quadruple is ExactVertexPositions'.
TEST(ExactOrientationMemo, EqualsTheExactOrientationInEveryVertexOrder) {
  std::mt19937_64 rng(8);
  int checked = 0, zero = 0;
  for (const Cell& c : cells()) {
    if (++checked % 20 != 0) continue;
    const CellSaddles s = cell_saddles(c);
    Decomposition d;
    DecompositionBuilder b(c, &s, d);
    const ExactVertexPositions& exact = *b.exact_positions();
    ExactOrientationMemo memo(exact);
    const int n = int(b.vertex_count());
    for (int k = 0; k < 40; ++k) {
      std::array<int, 4> q;
      for (int& v : q) v = int(rng() % n);
      if (q[0] == q[1] || q[0] == q[2] || q[0] == q[3] || q[1] == q[2] || q[1] == q[3] ||
          q[2] == q[3])
        continue;
      std::sort(q.begin(), q.end());
      do {
        const int want = exact.orient(q[0], q[1], q[2], q[3]);
        ASSERT_EQ(memo.orient(q[0], q[1], q[2], q[3]), want);
        zero += want == 0;
      } while (std::next_permutation(q.begin(), q.end()));
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(zero, 0);  // coplanar quadruples (four corners of a face, integer cells) too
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

namespace {

using namespace tptd;
using namespace tptd::detail;

// Case (iv)'s fallback as a plain search over its first two families (face-saddle cones, then
// corner stars with every apex), every candidate built and tested in full: the tets of the first
// that tiles with the reference's topology, or false if neither family has one.
bool plain_fallback_search(const Cell& c, const CellSaddles& s,
                           std::vector<std::array<int, 4>>* tets) {
  Decomposition d;
  DecompositionBuilder b(c, &s, d);
  int order[6];
  faces_by_saddle_value(c, s, order);
  auto joins_extremes = [&](int a) {
    auto is_pair = [&](int x, int y) { return (x ^ 1) == y && x / 2 == a; };
    return is_pair(order[0], order[1]) || is_pair(order[4], order[5]);
  };
  int first_axis = 0;
  while (first_axis < 2 && joins_extremes(first_axis)) ++first_axis;
  if (joins_extremes(first_axis)) first_axis = 0;
  add_diamond(b, first_axis);
  const ThresholdTopology reference = b.threshold_topology();
  for (int r : {2, 3, 1, 4, 0, 5}) {
    d.tets.clear();
    b.cone_from_face_saddle(order[r]);
    if (b.threshold_topology_equals(reference)) {
      *tets = d.tets;
      return true;
    }
  }
  std::vector<std::array<int, 3>> rest;
  for (int size = 0; size <= 8; ++size) {
    for (unsigned set = 0; set < 256; ++set) {
      if (__builtin_popcount(set) != size) continue;
      for (int r = 0; r < 14; ++r) {
        static constexpr int kRankOrder[6] = {2, 3, 1, 4, 0, 5};
        const int apex = r < 6 ? b.face_saddle(order[kRankOrder[r]]) : r - 6;
        if (r >= 6 && ((set >> apex) & 1)) continue;
        d.tets.clear();
        add_corner_stars(b, set, rest);
        cone_rest(b, rest, apex);
        if (tets_tile_cube(d, b.exact_positions()) && b.threshold_topology_equals(reference)) {
          *tets = d.tets;
          return true;
        }
      }
    }
  }
  return false;
}

TEST(CaseIvFallback, ChoiceEqualsThePlainSearch) {
  int fallbacks = 0, compared = 0, stars = 0;
  for (const Cell& c : cells()) {
    const CellSaddles s = cell_saddles(c);
    if (s.body.count != 0) continue;
    Decomposition got;
    DecompositionBuilder b(c, &s, got);
    tptd_case_iv_diamond(s, b);
    if (!got.decisions.fallback) continue;
    ++fallbacks;
    std::vector<std::array<int, 4>> want;
    if (!plain_fallback_search(c, s, &want)) continue;  // a later family decided
    ASSERT_EQ(got.tets, want) << "cell " << c.values[0] << ' ' << c.values[1] << ' ' << c.values[2]
                              << ' ' << c.values[3];
    ++compared;
    stars += got.decisions.apex_face < 0 || got.tets.size() != 20;
  }
  EXPECT_GT(fallbacks, 1000);
  EXPECT_GT(compared, fallbacks * 9 / 10);
  EXPECT_GT(stars, 300);  // the corner-star family decides many of them
}

}  // namespace
