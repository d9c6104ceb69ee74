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

void ChunkMerger::begin_sweep(std::size_t chunks) {
  chunks_ = chunks;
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
  // The first chunk into an empty output: its ids are the output's (nothing below to join).
  if (c == 0 && first_id_ == 0 && below_.empty() && points().empty()) {
    take_whole(chunk, stats);
    return;
  }
  remap_.assign(chunk.points.size(), ~0u);
  for (const auto& [key, local] : chunk.bottom) {
    const auto it = below_.find(key);
    if (it != below_.end()) remap_[local] = it->second;
  }
  std::size_t fresh = 0;
  for (auto& r : remap_) fresh += r == ~0u;
  if (first_id_ + points().size() + fresh >= 0xFFFFFFFFull)
    throw std::length_error("more than 2^32-1 output vertices");
  // Capacity: extrapolate from the chunks so far (untouched reserve costs no memory).
  const double scale = double(chunks_) / double(c + 1) * 1.1;
  auto ensure = [&](auto& v, std::size_t add) {
    const std::size_t need = v.size() + add;
    if (need > v.capacity())
      reserve_huge(v, std::max({need, std::size_t(double(need) * scale), 2 * v.capacity()}));
  };
  ensure(points(), fresh);
  ensure(values(), fresh);
  auto next = static_cast<std::uint32_t>(first_id_ + points().size());
  for (std::size_t l = 0; l < remap_.size(); ++l) {
    if (remap_[l] != ~0u) continue;
    remap_[l] = next++;
    points().push_back(chunk.points[l]);
    values().push_back(chunk.values[l]);
  }
  below_.clear();
  for (const auto& [key, local] : chunk.top) below_.emplace(key, remap_[local]);
  const auto& r = remap_;
  if (out_.tets) {
    ensure(out_.tets->tets, chunk.tets.size());
    ensure(out_.tets->tet_case, chunk.tets.size());
    for (const auto& t : chunk.tets)
      out_.tets->tets.push_back({r[t[0]], r[t[1]], r[t[2]], r[t[3]]});
    out_.tets->tet_case.insert(out_.tets->tet_case.end(), chunk.cases.begin(), chunk.cases.end());
  } else {
    ensure(out_.tris->triangles, chunk.tris.size());
    for (const auto& t : chunk.tris) out_.tris->triangles.push_back({r[t[0]], r[t[1]], r[t[2]]});
  }
  add_cell_counts(stats, chunk.stats);
  clear_for_reuse(chunk);
}

void ChunkMerger::take_whole(ChunkMesh& chunk, VolumeStats& stats) {
  add_cell_counts(stats, chunk.stats);
  if (chunk.points.size() >= 0xFFFFFFFFull)
    throw std::length_error("more than 2^32-1 output vertices");
  below_.clear();
  for (const auto& [key, local] : chunk.top) below_.emplace(key, local);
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
