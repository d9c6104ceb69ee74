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

// Bit m set: with free_mask m the plan may tile the cube. A cleared bit is certain: some tet of
// that construction is, by its exact double sign, oriented opposite to the same tet in a
// configuration where the construction tiles (face saddles at face centres, body saddles on the
// axis), and a tiling needs every tet oriented coherently with its neighbours, hence as there
// (docs/decomposition.md, "Choosing case (iv)'s diagonal and case (v)'s quads"). The quads are
// independent, so this is decided per quad: 8 fixed + 2 x 16 quad tets, no tiling test.
unsigned two_apex_masks_that_may_tile(const TwoApexPlan& plan, const DecompositionBuilder& b);

// The plan with the first free_mask (0..15) whose tets tile (exactly, as tets_tile_cube decides),
// built into b's tets, or -1 (tets then undefined). Masks two_apex_masks_that_may_tile rejects are
// skipped; a mask whose tets all certainly keep the reference orientation has the reference's
// (tiling) oriented tets, so only its exact orientations are left to test. The result is the
// first tiling mask of the plain search (core/tests/case_iv_v_choice_test.cpp).
int build_first_tiling_two_apex_prisms(TwoApexPlan plan, DecompositionBuilder& b);

// Tet (a, b, c, d) in this vertex order against the same tet at the reference points ra..rd:
// 1 if certainly (|6V| > 1e-14 at the doubles, where the double sign is exact) oriented alike,
// -1 if certainly opposite, 0 if the double sign is not certain (or the reference is flat).
int reference_orientation_match(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                                const Point3& ra, const Point3& rb, const Point3& rc,
                                const Point3& rd);

// Step 2 of tets_tile_cube alone: every tet positive at the exact critical-point positions.
bool tets_positive_at_exact_positions(const Decomposition& d, const ExactVertexPositions& exact);

// Do the tets (each oriented positively on insertion, at the double positions) tile the unit cube,
// with the face rule on its boundary? Decided exactly, without tolerances (docs/decomposition.md,
// "When a construction counts as tiling"): every tet positively oriented at the emitted doubles
// (exact orient3d) and, with `exact`, at the exact critical-point positions; every face-rule
// triangle in exactly one tet; every other triangle in exactly two, with opposite orientations.
bool tets_tile_cube(const Decomposition& d, const ExactVertexPositions* exact);

}  // namespace tptd::detail
