// Exact topology of triangle and tet meshes (mesh_topology.h). Combinatorics only, plus exact
// orientation. One structure carries it all: the elements around each vertex (compressed rows).
// Every edge and triangle is counted at its smallest vertex, from that vertex's elements, and the
// same local pass checks the vertex's link, so nothing is sorted globally: the per-vertex passes
// run on any number of threads, combined by sums and a concurrent union-find (the same result for
// any thread count).
#include "tptd/verify/mesh_topology.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "concurrent_union_find.h"
#include "dense_index_map.h"
#include "exact_point_merge.h"
#include "orientation_filter.h"
#include "parallel_ranges.h"
#include "union_find.h"

namespace tptd::verify {
namespace {

using Id = std::uint32_t;
using detail::ConcurrentUnionFind;
using detail::UnionFind;

constexpr std::size_t kVertexChunk = 1 << 12;   // vertices per task of a parallel pass
constexpr std::size_t kElementChunk = 1 << 15;  // elements per task of the orientation pass

enum ElementState : std::uint8_t { kKept, kDegenerate, kDuplicate };

// The elements in merged vertex ids, and the non-degenerate ones around each merged vertex.
template <std::size_t N>
struct Prepared {
  const std::array<Id, N>* cell = nullptr;  // per element its merged vertices, in input order
  std::vector<std::array<Id, N>> remapped;  // cell's storage when some points were merged
  std::size_t vertices = 0;                 // merged points
  std::vector<std::uint8_t> state;          // per element; kDuplicate is set by the vertex pass
  std::vector<std::size_t> start;           // the elements at v: item[start[v] .. start[v + 1])
  std::vector<Id> item;                     // element ids, ascending within a vertex
  std::size_t degree(std::size_t v) const { return start[v + 1] - start[v]; }
};

// Checks indices and coordinates, merges points, marks degenerate elements and lists the others
// at their vertices. Duplicates are found later, at each element's smallest vertex.
template <std::size_t N>
bool prepare(const std::vector<Point3>& points,
             const std::vector<std::array<std::uint32_t, N>>& elements, MeshTopology& out,
             Prepared<N>& p) {
  for (const Point3& pt : points)
    if (!std::isfinite(pt[0]) || !std::isfinite(pt[1]) || !std::isfinite(pt[2]))
      ++out.non_finite_points;
  for (const auto& e : elements)
    for (std::uint32_t v : e)
      if (v >= points.size()) ++out.bad_indices;
  if (out.bad_indices || out.non_finite_points) {
    out.why_not = out.bad_indices ? "indices out of range" : "non-finite coordinates";
    return false;
  }
  if (elements.size() >= std::size_t(UINT32_MAX))
    throw std::length_error("mesh_topology: too many elements");
  {
    detail::MergedPoints merged = detail::merge_exact_points(points);
    out.duplicate_vertices = merged.duplicates;
    p.vertices = merged.merged;
    if (merged.id.empty()) {
      p.cell = elements.data();
    } else {
      p.remapped.resize(elements.size());
      for (std::size_t e = 0; e < elements.size(); ++e)
        for (std::size_t k = 0; k < N; ++k) p.remapped[e][k] = merged.id[elements[e][k]];
      p.cell = p.remapped.data();
    }
  }
  p.state.assign(elements.size(), kKept);
  p.start.assign(p.vertices + 1, 0);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    std::array<Id, N> s = p.cell[e];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) {
      p.state[e] = kDegenerate;
      ++out.degenerate_elements;
    } else {
      for (Id v : s) ++p.start[v + 1];
    }
  }
  for (std::size_t v = 0; v < p.vertices; ++v) p.start[v + 1] += p.start[v];
  p.item.resize(p.start[p.vertices]);
  // Fill with start[v] as the cursor of v (it ends at v's end = v + 1's begin), then shift back.
  for (std::size_t e = 0; e < elements.size(); ++e)
    if (p.state[e] == kKept)
      for (Id v : p.cell[e]) p.item[p.start[v]++] = Id(e);
  for (std::size_t v = p.vertices; v > 0; --v) p.start[v] = p.start[v - 1];
  p.start[0] = 0;
  std::size_t unused = 0;
  for (std::size_t v = 0; v < p.vertices; ++v) unused += p.degree(v) == 0;
  out.unused_vertices = unused;
  out.vertices = p.vertices - unused;
  return true;
}

