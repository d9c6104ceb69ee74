#pragma once
// Internal: the six face saddles of a cell at once, for cell_saddles (face_saddle.cpp: the same
// computation as face_saddle, unrolled over the faces so that each face's corners are constants).
#include <array>

#include "tptd/face_saddle.h"

namespace tptd::detail {

// faces[f] = face_saddle(cell, f) for f = 0..5; returns how many are inside (s_f).
int all_face_saddles(const Cell& cell, std::array<FaceSaddle, 6>& faces);

}  // namespace tptd::detail
