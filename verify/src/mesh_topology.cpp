// Exact topology of triangle and tet meshes (mesh_topology.h). Combinatorics only, plus the exact
// orientation of global_exact.cpp.
#include "tptd/verify/mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "global_exact.h"
#include "union_find.h"

namespace tptd::verify {
namespace {

using detail::UnionFind;

// Merge points by exact coordinates. Returns the merged index per input point.
std::vector<std::size_t> merge(const std::vector<Point3>& pts, MeshTopology& out, std::vector<Point3>& merged) {
  std::map<std::array<double, 3>, std::size_t> index;
  std::vector<std::size_t> id(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const std::array<double, 3> key{pts[i][0] + 0.0, pts[i][1] + 0.0, pts[i][2] + 0.0};  // -0 == 0
    auto [it, fresh] = index.emplace(key, merged.size());
    if (fresh) merged.push_back(pts[i]);
    else ++out.duplicate_vertices;
    id[i] = it->second;
  }
  return id;
}

template <std::size_t N>
bool prepare(const std::vector<Point3>& points, const std::vector<std::array<std::uint32_t, N>>& elements,
             MeshTopology& out, std::vector<Point3>& merged, std::vector<std::array<std::size_t, N>>& cells) {
  for (const Point3& p : points)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) ++out.non_finite_points;
  for (const auto& e : elements)
    for (std::uint32_t v : e)
      if (v >= points.size()) ++out.bad_indices;
  if (out.bad_indices || out.non_finite_points) {
    out.why_not = out.bad_indices ? "indices out of range" : "non-finite coordinates";
    return false;
  }
  const std::vector<std::size_t> id = merge(points, out, merged);
  std::map<std::array<std::size_t, N>, int> seen;
  std::vector<bool> used(merged.size(), false);
  for (const auto& e : elements) {
    std::array<std::size_t, N> c;
    for (std::size_t k = 0; k < N; ++k) c[k] = id[e[k]];
    std::array<std::size_t, N> s = c;
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end()) {
      ++out.degenerate_elements;
      continue;
    }
    if (seen[s]++) {
      ++out.duplicate_elements;
      continue;
    }
    for (std::size_t v : c) used[v] = true;
    cells.push_back(c);
  }
  out.unused_vertices = std::size_t(std::count(used.begin(), used.end(), false));
  out.vertices = merged.size() - out.unused_vertices;
  return true;
}

}  // namespace

MeshTopology mesh_topology(const TriMesh& mesh) {
  MeshTopology out;
  std::vector<Point3> pts;
  std::vector<std::array<std::size_t, 3>> tris;
  if (!prepare(mesh.points, mesh.triangles, out, pts, tris)) return out;
  out.triangles = tris.size();
  std::map<std::pair<std::size_t, std::size_t>, int> edge_count;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> link(pts.size());
  UnionFind uf(pts.size());
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      ++edge_count[{std::min(a, b), std::max(a, b)}];
      link[c].push_back({std::min(a, b), std::max(a, b)});
      uf.unite(a, b);
    }
  out.edges = edge_count.size();
  std::vector<bool> comp_has_boundary(pts.size(), false);
  for (const auto& [e, n] : edge_count) {
    if (n == 1) {
      ++out.boundary_edges;
      comp_has_boundary[uf.find(e.first)] = true;
    }
    if (n >= 3) ++out.non_manifold_edges;
  }
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (link[v].empty()) continue;
    // the link: one path or one cycle <=> connected (edges in <= 2 triangles give degrees <= 2)
    std::map<std::size_t, std::size_t> local;
    for (const auto& [a, b] : link[v]) {
      local.emplace(a, local.size());
      local.emplace(b, local.size());
    }
    UnionFind l(local.size());
    std::size_t comps = local.size();
    for (const auto& [a, b] : link[v])
      if (l.unite(local[a], local[b])) --comps;
    if (comps != 1) ++out.non_manifold_vertices;
  }
  out.chi = (long long)out.vertices - (long long)out.edges + (long long)out.triangles;
  if (out.non_manifold_edges || out.non_manifold_vertices || out.degenerate_elements || out.duplicate_elements) {
    out.why_not = "not a manifold surface (non-manifold edges or vertices, degenerate or duplicate triangles): "
                  "no Betti numbers claimed";
    return out;
  }
  int b0 = 0, closed = 0;
  std::vector<bool> used(pts.size(), false);
  for (const auto& t : tris)
    for (std::size_t v : t) used[v] = true;
  for (std::size_t v = 0; v < pts.size(); ++v)
    if (used[v] && uf.find(v) == v) {
      ++b0;
      if (!comp_has_boundary[v]) ++closed;
    }
  out.betti = {b0, int(b0 + closed - out.chi), closed};
  out.betti_claimed = true;
  return out;
}

