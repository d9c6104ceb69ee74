#pragma once
// Internal: one function per TPTD case, each in the file named for it.
#include "decomposition_builder.h"
#include "tptd/saddles.h"

namespace tptd::detail {

void tptd_case_i_six_fold(DecompositionBuilder& b);
void tptd_case_ii_face_apex(const CellSaddles& s, DecompositionBuilder& b);
void tptd_case_iii_body_apex(DecompositionBuilder& b);
void tptd_case_iv_diamond(const CellSaddles& s, DecompositionBuilder& b);
void tptd_case_v_two_pyramids(const CellSaddles& s, DecompositionBuilder& b);

// Faces with a face saddle, sorted by increasing saddle value, compared exactly
// (face_saddle_order.cpp; exact ties: lower face first).
int faces_by_saddle_value(const Cell& cell, const CellSaddles& s, int (&faces)[6]);

}  // namespace tptd::detail
