#pragma once
// 6-fold (Freudenthal/Kuhn) decomposition: six tetrahedra around the cube diagonal 0-7, identical
// in every cell. Every face is split along kuhn_face_diagonal(face). Start here:
// decompose_six_fold(cell).
#include "tptd/cell.h"
#include "tptd/decomposition.h"

namespace tptd {

// @param[in]  cell  the eight corner values, copied into the corner vertices (not checked)
// @param[out] out   replaced by 8 vertices (the corners) and 6 positively oriented tets
void decompose_six_fold(const Cell& cell, Decomposition& out);
// The same, returned.
// @throws std::invalid_argument  for a NaN or infinite value (require_finite, cell.h)
Decomposition decompose_six_fold(const Cell& cell);

}  // namespace tptd
