#pragma once
// Joins the chunk meshes, in chunk order, into the final mesh: a vertex on a chunk's bottom plane
// may already exist in the chunk below (found through that chunk's top-plane list); the others are
// appended in their chunk-local order, so the result is that of a single sweep. When streaming,
// the output is handed on piece by piece (start_piece): ids stay global across pieces.
#include <cstddef>
#include <cstdint>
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
  // Empties the output.
  explicit ChunkMerger(MeshOutput out);

  // A sweep of `layers` layers in `chunks` chunks (split as by sweep_chunks) follows: for the
  // capacity estimate.
  void begin_sweep(std::size_t layers, std::size_t chunks);

  // Appends chunk number c of the sweep (the next one) and its cell counts (into `stats`);
  // empties `chunk` (keeping its capacity when copied). A sweep's first chunk, into an empty
  // output, is moved, not copied.
  // Throws std::length_error past 2^32 - 1 vertices (since the last forget_planes).
  void add(std::size_t c, ChunkMesh& chunk, VolumeStats& stats);

  // The output so far is a piece (mesh_sink.h) whose first vertex has global id piece_start();
  // start_piece() empties it for the next piece, whose ids continue.
  std::uint64_t piece_start() const { return first_id_; }
  void start_piece();
  // The next piece starts a mesh of its own: ids from 0, nothing shared with the pieces before.
  void forget_planes();

  std::uint64_t vertices() { return first_id_ + points().size(); }
  bool tets() const { return out_.tets != nullptr; }

 private:
  void take_whole(ChunkMesh& chunk, VolumeStats& stats);  // the fast path of add
  // below_ = the output ids of `top` (local ids, through remap unless it is null).
  void remember_top(const KeyedIds& top, const std::uint32_t* remap);
  void clear_output();
  std::vector<Point3>& points() { return out_.tets ? out_.tets->points : out_.tris->points; }
  std::vector<double>& values() {
    return out_.tets ? out_.tets->point_values : out_.tris->point_values;
  }

  MeshOutput out_;
  std::size_t layers_ = 1, chunks_ = 1;
  MeshSizes densest_;                 // the largest sizes per layer of a chunk merged in this sweep
  std::uint64_t first_id_ = 0;        // global id of the output's first point
  std::vector<std::uint32_t> remap_;  // chunk-local id -> output id
  // The output ids of the vertices on the top plane of the chunk added last.
  VertexTable below_;
};

}  // namespace tptd::volume
