#pragma once
// The critical points of F strictly inside the cube ("body saddles"), in closed form.
//
// With F = c0 + cx x + cy y + cz z + cxy xy + cyz yz + cxz xz + h xyz and h != 0, shift to the
// centre m = (-cyz/h, -cxz/h, -cxy/h): in X = x - m the bilinear terms vanish and
//   F = K + bx X + by Y + bz Z + h XYZ,  bx = cx - cxy cxz / h, by = cy - cxy cyz / h,
//   bz = cz - cxz cyz / h.
// The gradient vanishes where h YZ = -bx, h XZ = -by, h XY = -bz, i.e. at
//   (X,Y,Z) = +-(s / P, s / Q, s / R),  P = -bx/h, Q = -by/h, R = -bz/h,  s = sqrt(P Q R),
// two points symmetric about m that share the one root s; the values are K -+ 2 h s'
// with s' = XYZ = +-s. D = P Q R must be > 0.
// With h == 0 the gradient is linear: one critical point if cxy*cyz*cxz != 0, else none isolated.
//
// The two values differ by 4 h s, so the root with s' = +s is the smaller one exactly when h > 0:
// small/big is decided by the sign of h, never by comparing two rounded values.
//
// Which critical points count is decided EXACTLY (core/src/body_saddle_roots.cpp, a filtered
// predicate): each coordinate is rational + rational * sqrt(rational) in the eight values, and a
// critical point counts when it is strictly inside the cube. One exactly on a face or edge (common
// with integer data, e.g. the cell -3 -3 3 -7 3 -7 -5 4, whose critical point is (0.6, 0, 0)) is
// "on_boundary" and not counted; one 1e-17 inside a face (the decimal cell
// -0.9 0 0.9 -0.3 0.6 -0.4 0.3 0.5) counts. D <= 0 gives none (D == 0: the two roots merge, a
// degenerate critical point, not counted); with h == 0 and a singular linear system, none.
//
// Positions are doubles (closed form, Newton-polished). A counted saddle's position is then moved
// into [kBodySaddleInset, 1 - kBodySaddleInset]^3 (coordinate by coordinate), so that it is
// strictly inside the cube in double too; its value is F there.
//
// Start here: body_saddles(). Most callers want every saddle of a cell at once: cell_saddles()
// (saddles.h).
#include <array>

#include "tptd/cell.h"

namespace tptd {

// 2^-20 (about 9.5e-7): keeps the double position strictly inside the cube (and tets coned from it
// over the faces well away from underflow) even when the exact saddle is 1e-300 from a face. The
// case (iv)/(v) tiling test checks orientations exactly at these doubles and at the exact saddle
// positions (docs/decomposition.md, "When a construction counts as tiling"). It was 2^-40 until
// finding C5 (docs/audit.md): a body saddle 1e-17 inside a face at that face's saddle, placed only
// 2^-40 from it, made the edges from a corner to the two nearly parallel, and their cut points
// near the corner were written as one point.
inline constexpr double kBodySaddleInset = 0x1p-20;
// |h| below this fraction of the largest bilinear coefficient counts as "tiny": the closed form
// then cancels catastrophically, so the linear (h = 0) critical point is also tried. Every
// candidate is polished by Newton's method on the gradient.
inline constexpr double kTinyXyzRatio = 1e-7;

enum class BodySaddleNote : unsigned char {
  none,                   // nothing degenerate met
  negative_discriminant,  // h != 0, D < 0: no real critical points
  zero_discriminant,      // h != 0, D == 0: degenerate critical point, not counted
  singular_linear,        // h == 0 and cxy*cyz*cxz == 0: no isolated critical point
  on_boundary,  // a critical point lies exactly on the cube's boundary (not counted; exact)
  equal_values  // two body saddles whose double values tie (still ordered by the sign of h)
};
// "none", "negative_discriminant", ... (the enumerator's name, as the CLI and Python print it).
const char* to_string(BodySaddleNote note);

struct BodySaddles {
  int count = 0;                     // 0, 1 or 2 strictly inside the cube
  std::array<Point3, 2> position{};  // [0] small, [1] big (only the first `count` are valid)
  std::array<double, 2> value{};     // F at position[i]
  // Which exact critical point each counted saddle is: 0 or 1 for the closed form's roots
  // m + (s/P, s/Q, s/R) and m - (...) (h != 0), 2 for the linear system's solution (h == 0).
  std::array<signed char, 2> root{-1, -1};
  BodySaddleNote note = BodySaddleNote::none;  // the degenerate situation met, if any
  // With exactly one body saddle and h != 0, the other critical point of F (outside the cube, or on
  // its boundary): TPTD case (v) with one body saddle uses it to tell which face the missing saddle
  // left by and whether it was the small or the big one.
  bool has_partner = false;
  bool partner_is_big = false;  // the partner is the bigger of the two (decided by the sign of h)
  Point3 partner_position{};
  double partner_value = 0;
};

// The critical points of F strictly inside the cube, decided exactly (see above).
// @param[in] cell  the eight corner values; must be finite (not checked)
// @return  count (0-2) saddles ordered small then big, with double positions inside
//          [kBodySaddleInset, 1 - kBodySaddleInset]^3; `note` for a degenerate cell; with
//          count == 1 and h != 0, the partner critical point when its closed form is finite
BodySaddles body_saddles(const Cell& cell);

}  // namespace tptd
