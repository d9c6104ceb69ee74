// cell_pieces.h: Z/2 homology of small complexes with known topology, and the cell-by-cell
// comparison on one- and two-cell grids whose trilinear pieces are derived by hand.
#include "tptd/verify/cell_pieces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tptd/five_fold.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

TEST(Z2Betti, PointsEdgesAndCycles) {
  EXPECT_EQ(z2_betti({{0}, {1}, {1, 1}}), (Betti{2, 0, 0}));
  EXPECT_EQ(z2_betti({{0, 1}, {1, 2}, {2, 0}}), (Betti{1, 1, 0}));  // a triangle's boundary
  EXPECT_EQ(z2_betti({{0, 1, 2}}), (Betti{1, 0, 0}));               // a filled triangle
}

TEST(Z2Betti, SphereBallAndTorus) {
  // The boundary of a tet: a sphere. The tet itself: a ball.
  EXPECT_EQ(z2_betti({{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}), (Betti{1, 0, 1}));
  EXPECT_EQ(z2_betti({{0, 1, 2, 3}}), (Betti{1, 0, 0}));
  // The 7-vertex torus (Moebius, Csaszar): triangles {i, i+1, i+3} and {i, i+2, i+3} mod 7.
  std::vector<std::vector<std::size_t>> torus;
  for (std::size_t i = 0; i < 7; ++i) {
    torus.push_back({i, (i + 1) % 7, (i + 3) % 7});
    torus.push_back({i, (i + 2) % 7, (i + 3) % 7});
  }
  EXPECT_EQ(z2_betti(torus), (Betti{1, 2, 1}));
  // Two tets sharing only an edge (non-manifold, contractible), a degenerate tet (a triangle).
  EXPECT_EQ(z2_betti({{0, 1, 2, 3}, {0, 1, 4, 5}}), (Betti{1, 0, 0}));
  EXPECT_EQ(z2_betti({{0, 1, 2, 2}, {5}}), (Betti{2, 0, 0}));
}

Grid cell_grid(const std::array<double, 8>& v) {
  Grid g;
  g.dims = {2, 2, 2};
  g.values.assign(v.begin(), v.end());
  return g;
}

// Corner k of the unit cube.
Point3 corner(int k) {
  return {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)};
}
Point3 mid(int a, int b) {
  const Point3 p = corner(a), q = corner(b);
  return {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2};
}

TriMesh triangles(const std::vector<std::array<Point3, 3>>& tris) {
  TriMesh m;
  for (const auto& t : tris) {
    for (const Point3& p : t) m.points.push_back(p);
    const auto n = std::uint32_t(m.points.size());
    m.triangles.push_back({n - 3, n - 2, n - 1});
  }
  return m;
}

// Corner 0 alone above w = 0: S n C is one disk around corner 0.
TEST(CellPieces, OneCornerCellTakesOneTriangleAndRejectsTwo) {
  const Grid g = cell_grid({1, -1, -1, -1, -1, -1, -1, -1});
  const TriMesh good = triangles({{mid(0, 1), mid(0, 2), mid(0, 4)}});
  const CellPieces ok = compare_cell_pieces(g, parse_rational("0"), good);
  ASSERT_TRUE(ok.message.empty()) << ok.message;
  EXPECT_EQ(ok.cells_compared, 1u);
  EXPECT_EQ(ok.cells_wrong, 0u);
  // A second, disjoint triangle near corner 7: two components where the trilinear piece has one.
  const Point3 a{1, 1, 0.5}, b{1, 0.5, 1}, c{0.5, 1, 1};
  const TriMesh bad = triangles({{mid(0, 1), mid(0, 2), mid(0, 4)}, {a, b, c}});
  const CellPieces wrong = compare_cell_pieces(g, parse_rational("0"), bad);
  EXPECT_EQ(wrong.cells_wrong, 1u);
  ASSERT_EQ(wrong.first.size(), 1u);
  EXPECT_EQ(wrong.first[0].trilinear, (Betti{1, 0, 0}));
  EXPECT_EQ(wrong.first[0].mesh, (Betti{2, 0, 0}));
  EXPECT_FALSE(wrong.first[0].configuration.empty());
}

// A zero-area triangle (two of its points at the same coordinates) next to the right disk: the
// Betti numbers agree, the cell is listed as degenerate, not as wrong.
TEST(CellPieces, DegenerateTriangleIsListedNotWrong) {
  const Grid g = cell_grid({1, -1, -1, -1, -1, -1, -1, -1});
  const TriMesh m =
      triangles({{mid(0, 1), mid(0, 2), mid(0, 4)}, {mid(0, 1), mid(0, 2), mid(0, 2)}});
  const CellPieces r = compare_cell_pieces(g, parse_rational("0"), m);
  EXPECT_EQ(r.cells_wrong, 0u);
  EXPECT_EQ(r.cells_degenerate, 1u);
  ASSERT_EQ(r.first.size(), 1u);
  EXPECT_EQ(r.first[0].degenerate_elements, 1u);
  EXPECT_EQ(r.first[0].mesh, (Betti{1, 0, 0}));
}

