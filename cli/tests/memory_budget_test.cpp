// The in-memory estimate of cli/memory_budget.h counts the samples in the type read_volume keeps
// them in, so a uint8 volume stays in memory where its doubles would not fit.
#include "memory_budget.h"

#include <gtest/gtest.h>

namespace {

using namespace tptd;
using namespace tptd::cli;

VolumeGrid grid_100() {
  VolumeGrid g;
  g.dims = {100, 100, 100};
  return g;
}

VolumeArgs args_msh() {
  VolumeArgs a;
  a.input = "v.nrrd";
  a.output = "out.msh";
  return a;
}

// 100^3 samples, 99^3 = 970299 cells at 24 bytes (intervol): 23287176 bytes of output.
TEST(MemoryBudget, InMemoryEstimateIsTheStoredSamplesPlusTheOutput) {
  EXPECT_EQ(output_estimate("intervol").in_memory, 24);
  const RunPlan u8 = plan_run(args_msh(), "intervol", grid_100(), 1, 1ull << 40, false);
  EXPECT_FALSE(u8.stream);
  EXPECT_EQ(u8.in_memory_bytes, 1000000u + 23287176u);
  const RunPlan f64 = plan_run(args_msh(), "intervol", grid_100(), 8, 1ull << 40, false);
  EXPECT_EQ(f64.in_memory_bytes, 8000000u + 23287176u);
}

TEST(MemoryBudget, AUint8VolumeStaysInMemoryWhereDoublesWouldBeStreamed) {
  const std::size_t limit = 26000000;  // between 24.3 MB (uint8) and 31.3 MB (float64)
  EXPECT_FALSE(plan_run(args_msh(), "intervol", grid_100(), 1, limit, false).stream);
  EXPECT_FALSE(plan_run(args_msh(), "intervol", grid_100(), 2, limit, false).stream);
  const RunPlan f64 = plan_run(args_msh(), "intervol", grid_100(), 8, limit, false);
  EXPECT_TRUE(f64.stream);
  EXPECT_GT(f64.slab_layers, 0u);
}

}  // namespace
