// Exactly which cube face the segment from a body saddle (root `inside` of body_saddle_roots) to
// its partner (the other root) crosses first: TPTD case (v) with one body saddle collapses that
// face (docs/decomposition.md).
//
// With the notation of body_saddle_roots.cpp, the roots are m + sigma off and m - sigma off with
// off_x = -sqrt(E) / (|h| A), m_x = -cyz / h. On the segment B + t (partner - B) the x coordinate
// is m_x + sigma (1 - 2t) off_x; it moves towards side x = 1 when sigma sign(A) > 0, else x = 0,
// and reaches it at
//   t_x = (1 + sigma sign(h) (side h + cyz) A / sqrt(E)) / 2,
// so the first face is the axis with the smallest key sigma sign(h) (side h + cyz) A (degree 3;
// ties: lower axis), and sqrt(E) never appears.
#include "exact_cell_polynomials.h"
#include "exact_predicates.h"

namespace tptd::detail {
namespace {

template <class T>
int exit_face_code(const CellPolynomials<T>& p, int inside_root) {
  const int hs = p.h.sign();
  if (hs == kUndecided) return kUndecided;
  const T abc[3] = {p.A(), p.B(), p.C()};
  const T* shift[3] = {&p.cyz, &p.cxz, &p.cxy};
  const double sigma = inside_root == 0 ? 1.0 : -1.0;
  T key[3];
  int side[3];
  for (int axis = 0; axis < 3; ++axis) {
    const int sa = abc[axis].sign();
    if (sa == kUndecided) return kUndecided;
    side[axis] = sigma * sa > 0 ? 1 : 0;
    const T at_side = side[axis] ? p.h + *shift[axis] : *shift[axis];
    key[axis] = T(sigma * hs) * at_side * abc[axis];
  }
  int best = 0;
  for (int axis = 1; axis < 3; ++axis) {
    const int c = (key[axis] - key[best]).sign();
    if (c == kUndecided) return kUndecided;
    if (c < 0) best = axis;
  }
  return 16 + 2 * best + side[best];
}

}  // namespace

int body_saddle_exit_face(const Cell& cell, int inside_root, bool exact) {
  const Cell normalized = exactly_scaled_cell(cell);
  auto predicate = [&](const auto& p) { return exit_face_code(p, inside_root); };
  return (exact ? exact_only(normalized, predicate) : filtered(normalized, predicate)) - 16;
}

}  // namespace tptd::detail
