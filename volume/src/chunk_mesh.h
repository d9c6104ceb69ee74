#pragma once
// One chunk's piece of the output: the mesh of a run of z layers with chunk-local vertex ids, and
// the vertices on its bottom and top planes by global key, which the merge uses to join chunks.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tptd/geometry.h"
#include "tptd/volume/volume_mesh.h"
#include "vertex_table.h"

namespace tptd::volume {

struct ChunkMesh {
  std::vector<Point3> points;
  std::vector<double> values;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<std::uint8_t> cases;  // per tet, the case code of its cell
  std::vector<std::array<std::uint32_t, 3>> tris;
  KeyedIds bottom, top;  // vertices on the chunk's bottom / top plane
  VolumeStats stats;     // per-cell counts only (cells_met, cells_per_case and the STD/CTD ones)
  // Capacity only: when not 0, the arrays are reserved for this many layers at the density seen
  // so far rather than for the chunk's own (the first chunk of a sweep becomes the output).
  std::size_t reserve_layers = 0;
};

// Empties `mesh` for another chunk, keeping the arrays' capacity (pages already touched).
void clear_for_reuse(ChunkMesh& mesh);

// Adds the per-cell counts of `from` into `into`.
void add_cell_counts(VolumeStats& into, const VolumeStats& from);

// The sizes of a mesh's arrays, or their growth per layer: points (and values), tets (and cases),
// triangles.
struct MeshSizes {
  double points = 0, tets = 0, tris = 0;
};
MeshSizes sizes_of(const ChunkMesh& mesh);
MeshSizes max_of(const MeshSizes& a, const MeshSizes& b);  // each the larger

// Capacity for `layers` more layers at `per_layer` each (10% spare). Fed the densest layers seen
// so far, this rarely falls short on real volumes, whose layers grow denser towards the middle;
// reserving is cheap (pages that are never written are never resident), regrowing an array that
// is already large copies it. Capacity only: nothing observable depends on it.
void reserve_ahead(ChunkMesh& mesh, const MeshSizes& per_layer, std::size_t layers);

}  // namespace tptd::volume
