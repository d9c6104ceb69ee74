#pragma once
// One scheme's check of one cell, as the fuzzer and the corpus replay do it.
//  tptd: the exact certificate (verify::certify): valid at the exact and at the emitted positions,
//        every isovalue interval decided and PL == trilinear, methods M and C agree. The double
//        decisions vs the exact ones (certificate.disagreements) are recorded; a disagreement alone
//        is not a failure when the certificate still holds.
//  std:  cases::std_check on one interval (the cell-only exact levels; its exact isovalue).
//  ctd:  cases::ctd_check on one pair of intervals.
// None of these throws: an exception inside a check becomes kind `exception`.
//
// Start here: check_tptd(cell); checkable_intervals for what check_std and check_ctd take.
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/cases/cell_checks.h"
#include "tptd/cell.h"
#include "tptd/decomposition.h"

namespace tptd::fuzz {

struct Outcome {
  Scheme scheme = Scheme::tptd;
  // certified, or what failed: invalid, wrong_topology, undecided, mc_disagreement (methods M and
  // C of the oracle differ), exception (something threw), error (the check does not apply).
  cases::CheckKind kind = cases::CheckKind::certified;
  std::string detail;                      // what the check reported, in words
  std::vector<int> intervals;              // tptd: the failing rows; std: {j}; ctd: {j1, j2}
  std::vector<double> isovalues;           // std/ctd: the exact isovalues of those intervals
  std::vector<std::string> disagreements;  // tptd: double vs exact decisions
  bool degenerate = false;                 // the oracle reports a degeneracy of the cell
  std::string exact_case;                  // tptd: the exact case ("i".."v")
  bool failed() const { return kind != cases::CheckKind::certified; }
};

// @param[in] cell  the eight corner values (any doubles; non-finite ones give `exception`)
Outcome check_tptd(const Cell& cell);
// @param[in] interval  one of checkable_intervals(cell); any other gives `error`
Outcome check_std(const Cell& cell, int interval);
// @param[in] interval_a, interval_b  two of checkable_intervals(cell), interval_a < interval_b;
//                                   else `error`
Outcome check_ctd(const Cell& cell, int interval_a, int interval_b);

// The intervals of the cell (its own exact levels, no decomposition) whose isovalue is an exact
// dyadic double: the ones std/ctd can be checked on. Empty when the analysis throws.
// @param[in]  cell       the eight corner values
// @param[out] isovalues  null, or replaced by the exact isovalue of each interval returned
std::vector<int> checkable_intervals(const Cell& cell, std::vector<double>* isovalues = nullptr);

// Shrinks a failure (cases::shrink) keeping the scheme, the failure kind and, for std/ctd, the
// interval indices; a non-degenerate cell is not shrunk into a degenerate one. Returns the shrunk
// cell (== cell when nothing simpler keeps the failure) and its outcome in *out.
// @param[in]  cell     the failing cell
// @param[in]  failure  its outcome (scheme, kind, intervals, degenerate)
// @param[out] out      null, or the shrunk cell's outcome
Cell shrink_failure(const Cell& cell, const Outcome& failure, Outcome* out);

}  // namespace tptd::fuzz
