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
// The same into `out` (no copy of the struct: the volume code's hot path).
void cell_saddles(const Cell& cell, CellSaddles& out);

// face_saddle(cell, face).inside(), without the saddle's arithmetic: the face's two diagonals are
// separated in the order of (value, corner number) (face_saddle.h's rule, ties included).
// @param[in] cell  the eight corner values, finite (not checked)
// @param[in] face  0-5
bool face_saddle_inside(const Cell& cell, int face);

// cell_saddles(cell) would give s_f = 0 and s_b = 0 (TPTD case i), decided exactly and, for most
// such cells, cheaply: no face's diagonals separated, and the gradient's x, y or z component of
// one sign on the whole closed cube (else body_saddles(cell) itself).
// @param[in] cell  the eight corner values, finite (not checked)
bool cell_has_no_saddles(const Cell& cell);

}  // namespace tptd
