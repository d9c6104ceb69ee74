// tptd fuzz --volumes (fuzz/volumes.h): volumes are reproducible from (distribution, seed, index),
// have 2..8 samples per axis, and a failure is shrunk to the smallest failing sub-block.
#include "tptd/fuzz/volumes.h"

#include <gtest/gtest.h>

using namespace tptd;
using namespace tptd::fuzz;

namespace {

TEST(FuzzVolumes, VolumeDependsOnlyOnDistSeedAndIndex) {
  for (Dist d : all_distributions()) {
    const FuzzVolume a = fuzz_volume(d, 7, 3), b = fuzz_volume(d, 7, 3), c = fuzz_volume(d, 7, 4);
    EXPECT_EQ(a.volume.dims, b.volume.dims);
    EXPECT_EQ(a.volume.values, b.volume.values);
    EXPECT_NE(a.volume.values, c.volume.values);
    for (std::size_t n : a.volume.dims) {
      EXPECT_GE(n, 2u);
      EXPECT_LE(n, 8u);
    }
    EXPECT_EQ(a.volume.values.size(), a.volume.dims[0] * a.volume.dims[1] * a.volume.dims[2]);
  }
}

// The one-cell reproducer of finding C1 (docs/audit.md: TPTD's isosurface at the double nearest
// 80.3 is pinched next to the saddle of its face x = 0, of value 803/10) embedded at offset
// (0, 2, 0) of a 4x4x3 volume, that face on the volume's boundary, the other samples 0: shrinking
// finds exactly that cell (its neighbours meet w only through faces without a saddle near w).
TEST(FuzzVolumes, ShrinkFindsTheFailingCell) {
  // The open C1 corpus entry volume-tptd-2488b70d (corner values within ulps of each other: two
  // cut points round to the same doubles; docs/audit.md) inside a larger volume of zeros, placed so
  // that the cell's world origin is the entry's (1, 3, 2): where it rounds depends on it. (This
  // used C1's ch2 cell at 80.3, then C2's extreme cell, both fixed since.)
  const double cell[8] = {-1.0000000000000004, 0.9999999999999999, -0.9999999999999999, -1, -1,
                          -0.9999999999496196, 3.000000000000001,  8.000000000000004};
  const double w = 5.5;
  Volume v;
  v.dims = {4, 4, 3};
  v.origin = {1, 1, 2};
  v.values.assign(48, 0.0);
  for (int c = 0; c < 8; ++c)
    v.values.doubles()[v.index(c & 1, 2 + ((c >> 1) & 1), (c >> 2) & 1)] = cell[c];
  const VolumeCheck check{false, Scheme::tptd, w, 0};
  ASSERT_EQ(check_volume(v, check).kind, VolumeOutcome::failed);
  std::array<std::size_t, 3> offset{};
  const Volume block = shrink_volume(v, check, &offset);
  EXPECT_EQ(block.dims, (std::array<std::size_t, 3>{2, 2, 2}));
  EXPECT_EQ(offset, (std::array<std::size_t, 3>{0, 2, 0}));
  EXPECT_EQ(block.values, std::vector<double>(cell, cell + 8));
  EXPECT_EQ(check_volume(block, check).kind, VolumeOutcome::failed);
  // 5-fold has no face saddle vertex: clean there.
  EXPECT_EQ(check_volume(block, {false, Scheme::five_fold, w, 0}).kind, VolumeOutcome::certified);
}

TEST(FuzzVolumes, ShortRunOfTheCleanDistributionsCertifies) {
  VolumeRunOptions o;
  o.dists = {Dist::uniform, Dist::ints, Dist::boundary};
  o.volumes = 12;
  const VolumeRunSummary s = run_volumes(o);
  EXPECT_EQ(s.volumes, 12);
  EXPECT_GT(s.checks, 30);
  EXPECT_EQ(s.failures, 0);
  EXPECT_EQ(s.certified, s.checks);
}

}  // namespace
