#pragma once
// The mesh topology of verify/ before it counted per vertex (global sorts of every edge and face,
// kept verbatim as the reference the new code is compared with in mesh_topology_agrees_test.cpp):
// reference_mesh_topology(mesh) gives what mesh_topology(mesh) must give.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "../src/global_exact.h"
#include "../src/union_find.h"
#include "tptd/verify/mesh_topology.h"

namespace tptd::verify::reference {
namespace reference_detail {
using Id = std::uint32_t;

using ::tptd::verify::detail::UnionFind;

// Merge points by exact coordinates (-0 == 0). Returns the merged id of every input point; the
// merged points in `merged` (ids in order of first appearance).
inline std::vector<Id> merge(const std::vector<Point3>& pts, MeshTopology& out,
                             std::vector<Point3>& merged) {
  auto key = [&](Id i) {
    return std::array<double, 3>{pts[i][0] + 0.0, pts[i][1] + 0.0, pts[i][2] + 0.0};
  };
  std::vector<Id> order(pts.size());
  std::iota(order.begin(), order.end(), Id(0));
  std::stable_sort(order.begin(), order.end(), [&](Id a, Id b) { return key(a) < key(b); });
  std::vector<Id> first(pts.size());  // the first input point with the same coordinates
  for (std::size_t r = 0; r < order.size(); ++r)
    first[order[r]] = r > 0 && key(order[r]) == key(order[r - 1]) ? first[order[r - 1]] : order[r];
  std::vector<Id> id(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (first[i] == i) {
      id[i] = Id(merged.size());
      merged.push_back(pts[i]);
    } else {
      id[i] = id[first[i]];
      ++out.duplicate_vertices;
    }
  }
  return id;
}

// Checks indices and coordinates, merges points, drops degenerate and repeated elements (keeping
// the first of each vertex set).
template <std::size_t N>
inline bool prepare(const std::vector<Point3>& points,
                    const std::vector<std::array<std::uint32_t, N>>& elements, MeshTopology& out,
                    std::vector<Point3>& merged, std::vector<std::array<Id, N>>& cells) {
  for (const Point3& p : points)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      ++out.non_finite_points;
  for (const auto& e : elements)
    for (std::uint32_t v : e)
      if (v >= points.size()) ++out.bad_indices;
  if (out.bad_indices || out.non_finite_points) {
    out.why_not = out.bad_indices ? "indices out of range" : "non-finite coordinates";
    return false;
  }
  if (points.size() >= std::size_t(UINT32_MAX))
    throw std::length_error("mesh_topology: too many points");
  const std::vector<Id> id = merge(points, out, merged);
  std::vector<std::array<Id, N>> sorted;  // per element, its merged vertices ascending
  std::vector<Id> keep;                   // elements that are not degenerate
  sorted.reserve(elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) {
    std::array<Id, N> s;
    for (std::size_t k = 0; k < N; ++k) s[k] = id[elements[e][k]];
    std::sort(s.begin(), s.end());
    sorted.push_back(s);
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
      ++out.degenerate_elements;
    else
      keep.push_back(Id(e));
  }
  std::stable_sort(keep.begin(), keep.end(), [&](Id a, Id b) { return sorted[a] < sorted[b]; });
  std::vector<bool> take(elements.size(), false);
  for (std::size_t r = 0; r < keep.size(); ++r) {
    if (r > 0 && sorted[keep[r]] == sorted[keep[r - 1]])
      ++out.duplicate_elements;
    else
      take[keep[r]] = true;
  }
  sorted = {};
  std::vector<bool> used(merged.size(), false);
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (!take[e]) continue;
    std::array<Id, N> c;
    for (std::size_t k = 0; k < N; ++k) used[c[k] = id[elements[e][k]]] = true;
    cells.push_back(c);
  }
  out.unused_vertices = std::size_t(std::count(used.begin(), used.end(), false));
  out.vertices = merged.size() - out.unused_vertices;
  return true;
}

// The elements around each vertex (compressed rows: elements of vertex v are
// item[start[v] .. start[v + 1])).
template <std::size_t N>
inline void incidences(std::size_t vertices, const std::vector<std::array<Id, N>>& cells,
                       std::vector<std::size_t>& start, std::vector<Id>& item) {
  start.assign(vertices + 1, 0);
  for (const auto& c : cells)
    for (Id v : c) ++start[v + 1];
  for (std::size_t v = 0; v < vertices; ++v) start[v + 1] += start[v];
  item.resize(start[vertices]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < cells.size(); ++e)
    for (Id v : cells[e]) item[fill[v]++] = Id(e);
}

inline std::size_t local_index(const std::vector<Id>& sorted_ids, Id v) {
  return std::size_t(std::lower_bound(sorted_ids.begin(), sorted_ids.end(), v) -
                     sorted_ids.begin());
}

}  // namespace reference_detail

