#pragma once
// One comparison of the exact global topology (verify/global_topology.h) with the independent
// brute-force reference (brute_force_reference.h): U+, U-, S at one isovalue, or one interval
// volume, counted in a ReferenceTally. The validation (docs/verification.md, "Validation against
// a brute-force reference") runs these on random grids (fuzz/reference_grids.h), the catalogue's
// cells and hand-built grids (verify/tests/reference/).
//
// Convergence criterion: the reference's results at r = 9 and r = 17 refinements per cell edge
// agree, and at r = 17 they do not change when w moves by +-2 (value range)/128 (and no refined
// sample may equal the isovalue); otherwise the case is discarded and counted. When an isovalue is
// critical the method must say so, and the comparison is made at the regular rational it names
// above it instead.
#include <optional>
#include <string>
#include <vector>

#include "tptd/cases/brute_force_reference.h"
#include "tptd/verify/global_topology.h"

namespace tptd::cases {

// Nested odd refinements (each grid contains the previous one; an odd r puts no sample at the
// midpoint of a grid edge, where symmetric data would hit a dyadic isovalue exactly).
constexpr int kReferenceCoarse = 9, kReferenceFine = 17;

struct ReferenceTally {
  long comparisons = 0, agreements = 0, disagreements = 0;
  long discarded = 0;          // the reference did not converge (r = 9 vs 17) or hit w exactly
  long not_representable = 0;  // values the reference cannot scale to integers
  long critical = 0;   // isovalues the method reported critical (compared at its regular neighbour)
  long undecided = 0;  // the method certified nothing (a failure of the method)
  std::vector<std::string> failures;  // one line per disagreement or undecided case
  void add(const ReferenceTally& o);
};

reference::RefGrid reference_grid(const verify::Grid& g);

// The reference's convergence criterion at w (above); the r = 17 result, or nullopt (discarded).
// representable: set false when the reference cannot hold the values.
std::optional<reference::RefLevel> converged_level(const verify::Grid& g, double w,
                                                   bool* representable);

// U+, U-, S at w (or at the regular neighbour the method names when w is critical).
void compare_level(const verify::Grid& g, double w, ReferenceTally& t);
// The interval volume A <= F <= B, a < b (each moved like compare_level's w when critical).
void compare_interval(const verify::Grid& g, double a, double b, ReferenceTally& t);

}  // namespace tptd::cases
