#pragma once
// The per-cell functor of decompose_volume: every tet of every cell's decomposition.
#include <cstddef>

#include "cell_policy.h"
#include "cell_vertices.h"
#include "chunk_vertices.h"
#include "grid_cell.h"
#include "tptd/decomposition.h"
#include "tptd/volume.h"

namespace tptd::volume {

class DecomposeCells {
 public:
  // iso: the isovalue STD/CTD keep (NaN: none).
  // window: the samples (grid_cell.h; default: volume.values).
  DecomposeCells(const Volume& volume, Scheme scheme, double iso, SampleWindow window = {})
      : cells_(volume, window), policy_(volume, scheme, {iso, NAN}, window), vertices_(volume) {}

  void operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out);

 private:
  GridCells cells_;
  CellPolicy policy_;
  GridCell cell_;
  CellDecomposition dec_;
  CellVertices vertices_;
};

}  // namespace tptd::volume
