// The seeded cell stream of every random-cell campaign (prove --random, fuzz, verify --fuzz).
#include <gtest/gtest.h>

#include <set>

#include "tptd/cases/cell_stream.h"

using namespace tptd;
using namespace tptd::cases;

// Cell i of seed 1 is what `tptd prove --random N --seed 1` (CI's proof run, docs/proof.md) has
// always certified: the values below were printed by the proof run before the stream moved to its
// own header (random #0 in its failure listing) and agree with an independent implementation of
// splitmix64 (Python, integers mod 2^64).
TEST(CellStream, RandomCellIsTheProofRunsStream) {
  const std::array<double, 8> first = {
      0.17603220068037428, 0.8076306207842385,   0.7663165661847664, 0.2628912696379677,
      -0.7548854012803425, -0.17806299253212998, 0.7531636044041259, 0.7842017187622945};
  EXPECT_EQ(random_cell(1, 0).values, first);
  const std::array<double, 8> last = {
      -0.9348341957806532, 0.5286484234770314,  -0.21149213893919772, -0.9995255466293442,
      -0.9168225127868037, -0.3423774779983848, 0.409315054414332,    -0.7873163390804521};
  EXPECT_EQ(random_cell(1, 19999).values, last);  // the last random cell of CI's proof run
}

TEST(CellStream, CellDependsOnlyOnCampaignAndIndex) {
  EXPECT_EQ(random_cell(3, 10).values, random_cell(3, 10).values);
  EXPECT_NE(random_cell(3, 10).values, random_cell(4, 10).values);
  EXPECT_NE(random_cell(3, 10).values, random_cell(3, 11).values);
  for (std::uint64_t i = 0; i < 1000; ++i)
    for (double v : random_cell(1, i).values) {
      EXPECT_GE(v, -1);
      EXPECT_LT(v, 1);
    }
}

TEST(CellStream, DrawsCoverTheirRanges) {
  std::set<long> ints;
  int heads = 0;
  double lo = 1, hi = 0;
  for (std::uint64_t i = 0; i < 200; ++i) {
    CellStream s(7, i);
    for (int k = 0; k < 10; ++k) {
      const long r = s.range(-3, 3);
      EXPECT_GE(r, -3);
      EXPECT_LE(r, 3);
      ints.insert(r);
      heads += s.coin();
      const double u = s.unit();
      EXPECT_GE(u, 0);
      EXPECT_LT(u, 1);
      lo = std::min(lo, u);
      hi = std::max(hi, u);
    }
  }
  EXPECT_EQ(ints.size(), 7u);  // both ends included
  EXPECT_GT(heads, 800);
  EXPECT_LT(heads, 1200);
  EXPECT_LT(lo, 0.01);
  EXPECT_GT(hi, 0.99);
}
