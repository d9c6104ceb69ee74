#include "cell_vertices.h"

#include <algorithm>

#include "tptd/cube.h"

namespace tptd::volume {

CellVertices::CellVertices(const Volume& volume)
    : volume_(volume),
      nx_(volume.dims[0]),
      ny_(volume.dims[1]),
      samples_(volume.dims[0] * volume.dims[1] * volume.dims[2]) {}

// Keys: a corner is its sample index; a face saddle is (face axis, sample index of the face's
// corner (0, 0)), so both cells at the face agree; a body saddle is (cell, small / big). A saddle's
// value is clamped to the range of the corners it comes from.
void CellVertices::build(const GridCell& cell, const Decomposition& d, ChunkVertices& out) {
  out_ = &out;
  if (++stamp_ == 0) {  // wrapped: forget every cached cut point
    for (auto& x : cut_stamp_)
      for (auto& y : x) y[0] = y[1] = 0;
    stamp_ = 1;
  }
  // Locals, so that the stores into base_ cannot be taken to change them.
  const std::size_t nx = nx_, nxy = nx_ * ny_;
  const std::size_t plane0 = cell.index[0] + nx * cell.index[1];
  const std::size_t s0 = plane0 + nxy * cell.index[2];
  const double origin[3] = {volume_.origin[0], volume_.origin[1], volume_.origin[2]};
  const double spacing[3] = {volume_.spacing[0], volume_.spacing[1], volume_.spacing[2]};
  const double at[3] = {double(cell.index[0]), double(cell.index[1]), double(cell.index[2])};
  auto sample_of = [&](int q) -> std::uint64_t {
    return s0 + (q & 1) + nx * ((q >> 1) & 1) + nxy * ((q >> 2) & 1);
  };
  base_.resize(d.vertices.size());
  for (std::size_t t = 0; t < d.vertices.size(); ++t) {
    const Vertex& v = d.vertices[t];
    Base& b = base_[t];
    b.id = -1;
    for (int a = 0; a < 3; ++a) b.pos[a] = origin[a] + spacing[a] * (at[a] + v.position[a]);
    switch (v.kind) {
      case VertexKind::corner: {
        const int q = v.index;
        b.key = sample_of(q);
        b.value = cell.cell.values[q];
        b.flags = (q & 4) ? kTopPlane : kBottomPlane;
        b.in_plane = plane0 + (q & 1) + nx * ((q >> 1) & 1);
        break;
      }
      case VertexKind::face_saddle: {
        const int f = v.index;
        const std::uint64_t corner = sample_of(face_corner(f, 0, 0));
        b.key = kFaceTag | (std::uint64_t(face_axis(f)) * samples_ + corner);
        const auto qc = face_corners_cyclic(f);
        double fmin = cell.cell.values[qc[0]], fmax = fmin;
        for (int e = 1; e < 4; ++e) {
          fmin = std::min(fmin, cell.cell.values[qc[e]]);
          fmax = std::max(fmax, cell.cell.values[qc[e]]);
        }
        b.value = std::clamp(v.value, fmin, fmax);
        b.flags = f == 4 ? kBottomPlane : f == 5 ? kTopPlane : 0;
        break;
      }
      case VertexKind::body_saddle:
        b.key = kBodyTag | (std::uint64_t(s0) * 2 + std::uint64_t(v.index));
        b.value = std::clamp(v.value, cell.min, cell.max);
        b.flags = 0;
        break;
    }
    b.written = b.value;
  }
}

}  // namespace tptd::volume
