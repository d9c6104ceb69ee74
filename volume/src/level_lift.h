#pragma once
// Critical and near-critical levels (docs/volumes.md, "Critical values"). The clip and the marching
// classify a vertex with value >= L as above level L: the side just below L (every level taken as
// L - eps, a symbolic perturbation). A vertex exactly at L made every cut point on its edges to
// vertices below L land on it (duplicate points, zero-area triangles, zero-volume tets, pinches
// where the vertex is a saddle of the PL function); one within rounding of L did the same in
// doubles (finding C1, docs/audit.md). So, before clipping or marching (after the snapping to exact
// sides), the value seen of a base vertex within the window of a level, |v - L| <= 2^-40 m with
// m = max(max |v| over the volume, |L|), is moved to L + delta if v >= L, else to L - delta, with
// delta = 2^-20 m (for the two levels of an interval at most (beta - alpha) / 4; the window at
// most delta / 2). No vertex changes side of any level, the new values depend on the vertex alone
// (cells sharing it agree), so the mesh is the level set (interval volume) of one PL function f'
// at values no vertex takes: clean, with the combinatorics of the L - eps side; every cut point
// next to a moved vertex is at least about 2^-21 of its edge away from it. Vertices keep their
// true values in the output; only the cut points move. Outside the windows nothing changes.
#include <cmath>
#include <cstddef>

#include "cell_vertices.h"
#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"  // max_abs_sample

namespace tptd::volume {

class LevelLift {
 public:
  // Levels alpha < beta, either infinite or NaN for none (an isosurface: {w, NaN}); magnitude:
  // max |v| over the volume (max_abs_sample).
  LevelLift(double magnitude, double alpha, double beta);

  // Moves the values seen of base vertices 0..count-1 that are within the window of a level.
  void apply(CellVertices& vertices, std::size_t count) const {
    for (std::size_t t = 0; t < count; ++t) {
      const double x = vertices.value(int(t));
      for (int l = 0; l < levels_; ++l)
        if (std::abs(x - level_[l]) <= window_[l]) {
          vertices.lift_value(int(t), x >= level_[l] ? up_[l] : down_[l]);
          break;
        }
    }
  }

  // The window is 2^-kWindowBits of the data's magnitude.
  static constexpr int kWindowBits = 40;

 private:
  double level_[2] = {0, 0};
  double window_[2] = {-1, -1};
  double up_[2] = {0, 0}, down_[2] = {0, 0};
  int levels_ = 0;
};

}  // namespace tptd::volume
