// The fast path of the whole-grid topology for axis-monotone cells (verify/src/monotone_cell.h,
// docs/verification.md "Whole grids", fact 8) against the full path it replaces: the exact
// analysis, the location of w among the cell's levels, and method M (method C where M is
// undecided). Per cell: the Betti numbers and corner partitions of U+ and U-, S, and whether w is
// critical (the candidates the fast path checks are the ones the full path reports, same kind and
// face).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <string>

#include "../src/global_exact.h"
#include "../src/monotone_cell.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

struct Tally {
  long compared = 0;       // monotone crossing cells whose topology both paths decided
  long critical = 0;       // monotone crossing cells at a candidate (both paths: critical)
  long old_undecided = 0;  // the full path could not decide (the fast path is not compared)
  long face_saddle_at_w = 0;
};

// One cell at one w: the fast path's answer against the full path's.
void check(const Cell& cell, const Rational& w, Tally& tally) {
  const detail::MonotoneAxis m = detail::monotone_axis(cell.values);
  if (m.axis < 0) return;
  const detail::IsoValue iso(w);
  std::array<int, 8> side;
  for (int c = 0; c < 8; ++c) {
    side[c] = iso.compare_sample(cell.values[c]);
    if (side[c] == 0) return;  // a corner at w: the grid reports the sample
  }
  const bool all_plus = std::all_of(side.begin(), side.end(), [](int s) { return s > 0; });
  const bool all_minus = std::all_of(side.begin(), side.end(), [](int s) { return s < 0; });
  if (all_plus || all_minus) return;  // not a crossing cell
  std::string what = "cell";
  for (double v : cell.values) what += " " + std::to_string(v);
  what += " at " + w.text;
  AnalysisOptions ao;
  ao.validity = false;
  const ExactAnalysis a = analyze_exact(cell, nullptr, ao);
  const detail::CellLocation loc = detail::locate_in_cell(iso, cell, a, false);
  const detail::CellCandidates cc = detail::cell_candidates(iso, cell, false);
  if (cc.at_w) {
    // The grid falls back to the full path here; it must see the same critical value.
    ASSERT_EQ(loc.kind, detail::CellLocation::critical) << what;
    EXPECT_EQ(loc.what, std::string(cc.at_w)) << what;
    EXPECT_EQ(loc.face, cc.face) << what;
    tally.critical++;
    tally.face_saddle_at_w += std::string(cc.at_w) == "face saddle";
    return;
  }
  ASSERT_NE(loc.kind, detail::CellLocation::critical) << what << ": " << loc.what;
  // The same candidates with GMP only: the filter changes nothing.
  const detail::CellCandidates exact = detail::cell_candidates(iso, cell, true);
  ASSERT_EQ(exact.at_w, nullptr) << what;
  for (int f = 0; f < 6; ++f) ASSERT_EQ(exact.face_saddle[f], cc.face_saddle[f]) << what;
  if (loc.kind != detail::CellLocation::located) {
    tally.old_undecided++;
    return;
  }
  Topology full = morse_topology(a)[loc.interval];
  if (!full.decided()) full = mc33_topology(a)[loc.interval];
  if (!full.decided()) {
    tally.old_undecided++;
    return;
  }
  const Topology fast = detail::monotone_cell_topology(m, side, cc.face_saddle);
  EXPECT_EQ(fast.plus.betti, full.plus.betti) << what;
  EXPECT_EQ(fast.minus.betti, full.minus.betti) << what;
  EXPECT_EQ(fast.plus.corners, full.plus.corners) << what;
  EXPECT_EQ(fast.minus.corners, full.minus.corners) << what;
  EXPECT_EQ(fast.surface, full.surface) << what;
  tally.compared++;
}

void record(const Tally& t) {
  ::testing::Test::RecordProperty("compared", int(t.compared));
  ::testing::Test::RecordProperty("critical", int(t.critical));
  ::testing::Test::RecordProperty("face_saddle_at_w", int(t.face_saddle_at_w));
  ::testing::Test::RecordProperty("old_undecided", int(t.old_undecided));
}

