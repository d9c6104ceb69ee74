// Exact sign of the orientation determinant of four double points (docs/decomposition.md, "When
// a construction counts as tiling"): the same filter as every other predicate, Bounded first and
// Dyadic only when the bound cannot decide.
#include <cmath>

#include "exact_arithmetic.h"
#include "exact_predicates.h"

namespace tptd::detail {
namespace {

template <class T>
T orient3d_of(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const T b0 = T(b[0]) - T(a[0]), b1 = T(b[1]) - T(a[1]), b2 = T(b[2]) - T(a[2]);
  const T c0 = T(c[0]) - T(a[0]), c1 = T(c[1]) - T(a[1]), c2 = T(c[2]) - T(a[2]);
  const T d0 = T(d[0]) - T(a[0]), d1 = T(d[1]) - T(a[1]), d2 = T(d[2]) - T(a[2]);
  return b0 * (c1 * d2 - c2 * d1) - b1 * (c0 * d2 - c2 * d0) + b2 * (c0 * d1 - c1 * d0);
}

}  // namespace

int orient3d_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                  bool exact_only) {
  if (!exact_only) {
    // Shewchuk's first stage: the double determinant of the rounded differences is off by at most
    // (7 + 56 u) u times the permanent (u = 2^-53), barring underflow (hence the 2^-900 guard).
    const double b0 = b[0] - a[0], b1 = b[1] - a[1], b2 = b[2] - a[2];
    const double c0 = c[0] - a[0], c1 = c[1] - a[1], c2 = c[2] - a[2];
    const double d0 = d[0] - a[0], d1 = d[1] - a[1], d2 = d[2] - a[2];
    const double det =
        b0 * (c1 * d2 - c2 * d1) - b1 * (c0 * d2 - c2 * d0) + b2 * (c0 * d1 - c1 * d0);
    const double permanent = std::abs(b0) * (std::abs(c1 * d2) + std::abs(c2 * d1)) +
                             std::abs(b1) * (std::abs(c0 * d2) + std::abs(c2 * d0)) +
                             std::abs(b2) * (std::abs(c0 * d1) + std::abs(c1 * d0));
    constexpr double kU = 0x1p-53;
    const double bound = (7 + 56 * kU) * kU * permanent;
    if (std::isfinite(permanent) && permanent > 0x1p-900 && std::abs(det) > bound)
      return det > 0 ? 1 : -1;
    const int s = orient3d_of<Bounded>(a, b, c, d).sign();
    if (s != kUndecided) return s;
  }
  return orient3d_of<Dyadic>(a, b, c, d).sign();
}

}  // namespace tptd::detail
