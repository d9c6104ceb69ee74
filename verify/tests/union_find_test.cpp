// The oracle's one union-find (verify/src/union_find.h): the same sets whether the elements live
// inline (at most 64) or in the vector, and across the move from one to the other.
#include <gtest/gtest.h>

#include "../src/union_find.h"

using tptd::verify::detail::UnionFind;

namespace {

TEST(UnionFind, SmallSetsJoinAndCount) {
  UnionFind uf(8);
  EXPECT_EQ(uf.count(), 8u);
  EXPECT_TRUE(uf.unite(0, 7));
  EXPECT_TRUE(uf.unite(7, 3));
  EXPECT_FALSE(uf.unite(3, 0));  // one set already
  EXPECT_EQ(uf.find(0), uf.find(3));
  EXPECT_NE(uf.find(0), uf.find(1));
  EXPECT_EQ(uf.count(), 6u);
}

TEST(UnionFind, LargeSetsLiveInTheVector) {
  UnionFind uf(1000);
  for (std::size_t i = 0; i + 1 < 1000; i += 2) EXPECT_TRUE(uf.unite(i, i + 1));
  EXPECT_EQ(uf.count(), 500u);
  for (std::size_t i = 0; i + 2 < 1000; i += 2) uf.unite(i, i + 2);
  EXPECT_EQ(uf.count(), 1u);
  EXPECT_EQ(uf.find(999), uf.find(0));
}

TEST(UnionFind, SetsSurviveGrowingPastTheInlineElements) {
  UnionFind uf;
  for (int i = 0; i < 64; ++i) EXPECT_EQ(uf.add(), std::size_t(i));
  for (std::size_t i = 0; i + 1 < 64; ++i) uf.unite(i, i + 1);  // one set of 64
  for (int i = 64; i < 200; ++i) EXPECT_EQ(uf.add(), std::size_t(i));
  EXPECT_EQ(uf.size(), 200u);
  EXPECT_EQ(uf.count(), 1u + 136u);
  EXPECT_EQ(uf.find(63), uf.find(0));
  EXPECT_TRUE(uf.unite(199, 5));
  EXPECT_EQ(uf.find(199), uf.find(63));
  EXPECT_EQ(uf.count(), 136u);
}

}  // namespace
