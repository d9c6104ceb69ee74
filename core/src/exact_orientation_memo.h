#pragma once
// Internal: the orientations of tets at the exact critical-point positions (ExactVertexPositions),
// each vertex quadruple computed once per cell. The case (iv) fallbacks test many candidates that
// share tets (a corner set's stars with every apex, one apex's cone with every set); the answers
// are the same as asking ExactVertexPositions every time, since an exact sign is antisymmetric
// under swapping two vertices.
#include <array>
#include <cstring>
#include <vector>

#include "exact_vertex_positions.h"

namespace tptd::detail {

class ExactOrientationMemo {
 public:
  static constexpr int kMaxVertices = 16;

  explicit ExactOrientationMemo(const ExactVertexPositions& exact) : exact_(exact) {
    std::memset(sign_, kUnknown, sizeof sign_);
  }

  // sign(det[b-a, c-a, d-a]) at the exact positions (ExactVertexPositions::orient).
  int orient(int a, int b, int c, int d) {
    if ((a | b | c | d) >= kMaxVertices) return exact_.orient(a, b, c, d);
    int v[4] = {a, b, c, d}, parity = 0;
    for (int i = 1; i < 4; ++i)
      for (int j = i; j > 0 && v[j] < v[j - 1]; --j) std::swap(v[j], v[j - 1]), parity ^= 1;
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[3]) return 0;
    // The combinatorial number system: a distinct index per 4-subset of 0..15.
    const int index = v[0] + v[1] * (v[1] - 1) / 2 + v[2] * (v[2] - 1) * (v[2] - 2) / 6 +
                      v[3] * (v[3] - 1) * (v[3] - 2) * (v[3] - 3) / 24;
    signed char& s = sign_[index];
    if (s == kUnknown) s = static_cast<signed char>(exact_.orient(v[0], v[1], v[2], v[3]));
    return parity ? -s : s;
  }

  // tets_positive_at_exact_positions with the memo: every tet positive at the exact positions.
  bool all_positive(const std::vector<std::array<int, 4>>& tets) {
    for (const auto& q : tets)
      if (orient(q[0], q[1], q[2], q[3]) != 1) return false;
    return true;
  }

 private:
  static constexpr signed char kUnknown = 2;
  static constexpr int kSubsets = 1820;  // C(16, 4)

  const ExactVertexPositions& exact_;
  signed char sign_[kSubsets];
};

}  // namespace tptd::detail
