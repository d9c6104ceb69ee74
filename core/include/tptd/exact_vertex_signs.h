#pragma once
// Internal: the exact sign of (vertex value - w) for the vertices of a decomposition, for the
// single-isovalue decisions of STD and CTD (finding FZ2, docs/fuzzing.md).
//
// A vertex stands for an exact number: a corner for its value f_k, a face saddle for the critical
// value n / d of its face's bilinear function, a body saddle for the critical value of F at the
// exact critical point it stands for (saddles.body.root), as in exact_value_ranks
// (core/src/vertex_value_order.cpp) and as the oracle sees them. Their rounded double values
// (Vertex::value, F at the rounded position) can be on the wrong side of an isovalue that is
// within an ulp or so of them: STD then compared the wrong sign components. A Steiner point at the
// cell centre (STD's last resort, decompose_centre_fallback) stands for F(1/2, 1/2, 1/2), the mean
// of the corners.
//
// Each sign is a filtered predicate (exact_arithmetic.h): a double evaluation with an error bound on
// the cell scaled by normalized_cell (and w scaled alike when that is exact), the exact Dyadic
// evaluation on the unscaled values otherwise. Exact for every finite cell and finite w.
#include <vector>

#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd::detail {

// sign(s_f - w) for face f's critical value s_f = n / d (0 when d == 0). w finite or infinite (not NaN).
int face_saddle_value_sign(const Cell& cell, int face, double w, bool exact_only = false);

// sign(value - w) for every vertex of d. `centre`: the index of a vertex that is a Steiner point at
// the cell centre although it is labelled body saddle 0 (STD's kCentre), or -1. A body saddle
// vertex whose index is not a counted body saddle is taken as the centre too.
std::vector<signed char> vertex_value_signs(const Cell& cell, const CellSaddles& saddles, const Decomposition& d,
                                            double w, int centre = -1, bool exact_only = false);

}  // namespace tptd::detail
