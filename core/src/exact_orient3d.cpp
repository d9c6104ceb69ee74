// Exact sign of the orientation determinant of four double points (docs/decomposition.md, "When
// a construction counts as tiling"): the same filter as every other predicate, Bounded first and
// Dyadic only when the bound cannot decide.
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

int orient3d_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d, bool exact_only) {
  if (!exact_only) {
    const int s = orient3d_of<Bounded>(a, b, c, d).sign();
    if (s != kUndecided) return s;
  }
  return orient3d_of<Dyadic>(a, b, c, d).sign();
}

}  // namespace tptd::detail
