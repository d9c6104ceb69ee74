// The fast path of the whole-grid topology for axis-monotone cells (monotone_cell.h). The proof is
// in docs/verification.md ("Whole grids", fact 8); in short: F non-decreasing along x moves every
// point of U+ n C to the face x = 1 without leaving U+ (and every point of U- to x = 0), so each
// set has the homotopy type of its part on that face, whose components are contractible and are
// the face's corner classes (adjacent corners on one side, plus the diagonal the face saddle joins
// when the corners alternate); a corner off that face is joined to its neighbour along x.
#include "monotone_cell.h"

#include <algorithm>
#include <stdexcept>

#include "cube_faces.h"

namespace tptd::verify::detail {

MonotoneAxis monotone_axis(const std::array<double, 8>& v) {
  for (int axis = 0; axis < 3; ++axis) {
    const int bit = 1 << axis;
    bool up = true, down = true;
    for (int c = 0; c < 8; ++c) {
      if (c & bit) continue;
      up = up && v[c | bit] >= v[c];  // compared, never subtracted: exact
      down = down && v[c | bit] <= v[c];
    }
    if (up) return {axis, +1};
    if (down) return {axis, -1};
  }
  return {};
}

namespace {

// One side (sign +1: U+, -1: U-) of a monotone cell.
SetTopology one_side(MonotoneAxis m, int sign, const std::array<int, 8>& side,
                     const std::array<int, 6>& face_saddle) {
  const int bit = 1 << m.axis;
  // The set moves towards larger F for U+, smaller for U-: the face it retracts onto.
  const int face = 2 * m.axis + (sign * m.direction > 0 ? 1 : 0);
  const std::array<int, 4> q = face_cycle(face);
  // Eight corners, each class rooted at its smallest corner (the larger root joins the smaller).
  std::array<int, 8> parent{0, 1, 2, 3, 4, 5, 6, 7};
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x];
    return x;
  };
  auto join = [&](int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  for (int i = 0; i < 4; ++i)
    if (side[q[i]] == sign && side[q[(i + 1) % 4]] == sign) join(q[i], q[(i + 1) % 4]);
  const bool alternating =
      side[q[0]] == side[q[2]] && side[q[1]] == side[q[3]] && side[q[0]] != side[q[1]];
  if (alternating && face_saddle[face] == sign) {
    // the saddle is on this side of w: the diagonal of this sign is joined through it
    const int d = side[q[0]] == sign ? 0 : 1;
    join(q[d], q[d + 2]);
  }
  SetTopology t;
  for (int i = 0; i < 4; ++i)
    if (side[q[i]] == sign && find(q[i]) == q[i]) ++t.betti.b0;
  // A corner of the set off that face: its edge along the axis stays in the set (F monotone).
  for (int c = 0; c < 8; ++c)
    if (side[c] == sign && ((c & bit) != 0) != ((face & 1) != 0)) {
      if (side[c ^ bit] != sign) throw std::logic_error("monotone_cell_topology: not monotone");
      join(c, c ^ bit);
    }
  for (int c = 0; c < 8; ++c)
    if (side[c] == sign) t.corners[c] = std::int8_t(find(c));
  return t;
}

}  // namespace

Topology monotone_cell_topology(MonotoneAxis m, const std::array<int, 8>& side,
                                const std::array<int, 6>& face_saddle) {
  Topology t;
  t.plus = one_side(m, +1, side, face_saddle);
  t.minus = one_side(m, -1, side, face_saddle);
  t.surface = surface_from(t.plus, t.minus);
  return t;
}

}  // namespace tptd::verify::detail
