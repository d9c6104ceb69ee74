#pragma once
// The case catalogue: representative cells for every MC33 configuration (isovalue 0) and for every
// TPTD case, (s_f, s_b) combination and sub-choice, found by `tptd cases search` and compiled in
// from src/generated/catalogue_cells.inc (written by that search, never by hand). Known gaps (cells
// where TPTD is documented to be topologically wrong) are kept apart, with their own kind.
//
// Start here: catalogue_cells() (what `tptd prove` certifies) and tptd_variant(cell).
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"

namespace tptd::cases {

struct CatalogueCell {
  const char* id;     // unique, e.g. "mc33-4.1.2", "tptd-ii-sf3"
  const char* kind;   // "mc33", "tptd", "std", "regression", "known_gap" or "counterexample"
  const char* label;  // the MC33 configuration or the TPTD variant the cell represents
  Cell cell;
  double
      isovalue;  // mc33 entries: the isovalue (0); std entries: the isovalue STD keeps; others: 0
};

// mc33, tptd and regression entries (what `tptd prove` certifies by default). Regressions
// (src/regressions.inc, hand-kept inputs) are cells on which TPTD once failed.
// @return  static storage, in the generated file's order
std::span<const CatalogueCell> catalogue_cells();
// Cells on which TPTD is known to fail, kept apart: kind "known_gap" (the documented fallback gap,
// docs/decomposition.md) and "counterexample" (other failures found by the search, reported to
// core): `tptd prove --known-gaps` certifies them.
std::span<const CatalogueCell> known_gap_cells();

// The TPTD variant of a cell: the case, the exact (s_f, s_b) and the sub-choice, e.g.
// "ii s_f=3", "iv diamond axis 1", "iv fallback (matches)", "v s_b=1 partner big",
// "v s_b=2 fallback (no match)". "" when the double counts disagree with the exact ones or the
// cell is degenerate (then it is no clean representative). Saddle counts the paper rules out
// give "impossible s_f=5 s_b=0" and the like.
// @param[in] cell   the eight corner values, finite
// @param[in] exact  verify::analyze_exact(cell, nullptr) (the second form computes it)
std::string tptd_variant(const Cell& cell, const verify::ExactAnalysis& exact);
// @throws std::invalid_argument  for a NaN or infinite value (analyze_exact)
std::string tptd_variant(const Cell& cell);
// "" when TPTD certifies on the cell, else "invalid decomposition", "wrong topology" or
// "undecided".
// @param[in] cell  the eight corner values; std::invalid_argument unless finite (certify)
std::string tptd_failure(const Cell& cell);

// MC33 configuration of a cell at isovalue w, by method C, confirmed by method M ("" when w is
// too close to a critical value, the interval is undecided, or M and C differ).
struct Mc33AtIsovalue {
  std::string name;
  int interval = -1;
  bool confirmed = false;  // method M's topology equals method C's
  verify::Topology topology;
};
// @param[in] cell   the eight corner values, finite
// @param[in] w      the isovalue
// @param[in] exact  verify::analyze_exact(cell, nullptr) (the second form computes it)
// @return  interval -1 when w is too close to a level (interval_containing, mc33.h); name ""
//          when M or C is undecided there; topology method C's
Mc33AtIsovalue mc33_at(const Cell& cell, double w, const verify::ExactAnalysis& exact);
// @throws std::invalid_argument  for a NaN or infinite value (analyze_exact)
Mc33AtIsovalue mc33_at(const Cell& cell, double w);

// Simplicity: total decimal digits, then distinct values, then the sum of |values|.
struct Simplicity {
  int decimals = 0, distinct = 0;
  double magnitude = 0;
  bool operator<(const Simplicity& o) const;
};
// @param[in] cell  the eight corner values
// @return  its simplicity; smaller is simpler (operator<)
Simplicity simplicity(const Cell& cell);

// Greedy shrinking: replaces single values by simpler ones (values already in the cell, their
// negatives, small integers, roundings) while `keep` holds, until nothing simpler keeps it.
// @param[in] cell        the start; keep(cell) should hold (not checked)
// @param[in] keep        the property to keep (called many times: the cost is in it)
// @param[in] max_rounds  at most this many accepted replacements
// @return  the simplest cell found (cell itself when nothing simpler keeps the property)
Cell shrink(const Cell& cell, const std::function<bool(const Cell&)>& keep, int max_rounds = 60);

// Searches (deterministic for a seed). progress may be null.
struct FoundCell {
  std::string label;
  Cell cell;
};
struct SearchReport {
  std::vector<FoundCell> mc33;  // one per configuration found (shrunk)
  std::vector<FoundCell> tptd;  // one per TPTD variant found (shrunk)
  struct StdCell {
    std::string label;
    Cell cell;
    double isovalue;
  };
  std::vector<StdCell> std_cells;          // one per STD case at one isovalue
  std::vector<FoundCell> known_gaps;       // variants with "no match" (the documented gap)
  std::vector<FoundCell> counterexamples;  // other cells on which TPTD fails: "variant: failure"
  std::vector<std::string> unlisted;       // configuration names met that are not in MC33's list
  long cells_tried = 0;
};
// @param[in] seed             the random stream
// @param[in] budget_per_case  how many random cells each part of the search draws
// @param[in] progress         null, or called with one line of progress text at a time
SearchReport search_catalogue(std::uint64_t seed, long budget_per_case,
                              const std::function<void(const std::string&)>& progress);
// The source of src/generated/catalogue_cells.inc for a search report.
// @param[in] r             search_catalogue's report
// @param[in] seed, budget  the search's arguments, recorded in the file's header comment
std::string catalogue_source(const SearchReport& r, std::uint64_t seed, long budget);

}  // namespace tptd::cases
