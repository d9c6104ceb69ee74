#pragma once
// Internal: the exact sign of (vertex value - w) for the vertices of a decomposition, for the
// single-isovalue decisions of STD and CTD (finding FZ2, docs/fuzzing.md).
//
// A vertex stands for an exact number: a corner for its value f_k, a face saddle for the critical
// value n / d of its face's bilinear function, a body saddle for the critical value of F at the
// exact critical point it stands for (saddles.body.root), as in exact_value_ranks
// (core/src/vertex_value_order.cpp) and as the oracle sees them. Their rounded double values
// (Vertex::value, F at the rounded position) can be on the wrong side of an isovalue that is
// within an ulp or so of them: STD then compared the wrong sign components. A Steiner point (STD's
// last resort, decompose_centre_fallback) stands for F at its position: the cell centre
// F(1/2, 1/2, 1/2), the mean of the corners, or an octant's centre, coordinates in {1/4, 3/4}.
//
// Each sign is a filtered predicate (exact_arithmetic.h): a double evaluation with an error bound
// on the cell scaled by normalized_cell (and w scaled alike when that is exact), the exact Dyadic
// evaluation on the unscaled values otherwise. Exact for every finite cell and finite w.
//
// Start here: vertex_value_signs (what decompose_std compares, std_single.h).
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd::detail {

// sign(s_f - w) for face f's critical value s_f = n / d (0 when d == 0). w finite or infinite (not
// NaN).
// @param[in] cell        the eight corner values, finite
// @param[in] face        0-5; its critical value is used whether or not it lies inside the face
// @param[in] w           the isovalue
// @param[in] exact_only  skip the double filter and evaluate exactly (for tests)
// @return  -1, 0 or +1 (an infinite w gives -1 for +inf, +1 for -inf)
int face_saddle_value_sign(const Cell& cell, int face, double w, bool exact_only = false);

// sign(value - w) for every vertex of d. `centre`: the index of a vertex that is a Steiner point at
// the cell centre although it is labelled body saddle 0 (STD's kCentre), or -1. A body saddle
// vertex whose index is not a counted body saddle is taken as the centre too.
// @param[in] cell        the eight corner values, finite
// @param[in] saddles     cell_saddles(cell)
// @param[in] d           a decomposition of `cell` (any scheme)
// @param[in] w           the isovalue, finite or infinite (not NaN)
// @param[in] centre      see above
// @param[in] exact_only  skip the double filter and evaluate exactly (for tests)
// @return  #d.vertices signs, each -1, 0 or +1 (corners compared as doubles, which is exact)
std::vector<signed char> vertex_value_signs(const Cell& cell, const CellSaddles& saddles,
                                            const Decomposition& d, double w, int centre = -1,
                                            bool exact_only = false);

}  // namespace tptd::detail
