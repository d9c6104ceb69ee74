// The global topology on a volume of real size (256 x 256 x 100 samples, a smooth field with many
// components and handles): it must run in seconds, and agree with itself under F -> -F, w -> -w
// (U+ and U- swap), which exercises both sides of every cell and face independently.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "tptd/verify/global_topology.h"

using namespace tptd::verify;

namespace {

Grid smooth_volume(std::size_t nx, std::size_t ny, std::size_t nz) {
  Grid g;
  g.dims = {nx, ny, nz};
  g.values.reserve(nx * ny * nz);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const double x = double(i) / 9.3, y = double(j) / 7.1, z = double(k) / 5.7;
        g.values.push_back(std::sin(x) * std::cos(y) + std::sin(y + 0.3) * std::cos(z) +
                           std::sin(z + 0.7) * std::cos(x) + 0.2 * std::sin(3.1 * x + 2.3 * y - 1.7 * z));
      }
  return g;
}

}  // namespace

TEST(GlobalTopologyScale, RealSizeVolumeTakesSecondsAndIsSymmetricUnderNegation) {
  const Grid g = smooth_volume(256, 256, 100);
  Grid neg = g;
  for (double& v : neg.values) v = -v;
  for (const char* w : {"0.3"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const GlobalTopology t = global_topology(g, parse_rational(w));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("w = %s: %.2f s, %zu cells, %zu crossing, %zu exact, %zu by method C, %zu alternating faces; "
                "U+ (%d,%d,%d) U- (%d,%d,%d) S (%d,%d,%d)\n",
                w, seconds, t.cells, t.crossing_cells, t.exact_cells, t.method_c_cells, t.alternating_faces,
                t.plus.b0, t.plus.b1, t.plus.b2, t.minus.b0, t.minus.b1, t.minus.b2, t.surface.b0,
                t.surface.b1, t.surface.b2);
    ASSERT_EQ(t.status, GlobalStatus::certified) << t.message;
    EXPECT_LT(seconds, 30.0);  // generous: a shared 2-core machine; measured figures in the docs
    Rational minus_w = parse_rational(w);
    minus_w.text = minus_w.text[0] == '-' ? minus_w.text.substr(1) : "-" + minus_w.text;
    const GlobalTopology n = global_topology(neg, minus_w);
    ASSERT_EQ(n.status, GlobalStatus::certified) << n.message;
    EXPECT_EQ(n.plus, t.minus);
    EXPECT_EQ(n.minus, t.plus);
    EXPECT_EQ(n.surface, t.surface);
  }
}
