#include "chunk_vertices.h"

#include <algorithm>
#include <utility>

namespace tptd::volume {

void ChunkVertices::begin_chunk(ChunkMesh& mesh, std::size_t k0, std::size_t k1) {
  mesh_ = &mesh;
  first_layer_index_ = k0;
  last_layer_index_ = k1 - 1;
  carry_.clear();
  plane_[0].assign(plane_size_, ~0u);
  plane_[1].assign(plane_size_, ~0u);
}

void ChunkVertices::begin_layer(std::size_t k) {
  first_layer_ = k == first_layer_index_;
  layer_ = k;
  for (const auto& [key, id] : carry_) {
    bool found;
    const std::size_t slot = table_.find(key, found);
    table_.insert(slot, key, id, kBottomPlane);
  }
}

void ChunkVertices::end_layer() {
  table_.take(kTopPlane, carry_);
  if (layer_ == last_layer_index_) {  // corners on the chunk's top plane
    for (std::size_t q = 0; q < plane_size_; ++q)
      if (plane_[1][q] != ~0u)
        carry_.push_back({VertexKey{plane_size_ * (layer_ + 1) + q, ~0ull}, plane_[1][q]});
  }
  std::swap(plane_[0], plane_[1]);
  std::fill(plane_[1].begin(), plane_[1].end(), ~0u);
}

void ChunkVertices::end_chunk() {
  mesh_->top = std::move(carry_);
}

}  // namespace tptd::volume
