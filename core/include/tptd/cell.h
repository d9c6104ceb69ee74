#pragma once
// A trilinear cell: eight corner values on the unit cube, corner k = x + 2y + 4z.
//
//   F(x,y,z) = sum_k values[k] * Bx(k) * By(k) * Bz(k),  Bx(k) = x if corner k has x=1 else 1-x, ...
//
// which is the paper's F^c (section 3) with F_{xyz} = values[x + 2y + 4z].
#include <array>

#include "tptd/geometry.h"

namespace tptd {

struct Cell {
  std::array<double, 8> values{};
};

// The power-basis coefficients of F: F = c0 + cx x + cy y + cz z + cxy xy + cyz yz + cxz xz + cxyz xyz.
struct TrilinearCoefficients {
  double c0, cx, cy, cz, cxy, cyz, cxz, cxyz;
};

TrilinearCoefficients trilinear_coefficients(const Cell& cell);

// F at p (p need not be inside the cube).
double trilinear_value(const Cell& cell, const Point3& p);

// True when every value is finite (no NaN/Inf).
bool all_finite(const Cell& cell);
// Throws std::invalid_argument("cell values must be finite") unless all_finite(cell). The
// value-returning decompose_* functions call it; the out-parameter forms (the volume code's hot
// path, whose samples are checked when read) require finite values and do not check.
void require_finite(const Cell& cell);

// The cell times a power of two chosen so that its largest |value| lies in [2^-8, 2^8] (the cell
// itself if all values are 0). Saddle positions do not change under scaling, and scaling by a power
// of two is exact, so the saddle code works on this copy: products and differences of values near
// the ends of the double range (1e308, 1e-300) then neither overflow nor underflow.
// The cell is the returned copy times 2^*exponent.
Cell normalized_cell(const Cell& cell, int* exponent);

}  // namespace tptd
