#pragma once
// 5-fold decomposition: one central tetrahedron and four corner tetrahedra.
// parity 0: central tet on corners {1,2,4,7}, corners 0,3,5,6 cut off;
// parity 1: central tet on corners {0,3,5,6}, corners 1,2,4,7 cut off.
// In a volume, cell (i,j,k) uses parity (i+j+k) % 2, so neighbouring cells agree on their faces.
// Parity 0 splits each face along the diagonal joining its two corners of odd bit count (the
// central tet's edge), parity 1 along the even ones; so across a face two cells of opposite parity
// agree.
// Start here: decompose_five_fold(cell, parity).
#include "tptd/cell.h"
#include "tptd/decomposition.h"

namespace tptd {

// @param[in]  cell    the eight corner values, copied into the corner vertices (not checked)
// @param[in]  parity  0 or 1 (only its lowest bit is used)
// @param[out] out     replaced by 8 vertices (the corners) and 5 positively oriented tets
void decompose_five_fold(const Cell& cell, int parity, Decomposition& out);
// The same, returned.
// @throws std::invalid_argument  for a NaN or infinite value (require_finite, cell.h)
Decomposition decompose_five_fold(const Cell& cell, int parity = 0);

}  // namespace tptd
