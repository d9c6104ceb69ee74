#pragma once
// The proof-of-correctness run: exact certificates (verify/) of TPTD on every catalogue entry and
// on N seeded random cells, with 5-fold (both parities) and 6-fold measured on the same cells,
// failure rates per MC33 configuration, and every TPTD failure shrunk to a small counterexample.
// Returns the tallies and the failures; the CLI formats them (cli/prove_report.h).
//
// Start here for tptd_cases (namespace tptd::cases), the case catalogue and the proof run built on
// the oracle: prove (here, `tptd prove`); the catalogue and its search (catalogue.h, ctd.h); the
// one-cell STD and CTD checks (cell_checks.h); the seeded cell stream of every random campaign
// (cell_stream.h); the generated tables and pictures (tables.h, pictures.h); cube symmetries and
// sign classes (symmetry.h). tptd_cases depends on verify, volume, core and text.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/verify/certificate.h"

namespace tptd::cases {

struct ProveOptions {
  long random = 0;            // random cells (uniform in [-1, 1), cell i = random_cell(seed, i))
  std::uint64_t seed = 1;     // the campaign of the random cells and blocks
  int shard = 0, shards = 1;  // this run takes the items whose global index % shards == shard
                              // (shards >= 1, 0 <= shard < shards; not checked)
  bool catalogue = true;      // the catalogue entries (items 0..C-1, before the random cells)
  bool known_gaps = false;    // also the known-gap cells (after the catalogue)
  bool shrink = true;         // shrink failures of the must-pass schemes
  int max_shrunk = 20;        // shrink at most this many (the rest are listed unshrunk)
  std::vector<std::string> must_pass = {"tptd", "std",
                                        "ctd"};  // schemes whose failures fail the run
                                                 // ("tptd", "6fold", "5fold/0", "5fold/1", "std")
  bool std_single = true;  // also STD (one isovalue): every interval of catalogue entries, one
                           // seeded interval per random cell
  // Seeded random 2-cell CTD blocks (after the CTD catalogue entries): values uniform in [-1, 1)
  // (odd blocks: integers in [-9, 9]), pairs where B holds exactly one threshold preferred,
  // thresholds two of cell A's exact isovalues that A both contains; checked by check_block where
  // it applies (counted in ctd_block_stats; ctd_random_blocks_skipped where it does not).
  long random_blocks = 0;
  bool ctd = true;  // also CTD + Nielson-Sung interval volumes: every pair of intervals
                    // of catalogue entries, one seeded pair per random cell
};

// The schemes of a run, in table order. TPTD first: it is the one that must not fail.
struct ProveScheme {
  Scheme scheme;
  int parity;        // 5-fold pattern
  const char* name;  // "tptd", "6fold", "5fold/0", "5fold/1"
};
// @return  tptd, 6fold, 5fold/0, 5fold/1 (static storage)
const std::vector<ProveScheme>& prove_schemes();

struct SchemeStats {
  long cells = 0, intervals = 0;
  long failed_cells = 0;  // some decided interval differs, or invalid
  long failing_intervals = 0;
  long undecided_cells = 0;  // not failed, but some interval undecided (degenerate)
  long undecided_intervals = 0;
  long invalid_cells = 0;
  long degenerate_cells = 0;  // the oracle reports a degeneracy
  double seconds = 0;
};

struct ConfigStats {
  long intervals = 0;
  std::vector<long> failing;  // per scheme
};

struct ProveFailure {
  long item = 0;            // global item index (the run lists failures in item order)
  bool shrinkable = false;  // has a shrink predicate: counts against ProveOptions::max_shrunk
  std::string source;       // catalogue id, "random #i" or "random block #i"
  std::string scheme;       // "tptd", "6fold", "5fold/0", "5fold/1", "std", "ctd", "ctd block"
  Cell cell;                // ctd blocks: cell A
  Cell shrunk;              // == cell when not shrunk
  std::string variant;      // TPTD variant of the cell ("" for the CTD catalogue and blocks)
  bool known_gap = false;   // a documented gap: fallback without a matching alternative
  // tptd, 6fold, 5fold/*: the certificate's rows that are undecided or do not match, and whether
  // the decomposition is invalid.
  std::vector<verify::IntervalRow> rows;
  bool invalid = false;
  // std: {w}, the isovalue checked; ctd and ctd blocks: {alpha, beta}.
  std::vector<double> isovalues;
  std::vector<double> block_values;  // random ctd blocks: the 12 samples (catalogue ones: by id)
  std::string detail;                // std, ctd, ctd blocks: what the check found
};

// A cell on which the oracle's methods M and C disagree (on the TPTD certificate).
struct McDisagreement {
  std::string source;
  Cell cell;
  long item = 0;  // global item index
};

struct ProveResult {
  ProveOptions options;
  long items = 0;                                     // items of this shard
  std::vector<SchemeStats> schemes;                   // per prove_schemes()
  std::map<std::string, ConfigStats> configurations;  // by MC33 configuration of the interval
  std::vector<ProveFailure> failures;  // failures of the must-pass schemes (every one)
  // STD at single isovalues (the interval's exact isovalue): exact positivity of every tet at the
  // exact and at the emitted positions, exact volume 1, PL topology at w equal to the trilinear
  // one. And the oracle's own STD face rule (verify::CertifyOptions::std_isovalue): every face
  // split at its face saddle exactly when it is ambiguous at w (exact), else along the Kuhn
  // diagonal.
  SchemeStats std_stats;         // cells = (cell, isovalue) pairs
  long std_face_checks = 0;      // faces checked against the STD face rule
  long std_faces_ambiguous = 0;  // of them: ambiguous at w (must be split)
  std::map<std::string, std::array<long, 2>> std_configurations;  // sampled, failing
  // CTD: the interval-volume tets of V(a, b) that CTD + Nielson-Sung produce on the cell (a
  // one-cell volume), their own Z/2 simplicial homology against the trilinear V(a, b) (method M
  // with Mayer-Vietoris). cells = (cell, a, b) triples.
  SchemeStats ctd_stats;
  // The CTD catalogue's 2-cell blocks (cases/ctd.h, check_block); cells = blocks.
  SchemeStats ctd_block_stats;
  long ctd_random_block_fixes = 0;     // pyramid fixes in the checked random blocks
  long ctd_random_blocks_skipped = 0;  // random blocks the exact block check does not apply to
  long mc_disagreements = 0;           // intervals
  std::vector<McDisagreement> mc_disagreement_cells;  // the first 20
  double seconds = 0;
  // Whether a scheme, by index into prove_schemes() or by name, is in options.must_pass.
  bool must_pass(size_t scheme) const;
  bool must_pass(const std::string& name) const;
  // The exit status: 1 on any must-pass scheme's cell not certified or any M/C disagreement.
  // @return  0 or 1 (failed and undecided cells both count as not certified)
  int exit_status() const;
};

// Deterministic for given options; the shards of a run cover exactly the unsharded run's items.
// @param[in] options  what to certify, the random campaign, the shard and the must-pass schemes
// @return  the tallies per scheme and MC33 configuration, the STD and CTD stats, every failure of
//          a must-pass scheme (with shrink, the first max_shrunk shrunk) and the first 20 cells
//          with M/C disagreements
ProveResult prove(const ProveOptions& options);

// Whether two runs are shards of one campaign: every option equal but the shard index.
bool same_campaign(const ProveOptions& a, const ProveOptions& b);
// Adds the result of one shard to `total` (shards of one campaign, total.options the campaign's):
// every count added, per-scheme seconds added (checking time), total.seconds the longest (shards
// run side by side); failures and M/C disagreement cells merged in item order, then the shrink
// budget and the first-20 rule of one run applied, so that the campaign's shards added up give
// exactly the unsharded run's result, times apart.
void add(ProveResult& total, const ProveResult& part);
// @param[in] shards  the results of shards 0..n-1 of one campaign, any order
// @return  the unsharded run's result (options.shard 0 of 1), times apart
ProveResult merge_shards(const std::vector<ProveResult>& shards);

}  // namespace tptd::cases
