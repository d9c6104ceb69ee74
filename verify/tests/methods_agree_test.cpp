// Method M (stratified Morse theory) and method C (MC33 face tests + cross-section interior test)
// are independent; they must agree on every interval of every cube tried. 200,000 seeded uniform
// random cubes in four shards (ctest runs them in parallel) plus short-decimal cubes.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "test_util.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

std::string describe(const Cell& cell, const MethodDisagreement& d) {
  std::string s = "M != C " + std::string(d.decided_half_only ? "on the decided half of" : "at") +
                  " interval " + std::to_string(d.interval) + " (isovalue " +
                  std::to_string(d.isovalue) + ", config " + d.mc33_configuration + "): M U+ " +
                  format_betti(d.morse.plus.betti) + " U- " + format_betti(d.morse.minus.betti) +
                  " S " + format_betti(d.morse.surface) + "; C U+ " +
                  format_betti(d.mc33.plus.betti) + " U- " + format_betti(d.mc33.minus.betti) +
                  " S " + format_betti(d.mc33.surface) + "; cell";
  char buf[32];
  for (double v : cell.values) {
    std::snprintf(buf, sizeof buf, " %.17g", v);
    s += buf;
  }
  return s;
}

// Compares the methods on `cell`; adds a description of every disagreement to `problems`.
int compare(const Cell& cell, std::vector<std::string>& problems, bool force_exact = false) {
  const MethodComparison r = compare_methods(cell, force_exact);
  for (const auto& d : r.disagreements) problems.push_back(describe(cell, d));
  return r.compared;
}

void run_shard(std::uint64_t seed, int cells, bool short_decimals) {
  std::mt19937_64 rng(seed);
  long intervals = 0;
  std::vector<std::string> problems;
  for (int i = 0; i < cells; ++i) {
    const Cell c = short_decimals ? test::short_decimal_cell(rng) : test::random_cell(rng);
    intervals += compare(c, problems);
    ASSERT_LE(problems.size(), 5u) << problems.front();
  }
  for (const auto& p : problems) ADD_FAILURE() << p;
  std::printf("%d cubes, %ld intervals compared, %zu disagreements\n", cells, intervals,
              problems.size());
  EXPECT_GT(intervals, 8L * cells);
}

TEST(MethodsAgree, RandomShard0) {
  run_shard(1000, 50000, false);
}
TEST(MethodsAgree, RandomShard1) {
  run_shard(1001, 50000, false);
}
TEST(MethodsAgree, RandomShard2) {
  run_shard(1002, 50000, false);
}
TEST(MethodsAgree, RandomShard3) {
  run_shard(1003, 50000, false);
}
TEST(MethodsAgree, ShortDecimals) {
  run_shard(2000, 30000, true);
}

// The exact-only path agrees too (spot check).
TEST(MethodsAgree, ExactOnlyPath) {
  std::mt19937_64 rng(3000);
  std::vector<std::string> problems;
  for (int i = 0; i < 1000; ++i) compare(test::random_cell(rng), problems, true);
  for (const auto& p : problems) ADD_FAILURE() << p;
}

// M's own consistency: below everything U+ is the ball, above everything U- is.
TEST(MethodsAgree, MorseEndsAreBalls) {
  std::mt19937_64 rng(4000);
  for (int i = 0; i < 20000; ++i) {
    const auto a = analyze_exact(test::random_cell(rng), nullptr, {});
    const auto m = morse_topology(a);
    ASSERT_EQ(m.front().plus.betti, (Betti{1, 0, 0}));
    ASSERT_EQ(m.back().minus.betti, (Betti{1, 0, 0}));
  }
}

}  // namespace