inline MeshTopology reference_mesh_topology(const TriMesh& mesh) {
  using namespace reference_detail;
  MeshTopology out;
  std::vector<Point3> pts;
  std::vector<std::array<Id, 3>> tris;
  if (!prepare(mesh.points, mesh.triangles, out, pts, tris)) return out;
  out.triangles = tris.size();
  UnionFind uf(pts.size());
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * tris.size());
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const Id a = t[std::size_t(k)], b = t[std::size_t((k + 1) % 3)];
      edges.push_back(std::uint64_t(std::min(a, b)) << 32 | std::max(a, b));
      uf.unite(a, b);
    }
  std::sort(edges.begin(), edges.end());
  std::vector<bool> comp_has_boundary(pts.size(), false);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    ++out.edges;
    if (j - i == 1) {
      ++out.boundary_edges;
      comp_has_boundary[uf.find(edges[i] >> 32)] = true;
    }
    if (j - i >= 3) ++out.non_manifold_edges;
    i = j;
  }
  edges = {};
  // The link of v (the edges opposite v): one path or one cycle <=> connected, as edges lie in at
  // most two triangles (degrees <= 2) when the mesh passes the edge test.
  std::vector<std::size_t> start;
  std::vector<Id> item;
  incidences(pts.size(), tris, start, item);
  std::vector<Id> ids;
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (start[v] == start[v + 1]) continue;
    ids.clear();
    for (std::size_t r = start[v]; r < start[v + 1]; ++r)
      for (Id u : tris[item[r]])
        if (u != v) ids.push_back(u);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    UnionFind l(ids.size());
    std::size_t comps = ids.size();
    for (std::size_t r = start[v]; r < start[v + 1]; ++r) {
      const auto& t = tris[item[r]];
      const std::size_t at = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      if (l.unite(local_index(ids, t[(at + 1) % 3]), local_index(ids, t[(at + 2) % 3]))) --comps;
    }
    if (comps != 1) ++out.non_manifold_vertices;
  }
  out.chi = (long long)out.vertices - (long long)out.edges + (long long)out.triangles;
  if (out.non_manifold_edges || out.non_manifold_vertices || out.degenerate_elements ||
      out.duplicate_elements) {
    out.why_not =
        "not a manifold surface (non-manifold edges or vertices, degenerate or duplicate "
        "triangles): no Betti numbers claimed";
    return out;
  }
  int b0 = 0, closed = 0;
  for (std::size_t v = 0; v < pts.size(); ++v)
    if (start[v] != start[v + 1] && uf.find(v) == v) {
      ++b0;
      if (!comp_has_boundary[v]) ++closed;
    }
  out.betti = {b0, int(b0 + closed - out.chi), closed};
  out.betti_claimed = true;
  return out;
}