// The smallest vertex of an element: the one that counts it as a duplicate.
template <std::size_t N>
bool is_smallest(const std::array<Id, N>& element, Id v) {
  return *std::min_element(element.begin(), element.end()) == v;
}

std::uint64_t pair_key(Id a, Id b) {
  return std::uint64_t(a) << 32 | b;
}

// --- triangles ----------------------------------------------------------------------------------

struct TriCounts {
  std::size_t edges = 0, boundary_edges = 0, non_manifold_edges = 0, non_manifold_vertices = 0;
  std::size_t duplicates = 0;
};

struct alignas(64) TriScratch {
  detail::DenseIndexMap vertices, segments;  // neighbour -> local id; link edge -> link index
  std::vector<Id> ids, triangles_at;         // per local id: the neighbour, its triangles at v
  TriCounts counts;
};

// At v: the edges {v, u > v} with the number of triangles on them, and v's link (the edges
// opposite v: one path or one cycle <=> connected, as every edge lies in at most two triangles
// when the mesh passes the edge test). A triangle whose link edge came earlier (from a lower
// element id) is a duplicate.
void triangle_vertex(Prepared<3>& p, Id v, TriScratch& s, ConcurrentUnionFind& components,
                     std::vector<std::uint8_t>& has_boundary_edge) {
  const std::size_t n = p.degree(v);
  s.vertices.reset(2 * n);
  s.segments.reset(n);
  s.ids.clear();
  s.triangles_at.clear();
  UnionFind l(2 * n);
  std::size_t unions = 0;
  bool inserted;
  for (std::size_t r = p.start[v]; r < p.start[v + 1]; ++r) {
    const Id e = p.item[r];
    const auto& t = p.cell[e];
    Id end[2], k = 0;
    for (Id u : t) {
      if (u == v) continue;
      end[k++] = s.vertices.insert(u, inserted);
      if (inserted) {
        s.ids.push_back(u);
        s.triangles_at.push_back(0);
      }
    }
    if (end[1] < end[0]) std::swap(end[0], end[1]);
    s.segments.insert(pair_key(end[0], end[1]), inserted);
    if (!inserted) {
      if (is_smallest(t, v)) {
        ++s.counts.duplicates;
        p.state[e] = kDuplicate;
      }
      continue;
    }
    ++s.triangles_at[end[0]];
    ++s.triangles_at[end[1]];
    unions += l.unite(end[0], end[1]);
  }
  if (s.ids.size() - unions != 1) ++s.counts.non_manifold_vertices;
  for (std::size_t j = 0; j < s.ids.size(); ++j) {
    if (s.ids[j] < v) continue;
    ++s.counts.edges;
    if (s.triangles_at[j] == 1) {
      ++s.counts.boundary_edges;
      has_boundary_edge[v] = 1;
    }
    if (s.triangles_at[j] >= 3) ++s.counts.non_manifold_edges;
    components.unite(v, s.ids[j]);
  }
}

// --- tets ---------------------------------------------------------------------------------------

struct TetCounts {
  std::size_t triangles = 0, boundary_triangles = 0, non_manifold_triangles = 0;
  std::size_t edges = 0, non_manifold_vertices = 0, duplicates = 0;
  std::size_t inverted = 0, flat = 0;
};

// An edge of v's link (local ends a < b): the triangle {v, ids[a], ids[b]}.
struct LinkEdge {
  Id a, b;
  Id tets_on = 0;     // link triangles on it: tets on the triangle
  Id first_triangle;  // the first link triangle on it
};

struct alignas(64) TetScratch {
  // neighbour -> local id; link edge -> its index in link_edges; link triangle (the index of
  // its edge ab, then c) -> link triangle index
  detail::DenseIndexMap vertices, edges, triangles;
  std::vector<Id> ids;  // per local id, the neighbour
  std::vector<LinkEdge> link_edges;
  TetCounts counts;
};

