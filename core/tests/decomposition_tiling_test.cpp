// Every scheme tiles the cube: positive tets, volumes summing to 1, faces split as prescribed,
// interior triangles shared by exactly two tets. Hand-built cells cover every TPTD case and every
// (s_f, s_b) combination that occurs; 100,000 seeded random cells cover the rest.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "tptd/cube.h"
#include "tptd/example_cells.h"

#include "tptd/five_fold.h"
#include "tptd/six_fold.h"
#include "tptd/tiling_check.h"
#include "tptd/tptd.h"

namespace {

using tptd::Cell;
using tptd::FaceSplit;

// Saddle counts computed here independently of core: a face has a saddle iff its two diagonals are
// separated (both values of one above both of the other), equal values being ordered by corner
// number (the documented tie-break); body saddles by Newton's method on the gradient from a grid of
// starting points.
int independent_face_saddle_count(const Cell& c) {
  auto above = [&](int a, int b) {  // corner a above corner b, ties by corner number
    return c.values[a] > c.values[b] || (c.values[a] == c.values[b] && a > b);
  };
  int n = 0;
  for (int f = 0; f < 6; ++f) {
    const auto q = tptd::face_corners_cyclic(f);  // diagonals q0-q2 and q1-q3
    const bool main_above =
        above(q[0], q[1]) && above(q[0], q[3]) && above(q[2], q[1]) && above(q[2], q[3]);
    const bool main_below =
        above(q[1], q[0]) && above(q[3], q[0]) && above(q[1], q[2]) && above(q[3], q[2]);
    if (main_above || main_below) ++n;
  }
  return n;
}

int independent_body_saddle_count(const Cell& c) {
  const auto& f = c.values;
  auto grad_hess = [&](const std::array<double, 3>& p, double g[3], double H[3][3]) {
    // F = sum f_k prod_i w_i(k); derivatives written out from the corner form.
    for (int i = 0; i < 3; ++i) {
      g[i] = 0;
      for (int j = 0; j < 3; ++j) H[i][j] = 0;
    }
    for (int k = 0; k < 8; ++k) {
      double w[3], dw[3];
      for (int i = 0; i < 3; ++i) {
        const bool one = (k >> i) & 1;
        w[i] = one ? p[i] : 1 - p[i];
        dw[i] = one ? 1 : -1;
      }
      for (int i = 0; i < 3; ++i) {
        double t = f[k] * dw[i];
        for (int j = 0; j < 3; ++j)
          if (j != i) t *= w[j];
        g[i] += t;
        for (int j = 0; j < 3; ++j) {
          if (j == i) continue;
          const int l = 3 - i - j;
          H[i][j] += f[k] * dw[i] * dw[j] * w[l];
        }
      }
    }
  };
  std::vector<std::array<double, 3>> found;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int d = 0; d < 5; ++d) {
        std::array<double, 3> p{0.1 + 0.2 * a, 0.1 + 0.2 * b, 0.1 + 0.2 * d};
        for (int it = 0; it < 60; ++it) {
          double g[3], H[3][3];
          grad_hess(p, g, H);
          const double det = H[0][0] * (H[1][1] * H[2][2] - H[1][2] * H[2][1]) -
                             H[0][1] * (H[1][0] * H[2][2] - H[1][2] * H[2][0]) +
                             H[0][2] * (H[1][0] * H[2][1] - H[1][1] * H[2][0]);
          if (det == 0) break;
          double step[3];
          for (int col = 0; col < 3; ++col) {
            double M[3][3];
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) M[i][j] = j == col ? g[i] : H[i][j];
            step[col] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                         M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                         M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
                        det;
          }
          for (int i = 0; i < 3; ++i) p[i] -= step[i];
        }
        double g[3], H[3][3];
        grad_hess(p, g, H);
        if (std::abs(g[0]) + std::abs(g[1]) + std::abs(g[2]) > 1e-9) continue;
        bool inside = true;
        for (double x : p) inside = inside && x > 1e-6 && x < 1 - 1e-6;
        if (!inside) continue;
        bool dup = false;
        for (const auto& q : found)
          dup = dup || std::abs(q[0] - p[0]) + std::abs(q[1] - p[1]) + std::abs(q[2] - p[2]) < 1e-6;
        if (!dup) found.push_back(p);
      }
  return int(found.size());
}

// Expected tet counts from the counts alone: a pyramid over a face has 4 tets if the face has a
// saddle, else 2. (ii): 5 pyramids, the missing face has a saddle: 2 s_f + 8. (iii): 2 s_f + 12.
// (iv): 24. (v): 32 with two body saddles, 28 with one (one pyramid collapsed).
std::size_t expected_tptd_tets(int s_f, int s_b) {
  if (s_f == 0 && s_b == 0) return 6;
  if (s_f == 6) return s_b == 0 ? 24 : s_b == 1 ? 28 : 32;
  return s_b == 0 ? 2 * s_f + 8 : 2 * s_f + 12;
}

