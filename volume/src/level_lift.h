#pragma once
// Critical levels (docs/volumes.md, "Critical values"): the clip and the marching classify a vertex
// with value >= L as above level L, which is the side just below L (every level taken as L - eps,
// a symbolic perturbation). A vertex exactly at L would make every cut point on its edges to
// vertices below L land on it: duplicate points, zero-area triangles, zero-volume tets and pinches
// where the vertex is a saddle of the PL function. So, before clipping or marching, the value seen
// for such a vertex is lifted to L + delta: the mesh is then the level set (interval volume) of a
// PL function f' at values no vertex takes, a clean manifold, with the combinatorics of the L - eps
// side for any delta > 0 that moves no vertex across another level. delta = 2^-20 max(|v|) over
// the volume (at least 2^-20 |L|; for alpha at most (beta - alpha) / 4), a constant per level, so
// f' depends on the vertex alone and cells sharing a vertex agree. Vertices keep their values in
// the output; only the cut points move off them.
#include <cstddef>

#include "cell_vertices.h"
#include "tptd/volume.h"

namespace tptd::volume {

class LevelLift {
 public:
  // Levels alpha < beta, either infinite or NaN for none (an isosurface: {w, NaN}).
  LevelLift(const Volume& volume, double alpha, double beta);

  // Lifts the values seen of base vertices 0..count-1 that equal a level.
  void apply(CellVertices& vertices, std::size_t count) {
    for (std::size_t t = 0; t < count; ++t) {
      const double x = vertices.value(int(t));
      for (int l = 0; l < levels_; ++l)
        if (x == level_[l]) vertices.lift_value(int(t), lifted(l));
    }
  }

 private:
  double lifted(int l) {
    if (!ready_) compute();
    return lifted_[l];
  }
  void compute();  // on first use: most volumes never need it

  const Volume& volume_;
  double level_[2] = {0, 0};
  double lifted_[2] = {0, 0};
  int levels_ = 0;
  bool ready_ = false;
};

}  // namespace tptd::volume
