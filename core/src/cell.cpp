#include "tptd/cell.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tptd {

TrilinearCoefficients trilinear_coefficients(const Cell& cell) {
  const auto& f = cell.values;
  TrilinearCoefficients c{};
  c.c0 = f[0];
  c.cx = f[1] - f[0];
  c.cy = f[2] - f[0];
  c.cz = f[4] - f[0];
  c.cxy = f[0] - f[1] - f[2] + f[3];
  c.cxz = f[0] - f[1] - f[4] + f[5];
  c.cyz = f[0] - f[2] - f[4] + f[6];
  c.cxyz = -f[0] + f[1] + f[2] - f[3] + f[4] - f[5] - f[6] + f[7];
  return c;
}

double trilinear_value(const Cell& cell, const Point3& p) {
  const auto& f = cell.values;
  const double x = p[0], y = p[1], z = p[2];
  const double c00 = f[0] * (1 - x) + f[1] * x, c10 = f[2] * (1 - x) + f[3] * x;
  const double c01 = f[4] * (1 - x) + f[5] * x, c11 = f[6] * (1 - x) + f[7] * x;
  const double c0 = c00 * (1 - y) + c10 * y, c1 = c01 * (1 - y) + c11 * y;
  return c0 * (1 - z) + c1 * z;
}

Cell normalized_cell(const Cell& cell, int* exponent) {
  double largest = 0;
  for (double v : cell.values) largest = std::max(largest, std::abs(v));
  *exponent = 0;
  if (largest == 0 || !std::isfinite(largest)) return cell;
  int e = 0;
  std::frexp(largest, &e);  // largest = m * 2^e, m in [0.5, 1)
  if (e >= -8 && e <= 8) return cell;
  Cell out;
  for (int k = 0; k < 8; ++k) out.values[k] = std::ldexp(cell.values[k], -e);
  *exponent = e;
  return out;
}

bool all_finite(const Cell& cell) {
  for (double v : cell.values)
    if (!std::isfinite(v)) return false;
  return true;
}

void require_finite(const Cell& cell) {
  if (!all_finite(cell)) throw std::invalid_argument("cell values must be finite");
}

}  // namespace tptd
