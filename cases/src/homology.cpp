#include "tptd/cases/homology.h"

#include <algorithm>
#include <map>

namespace tptd::cases {
namespace {

// Rank over Z/2 of a sparse 0/1 matrix given as rows of column indices.
int rank_z2(const std::vector<std::vector<int>>& rows, int columns) {
  const int words = (columns + 63) / 64;
  std::vector<std::vector<std::uint64_t>> m;
  m.reserve(rows.size());
  for (const auto& r : rows) {
    std::vector<std::uint64_t> b(words, 0);
    for (int c : r) b[c / 64] ^= 1ull << (c % 64);
    m.push_back(std::move(b));
  }
  int rank = 0;
  std::vector<int> pivot_row_of_col(columns, -1);
  for (auto& row : m) {
    for (;;) {
      int lead = -1;
      for (int w = 0; w < words && lead < 0; ++w)
        if (row[w]) lead = w * 64 + __builtin_ctzll(row[w]);
      if (lead < 0) break;
      const int p = pivot_row_of_col[lead];
      if (p < 0) {
        pivot_row_of_col[lead] = int(&row - &m[0]);
        ++rank;
        break;
      }
      for (int w = 0; w < words; ++w) row[w] ^= m[p][w];
    }
  }
  return rank;
}

}  // namespace

MeshBetti tet_mesh_homology(std::size_t point_count,
                            const std::vector<std::array<std::uint32_t, 4>>& tets) {
  std::map<std::array<std::uint32_t, 2>, int> edges;
  std::map<std::array<std::uint32_t, 3>, int> tris;
  std::vector<bool> used(point_count, false);
  std::vector<std::array<int, 4>> tet_faces;
  std::vector<std::array<int, 3>> tri_edges;
  auto edge_id = [&](std::uint32_t a, std::uint32_t b) {
    std::array<std::uint32_t, 2> k{std::min(a, b), std::max(a, b)};
    auto it = edges.find(k);
    if (it != edges.end()) return it->second;
    const int id = int(edges.size());
    edges.emplace(k, id);
    return id;
  };
  auto tri_id = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    std::array<std::uint32_t, 3> k{a, b, c};
    std::sort(k.begin(), k.end());
    auto it = tris.find(k);
    if (it != tris.end()) return it->second;
    const int id = int(tris.size());
    tris.emplace(k, id);
    tri_edges.push_back({edge_id(k[0], k[1]), edge_id(k[1], k[2]), edge_id(k[0], k[2])});
    return id;
  };
  for (const auto& t : tets) {
    for (auto v : t) used[v] = true;
    tet_faces.push_back({tri_id(t[1], t[2], t[3]), tri_id(t[0], t[2], t[3]),
                         tri_id(t[0], t[1], t[3]), tri_id(t[0], t[1], t[2])});
  }
  // Vertex ids compacted to the used ones.
  std::vector<int> vid(point_count, -1);
  int V = 0;
  for (std::size_t i = 0; i < point_count; ++i)
    if (used[i]) vid[i] = V++;
  const int E = int(edges.size()), F = int(tris.size()), T = int(tets.size());
  std::vector<std::vector<int>> d1(E), d2(F), d3(T);
  for (const auto& [k, id] : edges) d1[id] = {vid[k[0]], vid[k[1]]};
  for (int f = 0; f < F; ++f) d2[f] = {tri_edges[f][0], tri_edges[f][1], tri_edges[f][2]};
  for (int t = 0; t < T; ++t)
    d3[t] = {tet_faces[t][0], tet_faces[t][1], tet_faces[t][2], tet_faces[t][3]};
  const int r1 = rank_z2(d1, std::max(V, 1)), r2 = rank_z2(d2, std::max(E, 1)),
            r3 = rank_z2(d3, std::max(F, 1));
  MeshBetti b;
  b.b0 = V - r1;
  b.b1 = E - r1 - r2;
  b.b2 = F - r2 - r3;
  b.b3 = T - r3;
  return b;
}

}  // namespace tptd::cases
