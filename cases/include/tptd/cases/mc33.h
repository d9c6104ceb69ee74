#pragma once
// Where cases looks up an MC33 configuration at a given double isovalue: the interval of an exact
// analysis that holds it. The configurations themselves (names, expected S, the namer) are the
// oracle's: tptd/verify/topology.h (verify::mc33_configuration).
#include "tptd/verify/exact_analysis.h"

namespace tptd::cases {

// The interval of analysis `a` that contains w, or -1 when w lies within `margin` of a level
// approximation (then it may be a level: too close to call without exact arithmetic).
int interval_containing(const verify::ExactAnalysis& a, double w, double margin = 1e-9);

}  // namespace tptd::cases
