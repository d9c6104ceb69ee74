// The global topology on a large volume (a smooth field with many components and handles) agrees
// with itself under F -> -F, w -> -w (U+ and U- swap), which exercises both sides of every cell and
// face independently. Its speed is measured in benchmarks/global (tptd_bench_global), not here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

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
                           std::sin(z + 0.7) * std::cos(x) +
                           0.2 * std::sin(3.1 * x + 2.3 * y - 1.7 * z));
      }
  return g;
}

}  // namespace

TEST(GlobalTopologyScale, LargeSmoothVolumeIsSymmetricUnderNegation) {
  // 128 x 128 x 64 (1 M cells); the sanitizer run (TPTD_SANITIZER_RUN) takes 64 x 64 x 32.
  const bool reduced = std::getenv("TPTD_SANITIZER_RUN") != nullptr;
  const Grid g = reduced ? smooth_volume(64, 64, 32) : smooth_volume(128, 128, 64);
  Grid neg = g;
  for (double& v : neg.values) v = -v;
  for (const char* w : {"0.3"}) {
    const GlobalTopology t = global_topology(g, parse_rational(w));
    std::printf(
        "w = %s: %zu cells, %zu crossing, %zu exact, %zu by method C, %zu alternating faces; "
        "U+ (%d,%d,%d) U- (%d,%d,%d) S (%d,%d,%d)\n",
        w, t.cells, t.crossing_cells, t.exact_cells, t.method_c_cells, t.alternating_faces,
        t.plus.b0, t.plus.b1, t.plus.b2, t.minus.b0, t.minus.b1, t.minus.b2, t.surface.b0,
        t.surface.b1, t.surface.b2);
    ASSERT_EQ(t.status, GlobalStatus::certified) << t.message;
    EXPECT_GT(t.crossing_cells, t.cells / 20);  // not vacuous: the level set meets many cells
    Rational minus_w = parse_rational(w);
    minus_w.text = minus_w.text[0] == '-' ? minus_w.text.substr(1) : "-" + minus_w.text;
    const GlobalTopology n = global_topology(neg, minus_w);
    ASSERT_EQ(n.status, GlobalStatus::certified) << n.message;
    EXPECT_EQ(n.plus, t.minus);
    EXPECT_EQ(n.minus, t.plus);
    EXPECT_EQ(n.surface, t.surface);
  }
}
