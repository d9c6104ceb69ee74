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

MeshSizes sizes_of(const ChunkMesh& mesh) {
  return {double(mesh.points.size()), double(mesh.tets.size()), double(mesh.tris.size())};
}

MeshSizes max_of(const MeshSizes& a, const MeshSizes& b) {
  return {std::max(a.points, b.points), std::max(a.tets, b.tets), std::max(a.tris, b.tris)};
}

void reserve_ahead(ChunkMesh& mesh, const MeshSizes& per_layer, std::size_t layers) {
  const double n = double(layers);
  reserve_ahead(mesh.points, per_layer.points * n);
  reserve_ahead(mesh.values, per_layer.points * n);
  reserve_ahead(mesh.tets, per_layer.tets * n);
  reserve_ahead(mesh.cases, per_layer.tets * n);
  reserve_ahead(mesh.tris, per_layer.tris * n);
}

}  // namespace tptd::volume
