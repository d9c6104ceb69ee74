// The brute-force reference (see the header). Deliberately plain: exact integer samples, the Kuhn
// triangulation enumerated simplex by simplex, union-find. No code shared with verify/
// and no include of it (cases.reference_is_independent): it validates verify's global method.
#include "tptd/cases/brute_force_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace tptd::cases::reference {
namespace {

using i128 = __int128;

struct UF {
  std::vector<std::uint32_t> p;
  explicit UF(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) p[a] = b;
  }
};

// Exact scaling of doubles to integers by one power of two: v = m 2^e with m odd.
struct Scaler {
  int emin = 0;
  bool ok = true;
  void collect(const std::vector<double>& xs) {
    bool first = true;
    int emax = 0;
    for (double x : xs) {
      if (x == 0) continue;
      int E;
      std::frexp(x, &E);
      long long m = (long long)std::ldexp(std::frexp(x, &E), 53);
      int e = E - 53;
      while ((m & 1) == 0) {
        m /= 2;
        ++e;
      }
      const int top = e + 64 - __builtin_clzll((unsigned long long)(m < 0 ? -m : m));  // bits above
      if (first) {
        emin = e;
        emax = top;
        first = false;
      } else {
        emin = std::min(emin, e);
        emax = std::max(emax, top);
      }
    }
    // |scaled| < 2^(emax - emin); with r^3 <= 2^15 and 8 terms the sums stay below 2^(emax-emin+18)
    ok = first || emax - emin <= 100;
  }
  i128 scale(double x) const {
    if (x == 0) return 0;
    int E;
    long long m = (long long)std::ldexp(std::frexp(x, &E), 53);
    const int e = E - 53;
    i128 v = m;
    int shift = e - emin;
    while (shift < 0) {  // m has trailing zeros (e < emin only then)
      v /= 2;
      ++shift;
    }
    for (int s = 0; s < shift; ++s) v *= 2;
    return v;
  }
};

struct Refined {
  std::size_t Nx = 0, Ny = 0, Nz = 0, n = 0;
  std::vector<i128> val;  // r^3 F (scaled)
  std::size_t id(std::size_t i, std::size_t j, std::size_t k) const {
    return i + Nx * (j + Ny * k);
  }
  std::array<std::size_t, 3> coords(std::size_t v) const {
    return {v % Nx, (v / Nx) % Ny, v / (Nx * Ny)};
  }
  bool in_range(std::size_t v, int mask) const {
    const auto c = coords(v);
    return c[0] + (mask & 1) < Nx && c[1] + ((mask >> 1) & 1) < Ny && c[2] + ((mask >> 2) & 1) < Nz;
  }
  std::size_t offset(int mask) const {
    return (mask & 1) + Nx * ((mask >> 1) & 1) + Nx * Ny * ((mask >> 2) & 1);
  }
  bool on_boundary(std::size_t v) const {
    const auto c = coords(v);
    return c[0] == 0 || c[1] == 0 || c[2] == 0 || c[0] + 1 == Nx || c[1] + 1 == Ny ||
           c[2] + 1 == Nz;
  }
  // Both ends on one face of the box.
  bool edge_on_boundary(std::size_t a, std::size_t b) const {
    const auto p = coords(a), q = coords(b);
    const std::array<std::size_t, 3> N{Nx, Ny, Nz};
    for (int o = 0; o < 3; ++o)
      if ((p[o] == 0 && q[o] == 0) || (p[o] + 1 == N[o] && q[o] + 1 == N[o])) return true;
    return false;
  }
};

