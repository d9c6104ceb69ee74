// The bit-mask threshold topology (at most 32 vertices and 64 tets: every case (iv)/(v)
// candidate) against the union-find one over explicit simplex lists, on random complexes: tied
// values, values whose midpoints round onto a value (thresholds not strictly between their
// values), more than 16 vertices, isolated vertices; and threshold_topology_equals
// against comparing the union-find rows, with the reference's values reused or not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "pl_threshold_topology.h"

namespace {

using namespace tptd::detail;

struct Complex {
  std::vector<std::array<int, 4>> tets;
  std::vector<double> values;
  std::vector<bool> boundary;
};

// kind 0 and 3: integer values in [0, 4] (ties); 1: uniform doubles; 2: values a few ulps apart,
// so that (a + b) / 2 rounds onto a or b. Four distinct vertices per tet (the two
// implementations count the faces of a tet with a repeated vertex differently).
Complex random_complex(std::mt19937_64& rng, int n, int tet_count, int kind) {
  Complex c;
  std::uniform_int_distribution<int> vertex(0, n - 1), small(0, 4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int v = 0; v < n; ++v) {
    double x = kind == 1 ? u(rng) : small(rng);
    if (kind == 2) x = 1.0 + std::ldexp(1.0, -52) * small(rng);  // (1 + (1 + ulp)) / 2 == 1
    c.values.push_back(x);
    c.boundary.push_back(rng() % 3 != 0);
  }
  for (int t = 0; t < tet_count; ++t) {
    std::array<int, 4> q;
    for (int& v : q) v = vertex(rng);
    while (q[1] == q[0]) q[1] = vertex(rng);
    while (q[2] == q[0] || q[2] == q[1]) q[2] = vertex(rng);
    while (q[3] == q[0] || q[3] == q[1] || q[3] == q[2]) q[3] = vertex(rng);
    c.tets.push_back(q);
  }
  return c;
}

TEST(PlThresholdTopology, BitMaskRowsEqualUnionFindRows) {
  std::mt19937_64 rng(21);
  int compared = 0, with_voids = 0;
  for (int i = 0; i < 20000; ++i) {
    const int kind = i % 4;
    const int n = i % 5 == 0 || kind == 3
                      ? 17 + int(rng() % 16)
                      : 8 + int(rng() % 9);  // >= 8: the rows label corners 0..7
    const Complex c = random_complex(rng, n, 1 + int(rng() % 40), kind);
    const ThresholdTopology fast = threshold_topology(c.tets, c.values, c.boundary);
    const ThresholdTopology slow = threshold_topology_by_union_find(c.tets, c.values, c.boundary);
    ASSERT_EQ(fast.rows, slow.rows) << "complex " << i << " kind " << kind << " n " << n;
    ++compared;
    for (const auto& row : slow.rows) with_voids += row[2] > 0 || row[1] > 0;
  }
  EXPECT_EQ(compared, 20000);
  EXPECT_GT(with_voids, 100);  // b1 and b2 are exercised, not only b0
}

TEST(PlThresholdTopology, EqualsAgreesWithComparingRows) {
  std::mt19937_64 rng(22);
  int equal = 0, different = 0;
  for (int i = 0; i < 20000; ++i) {
    const int kind = i % 4, n = 8 + int(rng() % 9);
    Complex a = random_complex(rng, n, 2 + int(rng() % 30), kind);
    // A candidate on the same vertices: a's tets with a few replaced, or the same tets.
    Complex b = a;
    const int replace = int(rng() % 3);
    for (int k = 0; k < replace; ++k)
      b.tets[rng() % b.tets.size()] = random_complex(rng, n, 1, kind).tets[0];
    // Sometimes other values (the reference's cached thresholds must not be used then).
    if (i % 7 == 0) b.values[rng() % n] += 1;
    const ThresholdTopology ref = threshold_topology(a.tets, a.values, a.boundary);
    const bool want = threshold_topology_by_union_find(b.tets, b.values, b.boundary).rows ==
                      threshold_topology_by_union_find(a.tets, a.values, a.boundary).rows;
    ASSERT_EQ(threshold_topology_equals(b.tets, b.values, b.boundary, ref), want) << "pair " << i;
    equal += want;
    different += !want;
  }
  EXPECT_GT(equal, 2000);
  EXPECT_GT(different, 2000);
}

}  // namespace
