#pragma once
// Internal: the polynomials in the eight corner values behind core's exact decisions, written once
// as templates over the number type (Bounded for the filter, Dyadic for the exact fallback; see
// exact_arithmetic.h). Every quantity is a homogeneous polynomial in the values, so its sign is the
// same for the cell and for normalized_cell(cell) (scaled by a power of two).
//
// Critical values are represented as (a + b sqrt(E)) / q with polynomials a, b, q and ONE
// E = -A B C per cell (body saddles; see body_saddle_roots.cpp); corners and face saddles have b =
// 0.
#include <array>
#include <cmath>

#include "exact_arithmetic.h"
#include "tptd/cell.h"
#include "tptd/cube.h"

namespace tptd::detail {

template <class T>
struct CellPolynomials {
  std::array<T, 8> f;
  T c0, cx, cy, cz, cxy, cyz, cxz, h;
  explicit CellPolynomials(const Cell& cell) {
    for (int k = 0; k < 8; ++k) f[k] = T(cell.values[k]);
    c0 = f[0];
    cx = f[1] - f[0];
    cy = f[2] - f[0];
    cz = f[4] - f[0];
    cxy = (f[0] - f[1]) + (f[3] - f[2]);
    cxz = (f[0] - f[1]) + (f[5] - f[4]);
    cyz = (f[0] - f[2]) + (f[6] - f[4]);
    h = ((f[1] - f[0]) + (f[2] - f[3])) + ((f[4] - f[5]) + (f[7] - f[6]));
  }
  // h (x - m) = (shifted coordinate) with A = bx h, B = by h, C = bz h (body_saddle.h's notation).
  T A() const { return cx * h - cxy * cxz; }
  T B() const { return cy * h - cxy * cyz; }
  T C() const { return cz * h - cxz * cyz; }
};

// (a + b sqrt(E)) / q, q != 0.
template <class T>
struct RootValue {
  T a, b, q;
};

// Corner of face f at local (u, v), as tptd::face_corner (cube.h), at compile time.
constexpr int face_corner_constexpr(int face, int u, int v) {
  const int axis = face / 2, side = face % 2;
  const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
  return side << axis | u << ua | v << va;
}

// Face f's saddle value n / d, n = g00 g11 - g10 g01, d = g00 + g11 - g10 - g01, from the values.
template <class T, class Values>
RootValue<T> face_saddle_root_value_of(const Values& f, int face) {
  const T g00 = T(f[face_corner_constexpr(face, 0, 0)]);
  const T g10 = T(f[face_corner_constexpr(face, 1, 0)]);
  const T g01 = T(f[face_corner_constexpr(face, 0, 1)]);
  const T g11 = T(f[face_corner_constexpr(face, 1, 1)]);
  return {g00 * g11 - g10 * g01, T(0.0), (g00 - g10) + (g11 - g01)};
}
template <class T>
RootValue<T> face_saddle_root_value(const CellPolynomials<T>& p, int face) {
  return face_saddle_root_value_of<T>(p.f, face);
}

// sign(x - y) for two critical values sharing E (E > 0 whenever a b is nonzero).
template <class T>
int compare_root_values(const RootValue<T>& x, const RootValue<T>& y, const T& E) {
  const int sq = sign_product(x.q.sign(), y.q.sign());
  if (sq == kUndecided) return kUndecided;
  const T a = x.a * y.q - y.a * x.q;
  const T b = x.b * y.q - y.b * x.q;
  return sign_product(sign_of_root_sum(a, b, E), sq);
}

// The cell scaled by a power of two like normalized_cell when that scaling is exact for all eight
// values, else the cell itself: with mixed magnitudes (1e150 next to 1e-308) the scaling would
// flush the small values to zero, and the "exact" decisions would be exact for other inputs
// (finding F10). Unscaled, the filter overflows to inf, which it reports as undecided, and the
// Dyadic path decides on the true values (it has no range limit).
inline Cell exactly_scaled_cell(const Cell& cell) {
  int exponent = 0;
  const Cell scaled = normalized_cell(cell, &exponent);
  if (exponent == 0) return scaled;
  for (int k = 0; k < 8; ++k)
    if (std::ldexp(scaled.values[k], exponent) != cell.values[k]) return cell;
  return scaled;
}

// Runs `predicate` (a generic lambda taking a CellPolynomials<T>) with the filter, and exactly only
// if the filter returns kUndecided.
template <class Predicate>
int filtered(const Cell& normalized, Predicate&& predicate) {
  const int r = predicate(CellPolynomials<Bounded>(normalized));
  if (r != kUndecided) return r;
  return predicate(CellPolynomials<Dyadic>(normalized));
}

// For the tests: the same predicate with the exact path only.
template <class Predicate>
int exact_only(const Cell& normalized, Predicate&& predicate) {
  return predicate(CellPolynomials<Dyadic>(normalized));
}

}  // namespace tptd::detail
