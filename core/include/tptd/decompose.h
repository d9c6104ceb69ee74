#pragma once
// One entry point for the single-cell schemes that need nothing but the cell.
#include "tptd/cell.h"
#include "tptd/decomposition.h"

namespace tptd {

// scheme: five_fold (parity 0), six_fold or tptd. Throws std::invalid_argument for std_single and
// ctd, which need an isovalue or an interval (see the volume functions), and for a cell with a NaN
// or infinite value (as the CLI rejects them; the oracle's certify() does the same).
Decomposition decompose(const Cell& cell, Scheme scheme);

}  // namespace tptd
