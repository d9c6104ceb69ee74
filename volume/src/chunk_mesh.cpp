#include "chunk_mesh.h"

#include <algorithm>

#include "huge_pages.h"

namespace tptd::volume {

void add_cell_counts(VolumeStats& into, const VolumeStats& from) {
  into.cells_met += from.cells_met;
  for (int c = 0; c < kCaseCodes; ++c) into.cells_per_case[c] += from.cells_per_case[c];
  into.std_unmatched += from.std_unmatched;
  into.pyramid_fixes += from.pyramid_fixes;
  into.cells_no_surface += from.cells_no_surface;
  into.std_forced_apex += from.std_forced_apex;
  into.tptd_fallbacks += from.tptd_fallbacks;
}

void clear_for_reuse(ChunkMesh& mesh) {
  mesh.points.clear();
  mesh.values.clear();
  mesh.tets.clear();
  mesh.cases.clear();
  mesh.tris.clear();
  mesh.bottom.clear();
  mesh.top.clear();
  mesh.stats = VolumeStats{};
  mesh.reserve_layers = 0;
}

void reserve_scaled(ChunkMesh& mesh, double scale) {
  auto grow = [&](auto& vec) {
    const double estimate = double(vec.size()) * scale;
    if (estimate > double(vec.capacity()))
      reserve_huge(vec, std::max(std::size_t(estimate * 1.25) + 1024, 2 * vec.capacity()));
  };
  grow(mesh.points);
  grow(mesh.values);
  grow(mesh.tets);
  grow(mesh.cases);
  grow(mesh.tris);
}

void reserve_from_rate(ChunkMesh& mesh, bool tets, std::size_t layers, std::uint64_t layers_seen,
                       std::uint64_t points, std::uint64_t elements) {
  if (layers_seen == 0) return;
  const double f = double(layers) / double(layers_seen) * 1.2;
  reserve_huge(mesh.points, std::size_t(double(points) * f));
  reserve_huge(mesh.values, std::size_t(double(points) * f));
  if (tets) {
    reserve_huge(mesh.tets, std::size_t(double(elements) * f));
    reserve_huge(mesh.cases, std::size_t(double(elements) * f));
  } else {
    reserve_huge(mesh.tris, std::size_t(double(elements) * f));
  }
}

}  // namespace tptd::volume