// The isovalues tried on an integer cell: half-integers, thirds, and every face saddle value of
// the cell exactly (p/q), where the corners alternate.
std::vector<Rational> integer_isovalues(const Cell& cell) {
  std::vector<Rational> ws;
  const double lo = *std::min_element(cell.values.begin(), cell.values.end());
  const double hi = *std::max_element(cell.values.begin(), cell.values.end());
  for (long k = long(lo); k < long(hi); ++k) {
    ws.push_back({std::to_string(2 * k + 1) + "/2"});
    ws.push_back({std::to_string(3 * k + 1) + "/3"});
  }
  static const int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                   {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
  for (const auto& f : kFaces) {
    const long g00 = long(cell.values[f[0]]), g10 = long(cell.values[f[1]]),
               g11 = long(cell.values[f[2]]), g01 = long(cell.values[f[3]]);
    const long d = g00 + g11 - g10 - g01;
    if (d == 0) continue;
    if (std::min(g00, g11) > std::max(g10, g01) || std::max(g00, g11) < std::min(g10, g01))
      ws.push_back({std::to_string(g00 * g11 - g10 * g01) + "/" + std::to_string(d)});
  }
  return ws;
}

// A random integer cell in [0, top], made monotone along a random axis half of the time (sorted
// edge by edge, so that many ties remain).
Cell integer_cell(std::mt19937_64& rng, int top) {
  std::uniform_int_distribution<int> value(0, top), axis(0, 2), coin(0, 1);
  Cell c;
  for (double& v : c.values) v = value(rng);
  if (coin(rng)) {
    const int bit = 1 << axis(rng);
    const bool down = coin(rng);
    for (int k = 0; k < 8; ++k)
      if (!(k & bit) && ((c.values[k | bit] < c.values[k]) != down))
        std::swap(c.values[k], c.values[k | bit]);
  }
  return c;
}

TEST(MonotoneCell, SameTopologyAsTheFullAnalysisOnSmallIntegerCells) {
  std::mt19937_64 rng(11);
  Tally tally;
  for (int n = 0; n < 15000; ++n) {
    const Cell c = integer_cell(rng, 5);
    for (const Rational& w : integer_isovalues(c)) check(c, w, tally);
  }
  EXPECT_GT(tally.compared, 50000);
  EXPECT_GT(tally.face_saddle_at_w, 100);  // the fallback at a face saddle is exercised
  EXPECT_LT(tally.old_undecided, tally.compared / 10);
  record(tally);
}

TEST(MonotoneCell, SameTopologyAsTheFullAnalysisOnByteCells) {
  std::mt19937_64 rng(12);
  Tally tally;
  for (int n = 0; n < 12000; ++n) {
    const Cell c = integer_cell(rng, 255);
    std::vector<Rational> ws = integer_isovalues(c);
    // keep the face saddles and a few others (a byte cell spans up to 255 half-integers)
    std::shuffle(ws.begin(), ws.end(), rng);
    std::stable_partition(ws.begin(), ws.end(), [](const Rational& w) {
      return w.text.find("/2") == std::string::npos && w.text.find("/3") == std::string::npos;
    });
    if (ws.size() > 8) ws.resize(8);
    for (const Rational& w : ws) check(c, w, tally);
  }
  EXPECT_GT(tally.compared, 30000);
  EXPECT_GT(tally.face_saddle_at_w, 100);
  record(tally);
}

TEST(MonotoneCell, SameTopologyAsTheFullAnalysisOnRandomDoubles) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> value(-1.0, 1.0), level(-0.8, 0.8);
  std::uniform_int_distribution<int> axis(0, 2);
  Tally tally;
  for (int n = 0; n < 12000; ++n) {
    Cell c;
    for (double& v : c.values) v = value(rng);
    const int bit = 1 << axis(rng);
    for (int k = 0; k < 8; ++k)
      if (!(k & bit) && c.values[k | bit] < c.values[k]) std::swap(c.values[k], c.values[k | bit]);
    for (int r = 0; r < 4; ++r) check(c, rational_from_double(level(rng)), tally);
  }
  EXPECT_GT(tally.compared, 25000);
  record(tally);
}

TEST(MonotoneCell, AxisIsFoundExactlyAndOnlyWhenMonotone) {
  Cell c;
  c.values = {0, 1, 0, 1, 0, 1, 0, 1};  // F = x
  EXPECT_EQ(detail::monotone_axis(c.values).axis, 0);
  EXPECT_EQ(detail::monotone_axis(c.values).direction, 1);
  c.values = {1, 0, 1, 0, 1, 0, 1, 0};  // F = 1 - x
  EXPECT_EQ(detail::monotone_axis(c.values).axis, 0);
  EXPECT_EQ(detail::monotone_axis(c.values).direction, -1);
  c.values = {1, 1, 1, 1, 0, 0, 0, 0};  // F = 1 - z: constant along x counts (differences 0)
  EXPECT_EQ(detail::monotone_axis(c.values).axis, 0);
  c.values = {0, 1, 1, 0, 1, 0, 0, 1};  // differences of both signs along every axis
  EXPECT_EQ(detail::monotone_axis(c.values).axis, -1);
  // Differences that a subtraction of the doubles would round to 0 (or lose): compared exactly.
  c.values = {1.0, 1.0 + 2.220446049250313e-16, 5, 5, 0, 1e-300, 2, 2};
  EXPECT_EQ(detail::monotone_axis(c.values).axis, 0);
  c.values[5] = -1e-300;  // one difference along x is now negative, another positive
  EXPECT_NE(detail::monotone_axis(c.values).axis, 0);
}

}  // namespace
