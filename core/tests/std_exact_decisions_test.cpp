// STD and CTD decide single-isovalue questions exactly (finding FZ2, docs/fuzzing.md): a vertex's
// side of the isovalue is that of the exact number it stands for, not of its rounded double value.
// The cells are the fuzz corpus entries of FZ2 (and two F10 cells fixed along the way); the
// expected topologies are the oracle's (the corpus replay checks them with the certificate).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "exact_arithmetic.h"
#include "tptd/cube.h"
#include "tptd/exact_vertex_signs.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace {

using namespace tptd;

int vertex_of(const Decomposition& d, VertexKind kind, int index) {
  for (size_t v = 0; v < d.vertices.size(); ++v)
    if (d.vertices[v].kind == kind && d.vertices[v].index == index) return int(v);
  return -1;
}

// std-378f9f32: face 2's saddle value is (40 - 7e) / (20 - e) with e = 2^-50 (corner 4 is 7 - e),
// 1e-32 below w = 2 - 2^-52 (the next level up is face 4's saddle value 2), but F at its
// rounded position is w itself in double.
// The double signs made the apex at face 4's saddle look like TPTD's sign components.
TEST(StdExactDecisions, AFaceSaddleRoundedOntoTheIsovalueIsBelowItExactly) {
  const Cell c{{-3, 7, 7, -3, 6.999999999999999, -3, -5, -1}};
  const double w = 1.9999999999999998;
  const CellSaddles s = cell_saddles(c);
  Decomposition d;
  const StdResult r = decompose_std(c, s, w, d);
  ASSERT_TRUE(r.matched);
  const int v2 = vertex_of(d, VertexKind::face_saddle, 2);
  ASSERT_GE(v2, 0);
  const auto sign = detail::vertex_value_signs(c, s, d, w);
  EXPECT_GE(d.vertices[size_t(v2)].value, w) << "the double value (the reason for FZ2)";
  EXPECT_EQ(sign[size_t(v2)], -1);
  EXPECT_EQ(detail::face_saddle_value_sign(c, 2, w), -1);
  EXPECT_EQ(detail::face_saddle_value_sign(c, 4, w), 1);
  EXPECT_EQ(detail::face_saddle_value_sign(c, 4, 2.0), 0);  // (-3)(-3) - 7 * 7 = -40, d = -20
  Decomposition truth;
  decompose_tptd(c, s, truth);
  EXPECT_EQ(sign_components(c, s, d, w), sign_components(c, s, truth, w));
  // The apex the double signs took (face 4) has other exact sign components.
  EXPECT_NE(r.apex_face, 4);
}

// Every FZ2 STD cell: the STD decomposition has TPTD's exact sign components at w.
TEST(StdExactDecisions, TheFz2CellsMatchTptdsExactSignComponents) {
  struct Item {
    Cell cell;
    double w;
  };
  const Item items[] = {
      {{{-3, 7, 7, -3, 6.999999999999999, -3, -5, -1}}, 1.9999999999999998},  // std-378f9f32
      {{{-3, 7, 7, -3, 6.999999999999998, -2.999999999999999, -8, 1}},
       1.9999999999999998},  // std-83391037
      {{{0.47111411621936283, 0.42407555655218604, 0.37921632169753705, 0.725873919522849, -1, 0.1,
         0.8177608714844122, -0.7143350420094263}},
       0.46013422777333624},  // std-2e6be6e9
  };
  for (const auto& it : items) {
    const CellSaddles s = cell_saddles(it.cell);
    Decomposition d, truth;
    const StdResult r = decompose_std(it.cell, s, it.w, d);
    decompose_tptd(it.cell, s, truth);
    EXPECT_TRUE(r.matched) << it.w;
    EXPECT_EQ(sign_components(it.cell, s, d, it.w), sign_components(it.cell, s, truth, it.w))
        << it.w;
  }
}

