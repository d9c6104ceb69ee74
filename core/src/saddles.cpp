#include "tptd/saddles.h"

#include <algorithm>
#include <array>

#include "all_face_saddles.h"
#include "exact_predicates.h"

namespace tptd {
namespace {

// The corners of face f at local (u, v) = (0,0), (1,0), (0,1), (1,1) (as face_corner).
struct FaceCorners {
  int c00, c10, c01, c11;
};
constexpr FaceCorners face_corners(int face) {
  const int axis = face / 2, side = face % 2;
  const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
  const int base = side << axis;
  return {base, base | 1 << ua, base | 1 << va, base | 1 << ua | 1 << va};
}
constexpr FaceCorners kFaceCorners[6] = {face_corners(0), face_corners(1), face_corners(2),
                                         face_corners(3), face_corners(4), face_corners(5)};

// The face's diagonals are separated in the order of (value, corner number), when they touch
// (an equal value across them): the tie-break decides. Rare; kept out of the common path.
[[gnu::noinline]] bool touching_diagonals_separated(const std::array<double, 8>& v,
                                                    const FaceCorners& c) {
  // a before b in the order of (value, corner number).
  auto less = [&v](int a, int b) { return v[a] < v[b] || (v[a] == v[b] && a < b); };
  const int lo_main = less(c.c00, c.c11) ? c.c00 : c.c11;
  const int hi_main = lo_main == c.c00 ? c.c11 : c.c00;
  const int lo_anti = less(c.c10, c.c01) ? c.c10 : c.c01;
  const int hi_anti = lo_anti == c.c10 ? c.c01 : c.c10;
  return less(hi_anti, lo_main) || less(hi_main, lo_anti);
}

// The face's diagonals are separated in the order of (value, corner number).
inline bool diagonals_separated(const std::array<double, 8>& v, const FaceCorners& c) {
  // Without an equal value across the diagonals the order of values decides (most faces).
  const double a = v[c.c00], b = v[c.c11], p = v[c.c10], q = v[c.c01];
  const double lo_m = std::min(a, b), hi_m = std::max(a, b);
  const double lo_a = std::min(p, q), hi_a = std::max(p, q);
  if (lo_m > hi_a || hi_m < lo_a) return true;
  if (lo_m < hi_a && hi_m > lo_a) return false;
  return touching_diagonals_separated(v, c);
}

// The same for face F, whose corners are then constants (the six calls of cell_has_no_saddles,
// which runs on every cell, unrolled).
template <int F>
inline bool face_diagonals_separated(const std::array<double, 8>& v) {
  return diagonals_separated(v, kFaceCorners[F]);
}

}  // namespace

void cell_saddles(const Cell& cell, CellSaddles& out) {
  out.face_count = detail::all_face_saddles(cell, out.face);
  out.body = body_saddles(cell);
}

CellSaddles cell_saddles(const Cell& cell) {
  CellSaddles s;
  cell_saddles(cell, s);
  return s;
}

bool face_saddle_inside(const Cell& cell, int face) {
  return diagonals_separated(cell.values, kFaceCorners[face]);
}

bool cell_has_no_saddles(const Cell& cell) {
  const auto& v = cell.values;
  if (face_diagonals_separated<0>(v) || face_diagonals_separated<1>(v) ||
      face_diagonals_separated<2>(v) || face_diagonals_separated<3>(v) ||
      face_diagonals_separated<4>(v) || face_diagonals_separated<5>(v))
    return false;
  return detail::no_critical_point_in_closed_cube(cell) || body_saddles(cell).count == 0;
}

}  // namespace tptd
