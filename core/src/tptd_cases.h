#pragma once
// Internal: one function per TPTD case, each in the file named for it.
#include <array>
#include <vector>

#include "decomposition_builder.h"
#include "tptd/saddles.h"

namespace tptd::detail {

void tptd_case_i_six_fold(DecompositionBuilder& b);
void tptd_case_ii_face_apex(const CellSaddles& s, DecompositionBuilder& b);
void tptd_case_iii_body_apex(DecompositionBuilder& b);
void tptd_case_iv_diamond(const CellSaddles& s, DecompositionBuilder& b);
void tptd_case_v_two_pyramids(const CellSaddles& s, DecompositionBuilder& b);

// Case (iv)'s diamond around the diagonal of `axis` (8 corner, 12 edge, 4 octahedron tets), and
// how its tets compare with the diamond with every face saddle at its face centre (where it
// tiles): 1 if every tet certainly keeps that orientation (exact double signs; the oriented tets
// are then the reference's, so only their exact signs decide the tiling), -1 if one certainly does
// not (it cannot tile), else 0 (docs/decomposition.md, "Choosing case (iv)'s diagonal and case
// (v)'s quads").
void add_diamond(DecompositionBuilder& b, int axis);
int diamond_reference_match(const DecompositionBuilder& b, int axis);
// add_diamond when diamond_reference_match(b, axis) > 0, with the tets' reference signs (the same
// tets: every exact double sign is then the reference's).
void add_diamond_with_reference_signs(DecompositionBuilder& b, int axis);

// Case (iv)'s "corner stars and a cone" fallback (docs/decomposition.md): the diamond's stars of a
// corner set, added to b's tets, with the triangles bounding the rest of the cube; the rest coned
// from an apex; and whether coning it from a corner apex gives a flat tet (so cannot tile).
void add_corner_stars(DecompositionBuilder& b, unsigned corners,
                      std::vector<std::array<int, 3>>& rest);
// The same, with opposite[i] the fourth vertex of the star tet bounded by rest[i] (-1 for a
// triangle on a cube face).
void add_corner_stars(DecompositionBuilder& b, unsigned corners,
                      std::vector<std::array<int, 3>>& rest, std::vector<int>* opposite);
// False if coning `rest` from `apex` certainly does not tile: a tet would be flat, or a rest
// triangle would have the apex on the same side as its star tet's fourth vertex (both tets
// positive, the triangle would get the same induced orientation twice, which tets_tile_cube
// rejects). Exact signs at the double positions.
bool cone_sides_may_tile(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                         const std::vector<int>& opposite, int apex);
// The same in two steps: the sides of the star tets (sides[i]: exact double sign of (opposite[i],
// rest[i]), 0 for a face triangle), once per corner set; then per apex, which also gives the sign
// of each cone tet (apex, rest[i]) for cone_rest_with_signs (the tets cone_rest would add).
void star_sides(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                const std::vector<int>& opposite, std::vector<signed char>& sides);
bool cone_sides_may_tile(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                         const std::vector<int>& opposite, const std::vector<signed char>& sides,
                         int apex, std::vector<signed char>& cone_signs);
void cone_rest(DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest, int apex);
void cone_rest_with_signs(DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                          int apex, const std::vector<signed char>& cone_signs);
bool corner_cone_is_flat(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                         int apex);

// Faces with a face saddle, sorted by increasing saddle value, compared exactly
// (face_saddle_order.cpp; exact ties: lower face first).
int faces_by_saddle_value(const Cell& cell, const CellSaddles& s, int (&faces)[6]);

}  // namespace tptd::detail
