#pragma once
// Joins the chunk meshes, in chunk order, into the final mesh: a vertex on a chunk's bottom plane
// may already exist in the chunk below (found through that chunk's top-plane list); the others are
// appended in their chunk-local order, so the result is that of a single sweep.
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "chunk_mesh.h"
#include "tptd/mesh.h"
#include "vertex_table.h"

namespace tptd::volume {

// Exactly one of the two is set: tets (decompose, interval volume) or triangles (isosurface).
struct MeshOutput {
  TetMesh* tets = nullptr;
  TriMesh* tris = nullptr;
};

class ChunkMerger {
 public:
  // Empties the output; `chunks`: how many will be added (for the capacity estimate).
  ChunkMerger(MeshOutput out, std::size_t chunks);

  // Appends chunk number c (the next one) and its cell counts (into `stats`); empties `chunk`.
  // Throws std::length_error past 2^32 - 1 vertices.
  void add(std::size_t c, ChunkMesh& chunk, VolumeStats& stats);

  // The single chunk of a one-chunk sweep becomes the output as it is.
  void take_whole(ChunkMesh& chunk, VolumeStats& stats);

  std::size_t vertices() { return points().size(); }

 private:
  std::vector<Point3>& points() { return out_.tets ? out_.tets->points : out_.tris->points; }
  std::vector<double>& values() {
    return out_.tets ? out_.tets->point_values : out_.tris->point_values;
  }

  MeshOutput out_;
  std::size_t chunks_;
  std::vector<std::uint32_t> remap_;  // chunk-local id -> output id
  // The output ids of the vertices on the top plane of the chunk added last.
  std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> below_;
};

}  // namespace tptd::volume
