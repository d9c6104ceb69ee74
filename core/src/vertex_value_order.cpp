// The exact order of a decomposition's vertex values. A vertex stands for a corner (value f_k), a
// face saddle (n / d, face_saddle_order.cpp) or a body saddle. Body saddle values: with h != 0 and
// the notation of body_saddle_roots.cpp, F at root i is
//   (Kn - 2 sigma sign(h) sqrt(E)) / h^2,  Kn = c0 h^2 - h (cx cyz + cy cxz + cz cxy) + 2 cxy cyz
//   cxz
// (sigma = +1 for root 0, -1 for root 1), from F = K - 2 h sigma s at the critical point with
// K = F(m) = Kn / h^2 and s = sqrt(E) / |h|^3. With h == 0, F at the linear critical point is
// c0 + (cx x_num + cy y_num + cz z_num) / (2 det). All share one E, so two values compare by the
// sign of one a + b sqrt(E) (compare_root_values).
//
// The PL threshold topology (pl_threshold_topology.h) depends on the vertex values only through
// their order, so the ranks computed here are passed to it in place of the values: case (iv) and
// (v) fallbacks then compare the same topology the oracle sees (finding F7: face saddles 1e-17
// apart that tied in double merged two thresholds).
#include <algorithm>
#include <numeric>
#include <optional>

#include "exact_cell_polynomials.h"
#include "exact_predicates.h"

namespace tptd::detail {
namespace {

template <class T>
struct VertexValues {
  std::vector<RootValue<T>> values;
  T E;
  VertexValues(const CellPolynomials<T>& p, const CellSaddles& s, const Decomposition& d) {
    const T A = p.A(), B = p.B(), C = p.C();
    E = -(A * B * C);
    for (const auto& v : d.vertices) {
      switch (v.kind) {
        case VertexKind::corner:
          values.push_back({p.f[v.index], T(0.0), T(1.0)});
          break;
        case VertexKind::face_saddle:
          values.push_back(face_saddle_root_value(p, v.index));
          break;
        case VertexKind::body_saddle: {
          const int root = s.body.root[v.index];
          if (root == 2) {
            const T det = T(2.0) * p.cxy * p.cyz * p.cxz;
            const T xn = p.cyz * p.cyz * p.cx - p.cxz * p.cyz * p.cy - p.cxy * p.cyz * p.cz;
            const T yn = p.cxz * p.cxz * p.cy - p.cxz * p.cyz * p.cx - p.cxy * p.cxz * p.cz;
            const T zn = p.cxy * p.cxy * p.cz - p.cxy * p.cyz * p.cx - p.cxy * p.cxz * p.cy;
            values.push_back(
                {T(2.0) * det * p.c0 + p.cx * xn + p.cy * yn + p.cz * zn, T(0.0), T(2.0) * det});
          } else {
            const T h2 = p.h * p.h;
            const T Kn = p.c0 * h2 - p.h * (p.cx * p.cyz + p.cy * p.cxz + p.cz * p.cxy) +
                         T(2.0) * p.cxy * p.cyz * p.cxz;
            const double sigma = root == 0 ? 1.0 : -1.0;
            const double hs = p.h.sign() > 0 ? 1.0 : -1.0;  // h != 0 exactly (root is 0 or 1)
            values.push_back({Kn, T(-2.0 * sigma * hs), h2});
          }
          break;
        }
      }
    }
  }
  int compare(int i, int j) const { return compare_root_values(values[i], values[j], E); }
};

}  // namespace

std::vector<double> exact_value_ranks(const Cell& cell, const CellSaddles& saddles,
                                      const Decomposition& d, bool exact_only) {
  const Cell normalized = exactly_scaled_cell(cell);
  const VertexValues<Bounded> filter(CellPolynomials<Bounded>(normalized), saddles, d);
  std::optional<VertexValues<Dyadic>> exact;
  auto compare = [&](int i, int j) {
    if (!exact_only) {
      const int r = filter.compare(i, j);
      if (r != kUndecided) return r;
    }
    if (!exact) exact.emplace(CellPolynomials<Dyadic>(normalized), saddles, d);
    return exact->compare(i, j);
  };
  const int n = int(d.vertices.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) { return compare(i, j) < 0; });
  std::vector<double> rank(n);
  int r = 0;
  for (int k = 0; k < n; ++k) {
    if (k > 0 && compare(order[k - 1], order[k]) != 0) ++r;
    rank[order[k]] = r;
  }
  return rank;
}

}  // namespace tptd::detail
