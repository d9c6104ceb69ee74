#pragma once
// Where cases looks up an MC33 configuration at a given double isovalue: the interval of an exact
// analysis that holds it. The configurations themselves (names, expected S, the namer) are the
// oracle's: tptd/verify/topology.h (verify::mc33_configuration).
// Start here: interval_containing; catalogue.h's mc33_at names the configuration.
#include "tptd/verify/exact_analysis.h"

namespace tptd::cases {

// The interval of analysis `a` that contains w, or -1 when w lies within `margin` of a level
// approximation (then it may be a level: too close to call without exact arithmetic).
// @param[in] a       verify::analyze_exact's result
// @param[in] w       the isovalue
// @param[in] margin  relative: |level - w| <= margin * (1 + |w|) counts as too close
// @return  0..a.level_count, or -1
int interval_containing(const verify::ExactAnalysis& a, double w, double margin = 1e-9);

}  // namespace tptd::cases
