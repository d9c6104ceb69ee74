// core's exact decisions (core/src/exact_*.h): the oracle's near-tie findings decide exactly,
// integer cells with critical points exactly on a face stay right, the filter never changes an
// answer, and extreme magnitudes neither crash nor produce NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exact_arithmetic.h"
#include "exact_cell_polynomials.h"
#include "exact_predicates.h"
#include "tptd/cube.h"
#include "tptd/saddles.h"
#include "tptd/tptd.h"

namespace {

using namespace tptd;
using namespace tptd::detail;

TEST(Dyadic, SignsOfSumsAndProductsAreExact) {
  const Dyadic one(1.0), tiny(std::ldexp(1.0, -100));
  EXPECT_EQ(((one + tiny) - one).sign(), 1);
  EXPECT_EQ(((one - tiny) - one).sign(), -1);
  EXPECT_EQ((one + tiny - one - tiny).sign(), 0);
  // 0.1 * 0.3 and 0.03 differ as doubles' exact values: the product's exact value is not a double.
  const Dyadic p = Dyadic(0.1) * Dyadic(0.3) - Dyadic(0.1 * 0.3);
  EXPECT_NE(p.sign(), 0);
  EXPECT_EQ((Dyadic(3.0) * Dyadic(-7.0) + Dyadic(21.0)).sign(), 0);
  // Subnormals and the top of the range multiply exactly.
  const Dyadic s(4.9e-324), m(1.7976931348623157e308);
  EXPECT_EQ((s * m * Dyadic(2.0) - s * m - s * m).sign(), 0);
  EXPECT_EQ((s * s).sign(), 1);
  EXPECT_DOUBLE_EQ((Dyadic(0.75) * Dyadic(-3.0)).to_double(), -2.25);
  EXPECT_DOUBLE_EQ((m * Dyadic(0.5)).to_double(), 1.7976931348623157e308 / 2);
}

TEST(Bounded, DecidesOnlyWhenTheBoundAllows) {
  const Bounded a(0.1), b(0.3);
  EXPECT_EQ((a * b).sign(), 1);
  EXPECT_EQ((a * b - Bounded(0.1 * 0.3)).sign(), kUndecided);  // a rounding-level difference
  EXPECT_EQ((Bounded(1.0) - Bounded(1.0)).sign(), 0);          // exact inputs, exact zero: bound 0
  EXPECT_EQ((Bounded(1.0) * Bounded(0.0)).sign(), 0);          // an exact factor 0: exact 0
  EXPECT_EQ((Bounded(0.1) * Bounded(0.3) * Bounded(0.0)).sign(), 0);
  EXPECT_EQ(((Bounded(0.1) * Bounded(0.3)) - (Bounded(0.3) * Bounded(0.1))).sign(),
            kUndecided);  // never claims 0
}

// F5: faces 2 and 4 have saddle value 0.425 in decimal; exactly (the cell's doubles) face 2's is
// the bigger one, so the second biggest of the four, case (ii)'s apex, is face 4 (double took face
// 2).
TEST(ExactDecisions, F5TiedFaceSaddleValuesAreOrderedExactly) {
  const Cell cell{{0.8, 0.3, -0.1, 0.6, 0.2, 0.5, 0.1, -0.3}};
  const auto s = cell_saddles(cell);
  ASSERT_TRUE(s.face[2].inside() && s.face[4].inside());
  EXPECT_EQ(compare_face_saddle_values(cell, 2, 4), 1);
  EXPECT_EQ(compare_face_saddle_values(cell, 4, 2), -1);
  EXPECT_EQ(compare_face_saddle_values(cell, 2, 4, /*exact_only=*/true), 1);
  const auto d = decompose_tptd(cell);
  EXPECT_EQ(d.decisions.tptd_case, TptdCase::ii);
  EXPECT_EQ(d.decisions.apex_face, 4);
}

// F7: face saddles 0 and 2 are 0.05 in decimal and ~1e-17 apart as doubles: decided, not tied.
TEST(ExactDecisions, F7NearTieOfFaceSaddlesIsDecided) {
  const Cell cell{{0.7, 0, -0.3, 0.8, -0.6, 0.1, 0.4, -0.1}};
  const int c = compare_face_saddle_values(cell, 0, 2);
  EXPECT_NE(c, 0);
  EXPECT_EQ(c, compare_face_saddle_values(cell, 0, 2, true));
  const auto d = decompose_tptd(cell);
  EXPECT_EQ(d.decisions.tptd_case, TptdCase::iv);
  if (d.decisions.fallback) {
    EXPECT_TRUE(d.decisions.fallback_matches_reference);
  }
}

// F8: a body saddle 1e-17 inside face x = 1 counts (case v with one body saddle), and is placed
// kBodySaddleInset inside.
TEST(ExactDecisions, F8BodySaddleNextToAFaceCounts) {
  const Cell cell{{-0.9, 0, 0.9, -0.3, 0.6, -0.4, 0.3, 0.5}};
  const auto s = cell_saddles(cell);
  EXPECT_EQ(s.body.count, 1);
  EXPECT_EQ(s.face_count, 6);
  for (double x : s.body.position[0]) {
    EXPECT_GE(x, kBodySaddleInset);
    EXPECT_LE(x, 1 - kBodySaddleInset);
  }
  EXPECT_EQ(decompose_tptd(cell).decisions.tptd_case, TptdCase::v);
}

// Integer data: the critical point (0.6, 0, 0) lies exactly on the boundary (not counted); its
// partner (0.3655..., 0.6896..., 0.6896...) is inside.
TEST(ExactDecisions, IntegerCriticalPointExactlyOnAFaceIsOnTheBoundary) {
  const Cell cell{{-3, -3, 3, -7, 3, -7, -5, 4}};
  const auto r = body_saddle_roots(cell);
  EXPECT_EQ(r.h_sign, 1);
  EXPECT_EQ(r.e_sign, 1);
  EXPECT_EQ(r.root[0], RootPlace::on_boundary);
  EXPECT_EQ(r.root[1], RootPlace::inside);
  const auto s = cell_saddles(cell);
  EXPECT_EQ(s.body.count, 1);
  EXPECT_EQ(s.body.note, BodySaddleNote::on_boundary);
  EXPECT_NEAR(s.body.position[0][0], 0.36551724137931035, 1e-14);
  EXPECT_TRUE(s.body.has_partner);
  EXPECT_NEAR(s.body.partner_position[0], 0.6, 1e-14);
}

// F9: near-degenerate case (v): small/big corners decided (7 and 0), body saddles accurate.
TEST(ExactDecisions, F9CaseVCornersAreDecidedAndSaddlesPlacedAccurately) {
  const Cell cell{{0.1, 0.7, 0.3, -0.6, 0.2, -0.4, 0, 0.9}};
  const auto s = cell_saddles(cell);
  ASSERT_EQ(s.body.count, 2);
  // Exact positions (the oracle's, rounded): (0.21498299..., 0.64494897..., 0.5) and
  // (0.05168367..., 0.15505102..., 0.5).
  EXPECT_NEAR(s.body.position[0][0], 0.21498299142610591, 1e-12);
  EXPECT_NEAR(s.body.position[1][1], 0.15505102572168222, 1e-12);
  const auto d = decompose_tptd(cell);
  EXPECT_EQ(d.decisions.small_corner, 7);
  EXPECT_EQ(d.decisions.big_corner, 0);
}

Cell random_cell(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> digit(-9, 9), small(-2, 2);
  Cell c;
  for (double& v : c.values)
    v = kind == 0 ? u(rng) : kind == 1 ? digit(rng) / 10.0 : kind == 2 ? digit(rng) : small(rng);
  return c;
}

// The filter never changes an answer: uniform doubles, one-digit decimals, integers in [-9, 9] and
// [-2, 2] (many exact ties and zeros, which only the exact path can call).
TEST(ExactDecisions, FilteredEqualsExactOnlyOnRandomCells) {
  std::mt19937_64 rng(77);
  for (int kind = 0; kind < 4; ++kind) {
    for (int n = 0; n < 3000; ++n) {
      const Cell cell = random_cell(rng, kind);
      const auto s = cell_saddles(cell);
      for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b)
          if (s.face[a].status != FaceSaddleStatus::no_critical_point &&
              s.face[b].status != FaceSaddleStatus::no_critical_point) {
            ASSERT_EQ(compare_face_saddle_values(cell, a, b),
                      compare_face_saddle_values(cell, a, b, true));
          }
      const auto f = body_saddle_roots(cell), e = body_saddle_roots_exact_only(cell);
      ASSERT_EQ(f.h_sign, e.h_sign);
      ASSERT_EQ(f.e_sign, e.e_sign);
      ASSERT_EQ(f.root, e.root);
      if (s.face_count == 5 || (s.body.count == 2 && s.face_count < 6)) continue;  // impossible
      const auto d = decompose_tptd(cell);
      ASSERT_EQ(exact_value_ranks(cell, s, d), exact_value_ranks(cell, s, d, true));
    }
  }
}

