// The proof run: shards cover exactly the unsharded run; random cells depend only on (seed, index).
#include <gtest/gtest.h>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_stream.h"
#include "tptd/cases/prove.h"
#include "tptd/cases/text.h"
#include "tptd/verify/certificate.h"

using namespace tptd::cases;

TEST(Prove, ShardsCoverExactlyTheUnshardedRun) {
  ProveOptions o;
  o.random = 300;
  o.seed = 7;
  o.shrink = false;
  o.catalogue =
      false;  // keeps it quick: CTD certifies every pair of intervals of a catalogue entry
  o.must_pass = {"tptd"};
  const auto whole = prove(o);
  long items = 0;
  std::vector<SchemeStats> sum(whole.schemes.size());
  std::map<std::string, long> config_intervals;
  long std_cells = 0, ctd_cells = 0, std_failed = 0, ctd_failed = 0;
  for (int i = 0; i < 3; ++i) {
    o.shard = i;
    o.shards = 3;
    const auto part = prove(o);
    items += part.items;
    for (size_t s = 0; s < sum.size(); ++s) {
      sum[s].cells += part.schemes[s].cells;
      sum[s].intervals += part.schemes[s].intervals;
      sum[s].failed_cells += part.schemes[s].failed_cells;
      sum[s].failing_intervals += part.schemes[s].failing_intervals;
    }
    for (const auto& [k, v] : part.configurations) config_intervals[k] += v.intervals;
    std_cells += part.std_stats.cells;
    ctd_cells += part.ctd_stats.cells;
    std_failed += part.std_stats.failed_cells;
    ctd_failed += part.ctd_stats.failed_cells;
  }
  EXPECT_EQ(std_cells, whole.std_stats.cells);
  EXPECT_EQ(ctd_cells, whole.ctd_stats.cells);
  EXPECT_EQ(std_failed, whole.std_stats.failed_cells);
  EXPECT_EQ(ctd_failed, whole.ctd_stats.failed_cells);
  EXPECT_EQ(ctd_cells, 300);
  EXPECT_EQ(items, whole.items);
  for (size_t s = 0; s < sum.size(); ++s) {
    EXPECT_EQ(sum[s].cells, whole.schemes[s].cells);
    EXPECT_EQ(sum[s].intervals, whole.schemes[s].intervals);
    EXPECT_EQ(sum[s].failed_cells, whole.schemes[s].failed_cells);
    EXPECT_EQ(sum[s].failing_intervals, whole.schemes[s].failing_intervals);
  }
  for (const auto& [k, v] : whole.configurations) EXPECT_EQ(config_intervals[k], v.intervals) << k;
}

// Random item i is the stream's cell i (cases/cell_stream.h, tested there).
TEST(Prove, RandomItemsAreTheCellStream) {
  ProveOptions o;
  o.catalogue = false;
  o.random = 12;
  o.seed = 5;
  o.shrink = false;
  o.std_single = o.ctd = false;
  o.must_pass = {"6fold"};
  const auto r = prove(o);
  ASSERT_FALSE(r.failures.empty());
  for (const auto& f : r.failures) {
    ASSERT_EQ(f.source.rfind("random #", 0), 0u) << f.source;
    EXPECT_EQ(f.cell.values, random_cell(5, std::stoul(f.source.substr(8))).values) << f.source;
  }
}

TEST(Prove, SixFoldAndFiveFoldFailOnAmbiguousCellsTptdDoesNot) {
  ProveOptions o;
  o.random = 200;
  o.shrink = false;
  o.must_pass = {"tptd"};
  o.std_single = o.ctd = false;
  const auto r = prove(o);
  EXPECT_EQ(r.schemes[0].failed_cells, 0);
  EXPECT_GT(r.schemes[1].failed_cells, 0);
  EXPECT_GT(r.schemes[2].failed_cells, 0);
  EXPECT_EQ(r.exit_status(), 0);
}

// Known gaps (kept cells on which TPTD currently fails): today there are none, and a --known-gaps
// run over them must fail exactly when some are listed, one failure per listed cell.
TEST(Prove, KnownGapsFailAndAreListed) {
  EXPECT_TRUE(known_gap_cells().empty()) << "a known gap was added: document it in docs/proof.md";
  ProveOptions o;
  o.catalogue = false;
  o.known_gaps = true;
  o.shrink = false;
  const auto r = prove(o);
  EXPECT_EQ(r.exit_status(), known_gap_cells().empty() ? 0 : 1);
  EXPECT_EQ(long(r.failures.size()), r.items);
}

