// The tiling test of the case (iv)/(v) constructions (two_apex_prisms.h, tets_tile_cube), exact
// since the fuzz finding FZ1 and the oracle finding F12 (docs/decomposition.md, "When a
// construction counts as tiling"): combinatorial closure plus exact orientations at the emitted
// doubles and at the exact critical-point positions, no volume tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "decomposition_builder.h"
#include "exact_cell_polynomials.h"
#include "exact_predicates.h"
#include "exact_vertex_positions.h"
#include "tptd/face_saddle.h"
#include "tptd/saddles.h"
#include "tptd/tiling_check.h"
#include "tptd/tptd.h"
#include "two_apex_prisms.h"

namespace {

using namespace tptd;
using namespace tptd::detail;

Decomposition kuhn_cube() {
  Decomposition d;
  DecompositionBuilder b(Cell{{0, 1, 2, 3, 4, 5, 6, 7}}, nullptr, d);
  b.add_kuhn_tets();
  return d;
}

TEST(TetsTileCube, AcceptsTheKuhnCube) {
  EXPECT_TRUE(tets_tile_cube(kuhn_cube(), nullptr));
}

// The old test (every tet positive, volumes summing to 1 within 1e-9) accepted this: six Kuhn tets
// plus a positive tet of six-fold volume 5e-10 overlapping them.
TEST(TetsTileCube, RejectsAnOverlapThatTheVolumeSumToleranceHid) {
  Decomposition d = kuhn_cube();
  d.vertices.push_back({VertexKind::body_saddle, 0, {0.5, 0.5, 0.5}, 0});
  d.vertices.push_back({VertexKind::body_saddle, 1, {0.5, 0.5, 0.5 + 1e-9}, 0});
  std::array<int, 4> extra{0, 1, 8, 9};
  if (signed_volume6(d.vertices[0].position, d.vertices[1].position, d.vertices[8].position,
                     d.vertices[9].position) < 0)
    std::swap(extra[2], extra[3]);
  d.tets.push_back(extra);
  double sum = 0;
  for (const auto& t : d.tets)
    sum += signed_volume6(d.vertices[t[0]].position, d.vertices[t[1]].position,
                          d.vertices[t[2]].position, d.vertices[t[3]].position);
  ASSERT_LT(std::abs(sum / 6 - 1), 1e-9);  // what the old test looked at
  EXPECT_FALSE(tets_tile_cube(d, nullptr));
}

TEST(TetsTileCube, RejectsAMissingTet) {
  Decomposition d = kuhn_cube();
  d.tets.pop_back();
  EXPECT_FALSE(tets_tile_cube(d, nullptr));
}

TEST(Orient3dSign, FilterAgreesWithTheExactSignOnNearlyCoplanarPoints) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  int zeros = 0, decided_by_rounding_wrongly = 0;
  for (int i = 0; i < 20000; ++i) {
    // On a 2^-10 grid for even i (then d below is exactly on the plane of a, b, c), random doubles
    // for odd i (d on it up to rounding).
    auto coordinate = [&] {
      return i % 2 ? u(rng) : std::ldexp(std::floor(std::ldexp(u(rng), 10)), -10);
    };
    const Point3 a{coordinate(), coordinate(), coordinate()},
        b{coordinate(), coordinate(), coordinate()}, c{coordinate(), coordinate(), coordinate()};
    const double t = u(rng), s = u(rng);
    const double tt = i % 2 ? t : std::ldexp(std::floor(std::ldexp(t, 8)), -8);
    const double ss = i % 2 ? s : std::ldexp(std::floor(std::ldexp(s, 8)), -8);
    Point3 d{};
    for (int k = 0; k < 3; ++k) d[k] = a[k] + tt * (b[k] - a[k]) + ss * (c[k] - a[k]);
    const int filtered = orient3d_sign(a, b, c, d),
              exact = orient3d_sign(a, b, c, d, /*exact_only=*/true);
    EXPECT_EQ(filtered, exact);
    zeros += exact == 0;
    const double v = signed_volume6(a, b, c, d);
    decided_by_rounding_wrongly += (v > 0 ? 1 : v < 0 ? -1 : 0) != exact;
  }
  EXPECT_GT(zeros, 0);
  EXPECT_GT(decided_by_rounding_wrongly, 0);  // the plain double determinant is not enough here
}

