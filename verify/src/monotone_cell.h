#pragma once
// Internal to verify/: the topology of U+ n C and U- n C for a cell along one of whose axes F is
// monotone (docs/verification.md, "Whole grids", fact 8): each set deformation-retracts onto one
// face of the cell, so its topology is that face's bilinear superlevel (sublevel) set. No exact
// arithmetic here: the caller supplies the corner signs and the face-saddle signs (exact).
#include <array>

#include "tptd/verify/topology.h"

namespace tptd::verify::detail {

// An axis along which F is monotone on the closed cell: all four edge differences along it are
// >= 0 (direction +1) or all <= 0 (direction -1), decided by comparing the doubles (exact).
struct MonotoneAxis {
  int axis = -1;  // 0, 1, 2; -1: F is monotone along no axis
  int direction = 0;
};
// The first of x, y, z (non-decreasing tried before non-increasing) along which F is monotone.
// @param[in] v  the corner values, corner k at (k & 1, (k >> 1) & 1, (k >> 2) & 1)
MonotoneAxis monotone_axis(const std::array<double, 8>& v);

// U+ = {F >= w} n C and U- = {F <= w} n C at a w equal to no corner value and to no face saddle
// value of the cell: Betti numbers (b1 = b2 = 0) and corner partitions (labels as in
// CornerPartition), and S by Mayer-Vietoris.
// @param[in] m            monotone_axis of the cell (axis >= 0)
// @param[in] side         sign(v_k - w) of each corner, +1 or -1
// @param[in] face_saddle  sign(saddle value - w) of each face whose corners alternate in sign at w
//                         (nonzero there; other entries are not read)
Topology monotone_cell_topology(MonotoneAxis m, const std::array<int, 8>& side,
                                const std::array<int, 6>& face_saddle);

}  // namespace tptd::verify::detail
