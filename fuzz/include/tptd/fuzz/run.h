#pragma once
// The fuzz run: global item g = 0, 1, 2, ... is cell g / D of distribution dists[g % D] (D =
// dists.size()), so a distribution's cells are the same whether it runs alone or in the mix. A
// shard i/n takes the items whose cell index (g / D) is i mod n: the n shards together cover
// exactly the unsharded run. --cells N: the items g < start + N of the unsharded run; --seconds T:
// stop after T.
//
// Start here for tptd_fuzz (namespace tptd::fuzz), the cube fuzzer behind `tptd fuzz`: run (here)
// draws cells (distributions.h), checks each scheme on them (check.h), shrinks the failures and
// writes them to the corpus (corpus.h), which the tests replay. tptd_fuzz depends on cases,
// verify, volume, io, core and text.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "tptd/fuzz/check.h"
#include "tptd/fuzz/distributions.h"

namespace tptd::fuzz {

struct RunOptions {
  std::vector<Dist> dists = all_distributions();
  std::vector<Scheme> schemes = {Scheme::tptd, Scheme::std_single, Scheme::ctd};
  std::uint64_t seed = 1;
  long start = 0;             // first global item
  long cells = -1;            // items of the unsharded run (-1: no limit)
  double seconds = -1;        // wall-clock limit (-1: none)
  int shard = 0, shards = 1;  // shards >= 1, 0 <= shard < shards (not checked)
  int max_shrink = 20;        // failures shrunk per run, at most two per (dist, scheme, kind;
                              // tptd: also exact case, disagreement topic)
  int max_listed = 50;        // failures kept in the summary (besides the shrunk ones)
  std::string corpus_dir;     // "" : nothing written
  // Called after every cell (the caller throttles).
  std::function<void(const struct RunSummary&, double elapsed)> progress;
};

struct SchemeCounts {
  long checked = 0;  // cells (std: (cell, interval); ctd: (cell, a, b)) checked
  long certified = 0;
  long failures = 0;
  long disagreements = 0;  // tptd: double decisions differ from the exact ones (certified or not)
  long disagreements_certified = 0;  // ... and the certificate holds anyway (not failures)
  long skipped = 0;                  // std/ctd: no (pair of) exact isovalue interval(s)
  double seconds = 0;
};

struct DistCounts {
  long cells = 0;
  double seconds = 0;  // checking time, shrinking left out
  std::map<Scheme, SchemeCounts> schemes;
  std::map<std::pair<Scheme, cases::CheckKind>, long> failure_kinds;  // failures per scheme, kind
};

struct Failure {
  long item = 0;  // global item g (index = cell index g / D of dist)
  Dist dist;
  std::uint64_t index = 0;
  std::string variant;
  Cell cell;
  Outcome outcome;
  bool shrunk = false;
  Cell shrunk_cell;
  Outcome shrunk_outcome;
  std::string file;  // corpus file (when written or already there)
  bool new_file = false;
  std::string command;     // one line that reproduces it
  std::string shrink_key;  // what the cap of two shrunk failures per kind counts
};

// A decision disagreement on a certified cell (not a failure), as the reports list it.
struct DisagreementExample {
  long item = 0;     // global item
  std::string text;  // "dist #i: v0..v7: what differs"
};

struct RunSummary {
  RunOptions options;
  long cells = 0;
  long last_item = -1;
  double seconds = 0;  // wall clock, shrinking included
  double shrink_seconds =
      0;  // spent shrinking (left out of the per-distribution and per-scheme rates)
  int shrunk = 0;
  std::map<Dist, DistCounts> dists;
  long failures = 0;
  std::vector<Failure> listed;
  std::vector<DisagreementExample> disagreement_examples;  // the first 20
  int exit_status() const { return failures ? 1 : 0; }
};

// Check failures are counted and listed, not thrown; a corpus file that cannot be written is
// noted in Failure::file ("(not written: ...)").
// @param[in] options  dists non-empty; cells >= 0 or seconds >= 0, else the run never ends
// @return  the counts per distribution and scheme, the listed failures, and exit_status()
RunSummary run(const RunOptions& options);

// Whether two runs are shards of one campaign: every option but the shard index, the corpus
// directory and the progress callback equal.
bool same_campaign(const RunOptions& a, const RunOptions& b);
// Adds one shard's summary to `total` (shards of one campaign, total.options the campaign's):
// counts added, checking times added, total.seconds the longest (shards run side by side); the
// listed failures and disagreement examples merged in item order, then the shrink budget, the
// cap per kind and the listing limit of one run applied: a failure a shard shrank that one run
// would not is listed unshrunk (its corpus file, written by the shard, stays).
// @return  false when the shard spent its whole shrink budget (then it may have left unshrunk, or
//          unlisted, a failure one run would shrink: the listing may differ from the unsharded
//          run's; the counts never do)
bool add(RunSummary& total, const RunSummary& part);
// @param[in]  shards         the summaries of shards 0..n-1 of one campaign, any order
// @param[out] listing_exact  (optional) whether every add() returned true
// @return  the unsharded run's summary (shard 0 of 1), times apart
RunSummary merge_shards(const std::vector<RunSummary>& shards, bool* listing_exact = nullptr);

// The reports of a run are formatted by the CLI (cli/fuzz_report.h).

}  // namespace tptd::fuzz
