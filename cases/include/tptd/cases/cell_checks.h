#pragma once
// The one-cell STD and CTD checks of `tptd prove` and `tptd fuzz`, and the kinds of their outcomes.
//  std: STD (decompose_std) at the exact isovalue w of one interval: exact positivity of every tet
//       at the exact and at the emitted positions, exact volume 1, the oracle's STD face rule, and
//       the PL topology at w equal to the trilinear one.
//  ctd: the interval-volume tets of V(a, b) that CTD + Nielson-Sung produce on the cell (a one-cell
//       volume), by their own Z/2 homology, against the trilinear V(a, b).
// Callers count and sort outcomes by `kind`; `detail` is for people (rewording it changes no
// statistic).
//
// Start here: std_check(cell, interval), ctd_check(cell, interval_a, interval_b); `tptd prove`
// uses the _at forms.
#include <array>
#include <string>
#include <string_view>

#include "tptd/cell.h"
#include "tptd/verify/certificate.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"

namespace tptd::cases {

enum class CheckKind : unsigned char {
  certified,
  invalid,          // not a valid decomposition (face rule, tiling, positivity, volume), or
                    // decompose_std threw
  wrong_topology,   // valid, but the PL topology differs from the trilinear one
  undecided,        // the exact comparison cannot be made (degenerate, an isovalue at a critical
                    // value, the trilinear topology undecided)
  mc_disagreement,  // the oracle's methods M and C differ (tptd fuzz's TPTD check)
  exception,        // the code under test threw
  error,            // the check does not apply (no such interval, bad thresholds)
};

// "certified", "invalid", "wrong topology", "undecided", "mc disagreement", "exception", "error".
std::string_view to_string(CheckKind kind);
// The inverse of to_string; false on any other text.
// @param[in]  text  one of the names above
// @param[out] out   the kind; unchanged when false is returned
bool parse_check_kind(std::string_view text, CheckKind& out);

struct CheckResult {
  CheckKind kind = CheckKind::certified;
  std::string detail;  // "" when certified; else what was found, in words
  bool certified() const { return kind == CheckKind::certified; }
};

// STD at the exact isovalue of interval `interval` of the cell's own exact levels (no
// decomposition). error when that interval has no exact dyadic isovalue.
// @param[in] cell      the eight corner values
// @param[in] interval  0..level_count of verify::analyze_exact(cell, nullptr); error outside
// @return  the outcome; a throw of decompose_std is `invalid`
// @throws std::invalid_argument  for a NaN or infinite value (analyze_exact)
CheckResult std_check(const Cell& cell, int interval);
// CTD on V(a, b), a and b the exact isovalues of intervals interval_a < interval_b, with the
// trilinear topology of the certificate (method M, method C where M is undecided).
// @param[in] cell                    the eight corner values
// @param[in] interval_a, interval_b  0 <= interval_a < interval_b <= level_count; error otherwise
// @return  the outcome; a throw of the volume code is `exception`
// @throws std::invalid_argument  for a NaN or infinite value (analyze_exact)
CheckResult ctd_check(const Cell& cell, int interval_a, int interval_b);

// The same checks on what `tptd prove` has at hand already.
// STD at the exact isovalue w = source.isovalue[interval] of `source` (an exact analysis of the
// same cell, with or without a decomposition). faces (in/out, may be null): {faces checked
// against the STD face rule, of them ambiguous at w} are added to it.
// @param[in]     cell      the eight corner values
// @param[in]     source    analyze_exact of this cell
// @param[in]     interval  0..source.level_count whose isovalue is an exact dyadic (not checked)
// @param[in,out] faces     null, or the two counters
CheckResult std_check_at(const Cell& cell, const verify::ExactAnalysis& source, int interval,
                         std::array<long, 2>* faces = nullptr);
// CTD on V(a, b) against the trilinear V from the topologies at a and at b (decided ones).
// @param[in] cell        the eight corner values
// @param[in] a, b        the thresholds, a < b (a > b: `exception`, from interval_volume)
// @param[in] at_a, at_b  the cell's trilinear topologies at a and at b
// @return  certified when the tets' Z/2 Betti numbers equal V's (and b3 == 0)
CheckResult ctd_check_at(const Cell& cell, double a, double b, const verify::Topology& at_a,
                         const verify::Topology& at_b);

// A certificate row as the checks and `tptd prove` print it:
// "k: (lower, upper) trilinear (U+)(U-)(S) pl (U+)(U-)(S) [configuration]".
// @param[in] row  a row of a verify::Certificate
std::string row_text(const verify::IntervalRow& row);

}  // namespace tptd::cases
