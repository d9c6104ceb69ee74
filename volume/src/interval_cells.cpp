#include "interval_cells.h"

#include <cstdint>

#include "exact_sides.h"

namespace tptd::volume {

void IntervalCells::operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out) {
  cells_.load(i, j, k, cell_);
  // A value equal to beta is above beta - eps (level_lift.h).
  if (cell_.max < alpha_ || cell_.min >= beta_) return;
  const bool inside = alpha_ <= cell_.min && cell_.max < beta_;
  ChunkMesh& mesh = out.mesh();
  policy_.decompose(cell_, dec_, mesh.stats);
  vertices_.build(cell_, dec_.d, out);
  const std::size_t before = mesh.tets.size();
  if (inside) {
    for (const auto& t : dec_.d.tets) {
      mesh.tets.push_back(
          {vertices_.id(t[0]), vertices_.id(t[1]), vertices_.id(t[2]), vertices_.id(t[3])});
      mesh.cases.push_back(dec_.code);
    }
  } else {
    snap_to_exact_sides_for_clip(cell_.cell, dec_, alpha_, beta_, vertices_);
    lift_.apply(vertices_, dec_.d.vertices.size());
    clip(mesh);
  }
  if (mesh.tets.size() > before) policy_.count_met(dec_, mesh.stats);
}

void IntervalCells::clip(ChunkMesh& mesh) {
  if (!(alpha_ < beta_)) return;  // clip_tet gives nothing
  const std::size_t n = dec_.d.vertices.size();
  cls_.resize(n);
  for (std::size_t v = 0; v < n; ++v) cls_[v] = clip_class(vertices_.value(int(v)), alpha_, beta_);
  for (const auto& t : dec_.d.tets) {
    const int c[4] = {cls_[t[0]], cls_[t[1]], cls_[t[2]], cls_[t[3]]};
    // All below alpha or all above beta: nothing (what clip_tet returns at once).
    if ((c[0] | c[1] | c[2] | c[3]) == 0 || (c[0] & c[1] & c[2] & c[3]) == 4) continue;
    double f[4];
    std::uint64_t key[4];
    for (int q = 0; q < 4; ++q) {
      f[q] = vertices_.value(t[q]);
      key[q] = vertices_.key(t[q]);
    }
    const ClipPieces& pieces = table_.pieces(f, c, key, alpha_, beta_);
    for (int e = 0; e < pieces.count; ++e) {
      std::array<std::uint32_t, 4> tet;
      for (int q = 0; q < 4; ++q) {
        const ClipRef r = pieces.ref(e, q);
        const double w = r.level == 0 ? alpha_ : beta_;
        tet[q] = r.i == r.j ? vertices_.id(t[r.i]) : vertices_.cut(t[r.i], t[r.j], r.level, w);
      }
      mesh.tets.push_back(tet);
      mesh.cases.push_back(dec_.code);
    }
  }
}

}  // namespace tptd::volume
