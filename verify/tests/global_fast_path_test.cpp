// The whole-grid topology with the monotone-cell fast path on and off (GlobalOptions::fast_cells),
// and with 1 to 5 threads: every field of the result is the same (the counts of the work done
// excepted where the two paths differ by design: GMP use and method C cells). Grids: integer
// noise with many ties, quantized smooth fields, and crops of a real MR volume when it is
// installed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <string>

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

std::string describe(const GlobalTopology& t) {
  return std::string(to_string(t.status)) + " " + t.message + " w=" + t.isovalue.text + " +" +
         format_betti(t.plus) + " -" + format_betti(t.minus) + " S" + format_betti(t.surface) +
         " witness " + t.witness.kind + " face " + std::to_string(t.witness.face);
}

// Every field but the work counts that depend on the path taken.
void expect_same_result(const GlobalTopology& a, const GlobalTopology& b, const std::string& what) {
  EXPECT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.message, b.message) << what;
  EXPECT_EQ(a.isovalue.text, b.isovalue.text) << what;
  EXPECT_EQ(a.requested.text, b.requested.text) << what;
  EXPECT_EQ(a.nudged, b.nudged) << what;
  EXPECT_EQ(a.plus, b.plus) << what;
  EXPECT_EQ(a.minus, b.minus) << what;
  EXPECT_EQ(a.surface, b.surface) << what;
  EXPECT_EQ(a.witness.kind, b.witness.kind) << what;
  EXPECT_EQ(a.witness.where, b.witness.where) << what;
  EXPECT_EQ(a.witness.face, b.witness.face) << what;
  EXPECT_EQ(a.regular_below, b.regular_below) << what;
  EXPECT_EQ(a.regular_above, b.regular_above) << what;
  EXPECT_EQ(a.cells, b.cells) << what;
  EXPECT_EQ(a.crossing_cells, b.crossing_cells) << what;
  EXPECT_EQ(a.alternating_faces, b.alternating_faces) << what;
}

// Fast path on and off; on, with 1, 2, 3 and 5 threads (all counts equal too). Returns the
// number of monotone cells the fast path decided.
std::size_t compare_paths(const Grid& g, const std::string& w, Nudge nudge,
                          const std::string& name) {
  GlobalOptions off;
  off.fast_cells = false;
  off.nudge = nudge;
  const GlobalTopology slow = global_topology(g, parse_rational(w), off);
  GlobalOptions on = off;
  on.fast_cells = true;
  const GlobalTopology fast = global_topology(g, parse_rational(w), on);
  const std::string what =
      name + " at " + w + ": fast " + describe(fast) + " / full " + describe(slow);
  expect_same_result(fast, slow, what);
  EXPECT_EQ(slow.monotone_cells, 0u);
  for (unsigned threads : {2u, 3u, 5u}) {
    on.threads = threads;
    const GlobalTopology t = global_topology(g, parse_rational(w), on);
    const std::string tw = what + ", " + std::to_string(threads) + " threads";
    expect_same_result(t, fast, tw);
    EXPECT_EQ(t.exact_cells, fast.exact_cells) << tw;
    EXPECT_EQ(t.method_c_cells, fast.method_c_cells) << tw;
    EXPECT_EQ(t.monotone_cells, fast.monotone_cells) << tw;
    off.threads = threads;
    const GlobalTopology ts = global_topology(g, parse_rational(w), off);
    expect_same_result(ts, slow, tw + " (full path)");
    EXPECT_EQ(ts.method_c_cells, slow.method_c_cells) << tw;
    EXPECT_EQ(ts.exact_cells, slow.exact_cells) << tw;
  }
  return fast.monotone_cells;
}

TEST(GlobalFastPath, SameResultOnIntegerNoise) {
  std::mt19937_64 rng(5);
  std::size_t monotone = 0;
  for (int top : {3, 5, 255}) {
    std::uniform_int_distribution<int> d(0, top);
    const Grid g =
        make_grid(9, 8, 11, [&](std::size_t, std::size_t, std::size_t) { return d(rng); });
    for (const char* w : {"1/2", "3/2", "5/2", "7/3", "127/2", "1000/7"})
      monotone += compare_paths(g, w, Nudge::none, "noise 0.." + std::to_string(top));
  }
  EXPECT_GT(monotone, 100u);
}

TEST(GlobalFastPath, SameResultOnQuantizedSmoothFields) {
  std::size_t monotone = 0;
  const Grid g = make_grid(17, 15, 13, [](std::size_t i, std::size_t j, std::size_t k) {
    return std::round(40 * (std::sin(0.7 * i) * std::cos(0.5 * j) + std::sin(0.6 * k + 0.3 * i)));
  });
  for (const char* w : {"1/2", "-21/2", "83/10", "31/2"})
    monotone += compare_paths(g, w, Nudge::none, "quantized waves");
  // critical values: a sample (0), a face saddle value, with and without a nudge
  for (Nudge n : {Nudge::none, Nudge::up, Nudge::down}) {
    monotone += compare_paths(g, "0", n, "quantized waves");
    monotone += compare_paths(g, "7", n, "quantized waves");
  }
  EXPECT_GT(monotone, 1000u);
}

// Every face saddle value of a small grid in turn: each is critical on the full path, and the
// fast path must name the same witness.
TEST(GlobalFastPath, SameWitnessAtEveryFaceSaddleValue) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> d(0, 6);
  const Grid g = make_grid(5, 4, 4, [&](std::size_t, std::size_t, std::size_t) { return d(rng); });
  int saddles = 0;
  for (std::size_t v = 0; v + 1 + g.dims[0] < g.values.size(); ++v) {
    // the face with corners v, v+1, v+nx+1, v+nx (z-normal)
    const long g00 = long(g.values[v]), g10 = long(g.values[v + 1]),
               g11 = long(g.values[v + g.dims[0] + 1]), g01 = long(g.values[v + g.dims[0]]);
    const long den = g00 + g11 - g10 - g01;
    if (std::min(g00, g11) <= std::max(g10, g01) && std::max(g00, g11) >= std::min(g10, g01))
      continue;
    const std::string w = std::to_string(g00 * g11 - g10 * g01) + "/" + std::to_string(den);
    compare_paths(g, w, Nudge::none, "saddle grid");
    ++saddles;
  }
  EXPECT_GT(saddles, 5);
}

// Crops of the MR head shipped with tachyon (256 x 256 x 109 bytes), when installed.
TEST(GlobalFastPath, SameResultOnMrHeadCrops) {
  const char* path = "/usr/share/doc/tachyon/examples/scenes/vol/brain.256x256x109";
  std::ifstream in(path, std::ios::binary);
  if (!in) GTEST_SKIP() << path << " not installed";
  std::vector<unsigned char> bytes(256 * 256 * 109);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  ASSERT_TRUE(in) << path;
  std::size_t monotone = 0;
  const std::array<std::array<std::size_t, 3>, 3> origins{
      {{100, 100, 50}, {60, 130, 30}, {128, 40, 70}}};
  for (const auto& o : origins) {
    const Grid g = make_grid(28, 24, 20, [&](std::size_t i, std::size_t j, std::size_t k) {
      return double(bytes[(o[0] + i) + 256 * ((o[1] + j) + 256 * (o[2] + k))]);
    });
    for (const char* w : {"137/100", "4037/100", "81/2", "9001/100"})
      monotone += compare_paths(g, w, Nudge::none, "MR crop");
  }
  EXPECT_GT(monotone, 1000u);
}

}  // namespace
