#pragma once
// All saddles of a cell at once: the six face saddles and the body saddles.
// Start here: cell_saddles(cell), the input decompose_tptd and decompose_std take.
#include <array>

#include "tptd/body_saddle.h"
#include "tptd/face_saddle.h"

namespace tptd {

struct CellSaddles {
  std::array<FaceSaddle, 6> face{};
  BodySaddles body{};
  int face_count = 0;  // s_f: number of faces with a face saddle strictly inside
  int body_count() const { return body.count; }  // s_b
};

// @param[in] cell  the eight corner values, finite (not checked)
// @return  face[f] = face_saddle(cell, f) for f = 0..5, body = body_saddles(cell), and s_f
CellSaddles cell_saddles(const Cell& cell);

}  // namespace tptd
