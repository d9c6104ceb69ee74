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

// Shrinking finds the one failing cell of a larger volume. No TPTD failure is open any more (the
// last one, C1's corner cell volume-tptd-2488b70d, certifies since face saddles are placed 1/1024
// inside their face), so the failing check is the 6-fold's: on the cell's face z = 0 the corners 0
// and 3 are above w = 0.1 and 1 and 2 below, the face saddle (value 0) is below w, so the trilinear
// level set has two pieces there, which the 6-fold's face diagonal 0-3 joins. The face lies on the
// volume's boundary, the other samples are 0, so the neighbouring cells each hold at most one
// corner above w: only this cell fails.
TEST(FuzzVolumes, ShrinkFindsTheFailingCell) {
  const double cell[8] = {1, -1, -1, 1, -1, -1, -1, -1};
  const double w = 0.1;
  Volume v;
  v.dims = {4, 4, 3};
  v.origin = {1, 1, 2};
  v.values.assign(48, 0.0);
  for (int c = 0; c < 8; ++c)
    v.values.doubles()[v.index(1 + (c & 1), 2 + ((c >> 1) & 1), (c >> 2) & 1)] = cell[c];
  const VolumeCheck check{false, Scheme::six_fold, w, 0};
  ASSERT_EQ(check_volume(v, check).kind, VolumeOutcome::failed);
  std::array<std::size_t, 3> offset{};
  const Volume block = shrink_volume(v, check, &offset);
  EXPECT_EQ(block.dims, (std::array<std::size_t, 3>{2, 2, 2}));
  EXPECT_EQ(offset, (std::array<std::size_t, 3>{1, 2, 0}));
  EXPECT_EQ(block.values, std::vector<double>(cell, cell + 8));
  EXPECT_EQ(check_volume(block, check).kind, VolumeOutcome::failed);
  // TPTD places the face saddle as a vertex and keeps the two pieces apart.
  EXPECT_EQ(check_volume(block, {false, Scheme::tptd, w, 0}).kind, VolumeOutcome::certified);
  EXPECT_EQ(check_volume(v, {false, Scheme::tptd, w, 0}).kind, VolumeOutcome::certified);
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