Refined refine(const RefGrid& g, const Scaler& s, int r) {
  Refined R;
  const std::size_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  R.Nx = (nx - 1) * r + 1;
  R.Ny = (ny - 1) * r + 1;
  R.Nz = (nz - 1) * r + 1;
  R.n = R.Nx * R.Ny * R.Nz;
  R.val.resize(R.n);
  std::vector<i128> V(g.values.size());
  for (std::size_t i = 0; i < V.size(); ++i) V[i] = s.scale(g.values[i]);
  for (std::size_t K = 0; K < R.Nz; ++K)
    for (std::size_t J = 0; J < R.Ny; ++J)
      for (std::size_t I = 0; I < R.Nx; ++I) {
        const std::size_t ci = std::min(I / r, nx - 2), cj = std::min(J / r, ny - 2),
                          ck = std::min(K / r, nz - 2);
        const long long a = (long long)(I - ci * r), b = (long long)(J - cj * r),
                        c = (long long)(K - ck * r);
        i128 sum = 0;
        for (int q = 0; q < 8; ++q) {
          const long long wx = (q & 1) ? a : r - a, wy = (q & 2) ? b : r - b,
                          wz = (q & 4) ? c : r - c;
          sum += V[(ci + (q & 1)) + nx * ((cj + ((q >> 1) & 1)) + ny * (ck + ((q >> 2) & 1)))] *
                 (i128)(wx * wy * wz);
        }
        R.val[R.id(I, J, K)] = sum;
      }
  return R;
}

// Signs of r^3 F - r^3 w; false if some sample equals w.
bool signs(const Refined& R, i128 threshold, std::vector<std::int8_t>& s) {
  s.resize(R.n);
  for (std::size_t v = 0; v < R.n; ++v) {
    if (R.val[v] == threshold) return false;
    s[v] = R.val[v] > threshold ? 1 : -1;
  }
  return true;
}

// The cubical inner approximation: Q = the cells (vertices, axis edges, squares, cubes) of the
// refined grid whose vertices all have sign s. Within one grid cell F is linear on axis edges,
// bilinear on squares and trilinear on cubes, so its minimum (maximum) over a small cell is at a
// vertex: |Q+| lies inside {F > w} exactly (|Q-| inside {F < w}). The complement of |Q+| in the box
// is connected exactly like the vertices of the other sign under 26-adjacency (two such vertices of
// one small cube are joined through the open cells of that cube, which avoid |Q+|).
struct Cubical {
  int b0 = 0;  // components of |Q_s| (union-find along axis edges)
  long long chi = 0;
  int inner26 = 0;  // 26-components of the vertices of sign s with no box-boundary vertex
};

Cubical cubical(const Refined& R, const std::vector<std::int8_t>& sg, int s) {
  Cubical out;
  long long V = 0, E = 0, F = 0, C = 0;
  UF six(R.n), all(R.n);
  for (std::size_t p = 0; p < R.n; ++p) {
    if (sg[p] != s) continue;
    ++V;
    for (int d : {1, 2, 4})
      if (R.in_range(p, d) && sg[p + R.offset(d)] == s) {
        ++E;
        six.unite(std::uint32_t(p), std::uint32_t(p + R.offset(d)));
      }
    for (int sq : {3, 5, 6}) {
      if (!R.in_range(p, sq)) continue;
      bool in = true;
      for (int m = 1; m < 8 && in; ++m)
        if ((m & sq) == m) in = sg[p + R.offset(m)] == s;
      F += in;
    }
    if (R.in_range(p, 7)) {
      bool in = true;
      for (int m = 1; m < 8 && in; ++m) in = sg[p + R.offset(m)] == s;
      C += in;
    }
    // 26-adjacency: every vertex of sign s in a small cube having p as a corner (lowest or not):
    // enough to unite with the seven others of the cube whose lowest corner is p, over all cubes.
  }
  // 26-adjacency over every small cube: unite all its vertices of sign s.
  for (std::size_t p = 0; p < R.n; ++p) {
    if (!R.in_range(p, 7)) continue;
    std::uint32_t first = UINT32_MAX;
    for (int m = 0; m < 8; ++m) {
      const std::size_t q = p + R.offset(m);
      if (sg[q] != s) continue;
      if (first == UINT32_MAX)
        first = std::uint32_t(q);
      else
        all.unite(first, std::uint32_t(q));
    }
  }
  out.chi = V - E + F - C;
  std::vector<std::uint8_t> flag(R.n, 0);
  for (std::size_t p = 0; p < R.n; ++p) {
    if (sg[p] != s) continue;
    if (six.find(std::uint32_t(p)) == p) ++out.b0;
    const std::uint32_t r = all.find(std::uint32_t(p));
    flag[r] |= 1;
    if (R.on_boundary(p)) flag[r] |= 2;
  }
  for (std::size_t p = 0; p < R.n; ++p)
    if ((flag[p] & 1) && !(flag[p] & 2)) ++out.inner26;
  return out;
}