inline MeshTopology reference_mesh_topology(const TetMesh& mesh) {
  using namespace reference_detail;
  MeshTopology out;
  std::vector<Point3> pts;
  std::vector<std::array<Id, 4>> tets;
  if (!prepare(mesh.points, mesh.tets, out, pts, tets)) return out;
  out.tets = tets.size();
  for (const auto& t : tets) {
    const int s =
        ::tptd::verify::detail::orient3d_exact(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]);
    if (s < 0) ++out.inverted_tets;
    if (s == 0) ++out.flat_tets;
  }
  UnionFind uf(pts.size());
  for (const auto& t : tets)
    for (int k = 1; k < 4; ++k) uf.unite(t[0], t[std::size_t(k)]);
  // Triangles with the number of tets on them.
  {
    std::vector<std::array<Id, 3>> faces;
    faces.reserve(4 * tets.size());
    for (const auto& t : tets)
      for (int k = 0; k < 4; ++k) {
        std::array<Id, 3> f{t[std::size_t((k + 1) % 4)], t[std::size_t((k + 2) % 4)],
                            t[std::size_t((k + 3) % 4)]};
        std::sort(f.begin(), f.end());
        faces.push_back(f);
      }
    std::sort(faces.begin(), faces.end());
    UnionFind boundary(pts.size());
    std::vector<bool> on_boundary(pts.size(), false);
    for (std::size_t i = 0; i < faces.size();) {
      std::size_t j = i;
      while (j < faces.size() && faces[j] == faces[i]) ++j;
      ++out.triangles;
      if (j - i == 1) {
        ++out.boundary_triangles;
        for (Id v : faces[i]) on_boundary[v] = true;
        boundary.unite(faces[i][0], faces[i][1]);
        boundary.unite(faces[i][1], faces[i][2]);
      }
      if (j - i >= 3) ++out.non_manifold_triangles;
      i = j;
    }
    faces = {};
    // shells: boundary surface components, for b2 below
    int shells = 0;
    for (std::size_t v = 0; v < pts.size(); ++v)
      if (on_boundary[v] && boundary.find(v) == v) ++shells;
    out.betti.b2 = shells;  // provisional: the number of boundary surface components
  }
  // Vertex links: the triangles opposite v in its tets. A manifold vertex has a sphere (interior)
  // or a disk (boundary) as link: connected through shared edges, with chi 2 or 1. The edges at
  // v are the link's vertices, which also gives the edge count.
  std::vector<std::size_t> start;
  std::vector<Id> item;
  incidences(pts.size(), tets, start, item);
  std::vector<Id> ids;
  struct LinkEdge {
    int a, b, triangle;  // local vertex ids a < b, local triangle
    bool operator<(const LinkEdge& o) const {
      return a != o.a ? a < o.a : b != o.b ? b < o.b : triangle < o.triangle;
    }
  };
  std::vector<LinkEdge> link_edges;
  std::size_t edge_ends = 0;
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (start[v] == start[v + 1]) continue;
    ids.clear();
    for (std::size_t r = start[v]; r < start[v + 1]; ++r)
      for (Id u : tets[item[r]])
        if (u != v) ids.push_back(u);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    edge_ends += ids.size();
    link_edges.clear();
    const std::size_t n_tri = start[v + 1] - start[v];
    for (std::size_t r = start[v]; r < start[v + 1]; ++r) {
      const auto& t = tets[item[r]];
      const std::size_t at = t[0] == v ? 0 : t[1] == v ? 1 : t[2] == v ? 2 : 3;
      int f[3];
      for (std::size_t k = 0; k < 3; ++k) f[k] = int(local_index(ids, t[(at + 1 + k) % 4]));
      std::sort(f, f + 3);
      const int tri = int(r - start[v]);
      link_edges.push_back({f[0], f[1], tri});
      link_edges.push_back({f[0], f[2], tri});
      link_edges.push_back({f[1], f[2], tri});
    }
    std::sort(link_edges.begin(), link_edges.end());
    UnionFind l(n_tri);
    std::size_t comps = n_tri, n_edges = 0;
    bool link_boundary = false;
    for (auto it = link_edges.begin(); it != link_edges.end();) {
      auto next = it + 1;
      for (; next != link_edges.end() && next->a == it->a && next->b == it->b; ++next)
        if (l.unite(it->triangle, next->triangle)) --comps;
      ++n_edges;
      if (next - it == 1) link_boundary = true;
      it = next;
    }
    const long long chi = (long long)ids.size() - (long long)n_edges + (long long)n_tri;
    if (comps != 1 || chi != (link_boundary ? 1 : 2)) ++out.non_manifold_vertices;
  }
  out.edges = edge_ends / 2;
  const int shells = out.betti.b2;
  out.betti = {};
  out.chi = (long long)out.vertices - (long long)out.edges + (long long)out.triangles -
            (long long)out.tets;
  if (out.non_manifold_triangles || out.non_manifold_vertices || out.degenerate_elements ||
      out.duplicate_elements) {
    out.why_not =
        "not a 3-manifold (non-manifold triangles or vertices, degenerate or duplicate tets): "
        "no Betti numbers claimed";
    return out;
  }
  int b0 = 0;
  for (std::size_t v = 0; v < pts.size(); ++v)
    if (start[v] != start[v + 1] && uf.find(v) == v) ++b0;
  const int b2 = shells - b0;
  out.betti = {b0, int(b0 + b2 - out.chi), b2};
  out.betti_claimed = true;
  return out;
}

}  // namespace tptd::verify::reference
