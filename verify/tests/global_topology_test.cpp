// The exact global topology of whole grids (global_topology.h) on grids whose topology is known by
// hand (the expected Betti numbers are derived in the comments, not produced by the code).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "tptd/verify/global_topology.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

Grid make_grid(std::size_t nx, std::size_t ny, std::size_t nz,
               const std::function<double(std::size_t, std::size_t, std::size_t)>& f) {
  Grid g;
  g.dims = {nx, ny, nz};
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) g.values.push_back(f(i, j, k));
  return g;
}

Grid cell_grid(const std::array<double, 8>& v) {
  return make_grid(
      2, 2, 2, [&](std::size_t i, std::size_t j, std::size_t k) { return v[i + 2 * j + 4 * k]; });
}

GlobalTopology at(const Grid& g, const std::string& w, GlobalOptions o = {}) {
  return global_topology(g, parse_rational(w), o);
}

void expect(const GlobalTopology& t, Betti plus, Betti minus, Betti surface) {
  ASSERT_EQ(t.status, GlobalStatus::certified) << t.message;
  EXPECT_EQ(t.plus, plus);
  EXPECT_EQ(t.minus, minus);
  EXPECT_EQ(t.surface, surface);
}

// A solid torus of positive samples: the ring of the eight samples around (2, 2) in the layer
// z = 1 of a 5x5x3 grid is +1, every other sample -1, w = 0. The ring is a closed edge path whose
// neighbourhood in U+ is a solid torus spanning eight cells (no face of the grid is ambiguous).
// U+ = solid torus (1, 1, 0); U- = the box minus an open solid torus inside it: connected, one
// loop (linking the torus), one cavity (the torus does not reach the boundary): (1, 1, 1);
// S = the torus surface (1, 2, 1).
Grid ring_grid() {
  return make_grid(5, 5, 3, [](std::size_t i, std::size_t j, std::size_t k) {
    const bool ring = k == 1 && i >= 1 && i <= 3 && j >= 1 && j <= 3 && !(i == 2 && j == 2);
    return ring ? 1.0 : -1.0;
  });
}

// A cavity: the central 2x2x2 samples of a 4x4x4 grid are -1, the others +1. U- is a ball spanning
// the 27 cells around it; U+ = box minus that ball: (1, 0, 1); S = a sphere (1, 0, 1).
Grid cavity_grid() {
  return make_grid(4, 4, 4, [](std::size_t i, std::size_t j, std::size_t k) {
    const bool inner = i >= 1 && i <= 2 && j >= 1 && j <= 2 && k >= 1 && k <= 2;
    return inner ? -1.0 : 1.0;
  });
}

}  // namespace

TEST(GlobalTopology, SingleCellOneCornerIsADisk) {
  // One corner above: U+ a ball around it, U- the rest (a ball), S a disk.
  expect(at(cell_grid({1, -1, -2, -3, -4, -5, -6, -7}), "0"), {1, 0, 0}, {1, 0, 0}, {1, 0, 0});
}

TEST(GlobalTopology, SingleCellMc33Case4SeparatedAndTunnel) {
  // docs/verification.md and known_topology_test.cpp: corners 0 and 7 positive. Separated: two
  // balls, U- a ball, S two disks. Tunnel: a tube 0-7 (a ball), U- a solid torus, S an annulus.
  expect(at(cell_grid({1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}), "0"), {2, 0, 0}, {1, 0, 0},
         {2, 0, 0});
  expect(at(cell_grid({10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5}), "0"), {1, 0, 0}, {1, 1, 0},
         {1, 1, 0});
}

TEST(GlobalTopology, AmbiguousFaceJoinsOrSeparatesAcrossTwoCells) {
  // Two cells sharing the face x = 1; on it corners (1,0,0) and (1,1,1) are +1 and (1,1,0), (1,0,1)
  // are -a: alternating. The face saddle value is (1 - a^2)/(2 + 2a) = (1 - a)/2: above 0 for
  // a < 1 (the two positive corners are joined on the face), below for a > 1. Every other sample is
  // -3, so F < G(y, z) off the face (F = (1 - t)(-3) + t G on the plane x = 1 -+ (1 - t)): U+ is
  // the set {G > 3(1 - t)/t} swept towards the face, which retracts onto {G >= 0} on the face.
  // a = 0.5: U+ a band across the face from the box edge at (1,0,0) to the one at (1,1,1), a rod
  // properly embedded in the box: (1,0,0); U- = the box drilled through: a solid torus (1,1,0);
  // S = the rod's side, an annulus (1,1,0). a = 2: two balls at the two box edges, U- a ball,
  // S two disks.
  auto grid = [](double a) {
    return make_grid(3, 2, 2, [a](std::size_t i, std::size_t j, std::size_t k) {
      if (i != 1) return -3.0;
      return (j == k) ? 1.0 : -a;
    });
  };
  expect(at(grid(0.5), "0"), {1, 0, 0}, {1, 1, 0}, {1, 1, 0});
  expect(at(grid(2.0), "0"), {2, 0, 0}, {1, 0, 0}, {2, 0, 0});
}

