#pragma once
// The clip (interval volumes) and the marching (isosurfaces) classify the base vertices by their
// double values against the levels; a face or body saddle's double value (F at its rounded
// position) can be on the wrong side of a level within an ulp or so of its exact critical value,
// which changes the topology (finding FZ2: CTD on V(0, 0.042857142857142864) of
// -0.7 0.9 0.5 -1 0.6 -0.6 -0.3 1). Each such value is replaced by the nearest double on the
// exact side (the level itself where the exact value equals it). Corners are exact already. The
// replacement depends only on the vertex's own exact value and double value, so two cells that
// share a face saddle classify it alike.
#include "cell_policy.h"
#include "cell_vertices.h"
#include "tptd/cell.h"

namespace tptd::volume {

// sign(exact value - w) of every vertex of dec.d into sign[0, n), n = #dec.d.vertices: what
// detail::vertex_value_signs gives, whose exact arithmetic runs only when w lies inside the range
// of corner values that holds a saddle's value (its face's, or the cell's for a body saddle).
// w finite or infinite (not NaN); dec.saddles must be the cell's when dec.d has saddles.
void exact_value_signs(const Cell& cell, const CellDecomposition& dec, double w, signed char* sign);

// For marching at w: F >= w is above.
void snap_to_exact_sides_for_march(const Cell& cell, const CellDecomposition& dec, double w,
                                   CellVertices& vertices);

// For clip_tet on [alpha, beta]: < alpha below, > beta above, == alpha or beta on a cap. Infinite
// levels are skipped.
void snap_to_exact_sides_for_clip(const Cell& cell, const CellDecomposition& dec, double alpha,
                                  double beta, CellVertices& vertices);

}  // namespace tptd::volume