// At v: the edges {v, u > v}; the triangles {v, a, b} with v < a, b (the link edges between
// neighbours above v) with the number of tets on them; v's link (the triangles opposite v), which
// for a manifold vertex is a sphere (interior) or a disk (boundary): connected through shared
// edges, with chi 2 or 1. A tet whose link triangle came earlier (a lower element id) is a
// duplicate.
void tet_vertex(Prepared<4>& p, Id v, TetScratch& s, ConcurrentUnionFind& components,
                ConcurrentUnionFind& boundary, std::vector<std::uint8_t>& on_boundary) {
  const std::size_t n = p.degree(v);
  s.vertices.reset(3 * n);
  s.edges.reset(3 * n);
  s.triangles.reset(n);
  s.ids.clear();
  s.link_edges.clear();
  UnionFind l(n);
  std::size_t comps = 0;
  bool inserted;
  auto edge = [&](Id a, Id b) {
    const Id i = s.edges.insert(pair_key(a, b), inserted);
    if (inserted) s.link_edges.push_back({a, b, 0, 0});
    return i;
  };
  auto on_triangle = [&](Id edge_index, Id triangle) {
    LinkEdge& g = s.link_edges[edge_index];
    if (g.tets_on++ == 0)
      g.first_triangle = triangle;
    else if (l.unite(triangle, g.first_triangle))
      --comps;
  };
  for (std::size_t r = p.start[v]; r < p.start[v + 1]; ++r) {
    const Id e = p.item[r];
    const auto& t = p.cell[e];
    Id f[3], k = 0;
    for (Id u : t) {
      if (u == v) continue;
      f[k++] = s.vertices.insert(u, inserted);
      if (inserted) s.ids.push_back(u);
    }
    if (f[1] < f[0]) std::swap(f[0], f[1]);
    if (f[2] < f[1]) std::swap(f[1], f[2]);
    if (f[1] < f[0]) std::swap(f[0], f[1]);
    const Id ab = edge(f[0], f[1]);
    const Id triangle = s.triangles.insert(pair_key(ab, f[2]), inserted);
    if (!inserted) {
      if (is_smallest(t, v)) {
        ++s.counts.duplicates;
        p.state[e] = kDuplicate;
      }
      continue;
    }
    ++comps;
    on_triangle(ab, triangle);
    on_triangle(edge(f[0], f[2]), triangle);
    on_triangle(edge(f[1], f[2]), triangle);
  }
  bool link_boundary = false;
  for (const LinkEdge& g : s.link_edges) {
    if (g.tets_on == 1) link_boundary = true;
    if (s.ids[g.a] < v || s.ids[g.b] < v) continue;  // counted at a smaller vertex
    ++s.counts.triangles;
    if (g.tets_on == 1) {
      ++s.counts.boundary_triangles;
      boundary.unite(v, s.ids[g.a]);
      boundary.unite(v, s.ids[g.b]);
    }
    if (g.tets_on >= 3) ++s.counts.non_manifold_triangles;
  }
  const long long chi =
      (long long)s.ids.size() - (long long)s.link_edges.size() + (long long)s.triangles.size();
  if (comps != 1 || chi != (link_boundary ? 1 : 2)) ++s.counts.non_manifold_vertices;
  on_boundary[v] = link_boundary;  // v is on a triangle in one tet
  for (Id u : s.ids) {
    if (u < v) continue;
    ++s.counts.edges;
    components.unite(v, u);
  }
}

// Over the vertices with elements, on `threads` workers, each with its own scratch.
template <class Scratch, class Visit>
std::vector<Scratch> for_each_vertex(std::size_t vertices, unsigned threads, Visit&& visit) {
  std::vector<Scratch> scratch(detail::workers(vertices, threads, kVertexChunk));
  detail::for_each_range(vertices, threads, kVertexChunk,
                         [&](std::size_t begin, std::size_t end, unsigned w) {
                           for (std::size_t v = begin; v < end; ++v) visit(Id(v), scratch[w]);
                         });
  return scratch;
}

}  // namespace