TEST(GlobalTopology, RingOfSamplesIsASolidTorusAcrossEightCells) {
  const Grid g = ring_grid();
  expect(at(g, "0"), {1, 1, 0}, {1, 1, 1}, {1, 2, 1});
  // The complement side: at w = 0 with F negated the roles swap.
  Grid neg = g;
  for (double& v : neg.values) v = -v;
  expect(at(neg, "0"), {1, 1, 1}, {1, 1, 0}, {1, 2, 1});
}

TEST(GlobalTopology, CentralBlockIsACavity) {
  expect(at(cavity_grid(), "0"), {1, 0, 1}, {1, 0, 0}, {1, 0, 1});
  expect(at(cavity_grid(), "1/3"), {1, 0, 1}, {1, 0, 0}, {1, 0, 1});
}

TEST(GlobalTopology, TwoBlobsAreTwoComponentsAndTwoCavities) {
  // Two positive samples far apart inside a 7x3x3 grid of -1: U+ two balls, U- the box with two
  // cavities, S two spheres.
  const Grid g = make_grid(7, 3, 3, [](std::size_t i, std::size_t j, std::size_t k) {
    return (j == 1 && k == 1 && (i == 1 || i == 5)) ? 1.0 : -1.0;
  });
  expect(at(g, "0"), {2, 0, 0}, {1, 0, 2}, {2, 0, 2});
}

TEST(GlobalTopology, OutsideTheDataRangeIsTheBoxOrEmpty) {
  const Grid g = ring_grid();
  expect(at(g, "-2"), {1, 0, 0}, {0, 0, 0}, {0, 0, 0});
  expect(at(g, "3/2"), {0, 0, 0}, {1, 0, 0}, {0, 0, 0});
}

TEST(GlobalTopology, SampleValueIsCriticalWithRegularNeighbours) {
  const Grid g = ring_grid();
  const GlobalTopology t = at(g, "1");
  EXPECT_EQ(t.status, GlobalStatus::critical);
  EXPECT_EQ(t.witness.kind, "sample");
  // Samples are only -1 and +1 and no face or body saddle lies strictly between (no cell has an
  // ambiguous face... the neighbours are some rationals in (-1, 1) and above 1).
  ASSERT_FALSE(t.regular_below.empty());
  EXPECT_TRUE(t.regular_above.empty());  // nothing above 1: every larger value is regular
  EXPECT_LT(compare_rationals(parse_rational(t.regular_below), parse_rational("1")), 0);
  EXPECT_GT(compare_rationals(parse_rational(t.regular_below), parse_rational("-1")), 0);
  const GlobalTopology below = at(g, t.regular_below);
  expect(below, {1, 1, 0}, {1, 1, 1}, {1, 2, 1});
  GlobalOptions nudge;
  nudge.nudge = Nudge::down;
  const GlobalTopology n = at(g, "1", nudge);
  expect(n, {1, 1, 0}, {1, 1, 1}, {1, 2, 1});
  EXPECT_TRUE(n.nudged);
  EXPECT_EQ(n.isovalue.text, t.regular_below);
  nudge.nudge = Nudge::up;
  expect(at(g, "1", nudge), {0, 0, 0}, {1, 0, 0}, {0, 0, 0});
}

TEST(GlobalTopology, FaceSaddleValueIsCritical) {
  // Face z = 0 has corners 1, 0, 1, 0 cyclically (corner values 1, 0, 0, 1 at corners 0, 1, 2, 3):
  // its saddle value is (1*1 - 0*0) / 2 = 1/2 (integer data at k + 1/2, the case). The top
  // face is 5 everywhere... any values keeping that face saddle: corners 4..7 = 5.
  const Grid g = cell_grid({1, 0, 0, 1, 5, 5, 5, 5});
  const GlobalTopology t = at(g, "1/2");
  EXPECT_EQ(t.status, GlobalStatus::critical);
  EXPECT_EQ(t.witness.kind, "face saddle");
  EXPECT_EQ(t.witness.face, 4);
  // The decimal literal is read exactly: 0.5 is 1/2.
  EXPECT_EQ(at(g, "0.5").status, GlobalStatus::critical);
  ASSERT_FALSE(t.regular_below.empty());
  ASSERT_FALSE(t.regular_above.empty());
  EXPECT_EQ(at(g, t.regular_below).status, GlobalStatus::certified);
  EXPECT_EQ(at(g, t.regular_above).status, GlobalStatus::certified);
  // Just below 1/2 the two corners at 1 are joined on the face (saddle above w): U+ one piece...
  // with the top face all above, everything above w is connected anyway; U- = the two corners at 0
  // separated (saddle above w): two components.
  EXPECT_EQ(at(g, t.regular_above).minus.b0, 1);
  EXPECT_EQ(at(g, t.regular_below).minus.b0, 2);
}

