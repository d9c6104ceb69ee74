// Orientation of tets at the exact positions of their vertices' critical points
// (exact_vertex_positions.h).
#include "exact_vertex_positions.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "exact_cell_polynomials.h"
#include "exact_predicates.h"
#include "tptd/cube.h"
#include "tptd/face_saddle.h"

namespace tptd::detail {
namespace {

template <class T>
RootNumber<T> rn(const T& a) {
  return {a, T(0.0)};
}
template <class T>
RootNumber<T> add(const RootNumber<T>& x, const RootNumber<T>& y) {
  return {x.a + y.a, x.b + y.b};
}
template <class T>
RootNumber<T> sub(const RootNumber<T>& x, const RootNumber<T>& y) {
  return {x.a - y.a, x.b - y.b};
}
template <class T>
RootNumber<T> mul(const RootNumber<T>& x, const RootNumber<T>& y, const T& E) {
  return {x.a * y.a + (x.b * y.b) * E, x.a * y.b + x.b * y.a};
}

template <class T>
HomogeneousPoints<T> homogeneous_points(const Cell& normalized, const CellSaddles& s,
                                        const Decomposition& d) {
  const CellPolynomials<T> p(normalized);
  HomogeneousPoints<T> out;
  const T A = p.A(), B = p.B(), C = p.C();
  out.E = -(A * B * C);
  const T one(1.0), zero(0.0);
  for (const Vertex& v : d.vertices) {
    std::array<RootNumber<T>, 4> q{rn(zero), rn(zero), rn(zero), rn(one)};
    if (v.kind == VertexKind::corner) {
      for (int i = 0; i < 3; ++i) q[i] = rn(T(double((v.index >> i) & 1)));
    } else if (v.kind == VertexKind::face_saddle) {
      const int f = v.index;
      const T g00 = p.f[face_corner_constexpr(f, 0, 0)], g10 = p.f[face_corner_constexpr(f, 1, 0)];
      const T g01 = p.f[face_corner_constexpr(f, 0, 1)], g11 = p.f[face_corner_constexpr(f, 1, 1)];
      const T den = (g00 - g10) + (g11 - g01);
      const auto fa = face_free_axes(f);
      T num[2] = {g00 - g01, g00 - g10};
      {  // clamp num/den into [inset, 1 - inset], as the vertex is (face_saddle.h, "Placement")
        const int ds = den.sign();
        for (T& x : num) {
          const T lo = den * T(kFaceSaddleInset), hi = den * T(1 - kFaceSaddleInset);
          const int below = sign_product((x - lo).sign(), ds),
                    above = sign_product((x - hi).sign(), ds);
          if (below == kUndecided || above == kUndecided || ds == kUndecided) {
            out.w_sign.push_back(kUndecided);  // let the exact path decide
            out.point.push_back(q);
            goto next;
          }
          if (below < 0) x = lo;
          if (above > 0) x = hi;
        }
      }
      q[face_axis(f)] = rn(T(double(face_side(f))) * den);
      q[fa[0]] = rn(num[0]);
      q[fa[1]] = rn(num[1]);
      q[3] = rn(den);
    } else if (v.kind == VertexKind::body_saddle &&
               (s.body.root[v.index] == 0 || s.body.root[v.index] == 1)) {
      // x = (-cyz sign(h) A - sigma sqrt(E)) / (|h| A), sigma = +1 for root 0; W = |h| A B C.
      const int hs = p.h.sign();
      if (hs == kUndecided || hs == 0) {
        out.w_sign.push_back(kUndecided);
        out.point.push_back(q);
        continue;
      }
      const T sh = T(double(hs)), minus_sigma = T(s.body.root[v.index] == 0 ? -1.0 : 1.0);
      const T* shift[3] = {&p.cyz, &p.cxz, &p.cxy};
      const T coef[3] = {A, B, C};
      for (int i = 0; i < 3; ++i) {
        const T other = coef[(i + 1) % 3] * coef[(i + 2) % 3];
        q[i] = {-(*shift[i]) * sh * coef[i] * other, minus_sigma * other};
      }
      q[3] = rn(sh * p.h * A * B * C);
    } else if (v.kind == VertexKind::body_saddle && s.body.root[v.index] == 2) {
      const T det = T(2.0) * p.cxy * p.cyz * p.cxz;
      q[0] = rn(p.cyz * p.cyz * p.cx - p.cxz * p.cyz * p.cy - p.cxy * p.cyz * p.cz);
      q[1] = rn(p.cxz * p.cxz * p.cy - p.cxz * p.cyz * p.cx - p.cxy * p.cxz * p.cz);
      q[2] = rn(p.cxy * p.cxy * p.cz - p.cxy * p.cyz * p.cx - p.cxy * p.cxz * p.cy);
      q[3] = rn(det);
    } else {  // no exact counterpart known: its double position
      for (int i = 0; i < 3; ++i) q[i] = rn(T(v.position[i]));
    }
    out.w_sign.push_back(q[3].b.sign() == 0 ? q[3].a.sign() : kUndecided);
    out.point.push_back(q);
  next:;
  }
  return out;
}

// sign(a + b sqrt(E)), E > 0, when exactly one of a, b has an undecided sign but the other part
// is bigger in magnitude than the undecided one can be (filter only: kUndecided otherwise).
int dominant_part_sign(const Bounded& a, const Bounded& b, const Bounded& E) {
  const int sa = a.sign(), sb = b.sign();
  if ((sa == kUndecided) == (sb == kUndecided)) return kUndecided;
  // |a| <= bound_a (inflated against the rounding of the bound itself), likewise for b.
  auto bound = [](const Bounded& x) {
    return Bounded((std::abs(x.v) + x.e * (1 + 1e-6)) * (1 + 0x1p-50));
  };
  if (sa == kUndecided && sb != 0) {
    const Bounded amax = bound(a);
    return (b * b * E - amax * amax).sign() == 1 ? sb : kUndecided;
  }
  if (sb == kUndecided && sa != 0) {
    const Bounded bmax = bound(b);
    return (a * a - bmax * bmax * E).sign() == 1 ? sa : kUndecided;
  }
  return kUndecided;
}

template <class T>
int orient_code(const HomogeneousPoints<T>& h, const std::array<int, 4>& v) {
  int ws = 1;
  for (int i : v) ws = sign_product(ws, h.w_sign[i]);
  if (ws == kUndecided || ws == 0) return kUndecided;
  const T& E = h.E;
  auto m = [&](int r, int c) -> const RootNumber<T>& { return h.point[v[r]][c]; };
  // det of the 4x4 matrix by 2x2 minors of rows 0,1 and rows 2,3 (Laplace).
  RootNumber<T> det = rn(T(0.0));
  const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (int i = 0; i < 6; ++i) {
    const int a = pairs[i][0], b = pairs[i][1];
    const int c = pairs[5 - i][0], d = pairs[5 - i][1];  // complementary columns
    const RootNumber<T> top = sub(mul(m(0, a), m(1, b), E), mul(m(0, b), m(1, a), E));
    const RootNumber<T> bottom = sub(mul(m(2, c), m(3, d), E), mul(m(2, d), m(3, c), E));
    // sign of the permutation (a b c d)
    const int parity = (i == 1 || i == 4) ? -1 : 1;
    const RootNumber<T> term = mul(top, bottom, E);
    det = parity > 0 ? add(det, term) : sub(det, term);
  }
  int ds = sign_of_root_sum(det.a, det.b, E);
  if constexpr (std::is_same_v<T, Bounded>) {
    // One part's sign undecided (typically P = 0 up to rounding, a tet with one body saddle): the
    // other part decides when it is bigger than any value the undecided one can have.
    if (ds == kUndecided) ds = dominant_part_sign(det.a, det.b, E);
  }
  if (ds == kUndecided) return kUndecided;
  return -ds * ws;
}

// Rigorous bound on |exact - double position| of every vertex, from the filter's homogeneous
// coordinates: x = (a + b sqrt(E)) / W with the errors of a, b, E, W propagated to first order
// (inflated; every quantity involved is far from zero where the bound is finite).
std::vector<double> displacements(const HomogeneousPoints<Bounded>& h, const Decomposition& d) {
  constexpr double kU = 0x1p-53, kInflate = 1 + 1e-6;
  std::vector<double> out(h.point.size(), INFINITY);
  double s = 0, s_err = INFINITY;  // sqrt(E)
  const double e_err = h.E.e * kInflate;
  if (std::isfinite(h.E.v) && h.E.v - e_err > 0) {
    s = std::sqrt(h.E.v);
    s_err = (e_err / s + kU * s) * kInflate;
  }
  for (std::size_t i = 0; i < h.point.size(); ++i) {
    if (h.w_sign[i] != 1 && h.w_sign[i] != -1) continue;
    const auto& q = h.point[i];
    const Bounded W = q[3].a;
    const double w_err = W.e * kInflate, aw = std::abs(W.v);
    if (!(aw > 2 * w_err) || !std::isfinite(aw)) continue;
    double delta = 0;
    for (int k = 0; k < 3 && std::isfinite(delta); ++k) {
      Bounded N = q[k].a;
      if (!(q[k].b.v == 0 && q[k].b.e == 0)) N = N + q[k].b * Bounded(s, s_err);
      const double n_err = N.e * kInflate;
      const double x = N.v / W.v;
      const double err = (n_err * aw + std::abs(N.v) * w_err) / (aw * (aw - w_err)) * kInflate +
                         2 * kU * std::abs(x);
      const double dk = (std::abs(d.vertices[i].position[k] - x) + err) * kInflate;
      delta = std::isfinite(x) && std::isfinite(err) ? std::max(delta, dk) : INFINITY;
    }
    out[i] = delta;
  }
  return out;
}

}  // namespace

ExactVertexPositions::ExactVertexPositions(const Cell& cell, const CellSaddles& saddles,
                                           const Decomposition& d)
    : saddles_(saddles), d_(d) {
  normalized_ = exactly_scaled_cell(cell);
  filter_ = homogeneous_points<Bounded>(normalized_, saddles_, d_);
  displacement_ = displacements(filter_, d_);
}

ExactVertexPositions::~ExactVertexPositions() = default;

int ExactVertexPositions::orient(int a, int b, int c, int d, bool exact_only) const {
  if (!exact_only) {
    // Positions (double and exact) are in the unit cube, so the difference vectors have entries in
    // [-1, 1]; moving every entry by at most eta changes each of the determinant's six products by
    // at most (1 + eta)^3 - 1, and the double determinant is within 4.7e-15 of its exact value
    // (Shewchuk's bound with permanent <= 6). Far above both, the sign at the exact positions is
    // the double sign.
    const double eta =
        2 * std::max({displacement_[a], displacement_[b], displacement_[c], displacement_[d]});
    if (eta < 1e-6) {
      const auto& v = d_.vertices;
      const double det = signed_volume6(v[a].position, v[b].position, v[c].position, v[d].position);
      const double change = 6 * (3 * eta + 3 * eta * eta + eta * eta * eta);
      if (std::abs(det) > (1e-14 + change) * (1 + 1e-6)) return det > 0 ? 1 : -1;
    }
    const int s = orient_code(filter_, {a, b, c, d});
    if (s != kUndecided) return s;
  }
  if (!exact_)
    exact_ = std::make_unique<HomogeneousPoints<Dyadic>>(
        homogeneous_points<Dyadic>(normalized_, saddles_, d_));
  return orient_code(*exact_, {a, b, c, d});
}

}  // namespace tptd::detail
