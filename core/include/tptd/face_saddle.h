#pragma once
// The critical point of the bilinear function on one face of a cell.
//
// On face f with corner values g00, g10, g11, g01 at local (u,v) = (0,0), (1,0), (1,1), (0,1):
//   G(u,v) = g00 (1-u)(1-v) + g10 u (1-v) + g01 (1-u) v + g11 u v,
//   d = g00 + g11 - g10 - g01,  u* = (g00 - g01) / d,  v* = (g00 - g10) / d,
//   G(u*,v*) = (g00 g11 - g10 g01) / d.
//
// Degenerate rule (one rule, used by every scheme): a face saddle counts exactly when
// 0 < u* < 1 and 0 < v* < 1, which holds iff the face's two diagonals are separated
// (min(g00, g11) > max(g10, g01) or max(g00, g11) < min(g10, g01)); that test compares inputs, so
// it is exact even where u* and v* round badly. Diagonals that touch (a critical point exactly on
// the face boundary, on an edge of two equal values) are told apart by breaking ties by corner
// number, which is the global sample order in a volume (simulation of simplicity); such a saddle
// counts if the tie-break separates the diagonals, and its vertex is moved kFaceSaddleInset into
// the face. A face with d == 0 (no isolated critical point) has no face saddle.
//
// Start here: face_saddle(). cell_saddles() (saddles.h) runs it on all six faces.
#include "tptd/cell.h"

namespace tptd {

enum class FaceSaddleStatus : unsigned char {
  inside,            // strictly inside the face: a face saddle
  outside,           // critical point outside the closed face
  on_boundary,       // critical point exactly on the face's boundary (not counted)
  no_critical_point  // d == 0: the bilinear function has no isolated critical point
};
// "inside", "outside", "on_boundary", "no_critical_point" (the CLI's and Python's names).
const char* to_string(FaceSaddleStatus status);

// How far inside the face a face saddle whose critical point lies on the face's boundary is placed
// (see on_boundary_by_ties).
inline constexpr double kFaceSaddleInset = 1.0 / 1024;

struct FaceSaddle {
  FaceSaddleStatus status = FaceSaddleStatus::no_critical_point;
  double u = 0, v = 0;  // local coordinates of the critical point (when d != 0)
  Point3 position{};    // the critical point in cube coordinates (when d != 0)
  double value = 0;     // G at the critical point (when d != 0)
  // The critical point lies exactly on the face's boundary (on an edge whose two corners are
  // equal) and the tie-break by corner number counts it as inside: `status` is inside and the
  // position is moved kFaceSaddleInset into the face.
  bool on_boundary_by_ties = false;
  bool inside() const { return status == FaceSaddleStatus::inside; }
};

// @param[in] cell  the eight corner values, finite (not checked)
// @param[in] face  0-5 (cube.h; not checked)
// @return  the status; with d != 0 also the critical point (a counted one clamped strictly
//          inside the face) and its value
FaceSaddle face_saddle(const Cell& cell, int face);

}  // namespace tptd