MeshTopology mesh_topology(const TriMesh& mesh, unsigned threads) {
  MeshTopology out;
  Prepared<3> p;
  if (!prepare(mesh.points, mesh.triangles, out, p)) return out;
  ConcurrentUnionFind components(p.vertices);
  std::vector<std::uint8_t> has_boundary_edge(p.vertices, 0);  // v is the smaller end of one
  const auto scratch = for_each_vertex<TriScratch>(p.vertices, threads, [&](Id v, TriScratch& s) {
    if (p.degree(v)) triangle_vertex(p, v, s, components, has_boundary_edge);
  });
  for (const TriScratch& s : scratch) {
    out.edges += s.counts.edges;
    out.boundary_edges += s.counts.boundary_edges;
    out.non_manifold_edges += s.counts.non_manifold_edges;
    out.non_manifold_vertices += s.counts.non_manifold_vertices;
    out.duplicate_elements += s.counts.duplicates;
  }
  out.triangles = mesh.triangles.size() - out.degenerate_elements - out.duplicate_elements;
  out.chi = (long long)out.vertices - (long long)out.edges + (long long)out.triangles;
  if (out.non_manifold_edges || out.non_manifold_vertices || out.degenerate_elements ||
      out.duplicate_elements) {
    out.why_not =
        "not a manifold surface (non-manifold edges or vertices, degenerate or duplicate "
        "triangles): no Betti numbers claimed";
    return out;
  }
  std::vector<std::uint8_t> comp_has_boundary(p.vertices, 0);
  for (std::size_t v = 0; v < p.vertices; ++v)
    if (has_boundary_edge[v]) comp_has_boundary[components.find(Id(v))] = 1;
  int b0 = 0, closed = 0;
  for (std::size_t v = 0; v < p.vertices; ++v)
    if (p.degree(v) && components.find(Id(v)) == v) {
      ++b0;
      if (!comp_has_boundary[v]) ++closed;
    }
  out.betti = {b0, int(b0 + closed - out.chi), closed};
  out.betti_claimed = true;
  return out;
}

MeshTopology mesh_topology(const TetMesh& mesh, unsigned threads) {
  MeshTopology out;
  Prepared<4> p;
  if (!prepare(mesh.points, mesh.tets, out, p)) return out;
  ConcurrentUnionFind components(p.vertices), boundary(p.vertices);
  std::vector<std::uint8_t> on_boundary(p.vertices, 0);
  auto scratch = for_each_vertex<TetScratch>(p.vertices, threads, [&](Id v, TetScratch& s) {
    if (p.degree(v)) tet_vertex(p, v, s, components, boundary, on_boundary);
  });
  // Orientation of the kept tets (after the vertex pass has marked the duplicates), by the input
  // points: a merged point has the coordinates of every point merged into it.
  detail::for_each_range(mesh.tets.size(), std::uint32_t(scratch.size()), kElementChunk,
                         [&](std::size_t begin, std::size_t end, unsigned w) {
                           TetCounts& c = scratch[w].counts;
                           for (std::size_t e = begin; e < end; ++e) {
                             if (p.state[e] != kKept) continue;
                             const auto& t = mesh.tets[e];
                             const auto& x = mesh.points;
                             const int s =
                                 detail::orient3d_filtered(x[t[0]], x[t[1]], x[t[2]], x[t[3]]);
                             c.inverted += s < 0;
                             c.flat += s == 0;
                           }
                         });
  for (const TetScratch& s : scratch) {
    out.edges += s.counts.edges;
    out.triangles += s.counts.triangles;
    out.boundary_triangles += s.counts.boundary_triangles;
    out.non_manifold_triangles += s.counts.non_manifold_triangles;
    out.non_manifold_vertices += s.counts.non_manifold_vertices;
    out.duplicate_elements += s.counts.duplicates;
    out.inverted_tets += s.counts.inverted;
    out.flat_tets += s.counts.flat;
  }
  out.tets = mesh.tets.size() - out.degenerate_elements - out.duplicate_elements;
  out.chi = (long long)out.vertices - (long long)out.edges + (long long)out.triangles -
            (long long)out.tets;
  if (out.non_manifold_triangles || out.non_manifold_vertices || out.degenerate_elements ||
      out.duplicate_elements) {
    out.why_not =
        "not a 3-manifold (non-manifold triangles or vertices, degenerate or duplicate tets): "
        "no Betti numbers claimed";
    return out;
  }
  // b2 = (boundary surface components) - b0: a compact 3-manifold in R^3 has b2 = boundary
  // components - 1 per component.
  int b0 = 0, shells = 0;
  for (std::size_t v = 0; v < p.vertices; ++v) {
    if (p.degree(v) && components.find(Id(v)) == v) ++b0;
    if (on_boundary[v] && boundary.find(Id(v)) == v) ++shells;
  }
  const int b2 = shells - b0;
  out.betti = {b0, int(b0 + b2 - out.chi), b2};
  out.betti_claimed = true;
  return out;
}

}  // namespace tptd::verify