TEST(TptdExampleCells, EachHasItsIndependentSaddleCountsExpectedTetCountAndTiles) {
  std::set<std::pair<int, int>> combos;
  for (const auto& ex : tptd::example_cells()) {
    SCOPED_TRACE(std::string(ex.name));
    const auto s = tptd::cell_saddles(ex.cell);
    const int s_f = independent_face_saddle_count(ex.cell);
    const int s_b = independent_body_saddle_count(ex.cell);
    EXPECT_EQ(s.face_count, s_f);
    EXPECT_EQ(s.body.count, s_b);
    combos.insert({s_f, s_b});
    tptd::Decomposition d;
    tptd::decompose_tptd(ex.cell, s, d);
    EXPECT_EQ(d.decisions.tptd_case, tptd::classify_tptd(s_f, s_b));
    if (!d.decisions.fallback) {
      EXPECT_EQ(d.tets.size(), expected_tptd_tets(s_f, s_b));
    }
    EXPECT_EQ(d.vertices.size(), std::size_t(8 + s_f + s_b));
    EXPECT_EQ(tptd::check_tiling(d, FaceSplit::tptd_face_rule, &s).problem, "");
  }
  // Every combination seen among random cells is represented (see RandomCells below). (0, 1), a
  // body saddle with no face saddle, occurs only in degenerate cells before ties are broken.
  const std::set<std::pair<int, int>> all = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {1, 1},
                                             {2, 1}, {3, 1}, {4, 1}, {6, 0}, {6, 1}, {6, 2}};
  for (const auto& c : all) EXPECT_TRUE(combos.count(c)) << c.first << "," << c.second;
}

TEST(TptdExampleCells, FallbacksAreRepresented) {
  bool iv = false, v = false;
  for (const auto& ex : tptd::example_cells()) {
    const auto d = tptd::decompose_tptd(ex.cell);
    if (!d.decisions.fallback) continue;
    iv = iv || d.decisions.tptd_case == tptd::TptdCase::iv;
    v = v || d.decisions.tptd_case == tptd::TptdCase::v;
  }
  EXPECT_TRUE(iv);
  EXPECT_TRUE(v);
}

TEST(SixFold, SixTetsAroundTheMainDiagonalTileTheCube) {
  const Cell c{{1, 2, 3, 4, 5, 6, 7, 8}};
  const auto d = tptd::decompose_six_fold(c);
  EXPECT_EQ(d.tets.size(), 6u);
  for (const auto& t : d.tets) {
    EXPECT_TRUE((t[0] == 0 || t[1] == 0 || t[2] == 0 || t[3] == 0));
    EXPECT_TRUE((t[0] == 7 || t[1] == 7 || t[2] == 7 || t[3] == 7));
  }
  EXPECT_EQ(tptd::check_tiling(d, FaceSplit::kuhn, nullptr).problem, "");
}

TEST(FiveFold, BothParitiesTileTheCubeWithOppositeFaceDiagonals) {
  const Cell c{{1, 2, 3, 4, 5, 6, 7, 8}};
  const auto d0 = tptd::decompose_five_fold(c, 0);
  const auto d1 = tptd::decompose_five_fold(c, 1);
  EXPECT_EQ(d0.tets.size(), 5u);
  EXPECT_EQ(d1.tets.size(), 5u);
  EXPECT_EQ(tptd::check_tiling(d0, FaceSplit::five_fold_0, nullptr).problem, "");
  EXPECT_EQ(tptd::check_tiling(d1, FaceSplit::five_fold_1, nullptr).problem, "");
}

TEST(RandomCells, EverySchemeTilesOneHundredThousandSeededCells) {
  std::mt19937_64 rng(20091231);
  std::uniform_real_distribution<double> u(-1, 1);
  std::map<tptd::TptdCase, int> per_case, fallbacks;
  std::map<std::pair<int, int>, int> per_counts;
  double min_tptd = 1, min_six = 1, min_five = 1;
  tptd::Decomposition d;
  int failures = 0;
  for (int n = 0; n < 100000; ++n) {
    Cell c;
    for (auto& v : c.values) v = u(rng);
    const auto s = tptd::cell_saddles(c);
    per_counts[{s.face_count, s.body.count}]++;
    try {
      tptd::decompose_tptd(c, s, d);
    } catch (const std::exception& e) {
      if (failures++ < 5) {
        ADD_FAILURE() << "tptd cell " << n << " threw: " << e.what()
                      << " values:" << ::testing::PrintToString(c.values);
      }
      continue;
    }
    per_case[d.decisions.tptd_case]++;
    if (d.decisions.fallback) ++fallbacks[d.decisions.tptd_case];
    auto r = tptd::check_tiling(d, FaceSplit::tptd_face_rule, &s);
    min_tptd = std::min(min_tptd, r.min_volume);
    if (!r.problem.empty() && failures++ < 5) {
      ADD_FAILURE() << "tptd cell " << n << ": " << r.problem << ::testing::PrintToString(c.values);
    }
    tptd::decompose_six_fold(c, d);
    r = tptd::check_tiling(d, FaceSplit::kuhn, nullptr);
    min_six = std::min(min_six, r.min_volume);
    EXPECT_EQ(r.problem, "");
    tptd::decompose_five_fold(c, n & 1, d);
    r = tptd::check_tiling(d, (n & 1) ? FaceSplit::five_fold_1 : FaceSplit::five_fold_0, nullptr);
    min_five = std::min(min_five, r.min_volume);
    EXPECT_EQ(r.problem, "");
  }
  EXPECT_EQ(failures, 0);
  std::printf("smallest tet volume: tptd %.3g, 6fold %.3g, 5fold %.3g\n", min_tptd, min_six,
              min_five);
  for (const auto& [c, n] : per_case) {
    std::printf("case %s: %d cells (%d by fallback)\n", std::string(tptd::to_string(c)).c_str(), n,
                fallbacks[c]);
  }
  for (const auto& [k, n] : per_counts)
    std::printf("s_f=%d s_b=%d: %d cells\n", k.first, k.second, n);
  EXPECT_EQ(per_case.count(tptd::TptdCase::impossible), 0u);
}

}  // namespace
