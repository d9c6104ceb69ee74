#include "decomposition_builder.h"

#include <cmath>
#include <utility>

#include "exact_predicates.h"
#include "tptd/cube.h"

namespace tptd::detail {

DecompositionBuilder::DecompositionBuilder(const Cell& cell, const CellSaddles* saddles,
                                           Decomposition& out)
    : cell_(cell), saddles_(saddles), out_(out) {
  out_.vertices.clear();
  out_.tets.clear();
  out_.decisions = TptdDecisions{};
  for (int k = 0; k < 8; ++k) {
    out_.vertices.push_back({VertexKind::corner, k, corner_position(k), cell.values[k]});
  }
  if (!saddles) return;
  for (int f = 0; f < 6; ++f) {
    if (!saddles->face[f].inside()) continue;
    face_vertex_[f] = int(out_.vertices.size());
    const Point3& p = saddles->face[f].position;
    out_.vertices.push_back({VertexKind::face_saddle, f, p, trilinear_value(cell, p)});
  }
  for (int b = 0; b < saddles->body.count; ++b) {
    body_vertex_[b] = int(out_.vertices.size());
    out_.vertices.push_back(
        {VertexKind::body_saddle, b, saddles->body.position[b], saddles->body.value[b]});
  }
}

ThresholdTopology DecompositionBuilder::threshold_topology() {
  if (!saddles_) return detail::threshold_topology(out_);
  if (exact_ranks_.size() != out_.vertices.size()) exact_ranks_ = exact_value_ranks(cell_, *saddles_, out_);
  std::vector<bool> boundary;
  for (const auto& v : out_.vertices) boundary.push_back(v.kind != VertexKind::body_saddle);
  return detail::threshold_topology(out_.tets, exact_ranks_, boundary);
}

const ExactVertexPositions* DecompositionBuilder::exact_positions() {
  if (!saddles_) return nullptr;
  if (!exact_positions_) exact_positions_ = std::make_unique<ExactVertexPositions>(cell_, *saddles_, out_);
  return exact_positions_.get();
}

void DecompositionBuilder::add_tet(int a, int b, int c, int d) {
  // The exact sign at the double positions: with saddles within 1e-150 of a face (extreme values)
  // the double determinant can round to 0 or to the wrong sign (finding F10). Every position is in
  // the unit cube, so the differences are in [-1, 1], the permanent is at most 6 and Shewchuk's
  // error bound (7 + 56 u) u * 6 < 1e-14: above that the double sign is the exact one.
  const double v = signed_volume6(position(a), position(b), position(c), position(d));
  const int sign = std::abs(v) > 1e-14 ? (v > 0 ? 1 : -1)
                                       : orient3d_sign(position(a), position(b), position(c), position(d));
  if (sign < 0) std::swap(c, d);
  out_.tets.push_back({a, b, c, d});
}

void DecompositionBuilder::cone_over_face(int apex, int face) {
  const auto q = face_corners_cyclic(face);
  const int s = face_vertex_[face];
  if (s >= 0) {
    for (int i = 0; i < 4; ++i) add_tet(apex, q[i], q[(i + 1) % 4], s);
  } else {  // q[0]-q[2] is the Kuhn diagonal (local (0,0)-(1,1))
    add_tet(apex, q[0], q[1], q[2]);
    add_tet(apex, q[0], q[2], q[3]);
  }
}

void DecompositionBuilder::cone_from_face_saddle(int apex_face) {
  const int apex = face_vertex_[apex_face];
  for (int f = 0; f < 6; ++f)
    if (f != apex_face) cone_over_face(apex, f);
}

void DecompositionBuilder::add_kuhn_tets() {
  // One tet per axis order (a, b, c): 0 -> e_a -> e_a + e_b -> 7.
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& o : orders) {
    const int p1 = 1 << o[0], p2 = p1 | (1 << o[1]);
    add_tet(0, p1, p2, 7);
  }
}

}  // namespace tptd::detail
