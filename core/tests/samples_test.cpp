// Samples keep the stored type: the bytes are size * sizeof(T) and every value reads back exactly.
#include "tptd/samples.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tptd/volume.h"

namespace tptd {
namespace {

template <class T>
void expect_kept(SampleType type, const std::vector<T>& stored) {
  const Samples s(stored);
  EXPECT_EQ(s.type(), type);
  EXPECT_EQ(s.size(), stored.size());
  EXPECT_EQ(s.bytes(), stored.size() * sizeof(T));
  EXPECT_EQ(sample_bytes(type), sizeof(T));
  ASSERT_NE(s.data<T>(), nullptr);
  EXPECT_TRUE(std::equal(stored.begin(), stored.end(), s.data<T>()));
  for (std::size_t i = 0; i < stored.size(); ++i) EXPECT_EQ(s[i], double(stored[i])) << i;
  const std::vector<double> d = s.to_doubles();
  ASSERT_EQ(d.size(), stored.size());
  for (std::size_t i = 0; i < stored.size(); ++i) EXPECT_EQ(d[i], double(stored[i])) << i;
  const std::size_t seen = s.visit([&](auto span) {
    EXPECT_TRUE((std::is_same_v<typename decltype(span)::element_type, const T>));
    return span.size();
  });
  EXPECT_EQ(seen, stored.size());
}

template <class T>
std::vector<T> extremes() {
  using L = std::numeric_limits<T>;
  return {L::lowest(), T(0), T(1), L::max(), T(L::max() / 3)};
}

TEST(Samples, EachTypeKeepsItsValuesAndBytes) {
  expect_kept(SampleType::uint8, extremes<std::uint8_t>());
  expect_kept(SampleType::int8, extremes<std::int8_t>());
  expect_kept(SampleType::int16, extremes<std::int16_t>());
  expect_kept(SampleType::uint16, extremes<std::uint16_t>());
  expect_kept(SampleType::int32, extremes<std::int32_t>());
  expect_kept(SampleType::uint32, extremes<std::uint32_t>());
  expect_kept(SampleType::float32, std::vector<float>{-3.5f, 1e-38f, 0.1f, 3.4e38f, -0.0f});
  expect_kept(SampleType::float64, std::vector<double>{-1e308, 5e-324, 0.1, 1e308});
}

TEST(Samples, FromDoublesIsFloat64AndGrowsLikeAVector) {
  Samples s;
  EXPECT_EQ(s.type(), SampleType::float64);
  EXPECT_TRUE(s.empty());
  s.push_back(1.5);
  s.push_back(-2);
  s.reserve(10);
  EXPECT_EQ(s.size(), 2u);
  EXPECT_EQ(s.bytes(), 16u);
  for (double& x : s) x = -x;
  EXPECT_EQ(s, Samples({-1.5, 2.0}));
  s.pop_back();
  s.assign(3, 7.0);
  EXPECT_EQ(s.to_doubles(), std::vector<double>({7, 7, 7}));
  Samples moved = std::vector<double>{4, 5};
  const std::vector<double> back = std::move(moved).to_doubles();
  EXPECT_EQ(back, std::vector<double>({4, 5}));
}

TEST(Samples, TypedSamplesRefuseDoubleWrites) {
  Samples s(std::vector<std::uint8_t>{1, 2, 3});
  EXPECT_THROW(s.push_back(4), std::logic_error);
  EXPECT_THROW(s.doubles(), std::logic_error);
  EXPECT_EQ(s.size(), 3u);
  EXPECT_EQ(s.typed<std::uint8_t>().size(), 3u);
}

TEST(Samples, EqualMeansSameTypeAndSameSamples) {
  const Samples u8(std::vector<std::uint8_t>{1, 2});
  const Samples u16(std::vector<std::uint16_t>{1, 2});
  EXPECT_EQ(u8, Samples(std::vector<std::uint8_t>{1, 2}));
  EXPECT_NE(u8, u16);
  EXPECT_NE(u8, Samples({1.0, 2.0}));
  EXPECT_EQ(u8.to_doubles(), u16.to_doubles());
}

TEST(Samples, ZerosOfAType) {
  const Samples s(SampleType::int16, 6);
  EXPECT_EQ(s.type(), SampleType::int16);
  EXPECT_EQ(s.bytes(), 12u);
  EXPECT_EQ(s.to_doubles(), std::vector<double>(6, 0.0));
}

TEST(Samples, ReadingIterationYieldsDoubles) {
  const Samples s(std::vector<std::int16_t>{-300, 7, 12000});
  const auto [lo, hi] = std::minmax_element(s.begin(), s.end());
  EXPECT_EQ(*lo, -300.0);
  EXPECT_EQ(*hi, 12000.0);
  EXPECT_EQ(s.end() - s.begin(), 3);
}

TEST(Samples, VolumeAtReadsTheStoredType) {
  Volume v;
  v.dims = {2, 2, 1};
  v.values = Samples(std::vector<std::uint16_t>{10, 20, 30, 65535});
  EXPECT_EQ(v.at(1, 1, 0), 65535.0);
  EXPECT_EQ(v.at(0, 1, 0), 30.0);
  EXPECT_EQ(v.values.bytes(), 8u);
}

}  // namespace
}  // namespace tptd
