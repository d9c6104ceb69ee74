#pragma once
// Internal: the "two pyramids and four prisms" construction of TPTD case (v) (and of the case (iv)
// fallbacks), and the tiling test used to accept a construction.
#include "decomposition_builder.h"
#include "exact_vertex_positions.h"

namespace tptd::detail {

struct TwoApexPlan {
  int small_face = -1;  // f: the face joined to apex A0; f' = opposite_face(f) is joined to A1
  int apex_small = -1;  // vertex of A0
  int apex_big = -1;    // vertex of A1
  bool small_collapsed = false;  // A0 is the saddle of f itself: no pyramid over f
  bool big_collapsed = false;    // A1 is the saddle of f' itself: no pyramid over f'
  int small_corner = -1;         // never joined to A1 (-1: no constraint)
  int big_corner = -1;           // never joined to A0 (-1: no constraint)
  // The quad of the k-th lateral edge (k in order of its corner on f) not fixed by the corners
  // above takes the diagonal p-A1 if bit k is set, else q-A0.
  unsigned free_mask = 0;
};

void build_two_apex_prisms(const TwoApexPlan& plan, DecompositionBuilder& b);

// Do the tets (each oriented positively on insertion, at the double positions) tile the unit cube,
// with the face rule on its boundary? Decided exactly, without tolerances (docs/decomposition.md,
// "When a construction counts as tiling"): every tet positively oriented at the emitted doubles
// (exact orient3d) and, with `exact`, at the exact critical-point positions; every face-rule
// triangle in exactly one tet; every other triangle in exactly two, with opposite orientations.
bool tets_tile_cube(const Decomposition& d, const ExactVertexPositions* exact);

}  // namespace tptd::detail
