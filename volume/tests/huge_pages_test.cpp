// The capacity helpers of the output arrays (volume/src/huge_pages.h): they change capacity only.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "huge_pages.h"

namespace {

using namespace tptd::volume;

std::vector<std::uint32_t> counting(std::size_t n) {
  std::vector<std::uint32_t> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(std::uint32_t(i * 3 + 1));
  return v;
}

TEST(HugePages, ReserveHugeKeepsTheElements) {
  std::vector<std::uint32_t> v = counting(100000);
  reserve_huge(v, 3000000);  // > 4 MiB: huge pages advised
  EXPECT_GE(v.capacity(), 3000000u);
  EXPECT_EQ(v, counting(100000));
  const auto* data = v.data();
  reserve_huge(v, 10);  // already enough: nothing moves
  EXPECT_EQ(v.data(), data);
}

TEST(HugePages, ReserveAheadGrowsForTheEstimateAndAtLeastHalfAgain) {
  std::vector<std::uint32_t> v = counting(1000);
  v.shrink_to_fit();
  reserve_ahead(v, 100000.0);
  EXPECT_GE(v.capacity(), 1000u + 110000u);
  EXPECT_EQ(v, counting(1000));
  const std::size_t cap = v.capacity();
  reserve_ahead(v, double(cap - 1000) / 1.1 - 1);  // fits: unchanged
  EXPECT_EQ(v.capacity(), cap);
  reserve_ahead(v, double(cap));  // a little more than fits: at least 1.5x
  EXPECT_GE(v.capacity(), cap + cap / 2);
}

TEST(HugePages, ReserveAheadFallsBackToTheNeedWhenTheEstimateIsImpossible) {
  std::vector<std::uint32_t> v = counting(1000);
  reserve_ahead(v, 1e30, 500);  // past max_size(): just room for 500 more
  EXPECT_GE(v.capacity(), 1500u);
  EXPECT_EQ(v, counting(1000));
  reserve_ahead(v, 0, 0);  // nothing expected, nothing needed: unchanged
  EXPECT_EQ(v, counting(1000));
}

}  // namespace