RefLevel level_from(const Refined& R, i128 threshold) {
  RefLevel out;
  std::vector<std::int8_t> sg;
  if (!signs(R, threshold, sg)) return out;
  out.ok = true;
  const Cubical p = cubical(R, sg, 1), m = cubical(R, sg, -1);
  out.plus = {p.b0, int(p.b0 + m.inner26 - p.chi), m.inner26};
  out.minus = {m.b0, int(m.b0 + p.inner26 - m.chi), p.inner26};
  out.chi_plus = int(p.chi);
  out.chi_minus = int(m.chi);
  // S by Mayer-Vietoris on the box = U+ u U- (contractible), U+ n U- = S.
  if (p.b0 == 0 || m.b0 == 0)
    out.surface = {};
  else
    out.surface = {out.plus.b0 + out.minus.b0 - 1, out.plus.b1 + out.minus.b1,
                   out.plus.b2 + out.minus.b2};
  return out;
}

}  // namespace

RefLevel reference_level(const RefGrid& g, double w, int r, bool* representable) {
  Scaler s;
  std::vector<double> all = g.values;
  all.push_back(w);
  s.collect(all);
  if (representable) *representable = s.ok;
  if (!s.ok) return {};
  const Refined R = refine(g, s, r);
  return level_from(R, s.scale(w) * (i128)r * r * r);
}

RefInterval reference_interval(const RefGrid& g, double a, double b, int r, bool* representable) {
  Scaler s;
  std::vector<double> all = g.values;
  all.push_back(a);
  all.push_back(b);
  s.collect(all);
  if (representable) *representable = s.ok;
  RefInterval out;
  if (!s.ok || !(a < b)) return out;
  const Refined R = refine(g, s, r);
  const i128 A = s.scale(a) * (i128)r * r * r, B = s.scale(b) * (i128)r * r * r;
  const RefLevel la = level_from(R, A), lb = level_from(R, B);
  if (!la.ok || !lb.ok) return out;
  // b0: the cubical inner approximation of I (small cells whose vertices all lie in (A, B); F on a
  // small cell stays within its vertex range), components along axis edges.
  std::vector<std::int8_t> in(R.n);
  for (std::size_t p = 0; p < R.n; ++p) in[p] = (R.val[p] > A && R.val[p] < B) ? 1 : 0;
  UF uf(R.n);
  int b0 = 0;
  for (std::size_t p = 0; p < R.n; ++p) {
    if (!in[p]) continue;
    for (int d : {1, 2, 4})
      if (R.in_range(p, d) && in[p + R.offset(d)])
        uf.unite(std::uint32_t(p), std::uint32_t(p + R.offset(d)));
  }
  for (std::size_t p = 0; p < R.n; ++p)
    if (in[p] && uf.find(std::uint32_t(p)) == p) ++b0;
  // chi(I) = chi({F >= A}) - chi_c({F > B}) = chi(U+(A)) - (1 - chi(U-(B))); bounded complementary
  // components: those of {F < A} plus those of {F > B}.
  const int chi = la.chi_plus + lb.chi_minus - 1;
  const int b2 = la.plus.b2 + lb.minus.b2;
  out.ok = true;
  out.interval = {b0, b0 + b2 - chi, b2};
  return out;
}

}  // namespace tptd::cases::reference
