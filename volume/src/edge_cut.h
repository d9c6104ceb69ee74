#pragma once
// Where a level crosses the segment between two vertices: the parameter t in [0, 1] of the cut
// point a + t (b - a), the one place the clip and the marching interpolate.
#include <cmath>

namespace tptd::volume {

// t = (level - va) / (vb - va) for a level between va and vb (va != vb). Values near +-DBL_MAX
// (finding C2, docs/audit.md) make the differences overflow to infinity and t NaN; then every
// value is halved first (exact for normal doubles; a subnormal loses at most its last bit, which
// is nothing next to a value whose difference overflowed), so t stays in [0, 1] and finite. Where
// nothing overflows t is the plain quotient, bit for bit.
inline double edge_cut_parameter(double va, double vb, double level) {
  const double num = level - va, den = vb - va;
  if (std::isfinite(num) && std::isfinite(den)) return num / den;
  return (level * 0.5 - va * 0.5) / (vb * 0.5 - va * 0.5);
}

}  // namespace tptd::volume
