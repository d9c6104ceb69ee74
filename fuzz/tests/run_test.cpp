// The runner: shards cover exactly the unsharded run, the output is deterministic, and failures are
// shrunk and written (only into a temporary directory here).
#include <gtest/gtest.h>
#include <vector>

#include <filesystem>

#include "tptd/fuzz/corpus.h"
#include "tptd/fuzz/run.h"

using namespace tptd;
using namespace tptd::fuzz;
namespace fs = std::filesystem;

TEST(Run, ShardsCoverExactlyTheUnshardedRun) {
  RunOptions o;
  o.cells = 240;
  o.seed = 3;
  o.max_shrink = 0;
  const RunSummary whole = run(o);
  EXPECT_EQ(whole.cells, 240);
  std::map<Dist, DistCounts> sum;
  long cells = 0;
  for (int i = 0; i < 3; ++i) {
    o.shard = i;
    o.shards = 3;
    const RunSummary part = run(o);
    cells += part.cells;
    for (const auto& [d, dc] : part.dists) {
      sum[d].cells += dc.cells;
      for (const auto& [sc, c] : dc.schemes) {
        auto& t = sum[d].schemes[sc];
        t.checked += c.checked;
        t.certified += c.certified;
        t.failures += c.failures;
        t.disagreements += c.disagreements;
        t.skipped += c.skipped;
      }
    }
  }
  EXPECT_EQ(cells, whole.cells);
  for (const auto& [d, dc] : whole.dists) {
    EXPECT_EQ(sum[d].cells, dc.cells) << to_string(d);
    EXPECT_EQ(dc.cells, 40) << to_string(d);
    for (const auto& [sc, c] : dc.schemes) {
      const auto& t = sum[d].schemes[sc];
      EXPECT_EQ(t.checked, c.checked);
      EXPECT_EQ(t.certified, c.certified);
      EXPECT_EQ(t.failures, c.failures);
      EXPECT_EQ(t.disagreements, c.disagreements);
      EXPECT_EQ(t.skipped, c.skipped);
    }
  }
}

// Every count and every listed failure (timings aside) equal for equal options. The byte identity
// of the reports is checked on the CLI (fuzz/tests/fuzz_cli_test.sh, --no-timing).
TEST(Run, SameInputSameCounts) {
  RunOptions o;
  o.cells = 120;
  o.seed = 9;
  o.max_shrink = 1;
  const RunSummary r1 = run(o), r2 = run(o);
  EXPECT_EQ(r1.cells, 120);
  EXPECT_EQ(r1.cells, r2.cells);
  EXPECT_EQ(r1.failures, r2.failures);
  EXPECT_EQ(r1.shrunk, r2.shrunk);
  ASSERT_EQ(r1.dists.size(), r2.dists.size());
  for (const auto& [d, dc] : r1.dists) {
    const DistCounts& dc2 = r2.dists.at(d);
    EXPECT_EQ(dc.cells, dc2.cells);
    EXPECT_EQ(dc.failure_kinds, dc2.failure_kinds);
    ASSERT_EQ(dc.schemes.size(), dc2.schemes.size());
    for (const auto& [sc, c] : dc.schemes) {
      const SchemeCounts& c2 = dc2.schemes.at(sc);
      EXPECT_EQ(c.checked, c2.checked);
      EXPECT_EQ(c.certified, c2.certified);
      EXPECT_EQ(c.failures, c2.failures);
      EXPECT_EQ(c.disagreements, c2.disagreements);
      EXPECT_EQ(c.skipped, c2.skipped);
    }
  }
  ASSERT_EQ(r1.listed.size(), r2.listed.size());
  for (size_t i = 0; i < r1.listed.size(); ++i) {
    EXPECT_EQ(r1.listed[i].index, r2.listed[i].index);
    EXPECT_EQ(r1.listed[i].cell.values, r2.listed[i].cell.values);
    EXPECT_EQ(r1.listed[i].command, r2.listed[i].command);
  }
}

TEST(Run, ADistributionsCellsDoNotDependOnTheMix) {
  // Item g of the mix is cell g / D of dists[g % D]: the decimal cells 0..19 of the mix are the
  // decimal cells 0..19 of a decimal-only run.
  RunOptions mix;
  mix.cells = 120;
  mix.schemes = {Scheme::tptd};
  mix.max_shrink = 0;  // the counts are compared, not the reproducers
  RunOptions one = mix;
  one.dists = {Dist::decimal};
  one.cells = 20;
  const auto a = run(mix).dists.at(Dist::decimal).schemes.at(Scheme::tptd);
  const auto b = run(one).dists.at(Dist::decimal).schemes.at(Scheme::tptd);
  EXPECT_EQ(a.checked, b.checked);
  EXPECT_EQ(a.certified, b.certified);
  EXPECT_EQ(a.disagreements, b.disagreements);
}

// A known open failure (docs/verification.md F5): the double code picks the wrong "second biggest"
// face saddle of two ~1e-17 apart. The fuzzer's check reports it; it is shrunk to a cell that still
// fails the same way, and written to the corpus directory it is given.
TEST(Run, FailuresAreShrunkAndWritten) {
  // Open TPTD failures of the committed corpus (F10: case (v) with saddles within ~1e-300 of a
  // face, tptd-4d74fb35, tptd-9e71efb1). When core fixes them, replace them by another open
  // failure.
  const std::vector<Cell> open_failures = {
      Cell{{1, -1e+300, -6, 1, -6, 1e+300, -1, -1e+300}},
      Cell{{-5e-324, 1.7976931348623157e+308, 1e-150, -5e-324, 1.504862190369348e+150, 1,
            1.7810048457783153e-300, 1.7976931348623157e+308}},
  };
  Cell failing{};
  Outcome o;
  for (const Cell& c : open_failures) {
    o = check_tptd(c);
    if (o.failed()) {
      failing = c;
      break;
    }
  }
  ASSERT_TRUE(o.failed()) << "no open TPTD failure left to shrink: put a current one in this test";
  Outcome small;
  const Cell s = shrink_failure(failing, o, &small);
  EXPECT_EQ(small.kind, o.kind);
  const fs::path dir = fs::temp_directory_path() / ("tptd_fuzz_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  CorpusEntry e;
  e.cell = s;
  e.kind = small.kind;
  e.intervals = small.intervals;
  const std::string path = write_entry(dir.string(), e);
  EXPECT_EQ(replay(read_entry(path)), "");
  fs::remove_all(dir);
}
