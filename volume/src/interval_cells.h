#pragma once
// The per-cell functor of interval_volume: the cell's tets inside [alpha, beta] as they are, the
// others clipped to the slab by the Nielson-Sung rule (interval_clip.h) after snapping the saddle
// values to their exact sides of alpha and beta and lifting the values at a level off it
// (level_lift.h: [alpha, beta] is taken as [alpha - eps, beta - eps]).
#include <array>
#include <cstddef>
#include <vector>

#include "cell_policy.h"
#include "cell_vertices.h"
#include "chunk_vertices.h"
#include "clip_table.h"
#include "grid_cell.h"
#include "level_lift.h"
#include "tptd/decomposition.h"
#include "tptd/volume.h"
#include "tptd/volume/interval_clip.h"

namespace tptd::volume {

class IntervalCells {
 public:
  // alpha < beta; alpha may be -inf, beta +inf; magnitude: max |sample| over the whole volume
  // (level_lift.h); window: the samples (grid_cell.h; default: volume.values).
  IntervalCells(const Volume& volume, Scheme scheme, double alpha, double beta, double magnitude,
                SampleWindow window = {})
      : cells_(volume, window),
        alpha_(alpha),
        beta_(beta),
        policy_(volume, scheme, {alpha, beta}, window),
        vertices_(volume),
        lift_(magnitude, alpha, beta) {}

  void operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out);

 private:
  void clip(ChunkMesh& mesh);  // the cell's tets clipped to [alpha, beta], into mesh

  GridCells cells_;
  double alpha_, beta_;
  CellPolicy policy_;
  GridCell cell_;
  CellDecomposition dec_;
  CellVertices vertices_;
  LevelLift lift_;
  ClipTable table_;
  std::vector<int> cls_;  // clip_class of each base vertex of the cell
};

}  // namespace tptd::volume