// The failure path (listing, shrinking, exit status) on a scheme that does fail: 6-fold.
TEST(Prove, FailuresOfARequiredSchemeAreListedAndShrunk) {
  ProveOptions o;
  o.catalogue = false;
  o.random = 6;
  o.seed = 3;
  o.max_shrunk = 2;
  o.must_pass = {"6fold"};
  o.std_single = o.ctd = false;
  const auto r = prove(o);
  EXPECT_EQ(r.exit_status(), 1);
  ASSERT_GE(r.failures.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const auto& f = r.failures[i];
    EXPECT_EQ(f.scheme, "6fold");
    ASSERT_FALSE(f.rows.empty());
    for (const auto& row : f.rows) EXPECT_TRUE(!row.decided || !row.match) << row.index;
    EXPECT_TRUE(simplicity(f.shrunk) < simplicity(f.cell)) << values_text(f.shrunk);
    EXPECT_FALSE(tptd::verify::certify(f.shrunk, tptd::Scheme::six_fold).certified());
  }
}

// The shards of a campaign added up (merge_shards) are the unsharded run, times apart: counts,
// failures in item order and the shrink budget spent as one run spends it.
TEST(Prove, MergedShardsAreTheUnshardedRun) {
  ProveOptions o;
  o.catalogue = false;
  o.random = 40;
  o.seed = 3;
  o.max_shrunk = 3;
  o.must_pass = {"6fold", "tptd"};
  const auto whole = prove(o);
  ASSERT_GT(whole.failures.size(), 4u);  // more failures than the shrink budget
  for (int n : {2, 3}) {
    std::vector<ProveResult> shards;
    for (int i = n - 1; i >= 0; --i) {  // any order
      o.shard = i;
      o.shards = n;
      shards.push_back(prove(o));
      EXPECT_TRUE(same_campaign(shards.front().options, shards.back().options));
    }
    const auto m = merge_shards(shards);
    EXPECT_EQ(m.options.shard, 0);
    EXPECT_EQ(m.options.shards, 1);
    EXPECT_EQ(m.items, whole.items);
    auto same = [](const SchemeStats& a, const SchemeStats& b) {
      return a.cells == b.cells && a.intervals == b.intervals && a.failed_cells == b.failed_cells &&
             a.failing_intervals == b.failing_intervals && a.undecided_cells == b.undecided_cells &&
             a.undecided_intervals == b.undecided_intervals && a.invalid_cells == b.invalid_cells &&
             a.degenerate_cells == b.degenerate_cells;
    };
    ASSERT_EQ(m.schemes.size(), whole.schemes.size());
    for (size_t s = 0; s < m.schemes.size(); ++s) EXPECT_TRUE(same(m.schemes[s], whole.schemes[s]));
    EXPECT_TRUE(same(m.std_stats, whole.std_stats));
    EXPECT_TRUE(same(m.ctd_stats, whole.ctd_stats));
    EXPECT_TRUE(same(m.ctd_block_stats, whole.ctd_block_stats));
    EXPECT_EQ(m.std_face_checks, whole.std_face_checks);
    EXPECT_EQ(m.std_faces_ambiguous, whole.std_faces_ambiguous);
    EXPECT_EQ(m.std_configurations, whole.std_configurations);
    ASSERT_EQ(m.configurations.size(), whole.configurations.size());
    for (const auto& [k, v] : whole.configurations) {
      EXPECT_EQ(m.configurations.at(k).intervals, v.intervals) << k;
      EXPECT_EQ(m.configurations.at(k).failing, v.failing) << k;
    }
    ASSERT_EQ(m.failures.size(), whole.failures.size());
    for (size_t i = 0; i < m.failures.size(); ++i) {
      const auto &a = m.failures[i], &b = whole.failures[i];
      EXPECT_EQ(a.item, b.item);
      EXPECT_EQ(a.source, b.source);
      EXPECT_EQ(a.scheme, b.scheme);
      EXPECT_EQ(a.cell.values, b.cell.values);
      EXPECT_EQ(a.shrunk.values, b.shrunk.values) << i;
      EXPECT_EQ(a.rows.size(), b.rows.size());
    }
    EXPECT_EQ(m.mc_disagreements, whole.mc_disagreements);
    EXPECT_EQ(m.exit_status(), whole.exit_status());
  }
}
