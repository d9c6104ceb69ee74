// exact_value_signs (volume/src/exact_sides.h), which answers from the corner ranges where it can,
// against detail::vertex_value_signs, which always evaluates: the same sign for every vertex of
// TPTD, STD and centre-fallback decompositions, at levels at, between and beside the values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cell_policy.h"
#include "exact_sides.h"
#include "tptd/cube.h"
#include "tptd/exact_vertex_signs.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace {

using namespace tptd;

void expect_same_signs(const Cell& c, const volume::CellDecomposition& dec, double w) {
  const std::size_t n = dec.d.vertices.size();
  std::vector<signed char> got(n);
  volume::exact_value_signs(c, dec, w, got.data());
  const std::vector<signed char> want =
      detail::vertex_value_signs(c, dec.saddles, dec.d, w, dec.centre_vertex);
  ASSERT_EQ(want.size(), n);
  for (std::size_t t = 0; t < n; ++t) ASSERT_EQ(got[t], want[t]) << "vertex " << t << " w " << w;
}

// Levels worth trying: the corner values, the saddles' double values, points between and beyond.
std::vector<double> levels(const Cell& c, const Decomposition& d) {
  std::vector<double> w = {-INFINITY, INFINITY, -1e9, 1e9};
  for (const Vertex& v : d.vertices) {
    w.push_back(v.value);
    w.push_back(std::nextafter(v.value, INFINITY));
    w.push_back(std::nextafter(v.value, -INFINITY));
  }
  for (int a = 0; a < 8; ++a) w.push_back(0.5 * (c.values[a] + c.values[(a + 3) % 8]));
  return w;
}

TEST(ExactValueSigns, AgreeWithTheExactSignsOfEveryVertex) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> byte(0, 12);
  int saddle_vertices = 0;
  for (int n = 0; n < 4000; ++n) {
    Cell c;
    for (auto& v : c.values) v = n % 2 ? u(rng) : double(byte(rng));
    volume::CellDecomposition dec;
    dec.saddles = cell_saddles(c);
    if (classify_tptd(dec.saddles.face_count, dec.saddles.body.count) != TptdCase::impossible) {
      decompose_tptd(c, dec.saddles, dec.d);
      for (double w : levels(c, dec.d)) expect_same_signs(c, dec, w);
    }
    decompose_centre_fallback(c, dec.saddles, dec.d);
    dec.centre_vertex = int(dec.d.vertices.size()) - 1;
    for (double w : levels(c, dec.d)) expect_same_signs(c, dec, w);
    const double w0 = c.values[n % 8] + (n % 3 == 0 ? 0.0 : 0.25);
    const StdResult r = decompose_std(c, dec.saddles, w0, dec.d);
    dec.centre_vertex = r.apex_body == 2 ? int(dec.d.vertices.size()) - 1 : -1;
    for (double w : levels(c, dec.d)) expect_same_signs(c, dec, w);
    saddle_vertices += int(dec.d.vertices.size()) - 8;
  }
  EXPECT_GT(saddle_vertices, 1000);
}

// Integer cells up to 2^26, whose face saddles take the one-fma path: levels at each face saddle's
// exact value n / d where it is a double, and at the doubles beside it.
TEST(ExactValueSigns, IntegerFaceSaddlesAgreeWithTheExactSigns) {
  std::mt19937_64 rng(100);
  std::uniform_int_distribution<int> pick(0, 2);
  const double ranges[4] = {255, 65535, 0x1p20, 0x1p26};
  int levels_tried = 0;
  for (int n = 0; n < 4000; ++n) {
    const double top = ranges[n % 4];
    std::uniform_int_distribution<std::int64_t> value(-std::int64_t(top), std::int64_t(top));
    Cell c;
    for (auto& v : c.values) v = n % 8 < 4 ? double(value(rng)) : (pick(rng) - 1) * top;
    volume::CellDecomposition dec;
    dec.saddles = cell_saddles(c);
    if (classify_tptd(dec.saddles.face_count, dec.saddles.body.count) == TptdCase::impossible)
      continue;
    decompose_tptd(c, dec.saddles, dec.d);
    for (const Vertex& v : dec.d.vertices) {
      if (v.kind != VertexKind::face_saddle) continue;
      const auto q = face_corners_cyclic(v.index);
      const double g00 = c.values[q[0]], g10 = c.values[q[1]];
      const double g11 = c.values[q[2]], g01 = c.values[q[3]];
      const double s = (g00 * g11 - g10 * g01) / ((g00 - g10) + (g11 - g01));
      for (double w : {s, std::nextafter(s, INFINITY), std::nextafter(s, -INFINITY), v.value,
                       std::floor(s), std::ceil(s)}) {
        expect_same_signs(c, dec, w);
        ++levels_tried;
      }
    }
  }
  EXPECT_GT(levels_tried, 1000);
}

}  // namespace