// F12: the body saddle is ~1e-17 inside face x = 0 at that face's saddle; its vertex is placed
// 2^-40 inside. The paper's construction (pyramid of the small body saddle over face x = 0,
// six-fold volumes ~1e-13 and below) is positive at both placements, so it is used, no fallback.
TEST(CaseV, F12BodySaddleAtAFaceSaddleUsesThePapersConstruction) {
  for (const Cell& cell : {Cell{{-0.6, -0.9, -0.8, 0, -0.7, 0.2, 0.1, -0.4}},
                           Cell{{0.2, -0.1, -0.3, 0, -0.5, 0.5, 0.9, -0.7}}}) {
    const CellSaddles s = cell_saddles(cell);
    Decomposition d;
    decompose_tptd(cell, s, d);
    EXPECT_EQ(d.decisions.tptd_case, TptdCase::v);
    EXPECT_FALSE(d.decisions.fallback);
    EXPECT_EQ(d.tets.size(), 32u);
    EXPECT_EQ(check_tiling(d, FaceSplit::tptd_face_rule, &s).problem, "");
    const ExactVertexPositions exact(cell, s, d);
    for (const auto& t : d.tets) {
      EXPECT_EQ(exact.orient(t[0], t[1], t[2], t[3]), 1);
      EXPECT_EQ(exact.orient(t[0], t[1], t[2], t[3], /*exact_only=*/true), 1);
      EXPECT_EQ(orient3d_sign(d.vertices[t[0]].position, d.vertices[t[1]].position,
                              d.vertices[t[2]].position, d.vertices[t[3]].position),
                1);
    }
  }
}

// FZ1: case (v) near ties at gaps 1e-12..1e-9; the old test accepted overlapping candidates whose
// volumes summed to 1 within 1e-9. Now every triangle is matched, so these tile.
TEST(CaseV, FZ1NearTieCellsTileWithoutOverlap) {
  const Cell cells[] = {
      {{-1, 5, 5, -7, 5, -7.00000000004335, -7, -1}},
      {{1, -2, -5, 1, -1, 0.9999999999986287, 1, -5}},
      {{-0.5156557428546886, -0.4, -0.3755444045498335, -0.5669040584212077, 0.17619556169957717,
        -1, -0.738290686564333, 0.5106858346647936}},
      {{-0.2, 0.4, -0.1, -0.7, -0.10833333333423331, -0.8083333333342333, -0.2083333333342333,
        0.6916666666657667}},
  };
  for (const Cell& cell : cells) {
    const CellSaddles s = cell_saddles(cell);
    Decomposition d;
    decompose_tptd(cell, s, d);
    EXPECT_EQ(d.decisions.tptd_case, TptdCase::v);
    EXPECT_EQ(check_tiling(d, FaceSplit::tptd_face_rule, &s).problem, "");
    EXPECT_TRUE(tets_tile_cube(d, nullptr));
  }
}

// Integer data has exactly coplanar vertex quadruples whose double positions are not coplanar
// (tied face saddles, here of 6 -6 -8 4 -7 2 5 -5): the exact-position orientation says 0 where
// the doubles give a sign, which is why tets_tile_cube checks both placements.
TEST(ExactVertexPositions, SeesExactCoplanarityThatRoundedPositionsHide) {
  const Cell cell{{6, -6, -8, 4, -7, 2, 5, -5}};
  const CellSaddles s = cell_saddles(cell);
  Decomposition d;
  decompose_tptd(cell, s, d);
  const ExactVertexPositions exact(cell, s, d);
  const int n = int(d.vertices.size());
  int hidden = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      for (int c = b + 1; c < n; ++c)
        for (int e = c + 1; e < n; ++e) {
          const int x = exact.orient(a, b, c, e);
          EXPECT_EQ(x, exact.orient(a, b, c, e, /*exact_only=*/true));
          const int y = orient3d_sign(d.vertices[a].position, d.vertices[b].position,
                                      d.vertices[c].position, d.vertices[e].position);
          hidden += x == 0 && y != 0;
        }
  EXPECT_GT(hidden, 0);
  for (const auto& t : d.tets) EXPECT_EQ(exact.orient(t[0], t[1], t[2], t[3]), 1);
}

}  // namespace