// The exact value order agrees with the double values wherever those are far apart.
TEST(ExactDecisions, ExactRanksAgreeWithWellSeparatedDoubleValues) {
  std::mt19937_64 rng(78);
  for (int n = 0; n < 3000; ++n) {
    const Cell cell = random_cell(rng, 0);
    const auto s = cell_saddles(cell);
    if (s.face_count == 5 || (s.body.count == 2 && s.face_count < 6)) continue;
    const auto d = decompose_tptd(cell);
    const auto rank = exact_value_ranks(cell, s, d);
    for (std::size_t i = 0; i < d.vertices.size(); ++i)
      for (std::size_t j = 0; j < d.vertices.size(); ++j)
        if (d.vertices[i].value < d.vertices[j].value - 1e-9) {
          ASSERT_LT(rank[i], rank[j]) << n;
        }
  }
}

// Scaling by a power of two changes no decision, down to the subnormal edge and up to overflow;
// a spread of magnitudes (1 next to subnormals) gives finite positions and the exact path's answer.
TEST(ExactDecisions, DecisionsAreScaleInvariantAndFiniteAtExtremeMagnitudes) {
  const Cell cells[] = {{{0.8, 0.3, -0.1, 0.6, 0.2, 0.5, 0.1, -0.3}},
                        {{-0.9, 0, 0.9, -0.3, 0.6, -0.4, 0.3, 0.5}},
                        {{0.1, 0.7, 0.3, -0.6, 0.2, -0.4, 0, 0.9}}};
  for (const Cell& base : cells) {
    const auto reference = decompose_tptd(base);
    for (int e : {-1015, -1000, -500, 500, 1000, 1015}) {  // exact scalings: no value subnormal
      Cell c = base;
      for (double& v : c.values) v = std::ldexp(v, e);
      const auto d = decompose_tptd(c);
      EXPECT_EQ(d.decisions.tptd_case, reference.decisions.tptd_case) << e;
      EXPECT_EQ(d.decisions.apex_face, reference.decisions.apex_face) << e;
      EXPECT_EQ(d.decisions.small_corner, reference.decisions.small_corner) << e;
      EXPECT_EQ(d.tets.size(), reference.tets.size()) << e;
    }
  }
  const Cell spread{{1, -4.9e-324, 1e-310, -1, 2.5e-320, 0.5, -1e-315, 0.25}};
  const auto s = cell_saddles(spread);
  for (int f = 0; f < 6; ++f)
    for (int g = 0; g < 6; ++g)
      if (s.face[f].status != FaceSaddleStatus::no_critical_point &&
          s.face[g].status != FaceSaddleStatus::no_critical_point) {
        EXPECT_EQ(compare_face_saddle_values(spread, f, g),
                  compare_face_saddle_values(spread, f, g, true));
      }
  const auto r = body_saddle_roots(spread), x = body_saddle_roots_exact_only(spread);
  EXPECT_EQ(r.root, x.root);
  for (int b = 0; b < s.body.count; ++b)
    for (double v : s.body.position[b]) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace

namespace {
TEST(ExactDecisions, CompileTimeFaceCornersMatchCube) {
  for (int f = 0; f < 6; ++f)
    for (int u = 0; u < 2; ++u)
      for (int v = 0; v < 2; ++v)
        EXPECT_EQ(tptd::detail::face_corner_constexpr(f, u, v), tptd::face_corner(f, u, v));
}
}  // namespace

namespace {
// The exact exit face agrees with the double ray test wherever the latter is clear, and the filter
// with the exact path everywhere.
TEST(ExactDecisions, ExitFaceOfTheDepartedPartnerIsExact) {
  std::mt19937_64 rng(79);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> digit(-9, 9);
  int seen = 0;
  for (int n = 0; n < 40000; ++n) {
    tptd::Cell c;
    for (double& v : c.values) v = n % 2 ? u(rng) : digit(rng) / 10.0;
    const auto s = tptd::cell_saddles(c);
    if (s.body.count != 1 || !s.body.has_partner || s.body.root[0] > 1) continue;
    ++seen;
    const int exact = tptd::detail::body_saddle_exit_face(c, s.body.root[0]);
    ASSERT_EQ(exact, tptd::detail::body_saddle_exit_face(c, s.body.root[0], true));
    // The double ray test, where the two first crossings are well apart.
    const auto& from = s.body.position[0];
    const auto& to = s.body.partner_position;
    double t[3];
    int side[3];
    for (int a = 0; a < 3; ++a) {
      const double d = to[a] - from[a];
      side[a] = d > 0;
      t[a] = d == 0 ? INFINITY : (side[a] - from[a]) / d;
    }
    int best = 0;
    for (int a = 1; a < 3; ++a)
      if (t[a] < t[best]) best = a;
    // (With h ~ 1e-16 Newton can pull the double partner onto the saddle itself: no ray at all.)
    bool clear =
        std::abs(to[0] - from[0]) + std::abs(to[1] - from[1]) + std::abs(to[2] - from[2]) > 1e-3;
    for (int a = 0; a < 3; ++a)
      if (a != best && t[a] < t[best] + 1e-6) clear = false;
    if (clear) {
      ASSERT_EQ(exact, 2 * best + side[best]) << n;
    }
  }
  EXPECT_GT(seen, 100);
}
}  // namespace