MeshTopology mesh_topology(const TetMesh& mesh) {
  MeshTopology out;
  std::vector<Point3> pts;
  std::vector<std::array<std::size_t, 4>> tets;
  if (!prepare(mesh.points, mesh.tets, out, pts, tets)) return out;
  out.tets = tets.size();
  for (const auto& t : tets) {
    const int s = detail::orient3d_exact(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]);
    if (s < 0) ++out.inverted_tets;
    if (s == 0) ++out.flat_tets;
  }
  std::map<std::array<std::size_t, 3>, int> tri_count;
  std::map<std::pair<std::size_t, std::size_t>, int> edges;
  std::vector<std::vector<std::array<std::size_t, 3>>> link(pts.size());
  UnionFind uf(pts.size());
  for (const auto& t : tets) {
    for (int k = 0; k < 4; ++k) {
      std::array<std::size_t, 3> f{t[(k + 1) % 4], t[(k + 2) % 4], t[(k + 3) % 4]};
      std::sort(f.begin(), f.end());
      ++tri_count[f];
      link[t[k]].push_back(f);
    }
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        edges[{std::min(t[a], t[b]), std::max(t[a], t[b])}] = 1;
        uf.unite(t[a], t[b]);
      }
  }
  out.edges = edges.size();
  out.triangles = tri_count.size();
  UnionFind boundary(pts.size());
  std::vector<bool> on_boundary(pts.size(), false);
  for (const auto& [f, n] : tri_count) {
    if (n == 1) {
      ++out.boundary_triangles;
      for (std::size_t v : f) on_boundary[v] = true;
      boundary.unite(f[0], f[1]);
      boundary.unite(f[1], f[2]);
    }
    if (n >= 3) ++out.non_manifold_triangles;
  }
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (link[v].empty()) continue;
    // the link of v: the triangles opposite v; a manifold vertex has a sphere (interior) or a
    // disk (boundary) as link: connected through shared edges, and chi = 2 or 1.
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> by_edge;
    std::map<std::size_t, int> lverts;
    for (std::size_t i = 0; i < link[v].size(); ++i) {
      const auto& f = link[v][i];
      for (int a = 0; a < 3; ++a) {
        lverts[f[a]] = 1;
        for (int b = a + 1; b < 3; ++b) by_edge[{f[a], f[b]}].push_back(i);
      }
    }
    UnionFind l(link[v].size());
    std::size_t comps = link[v].size();
    bool link_boundary = false;
    for (const auto& [e, fs] : by_edge) {
      if (fs.size() == 1) link_boundary = true;
      for (std::size_t i = 1; i < fs.size(); ++i)
        if (l.unite(fs[0], fs[i])) --comps;
    }
    const long long chi = (long long)lverts.size() - (long long)by_edge.size() + (long long)link[v].size();
    if (comps != 1 || chi != (link_boundary ? 1 : 2)) ++out.non_manifold_vertices;
  }
  out.chi = (long long)out.vertices - (long long)out.edges + (long long)out.triangles - (long long)out.tets;
  if (out.non_manifold_triangles || out.non_manifold_vertices || out.degenerate_elements ||
      out.duplicate_elements) {
    out.why_not = "not a 3-manifold (non-manifold triangles or vertices, degenerate or duplicate tets): "
                  "no Betti numbers claimed";
    return out;
  }
  int b0 = 0, shells = 0;
  std::vector<bool> used(pts.size(), false);
  for (const auto& t : tets)
    for (std::size_t v : t) used[v] = true;
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (used[v] && uf.find(v) == v) ++b0;
    if (on_boundary[v] && boundary.find(v) == v) ++shells;
  }
  const int b2 = shells - b0;
  out.betti = {b0, int(b0 + b2 - out.chi), b2};
  out.betti_claimed = true;
  return out;
}

}  // namespace tptd::verify
