#pragma once
// A trilinear cell: eight corner values on the unit cube, corner k = x + 2y + 4z.
//
//   F(x,y,z) = sum_k values[k] * Bx(k) * By(k) * Bz(k),  Bx(k) = x if corner k has x=1 else 1-x,
//   ...
//
// which is the paper's F^c (section 3) with F_{xyz} = values[x + 2y + 4z].
//
// Start here: Cell is the input of every single-cell function in core (saddles.h, decompose.h).
#include <array>

#include "tptd/geometry.h"

namespace tptd {

struct Cell {
  std::array<double, 8> values{};  // values[k]: F at corner k = x + 2y + 4z
};

// The power-basis coefficients of F: F = c0 + cx x + cy y + cz z + cxy xy + cyz yz + cxz xz + cxyz
// xyz.
struct TrilinearCoefficients {
  double c0, cx, cy, cz, cxy, cyz, cxz, cxyz;
};

// @param[in] cell  the eight corner values
// @return  the power-basis coefficients, as sums and differences of the values in double
TrilinearCoefficients trilinear_coefficients(const Cell& cell);

// F at p (p need not be inside the cube).
// @param[in] cell  the eight corner values
// @param[in] p     (x, y, z) in cube coordinates
// @return  F(p) by linear interpolation along x, then y, then z, in double
double trilinear_value(const Cell& cell, const Point3& p);

// True when every value is finite (no NaN/Inf).
// @param[in] cell  the eight corner values
bool all_finite(const Cell& cell);
// Throws std::invalid_argument("cell values must be finite") unless all_finite(cell). The
// value-returning decompose_* functions call it; the out-parameter forms (the volume code's hot
// path, whose samples are checked when read) require finite values and do not check.
// @param[in] cell  the eight corner values
// @throws std::invalid_argument  when a value is NaN or infinite
void require_finite(const Cell& cell);

// The cell times a power of two chosen so that its largest |value| lies in [2^-9, 2^8) (the cell
// itself if it is already there, is all 0, or has an infinite value). Saddle positions do not
// change under scaling, and scaling by a power of two is exact, so the saddle code works on this
// copy: products and differences of values near the ends of the double range (1e308, 1e-300)
// then neither overflow nor underflow.
// The cell is the returned copy times 2^*exponent.
// @param[in]  cell      the eight corner values
// @param[out] exponent  not null; the power e with cell = returned copy * 2^e (0: unscaled)
// @return  the scaled copy
Cell normalized_cell(const Cell& cell, int* exponent);

}  // namespace tptd
