// PL topology of a tetrahedral decomposition at a non-critical isovalue.
//
// For a PL function on a simplicial complex K and w equal to no vertex value, {F_PL > w}
// deformation retracts onto the full subcomplex K+ spanned by the vertices above w (push each
// point of a simplex away from its down face), likewise {F_PL < w} onto K-. So
//   b0(U+) = components of K+,  chi(U+) = V - E + F - T of K+,
//   b2(U+) = components of K- that contain no boundary vertex (Alexander duality in S^3: the
//            bounded components of the complement of {F >= w'} are the components of {F < w'}
//            that do not reach the boundary of the ball),
//   b1 = b0 + b2 - chi (b3 = 0 inside a ball).
#include <algorithm>
#include <stdexcept>

#include "tptd/verify/topology.h"
#include "union_find.h"

namespace tptd::verify {
namespace {

using detail::UnionFind;

int lowest_bit(std::uint32_t m) {
  return __builtin_ctz(m);
}
int popcount(std::uint32_t m) {
  return __builtin_popcount(m);
}

struct SubcomplexInfo {
  int components = 0;
  int chi = 0;
  int interior_components = 0;  // components with no boundary vertex
};

SubcomplexInfo subcomplex(const PlMesh& m, std::uint32_t set, UnionFind& uf) {
  SubcomplexInfo info;
  const int nv = popcount(set);
  int ne = 0, nt = 0, nT = 0;
  int comps = nv;
  for (std::uint32_t e : m.edges)
    if ((e & set) == e) {
      ++ne;
      const int a = lowest_bit(e), b = lowest_bit(e & (e - 1));
      if (uf.unite(a, b)) --comps;
    }
  for (std::uint32_t t : m.triangles)
    if ((t & set) == t) ++nt;
  for (std::uint32_t t : m.tets)
    if ((t & set) == t) ++nT;
  info.components = comps;
  info.chi = nv - ne + nt - nT;
  // components touching the boundary
  std::uint32_t touching_roots = 0;
  for (std::uint32_t b = m.boundary_vertices & set; b; b &= b - 1)
    touching_roots |= 1u << uf.find(lowest_bit(b));
  std::uint32_t roots = 0;
  for (std::uint32_t s = set; s; s &= s - 1) roots |= 1u << uf.find(lowest_bit(s));
  info.interior_components = popcount(roots & ~touching_roots);
  return info;
}

CornerPartition partition(const PlMesh& m, std::uint32_t set, UnionFind& uf) {
  CornerPartition p{-1, -1, -1, -1, -1, -1, -1, -1};
  std::array<int, 32> first;
  first.fill(-1);
  for (int k = 0; k < 8; ++k) {
    const int v = m.corner_vertex[k];
    if (v < 0 || !(set >> v & 1)) continue;
    const int r = int(uf.find(v));
    if (first[r] < 0) first[r] = k;
    p[k] = std::int8_t(first[r]);
  }
  return p;
}

}  // namespace

Betti surface_from(const SetTopology& plus, const SetTopology& minus) {
  Betti s;
  const bool plus_empty = plus.betti.b0 == 0, minus_empty = minus.betti.b0 == 0;
  if (plus_empty || minus_empty) return s;  // S empty
  s.b0 = plus.betti.b0 + minus.betti.b0 - 1;
  s.b1 = plus.betti.b1 + minus.betti.b1;
  s.b2 = plus.betti.b2 + minus.betti.b2;
  return s;
}

Betti interval_volume_from(const Topology& at_a, const Topology& at_b) {
  // A = S(a) + S(b), C = cl U-(a) + cl U+(b) (disjoint unions), B = V u C, V n C = A. Reduced
  // Mayer-Vietoris with H~(B) = 0: H~_k(A) = H~_k(V) + H~_k(C) whenever A is nonempty.
  const Betti& sa = at_a.surface;
  const Betti& sb = at_b.surface;
  const Betti& ca = at_a.minus.betti;
  const Betti& cb = at_b.plus.betti;
  const int a0 = sa.b0 + sb.b0, c0 = ca.b0 + cb.b0;
  if (a0 == 0) return c0 == 0 ? Betti{1, 0, 0} : Betti{};  // V is the whole cube, or empty
  Betti v;
  v.b0 = a0 - c0 + 1;
  v.b1 = sa.b1 + sb.b1 - ca.b1 - cb.b1;
  v.b2 = sa.b2 + sb.b2 - ca.b2 - cb.b2;
  return v;
}

PlMesh build_pl_mesh(const Decomposition& d) {
  PlMesh m;
  m.vertex_count = int(d.vertices.size());
  if (m.vertex_count > 32) throw std::length_error("PL mesh: more than 32 vertices");
  for (int i = 0; i < m.vertex_count; ++i)
    if (d.vertices[i].kind == VertexKind::corner && d.vertices[i].index >= 0 &&
        d.vertices[i].index < 8)
      m.corner_vertex[d.vertices[i].index] = i;
  std::vector<std::uint32_t> edges, tris;
  edges.reserve(6 * d.tets.size());
  tris.reserve(4 * d.tets.size());
  for (const auto& t : d.tets) {
    std::uint32_t mask = 0;
    for (int v : t) mask |= 1u << v;
    m.used_vertices |= mask;
    m.tets.push_back(mask);
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.push_back((1u << t[i]) | (1u << t[j]));
    for (int skip = 0; skip < 4; ++skip) tris.push_back(mask & ~(1u << t[skip]));
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::sort(tris.begin(), tris.end());
  for (size_t i = 0; i < tris.size();) {
    size_t j = i;
    while (j < tris.size() && tris[j] == tris[i]) ++j;
    if (j - i == 1) m.boundary_vertices |= tris[i];
    m.triangles.push_back(tris[i]);
    i = j;
  }
  m.edges = std::move(edges);
  return m;
}

Topology pl_topology(const PlMesh& m, std::uint32_t up) {
  const std::uint32_t all = m.used_vertices;
  up &= all;
  const std::uint32_t down = all & ~up;
  UnionFind ufp(m.vertex_count), ufm(m.vertex_count);
  const SubcomplexInfo p = subcomplex(m, up, ufp);
  const SubcomplexInfo n = subcomplex(m, down, ufm);
  Topology t;
  t.plus.betti.b0 = p.components;
  t.plus.betti.b2 = n.interior_components;
  t.plus.betti.b1 = p.components + t.plus.betti.b2 - p.chi;
  t.minus.betti.b0 = n.components;
  t.minus.betti.b2 = p.interior_components;
  t.minus.betti.b1 = n.components + t.minus.betti.b2 - n.chi;
  t.plus.corners = partition(m, up, ufp);
  t.minus.corners = partition(m, down, ufm);
  t.surface = surface_from(t.plus, t.minus);
  return t;
}

}  // namespace tptd::verify
