#pragma once
// The per-cell functor of isosurface: marching tetrahedra at w over the cell's decomposition, after
// snapping the saddle values to their exact sides of w and lifting the values at w off it
// (level_lift.h). Triangles point towards larger F.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cell_policy.h"
#include "cell_vertices.h"
#include "chunk_vertices.h"
#include "grid_cell.h"
#include "level_lift.h"
#include "tptd/decomposition.h"
#include "tptd/volume.h"

namespace tptd::volume {

class IsosurfaceCells {
 public:
  // w finite; magnitude: max |sample| over the whole volume (level_lift.h); window: the samples
  // (grid_cell.h; default: volume.values).
  IsosurfaceCells(const Volume& volume, Scheme scheme, double w, double magnitude,
                  SampleWindow window = {})
      : cells_(volume, window),
        w_(w),
        policy_(volume, scheme, {w, NAN}, window),
        vertices_(volume),
        lift_(magnitude, w, NAN) {}

  void operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out);

 private:
  // The isosurface triangles in `tet` (base vertex indices), into tris.
  void march(const std::array<int, 4>& tet, std::vector<std::array<std::uint32_t, 3>>& tris);

  GridCells cells_;
  double w_;
  CellPolicy policy_;
  GridCell cell_;
  CellDecomposition dec_;
  CellVertices vertices_;
  LevelLift lift_;
};

}  // namespace tptd::volume
