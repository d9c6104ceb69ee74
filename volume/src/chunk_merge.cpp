#include "chunk_merge.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "huge_pages.h"

namespace tptd::volume {

ChunkMerger::ChunkMerger(MeshOutput out) : out_(out) {
  clear_output();
}

void ChunkMerger::clear_output() {
  points().clear();
  values().clear();
  if (out_.tets) {
    out_.tets->tets.clear();
    out_.tets->tet_case.clear();
  } else {
    out_.tris->triangles.clear();
  }
}

void ChunkMerger::begin_sweep(std::size_t layers, std::size_t chunks) {
  layers_ = layers;
  chunks_ = chunks;
  densest_ = MeshSizes{};
}

void ChunkMerger::start_piece() {
  first_id_ += points().size();
  clear_output();
}

void ChunkMerger::forget_planes() {
  first_id_ = 0;
  below_.clear();
}

void ChunkMerger::add(std::size_t c, ChunkMesh& chunk, VolumeStats& stats) {
  const std::size_t layers = layers_ * (c + 1) / chunks_ - layers_ * c / chunks_;
  const std::size_t layers_after = layers_ - layers_ * (c + 1) / chunks_;
  const MeshSizes s = sizes_of(chunk);
  // The first chunk into an empty output: its ids are the output's (nothing below to join).
  if (c == 0 && first_id_ == 0 && below_.empty() && points().empty()) {
    densest_ = max_of(
        densest_, {s.points / double(layers), s.tets / double(layers), s.tris / double(layers)});
    take_whole(chunk, stats);
    return;
  }
  remap_.assign(chunk.points.size(), ~0u);
  for (const auto& [key, local] : chunk.bottom) {
    bool found;
    const std::size_t slot = below_.find(key, found);
    if (found) remap_[local] = below_.id(slot);
  }
  std::size_t fresh = 0;
  for (auto& r : remap_) fresh += r == ~0u;
  if (first_id_ + points().size() + fresh >= 0xFFFFFFFFull)
    throw std::length_error("more than 2^32-1 output vertices");
  // Capacity for this chunk and the layers after it at the densest chunk's sizes per layer
  // (untouched reserve costs no memory; regrowing a large output copies it).
  densest_ = max_of(
      densest_, {double(fresh) / double(layers), s.tets / double(layers), s.tris / double(layers)});
  auto ensure = [&](auto& v, std::size_t add, double per_layer) {
    reserve_ahead(v, double(add) + per_layer * double(layers_after), add);
  };
  ensure(points(), fresh, densest_.points);
  ensure(values(), fresh, densest_.points);
  auto next = static_cast<std::uint32_t>(first_id_ + points().size());
  for (std::size_t l = 0; l < remap_.size(); ++l) {
    if (remap_[l] != ~0u) continue;
    remap_[l] = next++;
    points().push_back(chunk.points[l]);
    values().push_back(chunk.values[l]);
  }
  remember_top(chunk.top, remap_.data());
  const auto& r = remap_;
  if (out_.tets) {
    ensure(out_.tets->tets, chunk.tets.size(), densest_.tets);
    ensure(out_.tets->tet_case, chunk.tets.size(), densest_.tets);
    for (const auto& t : chunk.tets)
      out_.tets->tets.push_back({r[t[0]], r[t[1]], r[t[2]], r[t[3]]});
    out_.tets->tet_case.insert(out_.tets->tet_case.end(), chunk.cases.begin(), chunk.cases.end());
  } else {
    ensure(out_.tris->triangles, chunk.tris.size(), densest_.tris);
    for (const auto& t : chunk.tris) out_.tris->triangles.push_back({r[t[0]], r[t[1]], r[t[2]]});
  }
  add_cell_counts(stats, chunk.stats);
  clear_for_reuse(chunk);
}

void ChunkMerger::remember_top(const KeyedIds& top, const std::uint32_t* remap) {
  below_.clear();
  for (const auto& [key, local] : top) {
    bool found;
    const std::size_t slot = below_.find(key, found);
    if (!found) below_.insert(slot, key, remap ? remap[local] : local, 0);
  }
}

void ChunkMerger::take_whole(ChunkMesh& chunk, VolumeStats& stats) {
  add_cell_counts(stats, chunk.stats);
  if (chunk.points.size() >= 0xFFFFFFFFull)
    throw std::length_error("more than 2^32-1 output vertices");
  remember_top(chunk.top, nullptr);
  points() = std::move(chunk.points);
  values() = std::move(chunk.values);
  if (out_.tets) {
    out_.tets->tets = std::move(chunk.tets);
    out_.tets->tet_case = std::move(chunk.cases);
  } else {
    out_.tris->triangles = std::move(chunk.tris);
  }
  chunk = ChunkMesh{};
}

}  // namespace tptd::volume
