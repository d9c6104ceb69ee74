#include "chunk_merge.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "huge_pages.h"

namespace tptd::volume {
namespace {

// Appends `from` to `to` with every vertex id l renumbered to r[l]: copied whole, then
// renumbered in place (no per-element capacity check).
template <class Element>
void append_renumbered(std::vector<Element>& to, const std::vector<Element>& from,
                       const std::uint32_t* r) {
  const std::size_t start = to.size();
  to.insert(to.end(), from.begin(), from.end());
  for (std::size_t e = start; e < to.size(); ++e)
    for (std::uint32_t& id : to[e]) id = r[id];
}

}  // namespace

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
  // The fresh vertices in their chunk order, copied a run between two shared ones at a time.
  auto next = static_cast<std::uint32_t>(first_id_ + points().size());
  for (std::size_t l = 0, n = remap_.size(); l < n;) {
    if (remap_[l] != ~0u) {
      ++l;
      continue;
    }
    std::size_t end = l;
    while (end < n && remap_[end] == ~0u) remap_[end++] = next++;
    points().insert(points().end(), chunk.points.begin() + l, chunk.points.begin() + end);
    values().insert(values().end(), chunk.values.begin() + l, chunk.values.begin() + end);
    l = end;
  }
  remember_top(chunk.top, remap_.data());
  if (out_.tets) {
    ensure(out_.tets->tets, chunk.tets.size(), densest_.tets);
    ensure(out_.tets->tet_case, chunk.tets.size(), densest_.tets);
    append_renumbered(out_.tets->tets, chunk.tets, remap_.data());
    out_.tets->tet_case.insert(out_.tets->tet_case.end(), chunk.cases.begin(), chunk.cases.end());
  } else {
    ensure(out_.tris->triangles, chunk.tris.size(), densest_.tris);
    append_renumbered(out_.tris->triangles, chunk.tris, remap_.data());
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
