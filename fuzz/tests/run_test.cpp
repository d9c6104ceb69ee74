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
  // Open TPTD failures of the committed corpus (F10, mixed extreme magnitudes: tptd-5f3570e4,
  // tptd-9f8331f5). When core fixes them, replace them by another open failure. (tptd-4d74fb35
  // and tptd-9e71efb1 were here until face saddles were placed 1/1024 inside their face.)
  const std::vector<Cell> open_failures = {
      Cell{{1, 1.7976931348623157e+308, 1.7976931348623157e+308, -5, 3, 1, 1, 3}},
      Cell{{-1, 2, 2.5e-323, -3e-323, 2, -1e+300, -1, 2}},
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

// merge_shards of real shards: every count of the unsharded run (timings aside).
TEST(Run, MergedShardsCountAsTheUnshardedRun) {
  RunOptions o;
  o.cells = 240;
  o.seed = 3;
  const RunSummary whole = run(o);
  std::vector<RunSummary> parts;
  for (int i = 0; i < 3; ++i) {
    o.shard = i;
    o.shards = 3;
    parts.push_back(run(o));
  }
  bool exact = false;
  const RunSummary m = merge_shards(parts, &exact);
  EXPECT_TRUE(exact);
  EXPECT_EQ(m.options.shards, 1);
  EXPECT_EQ(m.cells, whole.cells);
  EXPECT_EQ(m.last_item, whole.last_item);
  EXPECT_EQ(m.failures, whole.failures);
  EXPECT_EQ(m.shrunk, whole.shrunk);
  ASSERT_EQ(m.dists.size(), whole.dists.size());
  for (const auto& [d, dc] : whole.dists) {
    EXPECT_EQ(m.dists.at(d).cells, dc.cells);
    EXPECT_EQ(m.dists.at(d).failure_kinds, dc.failure_kinds);
    for (const auto& [sc, c] : dc.schemes) {
      const auto& t = m.dists.at(d).schemes.at(sc);
      EXPECT_EQ(t.checked, c.checked);
      EXPECT_EQ(t.certified, c.certified);
      EXPECT_EQ(t.failures, c.failures);
      EXPECT_EQ(t.disagreements, c.disagreements);
      EXPECT_EQ(t.disagreements_certified, c.disagreements_certified);
      EXPECT_EQ(t.skipped, c.skipped);
    }
  }
  EXPECT_EQ(m.listed.size(), whole.listed.size());
}

// The shrink and listing decisions of one run, replayed on the shards' listed failures in item
// order: at most two shrunk per shrink key, max_shrink in all, the others listed (unshrunk) while
// fewer than max_listed are listed.
TEST(Run, MergeShrinksAndListsAsOneRun) {
  RunOptions o;
  o.dists = {Dist::uniform};
  o.schemes = {Scheme::tptd};
  o.shards = 2;
  o.max_shrink = 20;
  o.max_listed = 3;
  auto failure = [](long item, const char* key) {
    Failure f;
    f.item = item;
    f.index = std::uint64_t(item);
    f.dist = Dist::uniform;
    f.shrink_key = key;
    f.outcome.kind = cases::CheckKind::wrong_topology;
    f.cell = Cell{{1, 2, 3, 4, 5, 6, 7, double(item)}};
    f.shrunk = true;
    f.shrunk_cell = Cell{{1, 0, 0, 0, 0, 0, 0, double(item)}};
    f.shrunk_outcome.kind = cases::CheckKind::wrong_topology;
    f.file = "corpus/tptd-" + std::to_string(item) + ".cell";
    f.command = "tptd fuzz --replay " + f.file;
    return f;
  };
  RunSummary a, b;
  a.options = b.options = o;
  b.options.shard = 1;
  a.listed = {failure(0, "k"), failure(2, "k"), failure(6, "j")};
  b.listed = {failure(1, "k"), failure(3, "j"), failure(5, "j")};
  a.shrunk = b.shrunk = 3;
  a.failures = b.failures = 3;
  bool exact = false;
  const RunSummary m = merge_shards({b, a}, &exact);
  EXPECT_TRUE(exact);
  EXPECT_EQ(m.failures, 6);
  // One run: 0 k shrunk, 1 k shrunk, 2 k third of its key: listed unshrunk (3 listed), 3 j and
  // 5 j shrunk, 6 j third of its key with the list full: left out.
  ASSERT_EQ(m.listed.size(), 5u);
  const long items[] = {0, 1, 2, 3, 5};
  const bool shrunk[] = {true, true, false, true, true};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(m.listed[i].item, items[i]);
    EXPECT_EQ(m.listed[i].shrunk, shrunk[i]) << i;
    EXPECT_EQ(m.listed[i].shrunk_cell.values == m.listed[i].cell.values, !shrunk[i]) << i;
    EXPECT_EQ(m.listed[i].file.empty(), !shrunk[i]) << i;
  }
  EXPECT_EQ(m.listed[2].command, "tptd verify 1 2 3 4 5 6 7 2 --scheme tptd");
  EXPECT_EQ(m.shrunk, 4);
  // A shard that spent its whole shrink budget: the listing is not guaranteed.
  a.options.max_shrink = b.options.max_shrink = 3;
  merge_shards({a, b}, &exact);
  EXPECT_FALSE(exact);
}
