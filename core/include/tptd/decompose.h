#pragma once
// One entry point for the single-cell schemes that need nothing but the cell.
//
// Start here for tptd_core (namespace tptd), the library of one trilinear cell: a Cell (cell.h,
// corners numbered as in cube.h) goes in; a Decomposition (decomposition.h: vertices that know
// which corner or saddle they stand for, positively oriented tets tiling the unit cube, and the
// decisions taken) comes out. Main entry points:
//   decompose (here)               5-fold, 6-fold or TPTD, chosen by Scheme
//   cell_saddles (saddles.h)       the face and body saddles, which decide the TPTD case
//   decompose_tptd (tptd.h)        TPTD; decompose_five_fold, decompose_six_fold likewise, each
//                                  also in an out-parameter form that reuses storage
//   decompose_std (std_single.h)   STD for one isovalue (CTD's building block in volume/)
//   check_tiling (tiling_check.h)  the double-precision geometric check of a decomposition
// Whole volumes are tptd_volume's job (volume/), the exact proof tptd_verify's (verify/). core
// depends on nothing else of ours, and never on CGAL or GMP.
#include "tptd/cell.h"
#include "tptd/decomposition.h"

namespace tptd {

// @param[in] cell    the eight corner values
// @param[in] scheme  five_fold (parity 0), six_fold or tptd
// @return  the decomposition: the 8 corners first; TPTD adds the cell's counted saddles
// @throws std::invalid_argument  for std_single and ctd, which need an isovalue or an interval
//                                (see the volume functions), and for a NaN or infinite value (as
//                                the CLI rejects them; the oracle's certify() does the same)
// @throws ImpossibleCaseError    (tptd.h) TPTD on saddle counts the paper says cannot occur
Decomposition decompose(const Cell& cell, Scheme scheme);

}  // namespace tptd