// The filter and the exact path agree, also at isovalues on or one ulp next to the rounded saddle
// values (where the filter must give way to the exact path), on cells with short decimals.
TEST(StdExactDecisions, VertexSignsOfTheFilterEqualTheExactOnes) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> digit(-9, 9);
  int undecided_by_double = 0, checked = 0;
  for (int n = 0; n < 3000; ++n) {
    Cell c;
    for (double& v : c.values) v = digit(rng) / 10.0 + (n % 3 == 0 ? 1e-16 * digit(rng) : 0.0);
    const CellSaddles s = cell_saddles(c);
    if (classify_tptd(s.face_count, s.body.count) == TptdCase::impossible) continue;
    Decomposition d;
    try {
      decompose_tptd(c, s, d);
    } catch (const std::exception&) {
      continue;
    }
    for (const Vertex& v : d.vertices) {
      if (v.kind == VertexKind::corner) continue;
      for (double w :
           {v.value, std::nextafter(v.value, INFINITY), std::nextafter(v.value, -INFINITY)}) {
        const auto a = detail::vertex_value_signs(c, s, d, w);
        const auto b = detail::vertex_value_signs(c, s, d, w, -1, /*exact_only=*/true);
        ASSERT_EQ(a, b) << n;
        for (size_t k = 0; k < d.vertices.size(); ++k) {
          const double x = d.vertices[k].value;
          undecided_by_double += (x > w ? 1 : x < w ? -1 : 0) != b[k];
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(undecided_by_double, 0)
      << "no isovalue where the double values would have decided wrongly";
}

// Extreme cells: the filter's scaled cell is not exact (1e-300 next to DBL_MAX underflows when
// scaled by 2^-1024), so the exact path decides; w far outside the cell's scale.
TEST(StdExactDecisions, ExtremeCellsAreDecidedOnTheUnscaledValues) {
  const Cell c{{1, -1, 2, 1.6197048700677688e-300, -1, 1.7976931348623157e+308, -2, -1e-300}};
  for (int f = 0; f < 6; ++f)
    for (double w : {0.0, 1e-300, -1e-300, 1e308, -1e308, double(INFINITY), -double(INFINITY)})
      EXPECT_EQ(detail::face_saddle_value_sign(c, f, w),
                detail::face_saddle_value_sign(c, f, w, true))
          << f << " " << w;
  EXPECT_EQ(detail::face_saddle_value_sign(c, 0, INFINITY), -1);
  EXPECT_EQ(detail::face_saddle_value_sign(c, 0, -INFINITY), 1);
}

// Exact orientation of the tets at their double positions (Dyadic arithmetic: no underflow).
int exact_orientation(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  using detail::Dyadic;
  Dyadic m[3][3];
  for (int i = 0; i < 3; ++i) {
    m[0][i] = Dyadic(b[i]) - Dyadic(a[i]);
    m[1][i] = Dyadic(c[i]) - Dyadic(a[i]);
    m[2][i] = Dyadic(d[i]) - Dyadic(a[i]);
  }
  const Dyadic det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return det.sign();
}

// std-88de4eba (F10): face saddles 1e-300 from an edge, the body saddle 2^-40 from two faces; the
// pyramids from the body saddle are slivers whose double volumes underflow. STD's cones are
// oriented combinatorially, so every tet is positive exactly and interior triangles pair up with
// opposite orientations.
TEST(StdExactDecisions, SliverConesAreOrientedPositivelyExactly) {
  const Cell c{{2, 1, 1, -1.1055902196198635e+300, 0.1, -2, -1, 1.1055902196198635e+300}};
  const CellSaddles s = cell_saddles(c);
  Decomposition d;
  const StdResult r = decompose_std(c, s, 0.5, d);
  EXPECT_TRUE(r.matched);
  EXPECT_EQ(r.std_case, StdCase::iii);
  std::map<std::array<int, 3>, std::vector<int>> tris;  // sorted triangle -> parities
  for (const auto& t : d.tets) {
    EXPECT_EQ(exact_orientation(d.vertices[t[0]].position, d.vertices[t[1]].position,
                                d.vertices[t[2]].position, d.vertices[t[3]].position),
              1);
    const int a = t[0], b = t[1], cc = t[2], e = t[3];
    for (std::array<int, 3> f : {std::array<int, 3>{b, cc, e}, {a, e, cc}, {a, b, e}, {a, cc, b}}) {
      const int inv = (f[0] > f[1]) + (f[0] > f[2]) + (f[1] > f[2]);
      std::sort(f.begin(), f.end());
      tris[f].push_back(inv % 2 ? -1 : 1);
    }
  }
  for (const auto& [f, p] : tris) {
    ASSERT_LE(p.size(), 2u);
    if (p.size() == 2) {
      EXPECT_NE(p[0], p[1]);
    }
  }
}

}  // namespace
