// Cheap exact answers for the common cells without a body saddle (see exact_predicates.h,
// quick_body_saddle_note): no Bounded/Dyadic arithmetic, a handful of double operations.
//
// 1. No critical point in the closed cube. dF/dx at (y, z) is the bilinear interpolation of the
//    four x-edge differences f(1,y,z) - f(0,y,z), (y, z) in {0,1}^2, with weights >= 0 that sum to
//    1 on the closed square. If the four differences are all > 0 (or all < 0), dF/dx > 0 (< 0) on
//    the whole closed cube, so the gradient vanishes nowhere in it: no critical point inside or on
//    the boundary. A difference's sign is a comparison of two doubles: exact. Likewise y and z.
// 2. The signs of h, cxy, cyz, cxz and A, B, C (body_saddle_roots.cpp) in double with a static
//    error bound. With M = max |f_k| and u = 2^-53, evaluated as in CellPolynomials:
//      cx = f1 - f0:                      |err| <= 2 u M (1 + u)               (bound used: 3 u M)
//      cxy = (f0 - f1) + (f3 - f2):       |err| <= 8 u M (1 + 2u)              (used: 10 u M)
//      h (eight values, three levels):    |err| <= 24 u M (1 + 3u)             (used: 32 u M)
//      A = cx h - cxy cxz, |cx| <= 2M (1+u), |h| <= 8M (1+3u), |cxy|, |cxz| <= 4M (1+2u):
//        |cx~ h~ - cx h| <= |cx~| e_h + |h| e_cx <= 64 u M^2 + 24 u M^2 (+ O(u^2)), rounding of the
//        product 16 u M^2, the same for cxy cxz (80 + 16), the subtraction 32 u M^2: 232 u M^2
//        (used: 256 u M^2).
//    With M in [2^-400, 2^400] nothing overflows and underflow errors (<= 2^-1074 per operation)
//    are far below these bounds, so |value| > bound gives the exact sign. Integer cells with
//    M <= 2^20 are evaluated without any rounding (|A| < 2^46): their signs are exact, zero
//    included (h == 0 is common on 8-bit data).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "exact_arithmetic.h"
#include "exact_predicates.h"

namespace tptd::detail {
namespace {

constexpr double kU = 0x1p-53;

// Sign of v with |v - exact| <= bound (bound >= 0), or kUndecided; bound 0: the exact sign.
int sign_within(double v, double bound) {
  if (v > bound) return 1;
  if (v < -bound) return -1;
  return bound == 0 && v == 0 ? 0 : kUndecided;
}

bool one_strict_sign(double a, double b, double c, double d) {
  return (a > 0 && b > 0 && c > 0 && d > 0) || (a < 0 && b < 0 && c < 0 && d < 0);
}

}  // namespace

bool no_critical_point_in_closed_cube(const Cell& cell) {
  const auto& f = cell.values;
  // f[b] - f[a] > 0 exactly when f[b] > f[a]; the subtraction's rounding keeps the sign.
  return one_strict_sign(f[1] - f[0], f[3] - f[2], f[5] - f[4], f[7] - f[6]) ||
         one_strict_sign(f[2] - f[0], f[3] - f[1], f[6] - f[4], f[7] - f[5]) ||
         one_strict_sign(f[4] - f[0], f[5] - f[1], f[6] - f[2], f[7] - f[3]);
}

QuickBodyNote quick_body_saddle_note(const Cell& cell) {
  const auto& f = cell.values;
  double m = 0;
  bool exact = true;  // integers of magnitude <= 2^20: every quantity below is computed exactly
  for (double v : f) {
    m = std::max(m, std::abs(v));
    exact = exact && std::abs(v) <= 0x1p20 && double(std::int32_t(v)) == v;
  }
  if (!exact && !(m >= 0x1p-400 && m <= 0x1p400)) return QuickBodyNote::undecided;
  const double e2 = exact ? 0 : 10 * kU * m, eh = exact ? 0 : 32 * kU * m;
  const double eabc = exact ? 0 : 256 * kU * m * m;
  const double cx = f[1] - f[0], cy = f[2] - f[0], cz = f[4] - f[0];
  const double cxy = (f[0] - f[1]) + (f[3] - f[2]);
  const double cxz = (f[0] - f[1]) + (f[5] - f[4]);
  const double cyz = (f[0] - f[2]) + (f[6] - f[4]);
  const double h = ((f[1] - f[0]) + (f[2] - f[3])) + ((f[4] - f[5]) + (f[7] - f[6]));
  const int sh = sign_within(h, eh);
  if (sh == kUndecided) return QuickBodyNote::undecided;
  if (sh == 0) {  // the linear system: det = 2 cxy cyz cxz
    const int s1 = sign_within(cxy, e2), s2 = sign_within(cyz, e2), s3 = sign_within(cxz, e2);
    if (s1 == 0 || s2 == 0 || s3 == 0) return QuickBodyNote::singular_linear;
    if (s1 == kUndecided || s2 == kUndecided || s3 == kUndecided) return QuickBodyNote::undecided;
    return QuickBodyNote::critical_point;
  }
  const int sa = sign_within(cx * h - cxy * cxz, eabc);
  const int sb = sign_within(cy * h - cxy * cyz, eabc);
  const int sc = sign_within(cz * h - cxz * cyz, eabc);
  if (sa == 0 || sb == 0 || sc == 0) return QuickBodyNote::zero_discriminant;  // E = -A B C = 0
  if (sa == kUndecided || sb == kUndecided || sc == kUndecided) return QuickBodyNote::undecided;
  return -sa * sb * sc < 0 ? QuickBodyNote::negative_discriminant : QuickBodyNote::critical_point;
}

}  // namespace tptd::detail
