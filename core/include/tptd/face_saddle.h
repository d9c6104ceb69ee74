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
// counts if the tie-break separates the diagonals. A face with d == 0 (no isolated critical point)
// has no face saddle.
//
// Placement: a counted face saddle's vertex is its critical point clamped into
// [kFaceSaddleInset, 1 - kFaceSaddleInset]^2 (both coordinates), and it carries the saddle's
// value. Where the critical point is within 1/1024 of the face's boundary the mesh vertex is
// then not on it; the mesh's topology depends only on the vertex values and on the tets being
// positively oriented, both checked exactly at the clamped positions. Why: a saddle 1e-16 from
// a corner made the cut points of nearly parallel edges from it and from the corner round to the
// same doubles, so the written mesh collapsed (finding C1, docs/audit.md).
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

// How far inside the face a face saddle's vertex is placed at least (see "Placement" above).
inline constexpr double kFaceSaddleInset = 1.0 / 1024;

struct FaceSaddle {
  FaceSaddleStatus status = FaceSaddleStatus::no_critical_point;
  double u = 0, v = 0;  // local coordinates of the vertex (when d != 0; see "Placement")
  Point3 position{};    // the vertex in cube coordinates (when d != 0)
  double value = 0;     // G at the critical point (when d != 0)
  // The critical point lies exactly on the face's boundary (on an edge whose two corners are
  // equal) and the tie-break by corner number counts it as inside: `status` is inside (its
  // position is clamped as every counted one is).
  bool on_boundary_by_ties = false;
  bool inside() const { return status == FaceSaddleStatus::inside; }
};

// @param[in] cell  the eight corner values, finite (not checked)
// @param[in] face  0-5 (cube.h; not checked)
// @return  the status; with d != 0 also the critical point (a counted one clamped strictly
//          inside the face) and its value
FaceSaddle face_saddle(const Cell& cell, int face);

}  // namespace tptd