// Face z = 0 has corners 0, 3 (a diagonal) at 3 and 1, 2 at -1: bilinear saddle value
// (g00 g11 - g10 g01) / (g00 + g11 - g10 - g01) = (9 - 1) / 8 = 1; the face z = 1 is far below.
// At w = 1/2 < 1 the corners 0 and 3 are joined through the face (MC33 3.2: S n C one piece); at
// w = 2 > 1 they are not (3.1: two disks).
TEST(CellPieces, FaceSaddleDecidesOneOrTwoPieces) {
  const Grid g = cell_grid({3, -1, -1, 3, -5, -6, -6, -9});
  // The two-disk piece (3.1): a triangle at each of the corners 0 and 3.
  const TriMesh two =
      triangles({{mid(0, 1), mid(0, 2), mid(0, 4)}, {mid(3, 1), mid(3, 2), mid(3, 7)}});
  const CellPieces at_2 = compare_cell_pieces(g, parse_rational("2"), two);
  EXPECT_EQ(at_2.cells_wrong, 0u);
  const CellPieces at_half = compare_cell_pieces(g, parse_rational("1/2"), two);
  EXPECT_EQ(at_half.cells_wrong, 1u);
  ASSERT_EQ(at_half.first.size(), 1u);
  EXPECT_EQ(at_half.first[0].trilinear.b0, 1);
  EXPECT_EQ(at_half.first[0].mesh.b0, 2);
}

// Two cells along x; a triangle from the first cell's interior into the second straddles: both
// cells are skipped and the triangle counted, nothing is called wrong.
TEST(CellPieces, StraddlingTriangleSkipsTheCellsItMeets) {
  Grid g;
  g.dims = {3, 2, 2};
  g.values = {1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
  const TriMesh m = triangles({{Point3{0.5, 0, 0}, Point3{1.5, 0.2, 0}, Point3{0, 0.5, 0.5}}});
  const CellPieces r = compare_cell_pieces(g, parse_rational("0"), m);
  EXPECT_EQ(r.straddling_elements, 1u);
  EXPECT_EQ(r.cells_skipped, 2u);
  EXPECT_EQ(r.cells_compared, 0u);
  EXPECT_EQ(r.cells_wrong, 0u);
}

// World coordinates: origin and spacing map back to the cell.
TEST(CellPieces, WorldFrameUsesOriginAndSpacing) {
  Grid g = cell_grid({1, -1, -1, -1, -1, -1, -1, -1});
  g.origin = {10, 20, 30};
  g.spacing = {2, 4, 8};
  TriMesh m = triangles({{mid(0, 1), mid(0, 2), mid(0, 4)}});
  for (Point3& p : m.points)
    for (int a = 0; a < 3; ++a) p[a] = g.origin[a] + g.spacing[a] * p[a];
  const CellPieces r = compare_cell_pieces(g, parse_rational("0"), m);
  EXPECT_EQ(r.cells_compared, 1u);
  EXPECT_EQ(r.straddling_elements, 0u);
  EXPECT_EQ(r.cells_wrong, 0u);
  CellPiecesOptions index;
  index.frame = MeshFrame::index;
  EXPECT_EQ(compare_cell_pieces(g, parse_rational("0"), m, index).elements_outside, 1u);
}

TetMesh tets_of(const Decomposition& d, bool drop_middle) {
  TetMesh m;
  for (const auto& v : d.vertices) m.points.push_back(v.position);
  for (const auto& t : d.tets) {
    std::array<std::uint32_t, 4> q;
    for (int k = 0; k < 4; ++k) q[k] = std::uint32_t(t[k]);
    m.tets.push_back(q);
  }
  if (drop_middle) {
    // the middle tet is the one of volume 1/3 (the corner tets have 1/6)
    for (std::size_t i = 0; i < m.tets.size(); ++i) {
      const auto& t = m.tets[i];
      const double v =
          std::abs(signed_volume6(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
      if (v > 1.5) {
        m.tets.erase(m.tets.begin() + std::ptrdiff_t(i));
        break;
      }
    }
  }
  return m;
}

// Every corner inside [A, B]: I n C is the whole cell, a ball. The 5-fold's five tets are a ball;
// without its middle tet the four corner tets enclose it: a sphere (1, 0, 1), wrong.
TEST(CellPieces, IntervalCellInsideIsABall) {
  const Cell c{{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}};
  const Grid g = cell_grid(c.values);
  const Decomposition d = decompose_five_fold(c);
  ASSERT_EQ(d.tets.size(), 5u);
  const CellPieces ok =
      compare_cell_pieces(g, parse_rational("0"), parse_rational("1"), tets_of(d, false));
  EXPECT_EQ(ok.cells_compared, 1u);
  EXPECT_EQ(ok.cells_wrong, 0u);
  const TetMesh hollow = tets_of(d, true);
  ASSERT_EQ(hollow.tets.size(), 4u);
  const CellPieces bad = compare_cell_pieces(g, parse_rational("0"), parse_rational("1"), hollow);
  ASSERT_EQ(bad.cells_wrong, 1u);
  EXPECT_EQ(bad.first[0].trilinear, (Betti{1, 0, 0}));
  EXPECT_EQ(bad.first[0].mesh, (Betti{1, 0, 1}));
}

// Corners all below A: I n C is empty; any tet there is wrong. Bad input is reported.
TEST(CellPieces, EmptyTrilinearPieceAndBadInput) {
  const Cell c{{0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}};
  const Grid g = cell_grid(c.values);
  const TetMesh m = tets_of(decompose_five_fold(c), false);
  const CellPieces r = compare_cell_pieces(g, parse_rational("2"), parse_rational("3"), m);
  ASSERT_EQ(r.cells_wrong, 1u);
  EXPECT_EQ(r.first[0].trilinear, (Betti{0, 0, 0}));
  EXPECT_EQ(r.first[0].mesh, (Betti{1, 0, 0}));
  TetMesh broken = m;
  broken.tets[0][0] = 99;
  EXPECT_FALSE(
      compare_cell_pieces(g, parse_rational("0"), parse_rational("1"), broken).message.empty());
  EXPECT_FALSE(compare_cell_pieces(g, parse_rational("1"), parse_rational("0"), m).message.empty());
}

}  // namespace
