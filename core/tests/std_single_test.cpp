// STD on single cells: a tiling of the cube with the STD face rule (ambiguous or forced faces split
// at their saddle, the others along the Kuhn diagonal), and the sign components of TPTD at w.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "tptd/cube.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace {

using namespace tptd;

// Checks the tiling and the face rule; returns false (with gtest failures) if broken.
void check_tiling(const Cell& cell, const Decomposition& d, const std::array<bool, 6>& split,
                  const std::string& what) {
  double total = 0;
  std::map<std::array<int, 3>, int> faces;
  for (const auto& t : d.tets) {
    const double v = signed_volume6(d.vertices[t[0]].position, d.vertices[t[1]].position,
                                    d.vertices[t[2]].position, d.vertices[t[3]].position) /
                     6;
    EXPECT_GT(v, 0) << what;
    total += v;
    for (int q = 0; q < 4; ++q) {
      std::array<int, 3> f{t[(q + 1) % 4], t[(q + 2) % 4], t[(q + 3) % 4]};
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  EXPECT_NEAR(total, 1.0, 1e-12) << what;
  // Expected boundary triangles from the face rule.
  std::map<std::array<int, 3>, int> expected;
  for (int f = 0; f < 6; ++f) {
    const auto q = face_corners_cyclic(f);
    if (split[f]) {
      int s = -1;
      for (std::size_t v = 0; v < d.vertices.size(); ++v)
        if (d.vertices[v].kind == VertexKind::face_saddle && d.vertices[v].index == f) s = int(v);
      ASSERT_GE(s, 0) << what << " face " << f;
      for (int i = 0; i < 4; ++i) {
        std::array<int, 3> t{q[i], q[(i + 1) % 4], s};
        std::sort(t.begin(), t.end());
        expected[t] = 1;
      }
    } else {
      for (auto t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
        std::sort(t.begin(), t.end());
        expected[t] = 1;
      }
    }
  }
  for (const auto& [f, n] : faces) {
    if (n == 2) continue;
    EXPECT_EQ(n, 1) << what;
    EXPECT_TRUE(expected.count(f)) << what << " unexpected boundary triangle";
    expected.erase(f);
  }
  EXPECT_TRUE(expected.empty()) << what << " face rule triangles missing";
  (void)cell;
}

TEST(StdSingle, RandomCellsTileTheCubeWithTheStdFaceRule) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> coin(0, 1);
  int counts[5] = {}, unmatched = 0, total = 0;
  for (int n = 0; n < 20000; ++n) {
    Cell c;
    for (double& v : c.values) v = u(rng);
    const CellSaddles s = cell_saddles(c);
    const int cls = int(classify_tptd(s.face_count, s.body.count));
    if (cls == 0) continue;
    const double w = u(rng) * 0.5;
    std::array<bool, 6> force{};
    for (int f = 0; f < 6; ++f) force[f] = n % 3 == 0 && coin(rng) && s.face[f].inside();
    Decomposition d;
    const StdResult r = decompose_std(c, s, w, d, &force);
    std::array<bool, 6> split{};
    for (int f = 0; f < 6; ++f) split[f] = face_ambiguous(c, s, f, w) || force[f];
    check_tiling(c, d, split, "cell " + std::to_string(n));
    if (::testing::Test::HasFailure()) return;
    ++counts[int(r.std_case)];
    unmatched += !r.matched;
    ++total;
  }
  std::printf("STD cases over %d random cells: i %d, ii %d, iii %d, iv %d; unmatched %d\n", total,
              counts[1], counts[2], counts[3], counts[4], unmatched);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(counts[3], 0);
  EXPECT_LE(unmatched * 100, total);
}

TEST(StdSingle, SignComponentsOfTheDecompositionMatchTptdWhenMatched) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 5000; ++n) {
    Cell c;
    for (double& v : c.values) v = u(rng);
    const CellSaddles s = cell_saddles(c);
    if (classify_tptd(s.face_count, s.body.count) == TptdCase::impossible) continue;
    Decomposition d, t;
    const double w = u(rng) * 0.3;
    const StdResult r = decompose_std(c, s, w, d);
    try {
      decompose_tptd(c, s, t);
    } catch (const std::exception&) {
      continue;
    }
    if (r.matched) {  // by the exact values the vertices stand for, as decompose_std compares
      EXPECT_EQ(sign_components(c, s, d, w), sign_components(c, s, t, w)) << n;
    }
  }
}

// Finding C4 (docs/audit.md): configuration 4.1.1 (corners 0 and 7 above w, the others below), no
// body saddle, the centre above w. The 6-fold's and the centre's pyramids join corners 0 and 7,
// which the trilinear function keeps apart; an octant's centre below w does not.
TEST(StdSingle, C4OppositeCornersWithoutBodySaddleTakeAnOctantSteinerPoint) {
  const Cell c{{0.37146544380180924, -0.22340481626947495, -3.697785493223493e-32,
                -9.860761315262648e-32, -0.000207602302591492, -0.00011746571924595324,
                -0.0013739565467858752, 0.0006100115094343135}};
  const double w = 0.00020120460342141073;
  const CellSaddles s = cell_saddles(c);
  ASSERT_EQ(s.body.count, 0);
  EXPECT_GT(trilinear_value(c, {0.5, 0.5, 0.5}), w);
  for (int k = 0; k < 8; ++k) EXPECT_EQ(c.values[k] >= w, k == 0 || k == 7) << k;
  Decomposition d, t;
  const StdResult r = decompose_std(c, s, w, d);
  decompose_tptd(c, s, t);
  EXPECT_TRUE(r.matched);
  EXPECT_EQ(r.apex_body, 2);
  const Vertex& apex = d.vertices.back();
  EXPECT_EQ(apex.kind, VertexKind::body_saddle);
  EXPECT_NE(apex.position, (Point3{0.5, 0.5, 0.5}));
  EXPECT_LT(apex.value, w);
  const SignComponents mine = sign_components(c, s, d, w), truth = sign_components(c, s, t, w);
  EXPECT_EQ(mine, truth);
  EXPECT_NE(mine.root[0], mine.root[7]);                 // two pieces
  check_tiling(c, d, std::array<bool, 6>{}, "C4 cell");  // no face is ambiguous at w
}

TEST(StdSingle, NoIsovalueIsTheSixFold) {
  Cell c{{0, 1, 2, 3, 4, 5, 6, 7}};
  const Decomposition d = decompose_std(c, NAN);
  EXPECT_EQ(d.tets.size(), 6u);
  EXPECT_EQ(d.vertices.size(), 8u);
}

}  // namespace
