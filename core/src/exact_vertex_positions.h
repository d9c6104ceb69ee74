#pragma once
// Internal: the orientation of a decomposition's tets at the EXACT positions of the critical points
// its vertices stand for (docs/decomposition.md, "When a construction counts as tiling").
//
// Corners are exact; a face saddle is at the rational point (g00 - g01, g00 - g10) / d of its face
// (clamped to [1/1024, 1 - 1/1024] per free axis when it is inside only by ties, as its vertex is);
// a body saddle at m + sigma off (body_saddle_roots.cpp), coordinates (a + b sqrt(E)) / q with the
// cell's one E = -A B C, or at the linear system's solution x_num / det (h == 0). In homogeneous
// coordinates every point is (X, Y, Z, W) with entries a + b sqrt(E), and orient3d is
// -sign(det[X Y Z W]) sign(W0 W1 W2 W3): a sign of P + Q sqrt(E), filtered like every predicate
// (Bounded first, Dyadic when undecided). Vertex positions are invariant under scaling the values,
// so everything runs on normalized_cell.
#include <array>
#include <memory>
#include <vector>

#include "exact_arithmetic.h"
#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd::detail {

template <class T>
struct RootNumber {  // a + b sqrt(E)
  T a, b;
};

template <class T>
struct HomogeneousPoints {
  T E;
  std::vector<std::array<RootNumber<T>, 4>> point;  // X, Y, Z, W per vertex
  std::vector<int> w_sign;                          // sign of W (kUndecided possible for Bounded)
};

class ExactVertexPositions {
 public:
  ExactVertexPositions(const Cell& cell, const CellSaddles& saddles, const Decomposition& d);
  ~ExactVertexPositions();
  // sign(det[b-a, c-a, d-a]) at the exact positions of vertices a, b, c, d.
  int orient(int a, int b, int c, int d, bool exact_only = false) const;

 private:
  Cell normalized_;
  const CellSaddles& saddles_;
  const Decomposition& d_;
  HomogeneousPoints<Bounded> filter_;
  // Per vertex, a bound on |exact - double position| (max over the coordinates; inf if unknown):
  // a tet whose double determinant is far above what such moves can change keeps its sign.
  std::vector<double> displacement_;
  mutable std::unique_ptr<HomogeneousPoints<Dyadic>> exact_;
};

}  // namespace tptd::detail
