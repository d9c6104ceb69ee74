#pragma once
// Internal: cells whose eight values are integers of magnitude at most 2^16 (every cell of an 8- or
// 16-bit volume). Their exact decisions need neither the filter nor the Dyadic fallback
// (exact_arithmetic.h): the polynomials behind them are integers small enough for __int128, and
// some for plain double, so they are evaluated exactly at the cost of ordinary arithmetic. Each
// user states the bound its polynomials stay within.
#include <cmath>
#include <cstdint>

#include "exact_arithmetic.h"
#include "tptd/cell.h"

namespace tptd::detail {

inline constexpr double kSmallIntegerBound = 0x1p16;

// Every value is an integer with |value| <= 2^16 (finite values; NaN is not).
inline bool is_small_integer_cell(const Cell& cell) {
  for (double v : cell.values)
    if (!(std::abs(v) <= kSmallIntegerBound) || double(std::int32_t(v)) != v) return false;
  return true;
}

// An integer in __int128, with the operations of the predicates' templates (exact_arithmetic.h):
// exact as long as every intermediate stays below 2^127 in magnitude, which each user bounds.
struct Int128 {
  __int128 v = 0;
  Int128() = default;
  Int128(double x) : v(std::int64_t(x)) {}  // NOLINT: x is an integer, |x| < 2^63
  static Int128 of(__int128 x) {
    Int128 r;
    r.v = x;
    return r;
  }
  friend Int128 operator+(const Int128& a, const Int128& b) { return of(a.v + b.v); }
  friend Int128 operator-(const Int128& a, const Int128& b) { return of(a.v - b.v); }
  friend Int128 operator-(const Int128& a) { return of(-a.v); }
  friend Int128 operator*(const Int128& a, const Int128& b) { return of(a.v * b.v); }
  int sign() const { return v > 0 ? 1 : v < 0 ? -1 : 0; }
};

}  // namespace tptd::detail
