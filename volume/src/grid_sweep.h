#pragma once
// Grid traversal, shaped after CGAL Isosurfacing_3's partition traits (for_each_cell with a
// sequential and a parallel overload) and its per-cell functors: the functor of an algorithm
// (decompose_cells.h, interval_cells.h, isosurface_cells.h) knows one cell, the traversal knows
// the order, the chunks of z layers, the threads and the merge.
//
// A cell functor F: f(i, j, k, ChunkVertices& out) writes the output of cell (i, j, k) into
// out.mesh(), with ids from `out`. One functor per thread; it may keep scratch from cell to cell.
//
// Order: cells x fastest, then y, then z; vertices in order of first use. The parallel overload
// gives the same mesh, byte for byte, for any thread count.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "chunk_merge.h"
#include "chunk_mesh.h"
#include "chunk_vertices.h"
#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::volume {

struct LayerRange {
  std::size_t begin = 0, end = 0;  // z layers [begin, end): the cells with k in it
};

struct Sequential {};
struct Parallel {
  unsigned threads = 1;  // 0: std::thread::hardware_concurrency(); at most one per layer
  // Called from the calling thread with the fraction of cells done, at most every ~0.1 s.
  const std::function<void(double)>* progress = nullptr;
  std::size_t chunks = 0;  // 0: chunk_count(threads, layers); at most one per layer
};

// The number of chunks a sweep of `layers` layers on `threads` threads is split into.
std::size_t chunk_count(unsigned threads, std::size_t layers);

// Every cell of `layers`, in order, into `mesh` (empty) through `vertices` (a worker's, reused
// from chunk to chunk); adds the cells of each finished layer to `cells_done`.
template <class CellFunctor>
void for_each_cell(CellFunctor& f, const Volume& volume, LayerRange layers, ChunkVertices& vertices,
                   ChunkMesh& mesh, std::atomic<std::uint64_t>& cells_done, Sequential) {
  const std::size_t nx = volume.dims[0], ny = volume.dims[1];
  vertices.begin_chunk(mesh, layers.begin, layers.end);
  const std::size_t last = layers.begin + (mesh.reserve_layers ? mesh.reserve_layers : 0);
  MeshSizes before = sizes_of(mesh), densest;
  for (std::size_t k = layers.begin; k < layers.end; ++k) {
    vertices.begin_layer(k);
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) f(i, j, k, vertices);
    vertices.end_layer();
    cells_done.fetch_add((nx - 1) * (ny - 1), std::memory_order_relaxed);
    const MeshSizes now = sizes_of(mesh);
    densest = max_of(densest,
                     {now.points - before.points, now.tets - before.tets, now.tris - before.tris});
    before = now;
    reserve_ahead(mesh, densest, std::max(last, layers.end) - (k + 1));
  }
  vertices.end_chunk();
}

// One worker's sweep of one chunk (its functor and vertices live in the closure).
using ChunkSweep = std::function<void(LayerRange, ChunkMesh&, std::atomic<std::uint64_t>&)>;

// The parallel engine: the cell layers of `layers` split into chunks, taken in order by
// `parallel.threads` workers (each made by make_sweep on its own thread) and joined in order into
// `merger` by the worker that finishes a chunk the merge is waiting for, while the others go on;
// the calling thread only waits (and reports progress). Adds to `stats` the cells, the cell
// counts, the two times and sets the threads; vertices, tets and triangles are the caller's.
// Rethrows a worker's exception.
void sweep_chunks(const Volume& volume, LayerRange layers,
                  const std::function<ChunkSweep()>& make_sweep, ChunkMerger& merger,
                  Parallel parallel, VolumeStats& stats);

// The ChunkSweep of functors from make_functor() (called once per worker, concurrently).
template <class MakeFunctor>
std::function<ChunkSweep()> chunk_sweeps(const MakeFunctor& make_functor, const Volume& volume) {
  return [&make_functor, &volume]() -> ChunkSweep {
    return [&volume, f = make_functor(), vertices = ChunkVertices(volume.dims[0], volume.dims[1])](
               LayerRange layers, ChunkMesh& mesh, std::atomic<std::uint64_t>& done) mutable {
      for_each_cell(f, volume, layers, vertices, mesh, done, Sequential{});
    };
  };
}

// Every cell of the volume, on the threads of `parallel`, one functor per thread from
// make_functor() (called concurrently), into `out`.
template <class MakeFunctor>
void for_each_cell(const MakeFunctor& make_functor, const Volume& volume, MeshOutput out,
                   VolumeStats* stats, Parallel parallel) {
  ChunkMerger merger(out);
  VolumeStats s;
  sweep_chunks(volume, LayerRange{0, volume.dims[2] - 1}, chunk_sweeps(make_functor, volume),
               merger, parallel, s);
  s.vertices = merger.vertices();
  s.tets = out.tets ? out.tets->tets.size() : 0;
  s.triangles = out.tris ? out.tris->triangles.size() : 0;
  if (stats) *stats = s;
}

}  // namespace tptd::volume
