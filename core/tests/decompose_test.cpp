// decompose(): the single-cell entry point.
#include "tptd/decompose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tptd {
namespace {

// Found by libfuzzer/fuzz_cell_oracle: a cell with an infinite corner was decomposed, TPTD with a
// face saddle at a NaN position; now every scheme rejects NaN and Inf like the CLI does.
TEST(Decompose, NonFiniteValuesAreRejected) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double bad : {inf, -inf, nan}) {
    for (int k = 0; k < 8; ++k) {
      Cell cell{{1, -1, 1, -1, 1, -1, 1, -1}};
      cell.values[k] = bad;
      for (Scheme s : {Scheme::five_fold, Scheme::six_fold, Scheme::tptd})
        EXPECT_THROW(decompose(cell, s), std::invalid_argument) << to_string(s) << " corner " << k;
    }
  }
}

TEST(Decompose, FiniteExtremeValuesAreAccepted) {
  const double big = std::numeric_limits<double>::max();
  const Cell cell{{big, -big, 1, 2, 3, 4, 5, 6}};
  for (Scheme s : {Scheme::five_fold, Scheme::six_fold, Scheme::tptd}) {
    const Decomposition d = decompose(cell, s);
    for (const Vertex& v : d.vertices)
      for (double x : v.position) EXPECT_TRUE(std::isfinite(x)) << to_string(s);
  }
}

}  // namespace
}  // namespace tptd
