#pragma once
// The vertices of the chunk a worker is sweeping, layer by layer: corners by their index in the
// layer's bottom or top plane, every other vertex through the VertexTable. Only the vertices of
// two neighbouring layers are kept: after a layer, those on its top plane are carried into the
// next one (as its bottom plane) and the rest are forgotten. Records the vertices on the chunk's
// bottom and top planes in ChunkMesh::bottom / top for the merge.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "chunk_mesh.h"
#include "tptd/geometry.h"
#include "vertex_table.h"

namespace tptd::volume {

class ChunkVertices {
 public:
  // nx, ny: the volume's samples along x and y.
  ChunkVertices(std::size_t nx, std::size_t ny) : plane_size_(nx * ny) {}

  // Starts writing into `mesh` (empty) at layer k0; the last layer will be k1 - 1.
  void begin_chunk(ChunkMesh& mesh, std::size_t k0, std::size_t k1);
  void begin_layer(std::size_t k);  // the cells at z = k follow
  void end_layer();
  void end_chunk();  // the vertices on the top plane go to mesh.top

  ChunkMesh& mesh() { return *mesh_; }

  // The id of corner sample `sample` (on the current layer's bottom or top plane), added on first
  // use at `pos` with `value`.
  std::uint32_t corner(std::uint64_t sample, const Point3& pos, double value) {
    const int dz = sample / plane_size_ == layer_ ? 0 : 1;
    return corner(sample, sample % plane_size_, dz, pos, value);
  }
  // The same, with the sample's index in its plane and its plane (0: the layer's bottom, 1: top).
  std::uint32_t corner(std::uint64_t sample, std::size_t in_plane, int dz, const Point3& pos,
                       double value) {
    std::uint32_t& slot = plane_[dz][in_plane];
    if (slot == ~0u) {
      slot = add(pos, value);
      if (first_layer_ && dz == 0) mesh_->bottom.push_back({VertexKey{sample, ~0ull}, slot});
    }
    return slot;
  }

  // The id of any other vertex, by key; on first use added at point() (a Point3) with `value` and
  // plane flags `flags` (kBottomPlane, kTopPlane).
  template <class PointFn>
  std::uint32_t shared(const VertexKey& key, std::uint8_t flags, double value, PointFn&& point) {
    bool found;
    const std::size_t slot = table_.find(key, found);
    if (found) return table_.id(slot);
    const std::uint32_t id = add(point(), value);
    table_.insert(slot, key, id, flags);
    if (first_layer_ && (flags & kBottomPlane)) mesh_->bottom.push_back({key, id});
    return id;
  }

 private:
  std::uint32_t add(const Point3& pos, double value) {
    const auto id = static_cast<std::uint32_t>(mesh_->points.size());
    mesh_->points.push_back(pos);
    mesh_->values.push_back(value);
    return id;
  }

  std::size_t plane_size_;
  ChunkMesh* mesh_ = nullptr;
  std::size_t first_layer_index_ = 0, last_layer_index_ = 0;
  std::size_t layer_ = 0;                // the layer being swept
  bool first_layer_ = false;             // layer_ is the chunk's first
  std::vector<std::uint32_t> plane_[2];  // corner ids on the bottom / top plane, ~0u unused
  VertexTable table_;
  KeyedIds carry_;  // the top plane's vertices, for the next layer
};

}  // namespace tptd::volume
