// decompose(): the single-cell entry point.
#include "tptd/decompose.h"
#include "tptd/five_fold.h"
#include "tptd/six_fold.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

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

// The per-scheme value-returning functions check too (the libFuzzer note: only decompose() did).
TEST(Decompose, PerSchemeFunctionsRejectNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Cell cell{{1, -1, 1, -1, 1, -1, 1, -1}};
  cell.values[3] = nan;
  EXPECT_THROW(decompose_tptd(cell), std::invalid_argument);
  EXPECT_THROW(decompose_six_fold(cell), std::invalid_argument);
  EXPECT_THROW(decompose_five_fold(cell, 1), std::invalid_argument);
  EXPECT_THROW(decompose_std(cell, 0.0), std::invalid_argument);
  const Cell ok{{1, -1, 1, -1, 1, -1, 1, -1}};
  EXPECT_THROW(decompose_std(ok, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_NO_THROW(decompose_std(ok, nan));  // NaN: no isovalue (documented in std_single.h)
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
