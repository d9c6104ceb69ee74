#include "isosurface_cells.h"

#include <cstdint>
#include <vector>

#include "exact_sides.h"

namespace tptd::volume {

void IsosurfaceCells::operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out) {
  cells_.load(i, j, k, cell_);
  if (!(cell_.min < w_ && w_ <= cell_.max)) return;
  ChunkMesh& mesh = out.mesh();
  policy_.decompose(cell_, dec_, mesh.stats);
  vertices_.build(cell_, dec_.d, out);
  snap_to_exact_sides_for_march(cell_.cell, dec_, w_, vertices_);
  lift_.apply(vertices_, dec_.d.vertices.size());
  const std::size_t before = mesh.tris.size();
  for (const auto& t : dec_.d.tets) march(t, mesh.tris);
  if (mesh.tris.size() > before) policy_.count_met(dec_, mesh.stats);
}

void IsosurfaceCells::march(const std::array<int, 4>& t,
                            std::vector<std::array<std::uint32_t, 3>>& tris) {
  int mask = 0;
  for (int q = 0; q < 4; ++q) mask |= (vertices_.value(t[q]) >= w_ ? 1 : 0) << q;
  const int n = __builtin_popcount(unsigned(mask));
  if (n == 0 || n == 4) return;
  auto x = [&](int a, int b) { return vertices_.cut(t[a], t[b], 0, w_); };
  if (n == 1 || n == 3) {
    static constexpr int kPerm[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
    int a = 0;
    for (int q = 0; q < 4; ++q)
      if (((mask >> q) & 1) == (n == 1 ? 1 : 0)) a = q;
    const int* p = kPerm[a];
    const std::uint32_t ab = x(p[0], p[1]), ac = x(p[0], p[2]), ad = x(p[0], p[3]);
    if (n == 1)
      tris.push_back({ab, ad, ac});  // p[0] above: normal towards it
    else
      tris.push_back({ab, ac, ad});
    return;
  }
  // Two above {a, b}, two below {c, d}, with (a, b, c, d) an even permutation.
  int p[4];
  switch (mask) {
    case 0b0011:
      p[0] = 0, p[1] = 1, p[2] = 2, p[3] = 3;
      break;
    case 0b0101:
      p[0] = 0, p[1] = 2, p[2] = 3, p[3] = 1;
      break;
    case 0b1001:
      p[0] = 0, p[1] = 3, p[2] = 1, p[3] = 2;
      break;
    case 0b0110:
      p[0] = 1, p[1] = 2, p[2] = 0, p[3] = 3;
      break;
    case 0b1010:
      p[0] = 1, p[1] = 3, p[2] = 2, p[3] = 0;
      break;
    default:
      p[0] = 2, p[1] = 3, p[2] = 0, p[3] = 1;
      break;  // 0b1100
  }
  const std::uint32_t ac = x(p[0], p[2]), ad = x(p[0], p[3]), bd = x(p[1], p[3]),
                      bc = x(p[1], p[2]);
  tris.push_back({ac, bd, ad});
  tris.push_back({ac, bc, bd});
}

}  // namespace tptd::volume
