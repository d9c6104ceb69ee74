// The shared-vertex table (volume/src/vertex_table.h) against std::unordered_map.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

#include "vertex_table.h"

namespace {

using namespace tptd::volume;

struct Stored {
  std::uint32_t id;
  std::uint8_t flags;
};

// Keys shaped like the real ones: corners, tagged saddles and cut points.
std::vector<VertexKey> random_keys(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<VertexKey> keys;
  std::unordered_map<VertexKey, int, VertexKeyHash> seen;
  while (keys.size() < n) {
    const std::uint64_t base = rng() % 100000;
    VertexKey k;
    switch (rng() % 4) {
      case 0:
        k = {base, ~0ull};
        break;
      case 1:
        k = {kFaceTag | base, ~0ull};
        break;
      case 2:
        k = {kBodyTag | base, ~0ull};
        break;
      default:
        k = {base, ((base + 1 + rng() % 1000) << 1) | (rng() & 1)};
        break;
    }
    if (seen.emplace(k, 0).second) keys.push_back(k);
  }
  return keys;
}

TEST(VertexTable, FindsEveryInsertedKeyAcrossRehashes) {
  const std::vector<VertexKey> keys = random_keys(20000, 1);  // grows from 1024 slots many times
  VertexTable table;
  std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> want;
  for (std::size_t n = 0; n < keys.size(); ++n) {
    bool found = true;
    const std::size_t slot = table.find(keys[n], found);
    ASSERT_FALSE(found) << n;
    table.insert(slot, keys[n], std::uint32_t(n * 7 + 3), 0);
    want[keys[n]] = std::uint32_t(n * 7 + 3);
  }
  for (const auto& [key, id] : want) {
    bool found = false;
    const std::size_t slot = table.find(key, found);
    ASSERT_TRUE(found);
    EXPECT_EQ(table.id(slot), id);
  }
  for (const VertexKey& absent : random_keys(2000, 2)) {
    if (want.count(absent)) continue;
    bool found = true;
    table.find(absent, found);
    EXPECT_FALSE(found);
  }
}

TEST(VertexTable, TakeGivesTheFlaggedEntriesAndEmptiesTheTable) {
  const std::vector<VertexKey> keys = random_keys(5000, 3);
  VertexTable table;
  std::vector<std::pair<VertexKey, std::uint32_t>> want_top;
  const std::uint8_t flag_of[4] = {0, kBottomPlane, kTopPlane, kBottomPlane | kTopPlane};
  for (std::size_t n = 0; n < keys.size(); ++n) {
    const std::uint8_t flags = flag_of[n % 4];
    bool found;
    table.insert(table.find(keys[n], found), keys[n], std::uint32_t(n), flags);
    if (flags & kTopPlane) want_top.push_back({keys[n], std::uint32_t(n)});
  }
  KeyedIds got;
  table.take(kTopPlane, got);
  auto by_id = [](const auto& a, const auto& b) { return a.second < b.second; };
  std::sort(got.begin(), got.end(), by_id);
  EXPECT_EQ(got, want_top);
  for (const VertexKey& k : keys) {
    bool found = true;
    table.find(k, found);
    EXPECT_FALSE(found);
  }
  // Still usable after emptying.
  bool found;
  table.insert(table.find(keys[0], found), keys[0], 42, kBottomPlane);
  const std::size_t slot = table.find(keys[0], found);
  EXPECT_TRUE(found);
  EXPECT_EQ(table.id(slot), 42u);
}

TEST(VertexTable, ClearEmptiesTheTableForReuse) {
  const std::vector<VertexKey> keys = random_keys(3000, 4);  // rehashes before the clear
  VertexTable table;
  EXPECT_TRUE(table.empty());
  bool found;
  for (std::size_t n = 0; n < keys.size(); ++n)
    table.insert(table.find(keys[n], found), keys[n], std::uint32_t(n), 0);
  EXPECT_FALSE(table.empty());
  table.clear();
  EXPECT_TRUE(table.empty());
  for (const VertexKey& k : keys) {
    table.find(k, found);
    EXPECT_FALSE(found);
  }
  table.insert(table.find(keys[5], found), keys[5], 9, 0);
  const std::size_t slot = table.find(keys[5], found);
  EXPECT_TRUE(found);
  EXPECT_EQ(table.id(slot), 9u);
}

}  // namespace