namespace {

using namespace tptd;
using namespace tptd::detail;

// F10, mixed magnitudes: the whole cell scaled to its largest value (1.9e150) flushed face z = 1's
// values -3.8e-308 and -1.98e-300 to zero, which the tie-break then counted as a face saddle
// exactly where there is none. The face's own scale and the original values decide now.
TEST(FaceSaddleF10, MixedMagnitudesDoNotUnderflowIntoTies) {
  const Cell cell{
      {1, 1, 1, 1, -3.8432054379040344e-308, 1, -1.98279042321457e-300, -1.9225542719981572e+150}};
  const FaceSaddle s = face_saddle(cell, 5);
  EXPECT_FALSE(s.inside());
  EXPECT_FALSE(s.on_boundary_by_ties);
}

TEST(FaceSaddleF10, AFaceOfTinyValuesNextToAHugeCornerKeepsItsSaddle) {
  // Face x = 0 (corners 0, 2, 4, 6) has separated diagonals at scale 1e-308; corner 7 is 1e150.
  const Cell cell{{1e-308, 1, -1e-308, 1, -1e-308, 1, 2e-308, 1e150}};
  const FaceSaddle s = face_saddle(cell, 0);
  ASSERT_TRUE(s.inside());
  EXPECT_GT(s.u, 0);
  EXPECT_LT(s.u, 1);
  EXPECT_GT(s.v, 0);
  EXPECT_LT(s.v, 1);
  EXPECT_NEAR(s.u, 0.4, 1e-12);  // u* = (g00 - g01) / d = 2e-308 / 5e-308 (g10 = f2, g01 = f4)
  EXPECT_NEAR(s.v, 0.4, 1e-12);
}

// F10: a face saddle 2e-150 from a corner made the double determinant of a cone tet over it round
// to 0, and the builder used to keep the tet inverted; it now orients every tet by the exact sign
// at the doubles. Face saddles are now placed at least 1/1024 inside their face (C1), so that cell
// no longer comes near; case (v) cells of mixed magnitudes still have tets whose double determinant
// is below the filter's bound (1e-14), here 0 (slivers between saddles placed at their insets).
TEST(BuilderF10, TetsAreOrientedByTheExactSignAtTheDoubles) {
  const Cell cells[] = {{{1, -1, -1, 1, -1, 1, 1e150, 2}},
                        {{2, 2, 0.5, 1e300, 2, -1e150, 1e150, -3}},
                        {{1e300, 0.1, -0.5, 7, 0.1, 1e300, 1e300, 1e-20}}};
  bool some_below_filter = false;
  for (const Cell& cell : cells) {
    const Decomposition d = decompose_tptd(cell);
    for (const auto& t : d.tets) {
      const Point3 &a = d.vertices[t[0]].position, &b = d.vertices[t[1]].position,
                   &c = d.vertices[t[2]].position, &e = d.vertices[t[3]].position;
      EXPECT_EQ(orient3d_sign(a, b, c, e), 1);
      some_below_filter = some_below_filter || std::abs(signed_volume6(a, b, c, e)) <= 1e-14;
    }
  }
  EXPECT_TRUE(some_below_filter);  // where the double sign is not trusted
}

// F10: scaling the cell to its largest value (1e300) flushes 2.5e-323 to zero, and the exact
// predicates then decided another cell: body saddle counted, case (iii); exactly it is (ii).
TEST(ExactScalingF10, DecisionsUseTheTrueValuesWhenScalingWouldUnderflow) {
  const Cell cell{{-1, -0.1, -2.5e-323, 1.4958769369511975e-150, 2, 1e+300, 1, -1}};
  const Cell scaled = exactly_scaled_cell(cell);
  EXPECT_EQ(scaled.values, cell.values);  // not exactly scalable: kept as is
  const Cell fine{{1e300, -1e300, 3e299, 0.5e300, 1e299, 2e300, -1e300, 1e300}};
  EXPECT_NE(exactly_scaled_cell(fine).values, fine.values);  // exactly scalable: scaled
  EXPECT_EQ(body_saddle_roots(cell).root[0] == RootPlace::inside ||
                body_saddle_roots(cell).root[1] == RootPlace::inside,
            body_saddle_roots_exact_only(cell).root[0] == RootPlace::inside ||
                body_saddle_roots_exact_only(cell).root[1] == RootPlace::inside);
  EXPECT_EQ(decompose_tptd(cell).decisions.tptd_case, TptdCase::ii);
}

}  // namespace

namespace {

using namespace tptd;
using namespace tptd::detail;

// The fast paths of ExactVertexPositions::orient (the displacement bound, the dominant-part rule of
// the filter) never change an answer: on random case (iv)/(v) cells, for the decomposition's tets
// and for random vertex quadruples, the filtered sign equals the exact one.
TEST(ExactVertexPositions, FastPathsAgreeWithTheExactOrientation) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  int cells = 0, checked = 0;
  for (int it = 0; it < 400000 && cells < 60; ++it) {
    Cell cell;
    for (double& v : cell.values) v = it % 2 ? u(rng) : std::round(u(rng) * 9);
    const CellSaddles s = cell_saddles(cell);
    if (s.face_count != 6) continue;
    ++cells;
    Decomposition d;
    decompose_tptd(cell, s, d);
    const ExactVertexPositions exact(cell, s, d);
    for (const auto& t : d.tets) {
      EXPECT_EQ(exact.orient(t[0], t[1], t[2], t[3]), exact.orient(t[0], t[1], t[2], t[3], true));
      ++checked;
    }
    const int n = int(d.vertices.size());
    std::uniform_int_distribution<int> pick(0, n - 1);
    for (int k = 0; k < 40; ++k) {
      const int a = pick(rng), b = pick(rng), c = pick(rng), e = pick(rng);
      EXPECT_EQ(exact.orient(a, b, c, e), exact.orient(a, b, c, e, true));
      ++checked;
    }
  }
  EXPECT_EQ(cells, 60);
  EXPECT_GT(checked, 3000);
}

}  // namespace
