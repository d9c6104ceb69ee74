// Exact sign(vertex value - w), see exact_vertex_signs.h. Every vertex value is written as a root
// value (a + b sqrt(E)) / q of the cell polynomials (exact_cell_polynomials.h) and compared with
// w = (w + 0 sqrt(E)) / 1 by compare_root_values. The body saddle values are those of
// core/src/vertex_value_order.cpp (the same formulas, repeated here: that file's are internal).
#include "tptd/exact_vertex_signs.h"

#include <cmath>
#include <optional>

#include "exact_cell_polynomials.h"

namespace tptd::detail {
namespace {

// The exact number vertex `v` stands for.
template <class T>
RootValue<T> vertex_root_value(const CellPolynomials<T>& p, const CellSaddles& s, const Vertex& v,
                               bool is_centre) {
  switch (v.kind) {
    case VertexKind::corner:
      return {p.f[v.index], T(0.0), T(1.0)};
    case VertexKind::face_saddle:
      return face_saddle_root_value(p, v.index);
    case VertexKind::body_saddle:
      break;
  }
  if (is_centre) {  // a Steiner point: F(1/2, 1/2, 1/2) = (f_0 + ... + f_7) / 8, or an octant's
    const Point3& q = v.position;
    if (q[0] == 0.5 && q[1] == 0.5 && q[2] == 0.5) {
      const T sum =
          ((p.f[0] + p.f[1]) + (p.f[2] + p.f[3])) + ((p.f[4] + p.f[5]) + (p.f[6] + p.f[7]));
      return {sum, T(0.0), T(8.0)};
    }
    // Coordinates in {1/4, 3/4}: weight of corner k = product of (1 or 3) / 4 per axis, so
    // 64 F = sum of f_k times 1, 3, 9 or 27, all exact.
    T sum(0.0);
    for (int k = 0; k < 8; ++k) {
      double weight = 1;
      for (int a = 0; a < 3; ++a) weight *= ((k >> a) & 1) == (q[a] > 0.5) ? 3 : 1;
      sum = sum + T(weight) * p.f[k];
    }
    return {sum, T(0.0), T(64.0)};
  }
  const int root = s.body.root[v.index];
  if (root == 2) {  // h == 0: the linear system's solution
    const T det = T(2.0) * p.cxy * p.cyz * p.cxz;
    const T xn = p.cyz * p.cyz * p.cx - p.cxz * p.cyz * p.cy - p.cxy * p.cyz * p.cz;
    const T yn = p.cxz * p.cxz * p.cy - p.cxz * p.cyz * p.cx - p.cxy * p.cxz * p.cz;
    const T zn = p.cxy * p.cxy * p.cz - p.cxy * p.cyz * p.cx - p.cxy * p.cxz * p.cy;
    return {T(2.0) * det * p.c0 + p.cx * xn + p.cy * yn + p.cz * zn, T(0.0), T(2.0) * det};
  }
  const T h2 = p.h * p.h;
  const T Kn = p.c0 * h2 - p.h * (p.cx * p.cyz + p.cy * p.cxz + p.cz * p.cxy) +
               T(2.0) * p.cxy * p.cyz * p.cxz;
  const double sigma = root == 0 ? 1.0 : -1.0;
  const double hs = p.h.sign() > 0 ? 1.0 : -1.0;  // h != 0 exactly (root is 0 or 1)
  return {Kn, T(-2.0 * sigma * hs), h2};
}

template <class T>
T radicand(const CellPolynomials<T>& p) {
  return -(p.A() * p.B() * p.C());
}

// w scaled like normalized_cell scales the cell, when that scaling is exact for w and for every
// corner value (scaling by 2^-e rounds values that become subnormal, e.g. 1e-300 next to DBL_MAX)
// and finite; else the filter is skipped and the exact path runs on the unscaled cell.
std::optional<double> scaled_isovalue(const Cell& cell, const Cell& normalized, double w,
                                      int exponent) {
  for (int k = 0; k < 8; ++k)
    if (std::ldexp(normalized.values[k], exponent) != cell.values[k]) return std::nullopt;
  const double ws = std::ldexp(w, -exponent);
  if (!std::isfinite(ws) || std::ldexp(ws, exponent) != w) return std::nullopt;
  return ws;
}

bool is_centre_vertex(const CellSaddles& s, const Decomposition& d, int i, int centre) {
  const Vertex& v = d.vertices[size_t(i)];
  return v.kind == VertexKind::body_saddle &&
         (i == centre || v.index < 0 || v.index >= s.body.count);
}

}  // namespace

int face_saddle_value_sign(const Cell& cell, int face, double w, bool exact_only) {
  if (std::isinf(w)) return w > 0 ? -1 : 1;  // every value is finite
  auto predicate = [&](const auto& p, double ww) {
    using T = typename std::decay_t<decltype(p.h)>;
    const RootValue<T> x = face_saddle_root_value(p, face);
    if (x.q.sign() == 0) return 0;
    return compare_root_values(x, RootValue<T>{T(ww), T(0.0), T(1.0)}, T(0.0));
  };
  if (!exact_only) {
    int exponent = 0;
    const Cell normalized = normalized_cell(cell, &exponent);
    if (const auto ws = scaled_isovalue(cell, normalized, w, exponent)) {
      const int r = predicate(CellPolynomials<Bounded>(normalized), *ws);
      if (r != kUndecided) return r;
    }
  }
  return predicate(CellPolynomials<Dyadic>(cell), w);
}

std::vector<signed char> vertex_value_signs(const Cell& cell, const CellSaddles& s,
                                            const Decomposition& d, double w, int centre,
                                            bool exact_only) {
  const int n = int(d.vertices.size());
  std::vector<signed char> out(size_t(n), 0);
  if (std::isinf(w)) {  // every value is finite
    for (auto& x : out) x = w > 0 ? -1 : 1;
    return out;
  }
  std::vector<int> todo;  // vertices the filter left undecided
  int exponent = 0;
  const Cell normalized = normalized_cell(cell, &exponent);
  const auto ws = exact_only ? std::nullopt : scaled_isovalue(cell, normalized, w, exponent);
  std::optional<CellPolynomials<Bounded>> bp;
  Bounded bE;
  for (int i = 0; i < n; ++i) {
    const Vertex& v = d.vertices[size_t(i)];
    if (v.kind == VertexKind::corner) {  // doubles: the comparison is exact
      const double f = cell.values[v.index];
      out[size_t(i)] = static_cast<signed char>(f > w ? 1 : f < w ? -1 : 0);
      continue;
    }
    if (!ws) {
      todo.push_back(i);
      continue;
    }
    if (!bp) {
      bp.emplace(normalized);
      bE = radicand(*bp);
    }
    const RootValue<Bounded> x = vertex_root_value(*bp, s, v, is_centre_vertex(s, d, i, centre));
    const int r =
        compare_root_values(x, RootValue<Bounded>{Bounded(*ws), Bounded(0.0), Bounded(1.0)}, bE);
    if (r == kUndecided)
      todo.push_back(i);
    else
      out[size_t(i)] = static_cast<signed char>(r);
  }
  if (todo.empty()) return out;
  const CellPolynomials<Dyadic> p(cell);
  const Dyadic E = radicand(p);
  const RootValue<Dyadic> wv{Dyadic(w), Dyadic(0.0), Dyadic(1.0)};
  for (int i : todo) {
    const RootValue<Dyadic> x =
        vertex_root_value(p, s, d.vertices[size_t(i)], is_centre_vertex(s, d, i, centre));
    out[size_t(i)] = static_cast<signed char>(compare_root_values(x, wv, E));
  }
  return out;
}

}  // namespace tptd::detail
