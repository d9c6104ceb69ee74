#pragma once
// The vertices of one decomposed cell as the whole volume sees them: world position, global key,
// value and plane flags (the "base vertices"), and their ids in the chunk's mesh, made on first
// use, as are those of the cut points on the segments between them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "chunk_vertices.h"
#include "edge_cut.h"
#include "grid_cell.h"
#include "tptd/decomposition.h"
#include "tptd/geometry.h"
#include "tptd/volume.h"
#include "vertex_table.h"

namespace tptd::volume {

class CellVertices {
 public:
  explicit CellVertices(const Volume& volume);

  // Base vertices of decomposition `d` of `cell`, their ids to come from `out`; forgets the ids of
  // the previous cell.
  void build(const GridCell& cell, const Decomposition& d, ChunkVertices& out);

  // The value the clip and the marching see (and cut points are interpolated with).
  double value(int t) const { return base_[t].value; }
  // For the snapping to exact sides: the value seen and the value written.
  void set_value(int t, double x) { base_[t].value = base_[t].written = x; }
  // For the lift off the levels (level_lift.h): the value seen only; the vertex keeps its value
  // in the output.
  void lift_value(int t, double x) { base_[t].value = x; }
  std::uint64_t key(int t) const { return base_[t].key; }

  // The id of base vertex t.
  std::uint32_t id(int t) {
    Base& v = base_[t];
    if (v.id >= 0) return static_cast<std::uint32_t>(v.id);
    if (v.key < kFaceTag) {
      v.id = out_->corner(v.key, v.in_plane, v.flags == kTopPlane ? 1 : 0, v.pos, v.written);
    } else {
      v.id = out_->shared(VertexKey{v.key, ~0ull}, v.flags, v.written, [&v] { return v.pos; });
    }
    return static_cast<std::uint32_t>(v.id);
  }

  // The id of the point where F = value on segment (a, b) of base vertices, at `level` (0 or 1:
  // which of the two levels of an interval volume; 0 for an isosurface).
  std::uint32_t cut(int a, int b, int level, double value) {
    if (base_[b].key < base_[a].key) std::swap(a, b);
    std::uint32_t* cached = nullptr;
    if (a < kCache && b < kCache) {
      cached = &cut_cache_[a][b][level];
      if (cut_stamp_[a][b][level] == stamp_) return *cached;
      cut_stamp_[a][b][level] = stamp_;
    }
    const std::uint32_t id = cut_id(base_[a], base_[b], level, value);
    if (cached) *cached = id;
    return id;
  }

 private:
  struct Base {
    std::uint64_t key;
    Point3 pos;
    double value;    // seen by the clip and the marching
    double written;  // in the output mesh
    std::uint8_t flags;
    std::int64_t id;       // id in the chunk's mesh, -1 until used
    std::size_t in_plane;  // a corner's sample index within its z plane
  };

  // Computed from the endpoints in key order, so every cell gets the identical point.
  std::uint32_t cut_id(const Base& a, const Base& b, int level, double value) {
    const VertexKey key{a.key, (b.key << 1) | std::uint64_t(level)};
    return out_->shared(key, a.flags & b.flags, value, [&] {
      const double t = edge_cut_parameter(a.value, b.value, value);
      return Point3{a.pos[0] + t * (b.pos[0] - a.pos[0]), a.pos[1] + t * (b.pos[1] - a.pos[1]),
                    a.pos[2] + t * (b.pos[2] - a.pos[2])};
    });
  }

  const Volume& volume_;
  std::size_t nx_, ny_, samples_;
  std::vector<Base> base_;
  ChunkVertices* out_ = nullptr;
  // Cut ids of this cell by (vertex, vertex, level) for its first kCache vertices; an entry is
  // valid when its stamp is the cell's.
  static constexpr int kCache = 16;
  std::uint32_t cut_cache_[kCache][kCache][2];
  std::uint32_t cut_stamp_[kCache][kCache][2] = {};
  std::uint32_t stamp_ = 0;
};

}  // namespace tptd::volume
