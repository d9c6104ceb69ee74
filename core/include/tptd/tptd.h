#pragma once
// Topology preserving tetrahedral decomposition (TPTD) of one trilinear cell (paper section 4).
//
// Face rule, obeyed on every face: a face with a face saddle strictly inside is split into four
// triangles at that saddle; a face without one into two along kuhn_face_diagonal(face).
// The case rules live one per file: tptd_case_i_six_fold.cpp, tptd_case_ii_face_apex.cpp,
// tptd_case_iii_body_apex.cpp, tptd_case_iv_diamond.cpp, tptd_case_v_two_pyramids.cpp.
//
// Start here: decompose_tptd(cell). The library's overview and its other entry points:
// decompose.h.
#include <stdexcept>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd {

// Thrown when a cell's saddle counts fall in a combination the paper says cannot occur
// (s_f = 5, or s_b = 2 with s_f < 6). The message names the counts and the cell.
class ImpossibleCaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// @param[in]  cell     the eight corner values, finite (not checked)
// @param[in]  saddles  cell_saddles(cell)
// @param[out] out      replaced by the corners, the counted face saddles (face order), the body
//                      saddles (small, big) and the tets; out.decisions records the case and
//                      its choices
// @throws ImpossibleCaseError  for an impossible combination (out is then left unchanged)
void decompose_tptd(const Cell& cell, const CellSaddles& saddles, Decomposition& out);
// The same, returned, with the saddles computed here.
// @throws std::invalid_argument  for a NaN or infinite value (require_finite, cell.h)
// @throws ImpossibleCaseError    as above
Decomposition decompose_tptd(const Cell& cell);

}  // namespace tptd
