#include "tptd/six_fold.h"

#include "decomposition_builder.h"

namespace tptd {

void decompose_six_fold(const Cell& cell, Decomposition& out) {
  detail::DecompositionBuilder b(cell, nullptr, out);
  b.add_kuhn_tets();
}

Decomposition decompose_six_fold(const Cell& cell) {
  require_finite(cell);
  Decomposition d;
  decompose_six_fold(cell, d);
  return d;
}

}  // namespace tptd
