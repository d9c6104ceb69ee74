#include "tptd/five_fold.h"

#include "decomposition_builder.h"

namespace tptd {

void decompose_five_fold(const Cell& cell, int parity, Decomposition& out) {
  detail::DecompositionBuilder b(cell, nullptr, out);
  // Parity 0 keeps the corners of odd bit count {1,2,4,7} as the central tet; parity 1 the even
  // ones.
  const int flip = (parity & 1) ? 1 : 0;
  const int central[4] = {1 ^ flip, 2 ^ flip, 4 ^ flip, 7 ^ flip};
  b.add_tet(central[0], central[1], central[2], central[3]);
  for (int cut : {0, 3, 5, 6}) {
    const int c = cut ^ flip;
    b.add_tet(c, c ^ 1, c ^ 2, c ^ 4);  // the cut corner and its three edge neighbours
  }
}

Decomposition decompose_five_fold(const Cell& cell, int parity) {
  require_finite(cell);
  Decomposition d;
  decompose_five_fold(cell, parity, d);
  return d;
}

}  // namespace tptd
