// The clip table (volume/src/clip_table.h) against clip_tet itself: the same pieces, in the same
// order, for every class vector and key order, on values and keys of every kind.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>

#include "clip_table.h"
#include "tptd/volume/interval_clip.h"

namespace {

using namespace tptd::volume;

// A value of class c against [alpha, beta]; the classes at a level are the level itself.
double value_of_class(int c, double alpha, double beta, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double lo = std::isinf(alpha) ? beta - 10 : alpha;
  const double hi = std::isinf(beta) ? lo + 10 : beta;
  switch (c) {
    case 0:
      return std::nextafter(lo, -INFINITY) - u(rng) * 5;
    case 1:
      return alpha;
    case 2: {
      const double x = lo + (hi - lo) * u(rng);
      return x > alpha && x < beta ? x : std::nextafter(alpha, beta);
    }
    case 3:
      return beta;
    default:
      return std::nextafter(hi, INFINITY) + u(rng) * 5;
  }
}

void expect_same(ClipTable& table, const double f[4], const std::uint64_t key[4], double alpha,
                 double beta) {
  std::array<ClipRef, 4> expected[kMaxClipTets];
  const int n = clip_tet(f, key, alpha, beta, expected);
  int cls[4];
  for (int q = 0; q < 4; ++q) cls[q] = clip_class(f[q], alpha, beta);
  const ClipPieces& got = table.pieces(f, cls, key, alpha, beta);
  ASSERT_EQ(int(got.count), n) << f[0] << ' ' << f[1] << ' ' << f[2] << ' ' << f[3];
  for (int e = 0; e < n; ++e)
    for (int q = 0; q < 4; ++q) ASSERT_EQ(got.ref(e, q), expected[e][q]) << "piece " << e;
}

TEST(ClipTable, ClassesAreTheComparisonsOfClipTet) {
  EXPECT_EQ(clip_class(-1, 0, 1), 0);
  EXPECT_EQ(clip_class(0, 0, 1), 1);
  EXPECT_EQ(clip_class(0.5, 0, 1), 2);
  EXPECT_EQ(clip_class(1, 0, 1), 3);
  EXPECT_EQ(clip_class(2, 0, 1), 4);
  EXPECT_EQ(clip_class(-1e300, -INFINITY, INFINITY), 2);
  EXPECT_EQ(clip_class(1e300, -INFINITY, 5), 4);
}

TEST(ClipTable, OrderIndexNumbersTheTwentyFourOrders) {
  int valid = 0;
  bool seen[24] = {};
  for (int m = 0; m < 64; ++m) {
    const int o = kClipOrderIndex[m];
    if (o < 0) continue;
    ++valid;
    ASSERT_LT(o, 24);
    EXPECT_FALSE(seen[o]);
    seen[o] = true;
  }
  EXPECT_EQ(valid, 24);
}

// Every class vector (625) and every order of the keys (24), with a fresh table (the entry is
// filled by this call) and again with the filled table, values drawn anew.
TEST(ClipTable, EveryClassVectorAndKeyOrderMatchesClipTet) {
  std::mt19937_64 rng(7);
  const double intervals[][2] = {{0.0, 1.0}, {-3.5, 80.25}, {-INFINITY, 2.0}, {2.0, INFINITY}};
  for (const auto& iv : intervals) {
    ClipTable table;
    for (int pass = 0; pass < 2; ++pass)
      for (int code = 0; code < 625; ++code) {
        int cls[4] = {code % 5, code / 5 % 5, code / 25 % 5, code / 125};
        bool possible = true;  // an infinite level has no values at it or beyond it
        for (int c : cls)
          possible = possible && !(std::isinf(iv[0]) && c <= 1) && !(std::isinf(iv[1]) && c >= 3);
        if (!possible) continue;
        std::array<int, 4> perm = {0, 1, 2, 3};
        do {
          double f[4];
          std::uint64_t key[4];
          for (int q = 0; q < 4; ++q) {
            f[q] = value_of_class(cls[q], iv[0], iv[1], rng);
            key[q] = 1000 * std::uint64_t(perm[q]) + rng() % 1000;
          }
          expect_same(table, f, key, iv[0], iv[1]);
        } while (std::next_permutation(perm.begin(), perm.end()));
      }
  }
}

// Random tets as a volume makes them: values near the levels, large keys of any order.
TEST(ClipTable, RandomTetsMatchClipTet) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> small(-4, 4);
  ClipTable table;
  for (int i = 0; i < 200000; ++i) {
    const double alpha = small(rng), beta = alpha + 1 + (rng() % 3);
    double f[4];
    std::uint64_t key[4];
    for (int q = 0; q < 4; ++q) {
      f[q] = small(rng) + (rng() % 2 ? 0.5 : 0.0);
      key[q] = rng() >> (rng() % 60);
    }
    if (key[0] == key[1] || key[0] == key[2] || key[0] == key[3] || key[1] == key[2] ||
        key[1] == key[3] || key[2] == key[3])
      continue;
    expect_same(table, f, key, alpha, beta);
  }
}

}  // namespace
