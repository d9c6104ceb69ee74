// The trilinear interpolant of one cell as a polynomial, and the closed forms of its interior
// critical points (docs/verification.md, "Numbers"), over any exact or interval number type FT
// (constructible from double, with + - * /). Shared by exact_analysis.cpp (the cell's levels) and
// global_exact.cpp (where an isovalue lies among them), so that both solve the same equations.
#pragma once

#include <array>

namespace tptd::verify::detail {

// F(x, y, z) = c0 + cx x + cy y + cz z + cxy x y + cxz x z + cyz y z + h x y z on [0, 1]^3, corner
// i at (i & 1, (i >> 1) & 1, (i >> 2) & 1).
template <class FT>
struct TrilinearForm {
  FT c0, cx, cy, cz, cxy, cxz, cyz, h;

  static TrilinearForm from_corners(const std::array<FT, 8>& v) {
    return {v[0],
            v[1] - v[0],
            v[2] - v[0],
            v[4] - v[0],
            v[0] - v[1] - v[2] + v[3],
            v[0] - v[1] - v[4] + v[5],
            v[0] - v[2] - v[4] + v[6],
            v[7] - v[6] - v[5] + v[4] - v[3] + v[2] + v[1] - v[0]};
  }

  FT value(const std::array<FT, 3>& p) const {
    return c0 + cx * p[0] + cy * p[1] + cz * p[2] + cxy * p[0] * p[1] + cxz * p[0] * p[2] +
           cyz * p[1] * p[2] + h * p[0] * p[1] * p[2];
  }

  // dF/d(axis) at p.
  FT derivative(int axis, const std::array<FT, 3>& p) const {
    if (axis == 0) return cx + cxy * p[1] + cxz * p[2] + h * p[1] * p[2];
    if (axis == 1) return cy + cxy * p[0] + cyz * p[2] + h * p[0] * p[2];
    return cz + cxz * p[0] + cyz * p[1] + h * p[0] * p[1];
  }
};

// h != 0: with m = (-cyz, -cxz, -cxy) / h and (X, Y, Z) = p - m, F = K + bx X + by Y + bz Z +
// h X Y Z (K = F(m)). The gradient vanishes where Y Z = P, X Z = Q, X Y = R (P = -bx / h,
// Q = -by / h, R = -bz / h): for D = P Q R > 0 at the two points m + sigma sqrt(D) (1/P, 1/Q, 1/R),
// sigma = +-1, with values K - 2 sigma h sqrt(D); none for D < 0; D = 0 is degenerate.
template <class FT>
struct BodyCenter {
  std::array<FT, 3> m;
  std::array<FT, 3> b;  // bx, by, bz
  FT P, Q, R, D, K;
};

template <class FT>
BodyCenter<FT> body_center(const TrilinearForm<FT>& t) {
  const FT mx = -t.cyz / t.h, my = -t.cxz / t.h, mz = -t.cxy / t.h;
  const FT bx = t.cx - t.cxy * t.cxz / t.h, by = t.cy - t.cxy * t.cyz / t.h,
           bz = t.cz - t.cxz * t.cyz / t.h;
  const FT P = -bx / t.h, Q = -by / t.h, R = -bz / t.h;
  return {{mx, my, mz}, {bx, by, bz}, P, Q, R, P * Q * R, t.value({mx, my, mz})};
}

// h == 0 with cxy, cyz, cxz all nonzero: the one critical point (a rational point).
template <class FT>
std::array<FT, 3> rank3_critical_point(const TrilinearForm<FT>& t) {
  const FT e = t.cxy, f = t.cyz, g = t.cxz;
  const FT det = FT(2.0) * e * f * g;
  const FT rx = -t.cx, ry = -t.cy, rz = -t.cz;
  return {(-f * f * rx + f * g * ry + e * f * rz) / det,
          (f * g * rx - g * g * ry + e * g * rz) / det,
          (e * f * rx + e * g * ry - e * e * rz) / det};
}

// h == 0 with some of cxy (e), cyz (f), cxz (g) zero but not all: the gradient system has no
// solution or the line p0 + s dir of solutions, on which F is constant; it has them iff the
// residual is zero. se, sf, sg: the signs of e, f, g.
template <class FT>
struct CriticalLine {
  FT residual;
  std::array<FT, 3> p0, dir;
};

template <class FT>
CriticalLine<FT> rank2_critical_line(const TrilinearForm<FT>& t, int se, int sf, int sg) {
  const FT e = t.cxy, f = t.cyz, g = t.cxz, zero(0.0), one(1.0);
  if (se == 0 && sf != 0 && sg != 0)
    return {t.cx * f - t.cy * g, {-t.cz / g, zero, -t.cx / g}, {f, -g, zero}};
  if (sf == 0 && se != 0 && sg != 0)
    return {t.cy * g - t.cz * e, {-t.cy / e, -t.cx / e, zero}, {zero, g, -e}};
  if (sg == 0 && se != 0 && sf != 0)
    return {t.cx * f - t.cz * e, {-t.cy / e, -t.cx / e, zero}, {f, zero, -e}};
  if (se != 0) return {t.cz, {-t.cy / e, -t.cx / e, zero}, {zero, zero, one}};
  if (sf != 0) return {t.cx, {zero, -t.cz / f, -t.cy / f}, {one, zero, zero}};
  return {t.cy, {-t.cz / g, zero, -t.cx / g}, {zero, one, zero}};
}

}  // namespace tptd::verify::detail
