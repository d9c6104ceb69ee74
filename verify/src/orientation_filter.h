#pragma once
// Internal to verify/: the sign of det[b-a, c-a, d-a] for four double points, as
// orient3d_exact (global_exact.h) gives it, decided first in plain doubles. Shewchuk's static
// bound ("Adaptive precision floating-point arithmetic and fast robust geometric predicates",
// 1997, orient3d: |error| <= (7 + 56 eps) eps * permanent, eps = 2^-53) holds when no operation
// overflows or underflows; here the bound is taken as 8 eps * permanent and used only when every
// difference of coordinates is 0 or of magnitude in [2^-300, 2^300] (so every product is a normal
// double, and a sum that leaves the normal range is exact). Anything else, and every value
// within the bound, goes to orient3d_exact. No rounding-mode switch on the fast path, which is
// what makes it cheaper than orient3d_exact's interval filter for the millions of tets of a mesh.
#include <array>
#include <cmath>

#include "global_exact.h"

namespace tptd::verify::detail {

inline int orient3d_filtered(const std::array<double, 3>& a, const std::array<double, 3>& b,
                             const std::array<double, 3>& c, const std::array<double, 3>& d) {
  const double b0 = b[0] - a[0], b1 = b[1] - a[1], b2 = b[2] - a[2];
  const double c0 = c[0] - a[0], c1 = c[1] - a[1], c2 = c[2] - a[2];
  const double d0 = d[0] - a[0], d1 = d[1] - a[1], d2 = d[2] - a[2];
  constexpr double kLow = 0x1p-300, kHigh = 0x1p300;
  bool in_range = true;
  for (double x : {b0, b1, b2, c0, c1, c2, d0, d1, d2}) {
    const double m = std::fabs(x);
    in_range &= m == 0 || (m >= kLow && m <= kHigh);  // false for inf and NaN too
  }
  if (in_range) {
    const double m0 = c1 * d2 - c2 * d1, m1 = c0 * d2 - c2 * d0, m2 = c0 * d1 - c1 * d0;
    const double det = b0 * m0 - b1 * m1 + b2 * m2;
    const double permanent = std::fabs(b0) * (std::fabs(c1 * d2) + std::fabs(c2 * d1)) +
                             std::fabs(b1) * (std::fabs(c0 * d2) + std::fabs(c2 * d0)) +
                             std::fabs(b2) * (std::fabs(c0 * d1) + std::fabs(c1 * d0));
    const double bound = 0x1p-50 * permanent;  // 8 eps
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return orient3d_exact(a, b, c, d);
}

}  // namespace tptd::verify::detail
