#include "tptd/body_saddle.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "exact_predicates.h"
#include "small_integer_cell.h"

namespace tptd {
namespace {

// Distance (max norm) from p to the closed unit cube; 0 inside.
double distance_to_cube(const Point3& p) {
  double d = 0;
  for (double x : p) d = std::max({d, -x, x - 1});
  return d;
}

// Solves M x = r by Cramer's rule; false if det M is 0 or not finite.
bool solve3(const double M[3][3], const double r[3], double x[3]) {
  auto det3 = [](const double A[3][3]) {
    return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
           A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  };
  const double det = det3(M);
  if (det == 0 || !std::isfinite(det)) return false;
  for (int col = 0; col < 3; ++col) {
    double A[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) A[i][j] = j == col ? r[i] : M[i][j];
    x[col] = det3(A) / det;
  }
  return true;
}

// Newton's method on the gradient (the Hessian of F is exact and cheap); a step is kept only if it
// reduces the gradient. Repairs the closed form's cancellation when h is tiny.
Point3 refine(const TrilinearCoefficients& c, Point3 p) {
  auto gradient = [&](const Point3& q, double g[3]) {
    g[0] = c.cx + c.cxy * q[1] + c.cxz * q[2] + c.cxyz * q[1] * q[2];
    g[1] = c.cy + c.cxy * q[0] + c.cyz * q[2] + c.cxyz * q[0] * q[2];
    g[2] = c.cz + c.cxz * q[0] + c.cyz * q[1] + c.cxyz * q[0] * q[1];
  };
  auto norm = [](const double g[3]) { return std::abs(g[0]) + std::abs(g[1]) + std::abs(g[2]); };
  for (int it = 0; it < 4; ++it) {
    double g[3];
    gradient(p, g);
    const double a = c.cxy + c.cxyz * p[2], b = c.cxz + c.cxyz * p[1], d = c.cyz + c.cxyz * p[0];
    const double H[3][3] = {{0, a, b}, {a, 0, d}, {b, d, 0}};
    double step[3];
    if (!solve3(H, g, step)) break;
    const Point3 next{p[0] - step[0], p[1] - step[1], p[2] - step[2]};
    double gn[3];
    gradient(next, gn);
    if (!(norm(gn) < norm(g))) break;
    p = next;
  }
  return p;
}

// The critical point of F with the xyz term dropped (the linear gradient system), if isolated.
bool linear_critical_point(const TrilinearCoefficients& c, Point3& out) {
  if (c.cxy * c.cyz * c.cxz == 0) return false;  // det = 2 cxy cyz cxz
  const double A[3][3] = {{0, c.cxy, c.cxz}, {c.cxy, 0, c.cyz}, {c.cxz, c.cyz, 0}};
  const double r[3] = {-c.cx, -c.cy, -c.cz};
  double x[3];
  if (!solve3(A, r, x)) return false;
  out = {x[0], x[1], x[2]};
  return true;
}

}  // namespace

BodySaddles body_saddles(const Cell& cell) {
  BodySaddles out;
  // The common cells without a body saddle, decided exactly without the filtered predicates
  // (body_saddle_quick.cpp); the same answer as the full path below, note included.
  switch (detail::quick_body_saddle_note(cell)) {
    case detail::QuickBodyNote::singular_linear:
      out.note = BodySaddleNote::singular_linear;
      return out;
    case detail::QuickBodyNote::negative_discriminant:
      out.note = BodySaddleNote::negative_discriminant;
      return out;
    case detail::QuickBodyNote::zero_discriminant:
      out.note = BodySaddleNote::zero_discriminant;
      return out;
    case detail::QuickBodyNote::critical_point:
      if (detail::no_critical_point_in_closed_cube(cell)) return out;  // both roots outside: none
      break;
    case detail::QuickBodyNote::undecided:
      break;
  }
  // Which critical points count: exact (body_saddle_roots.cpp). Everything below only places them.
  const detail::BodySaddleRoots exact = detail::body_saddle_roots(cell);
  if (exact.h_sign == 0 && exact.root[0] == detail::RootPlace::none) {
    out.note = BodySaddleNote::singular_linear;
    return out;
  }
  if (exact.h_sign != 0 && exact.e_sign < 0) {
    out.note = BodySaddleNote::negative_discriminant;
    return out;
  }
  if (exact.h_sign != 0 && exact.e_sign == 0) {
    out.note = BodySaddleNote::zero_discriminant;
    return out;
  }
  using detail::RootPlace;
  if (exact.root[0] != RootPlace::inside && exact.root[1] != RootPlace::inside) {
    // Nothing to place (most cells that get here); what the loop below would note.
    if (exact.root[0] == RootPlace::on_boundary || exact.root[1] == RootPlace::on_boundary)
      out.note = BodySaddleNote::on_boundary;
    return out;
  }
  int exponent = 0;
  const Cell normalized = normalized_cell(cell, &exponent);
  const auto c = trilinear_coefficients(normalized);
  const double h = c.cxyz;
  const double bilinear_scale = std::max({std::abs(c.cxy), std::abs(c.cyz), std::abs(c.cxz)});
  // closed[i]: the closed form's root i (0: m + (s/P, s/Q, s/R), 1: m - (...)), if double gives it.
  Point3 closed[2];
  bool has_closed[2] = {false, false};
  const bool tiny_h = std::abs(h) <= kTinyXyzRatio * bilinear_scale;
  if (exact.h_sign != 0 && h != 0) {
    // x = m_x + sigma s / P = -cyz/h - sigma sign(A) sqrt(-B C / A) / |h| (and cyclically) with
    // A = bx h, B = by h, C = bz h, which cancel badly in near-degenerate cells (the decimal cell
    // 0.1 0.7 0.3 -0.6 0.2 -0.4 0 0.9 has A ~ 1e-16): they are evaluated to a few ulps.
    // A small integer cell's A, B, C (scaled by a power of two) are integers below 2^38 times that
    // power: exact in double, the value body_saddle_abc's filter would return.
    const auto abc = detail::is_small_integer_cell(cell)
                         ? std::array<double, 3>{c.cx * h - c.cxy * c.cxz, c.cy * h - c.cxy * c.cyz,
                                                 c.cz * h - c.cxz * c.cyz}
                         : detail::body_saddle_abc(normalized);
    const Point3 m{-c.cyz / h, -c.cxz / h, -c.cxy / h};
    const double A = abc[0], B = abc[1], C = abc[2];
    if (A != 0 && B != 0 && C != 0) {
      const double ah = std::abs(h);
      const Point3 offset{std::copysign(std::sqrt(std::abs(B * C / A)), A) / ah,
                          std::copysign(std::sqrt(std::abs(A * C / B)), B) / ah,
                          std::copysign(std::sqrt(std::abs(A * B / C)), C) / ah};
      for (int i = 0; i < 2; ++i) {
        const double sg = i == 0 ? 1.0 : -1.0;
        closed[i] = {m[0] - sg * offset[0], m[1] - sg * offset[1], m[2] - sg * offset[2]};
        // Newton's method only where the closed form cancels (tiny h); elsewhere the closed form is
        // accurate, while Newton on the rounded coefficients can wander in near-degenerate cells.
        if (tiny_h) closed[i] = refine(c, closed[i]);
        has_closed[i] = std::isfinite(closed[i][0]) && std::isfinite(closed[i][1]) &&
                        std::isfinite(closed[i][2]);
      }
    }
  }
  // With h == 0 the gradient is linear. With h tiny against the bilinear terms the closed form
  // cancels catastrophically (m is huge), while the critical point near the cube is close to the
  // linear one: take that too, polished by Newton's method.
  Point3 linear{};
  bool has_linear = false;
  if (exact.h_sign == 0 || tiny_h) {
    has_linear = linear_critical_point(c, linear);
    if (has_linear) linear = refine(c, linear);
  }
  // The position of exact root i: the closed form's if it lands near the cube, else the linear one.
  auto place = [&](int i, Point3& p) {
    if (exact.h_sign == 0) {
      p = linear;
      return has_linear;
    }
    const bool closed_ok = has_closed[i] && distance_to_cube(closed[i]) < 1e-6;
    if (closed_ok)
      p = closed[i];
    else if (has_linear)
      p = linear;
    else if (has_closed[i])
      p = closed[i];
    else
      return false;
    return true;
  };
  // Small before big: root 0 is the smaller exactly when h > 0.
  const int order[2] = {exact.h_sign >= 0 ? 0 : 1, exact.h_sign >= 0 ? 1 : 0};
  for (int i : order) {
    if (exact.root[i] == detail::RootPlace::on_boundary) out.note = BodySaddleNote::on_boundary;
    if (exact.root[i] != detail::RootPlace::inside) continue;
    Point3 p{0.5, 0.5, 0.5};
    place(i,
          p);  // nothing placeable (not met in practice): the centre, clamped below like the rest
    for (double& x : p)
      x = std::isfinite(x) ? std::clamp(x, kBodySaddleInset, 1 - kBodySaddleInset) : 0.5;
    out.position[out.count] = p;
    out.value[out.count] = trilinear_value(cell, p);
    out.root[out.count] = static_cast<signed char>(exact.h_sign == 0 ? 2 : i);
    ++out.count;
  }
  if (out.count == 2 && out.value[0] == out.value[1]) out.note = BodySaddleNote::equal_values;
  if (out.count == 1 && exact.h_sign != 0) {
    const int other = 1 - out.root[0];
    if (has_closed[other]) {
      out.has_partner = true;
      // Root 0 is the smaller exactly when h > 0, so the partner (root `other`) is the bigger one
      // exactly when it is root 1 and h > 0, or root 0 and h < 0.
      out.partner_is_big = (other == 1) == (exact.h_sign > 0);
      out.partner_position = closed[other];
      out.partner_value = trilinear_value(cell, closed[other]);
    }
  }
  return out;
}

const char* to_string(BodySaddleNote n) {
  switch (n) {
    case BodySaddleNote::none:
      return "none";
    case BodySaddleNote::negative_discriminant:
      return "negative_discriminant";
    case BodySaddleNote::zero_discriminant:
      return "zero_discriminant";
    case BodySaddleNote::singular_linear:
      return "singular_linear";
    case BodySaddleNote::on_boundary:
      return "on_boundary";
    case BodySaddleNote::equal_values:
      return "equal_values";
  }
  return "?";
}

}  // namespace tptd