TEST(GlobalTopology, IntervalVolumeIsAShell) {
  // Chebyshev shells around the centre of a 5x5x5 grid: -2 at the centre, 0 on the 26 samples
  // around it, 2 on the boundary. {-1 <= F <= 1} lies between two spheres around the centre: a
  // thick sphere S^2 x [0,1], (1, 0, 1); {F <= -1} a ball, {F >= 1} the box minus a ball.
  const Grid g = make_grid(5, 5, 5, [](std::size_t i, std::size_t j, std::size_t k) {
    auto d = [](std::size_t x) { return x > 2 ? x - 2 : 2 - x; };
    const std::size_t c = std::max({d(i), d(j), d(k)});
    return c == 0 ? -2.0 : c == 1 ? 0.0 : 2.0;
  });
  const GlobalIntervalTopology t =
      global_interval_topology(g, parse_rational("-1"), parse_rational("1"));
  ASSERT_EQ(t.status, GlobalStatus::certified) << t.message;
  EXPECT_EQ(t.interval, (Betti{1, 0, 1}));
  EXPECT_EQ(t.at_a.minus, (Betti{1, 0, 0}));
  EXPECT_EQ(t.at_b.plus, (Betti{1, 0, 1}));
  // Whole range: the box. Above everything: empty.
  EXPECT_EQ(global_interval_topology(g, parse_rational("-3"), parse_rational("3")).interval,
            (Betti{1, 0, 0}));
  EXPECT_EQ(global_interval_topology(g, parse_rational("3"), parse_rational("4")).interval,
            (Betti{0, 0, 0}));
  // An interval around the centre value only: a small ball.
  EXPECT_EQ(global_interval_topology(g, parse_rational("-3"), parse_rational("-1")).interval,
            (Betti{1, 0, 0}));
  // A < B is required.
  EXPECT_EQ(global_interval_topology(g, parse_rational("1"), parse_rational("-1")).status,
            GlobalStatus::bad_input);
  // A critical end: nothing certified.
  EXPECT_EQ(global_interval_topology(g, parse_rational("0"), parse_rational("1")).status,
            GlobalStatus::critical);
}

TEST(GlobalTopology, BadInputIsReported) {
  Grid g = cell_grid({1, -1, -2, -3, -4, -5, -6, -7});
  g.values.pop_back();
  EXPECT_EQ(global_topology(g, parse_rational("0")).status, GlobalStatus::bad_input);
  Grid flat;
  flat.dims = {2, 2, 1};
  flat.values = {1, 2, 3, 4};
  EXPECT_EQ(global_topology(flat, parse_rational("0")).status, GlobalStatus::bad_input);
  Grid nan = cell_grid({1, -1, -2, -3, -4, -5, -6, std::nan("")});
  EXPECT_EQ(global_topology(nan, parse_rational("0")).status, GlobalStatus::bad_input);
  EXPECT_EQ(global_topology(cell_grid({1, -1, -2, -3, -4, -5, -6, -7}), Rational{"1/0"}).status,
            GlobalStatus::bad_input);
  EXPECT_THROW(parse_rational("abc"), std::invalid_argument);
}

TEST(GlobalTopology, RationalsAreReadExactly) {
  EXPECT_EQ(parse_rational("150.5").text, "301/2");
  EXPECT_EQ(parse_rational("-1.25e-1").text, "-1/8");
  EXPECT_EQ(parse_rational("0.1").text, "1/10");
  EXPECT_EQ(parse_rational("6/4").text, "3/2");
  EXPECT_NE(rational_from_double(0.1).text, "1/10");  // the double 0.1 is a dyadic rational
  EXPECT_EQ(rational_from_double(-0.75).text, "-3/4");
}

TEST(GlobalTopology, FilterDoesNotChangeAnswers) {
  GlobalOptions exact;
  exact.force_exact = true;
  for (const Grid& g :
       {ring_grid(), cavity_grid(), cell_grid({10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5})}) {
    for (const char* w : {"0", "1/3", "-1/7"}) {
      const GlobalTopology a = at(g, w), b = at(g, w, exact);
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.plus, b.plus);
      EXPECT_EQ(a.minus, b.minus);
      EXPECT_EQ(a.surface, b.surface);
    }
  }
}
