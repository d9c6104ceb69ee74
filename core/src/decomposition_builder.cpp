#include "decomposition_builder.h"

#include <array>
#include <cmath>
#include <utility>

#include "exact_predicates.h"
#include "tptd/cube.h"

namespace tptd::detail {
namespace {

// Orientations known without arithmetic on the cell, computed at compile time in integer
// coordinates (every point below doubled, so that cube and face centres are integers).
using IPoint = std::array<int, 3>;
constexpr IPoint doubled_corner(int k) {
  return {2 * (k & 1), 2 * ((k >> 1) & 1), 2 * ((k >> 2) & 1)};
}
constexpr int orient(const IPoint& a, const IPoint& b, const IPoint& c, const IPoint& d) {
  const long b0 = b[0] - a[0], b1 = b[1] - a[1], b2 = b[2] - a[2];
  const long c0 = c[0] - a[0], c1 = c[1] - a[1], c2 = c[2] - a[2];
  const long d0 = d[0] - a[0], d1 = d[1] - a[1], d2 = d[2] - a[2];
  const long v = b0 * (c1 * d2 - c2 * d1) - b1 * (c0 * d2 - c2 * d0) + b2 * (c0 * d1 - c1 * d0);
  return v > 0 ? 1 : v < 0 ? -1 : 0;
}

// The sign of every tet of four corners (index a + 8 b + 64 c + 512 d). Corner positions are exact,
// so this is the sign add_tet computes for them.
struct CornerOrientations {
  signed char sign[4096];
  constexpr CornerOrientations() : sign() {
    for (int i = 0; i < 4096; ++i)
      sign[i] =
          static_cast<signed char>(orient(doubled_corner(i & 7), doubled_corner((i >> 3) & 7),
                                          doubled_corner((i >> 6) & 7), doubled_corner(i >> 9)));
  }
};
constexpr CornerOrientations kCornerOrientations;

// Cone from a vertex strictly on the inner side of face f's plane over the triangles of f's face
// rule (cone_over_face): det[q_i - apex, q_i+1 - apex, s - apex] is the apex's distance from the
// plane (> 0, exactly, at the double positions) times the orientation of the triangle in the
// plane, which is fixed by f: its corners are exact and a face saddle's double (u, v) lies strictly
// inside (0, 1)^2 (face_saddle.cpp). So the sign is that of the same cone from the cube centre over
// the triangles at the face centre, at compile time. saddle[f][i]: (apex, q_i, q_i+1, s);
// kuhn[f][t]: (apex, q0, q1, q2) and (apex, q0, q2, q3).
struct ConeOrientations {
  signed char saddle[6][4];
  signed char kuhn[6][2];
  constexpr ConeOrientations() : saddle(), kuhn() {
    for (int f = 0; f < 6; ++f) {
      const int axis = f / 2, side = f % 2;
      const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
      const int base = side << axis;
      const int q[4] = {base, base | 1 << ua, base | 1 << ua | 1 << va, base | 1 << va};
      IPoint centre{1, 1, 1};
      IPoint face_centre{1, 1, 1};
      face_centre[axis] = 2 * side;
      for (int i = 0; i < 4; ++i)
        saddle[f][i] = static_cast<signed char>(
            orient(centre, doubled_corner(q[i]), doubled_corner(q[(i + 1) % 4]), face_centre));
      kuhn[f][0] = static_cast<signed char>(
          orient(centre, doubled_corner(q[0]), doubled_corner(q[1]), doubled_corner(q[2])));
      kuhn[f][1] = static_cast<signed char>(
          orient(centre, doubled_corner(q[0]), doubled_corner(q[2]), doubled_corner(q[3])));
    }
  }
};
constexpr ConeOrientations kConeOrientations;

// face_corners_cyclic of each face, at compile time (cone_over_face runs for most tets of TPTD).
constexpr std::array<std::array<int, 4>, 6> kFaceCycles = {
    face_corners_cyclic(0), face_corners_cyclic(1), face_corners_cyclic(2),
    face_corners_cyclic(3), face_corners_cyclic(4), face_corners_cyclic(5)};

constexpr Vertex corner_vertex(int k) {
  return {VertexKind::corner, k, {double(k & 1), double((k >> 1) & 1), double((k >> 2) & 1)}, 0.0};
}
constexpr std::array<Vertex, 8> kCornerVertices = {
    corner_vertex(0), corner_vertex(1), corner_vertex(2), corner_vertex(3),
    corner_vertex(4), corner_vertex(5), corner_vertex(6), corner_vertex(7)};

}  // namespace

DecompositionBuilder::DecompositionBuilder(const Cell& cell, const CellSaddles* saddles,
                                           Decomposition& out)
    : cell_(cell), saddles_(saddles), out_(out) {
  out_.vertices.assign(kCornerVertices.begin(), kCornerVertices.end());
  out_.tets.clear();
  out_.decisions = TptdDecisions{};
  for (int k = 0; k < 8; ++k) out_.vertices[k].value = cell.values[k];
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

void DecompositionBuilder::compute_exact_ranks() {
  if (exact_ranks_.size() == out_.vertices.size()) return;
  exact_ranks_ = exact_value_ranks(cell_, *saddles_, out_);
  boundary_.clear();
  for (const auto& v : out_.vertices) boundary_.push_back(v.kind != VertexKind::body_saddle);
}

ThresholdTopology DecompositionBuilder::threshold_topology() {
  if (!saddles_) return detail::threshold_topology(out_);
  compute_exact_ranks();
  return detail::threshold_topology(out_.tets, exact_ranks_, boundary_);
}

bool DecompositionBuilder::threshold_topology_equals(const ThresholdTopology& reference) {
  if (!saddles_) return detail::threshold_topology(out_) == reference;
  compute_exact_ranks();
  return detail::threshold_topology_equals(out_.tets, exact_ranks_, boundary_, reference);
}

const ExactVertexPositions* DecompositionBuilder::exact_positions() {
  if (!saddles_) return nullptr;
  if (!exact_positions_)
    exact_positions_ = std::make_unique<ExactVertexPositions>(cell_, *saddles_, out_);
  return exact_positions_.get();
}

void DecompositionBuilder::add_tet(int a, int b, int c, int d) {
  if ((a | b | c | d) < 8) {  // four corners: exact positions, sign from the table
    add_tet_with_sign(a, b, c, d, kCornerOrientations.sign[a + 8 * b + 64 * c + 512 * d]);
    return;
  }
  // The exact sign at the double positions: with saddles within 1e-150 of a face (extreme values)
  // the double determinant can round to 0 or to the wrong sign (finding F10). Every position is in
  // the unit cube, so the differences are in [-1, 1], the permanent is at most 6 and Shewchuk's
  // error bound (7 + 56 u) u * 6 < 1e-14: above that the double sign is the exact one.
  const double v = signed_volume6(position(a), position(b), position(c), position(d));
  const int sign = std::abs(v) > 1e-14
                       ? (v > 0 ? 1 : -1)
                       : orient3d_sign(position(a), position(b), position(c), position(d));
  add_tet_with_sign(a, b, c, d, sign);
}

void DecompositionBuilder::cone_over_face(int apex, int face) {
  const auto& q = kFaceCycles[std::size_t(face)];
  const int s = face_vertex_[face];
  if (position(apex)[face_axis(face)] != double(face_side(face))) {  // strictly inner side
    const ConeOrientations& o = kConeOrientations;
    if (s >= 0) {
      for (int i = 0; i < 4; ++i)
        add_tet_with_sign(apex, q[i], q[(i + 1) % 4], s, o.saddle[face][i]);
    } else {
      add_tet_with_sign(apex, q[0], q[1], q[2], o.kuhn[face][0]);
      add_tet_with_sign(apex, q[0], q[2], q[3], o.kuhn[face][1]);
    }
    return;
  }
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
