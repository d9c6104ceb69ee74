#include "tptd/std_single.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "exact_predicates.h"
#include "tptd/cube.h"
#include "tptd/exact_vertex_signs.h"
#include "tptd/tptd.h"

namespace tptd {
namespace {

// Assembles a decomposition: corners, then the face saddles of `split` faces (face order), then the
// body saddles; tets are oriented positively on insertion.
constexpr int kCentre = -2;

// STD's last resort is a Steiner point inside the cell, the apex of six pyramids: the centre, then,
// where the centre's sign at w gives the wrong topology, the centres of the eight octants in corner
// order (point k is nearest corner k). Finding C4 (docs/audit.md): configuration 4.1.1 (two
// opposite corners above w) with no body saddle and the centre above w; every other candidate
// joins the two corners, a point below w next to a corner below w does not. The coordinates are
// dyadic, so the point's value F(p) is decided exactly (exact_vertex_signs.h).
Point3 steiner_point(int which) {
  if (which == 0) return {0.5, 0.5, 0.5};
  const int k = which - 1;
  return {k & 1 ? 0.75 : 0.25, k & 2 ? 0.75 : 0.25, k & 4 ? 0.75 : 0.25};
}
constexpr int kSteinerPoints = 9;

class Builder {
 public:
  Builder(const Cell& cell, const CellSaddles& s, const std::array<bool, 6>& split, int body,
          Decomposition& out, int steiner = 0)
      : out_(out), split_(split) {
    out_.vertices.clear();
    out_.tets.clear();
    out_.decisions = TptdDecisions{};
    for (int k = 0; k < 8; ++k)
      out_.vertices.push_back({VertexKind::corner, k, corner_position(k), cell.values[k]});
    for (int f = 0; f < 6; ++f) {
      if (!split_[f]) continue;
      face_[f] = int(out_.vertices.size());
      const Point3& p = s.face[f].position;
      out_.vertices.push_back({VertexKind::face_saddle, f, p, trilinear_value(cell, p)});
    }
    if (body >= 0) {
      body_ = int(out_.vertices.size());
      out_.vertices.push_back(
          {VertexKind::body_saddle, body, s.body.position[body], s.body.value[body]});
    } else if (body == kCentre) {  // a Steiner point (steiner_point), marked as body saddle 0
      body_ = int(out_.vertices.size());
      const Point3 c = steiner_point(steiner);
      out_.vertices.push_back({VertexKind::body_saddle, 0, c, trilinear_value(cell, c)});
    }
  }
  int face(int f) const { return face_[f]; }
  int body() const { return body_; }
  // Cone from `apex` over face f's two or four triangles. Every apex used (a corner not on f, a
  // face saddle strictly inside another face, a point strictly inside the cube) is off f's plane on
  // the cube's side, and every triangle (q[i], q[i+1], saddle) runs round the face like the
  // square's corners q, so each tet has the orientation of (centre, q0, q1, q2): decided once per
  // face with coordinates 0, 1/2, 1 (exact in double), not from the tets' own double volumes, which
  // underflow or cancel for slivers next to extreme saddle positions (e.g. a face saddle 1e-300
  // from an edge).
  void cone(int apex, int f) {
    const auto q = face_corners_cyclic(f);
    const bool flip = signed_volume6({0.5, 0.5, 0.5}, corner_position(q[0]), corner_position(q[1]),
                                     corner_position(q[2])) < 0;
    auto tet = [&](int a, int b, int c, int d) {
      if (flip) std::swap(c, d);
      out_.tets.push_back({a, b, c, d});
    };
    if (face_[f] >= 0) {
      for (int i = 0; i < 4; ++i) tet(apex, q[i], q[(i + 1) % 4], face_[f]);
    } else {
      tet(apex, q[0], q[1], q[2]);
      tet(apex, q[0], q[2], q[3]);
    }
  }

 private:
  Decomposition& out_;
  std::array<bool, 6> split_;
  int face_[6] = {-1, -1, -1, -1, -1, -1};
  int body_ = -1;
};

// The 6-fold is three 2-tet pyramids from corner 7 over the faces at corner 0 (0, 2, 4), or,
// equally, three from corner 0 over faces 1, 3, 5. Valid while the faces at the apex are unsplit.
void build_corner_apex(Builder& b, int apex) {
  for (int f = apex == 7 ? 0 : 1; f < 6; f += 2) b.cone(apex, f);
}

void build_point_apex(Builder& b) {
  for (int f = 0; f < 6; ++f) b.cone(b.body(), f);
}

void build_face_apex(Builder& b, int apex_face) {
  for (int f = 0; f < 6; ++f)
    if (f != apex_face) b.cone(b.face(apex_face), f);
}

int find(std::vector<int>& p, int x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

}  // namespace

bool face_ambiguous(const Cell& cell, const CellSaddles& saddles, int face, double w) {
  if (!saddles.face[face].inside() || std::isnan(w)) return false;
  const auto q = face_corners_cyclic(face);
  const bool s0 = cell.values[q[0]] >= w, s1 = cell.values[q[1]] >= w;
  const bool s2 = cell.values[q[2]] >= w, s3 = cell.values[q[3]] >= w;
  return s0 == s2 && s1 == s3 && s0 != s1;
}

namespace {

// plus[v]: vertex v is in {f >= w}.
SignComponents sign_components_of(const Decomposition& d, const std::vector<bool>& plus) {
  const int n = int(d.vertices.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : d.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (plus[t[i]] == plus[t[j]]) {
          const int a = find(parent, t[i]), b = find(parent, t[j]);
          if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
  SignComponents c;
  // Corners are vertices 0..7, so a component holding a corner has a corner as its root.
  for (int k = 0; k < 8; ++k) c.root[k] = static_cast<signed char>(find(parent, k));
  for (int v = 8; v < n; ++v)
    if (find(parent, v) == v) (plus[v] ? c.cornerless_plus : c.cornerless_minus)++;
  return c;
}

SignComponents exact_sign_components(const Cell& cell, const CellSaddles& s, const Decomposition& d,
                                     double w, int centre) {
  const std::vector<signed char> sign = detail::vertex_value_signs(cell, s, d, w, centre);
  std::vector<bool> plus(sign.size());
  for (size_t v = 0; v < sign.size(); ++v) plus[v] = sign[v] >= 0;
  return sign_components_of(d, plus);
}

}  // namespace

SignComponents sign_components(const Decomposition& d, double w) {
  std::vector<bool> plus(d.vertices.size());
  for (size_t v = 0; v < plus.size(); ++v) plus[v] = d.vertices[v].value >= w;
  return sign_components_of(d, plus);
}

SignComponents sign_components(const Cell& cell, const CellSaddles& saddles, const Decomposition& d,
                               double w) {
  return exact_sign_components(cell, saddles, d, w, -1);
}

StdResult decompose_std(const Cell& cell, const CellSaddles& s, double w, Decomposition& out,
                        const std::array<bool, 6>* force_split) {
  std::array<bool, 6> amb{}, split{};
  int ambiguous[6], n_amb = 0;
  for (int f = 0; f < 6; ++f) {
    amb[f] = face_ambiguous(cell, s, f, w);
    split[f] = amb[f] || (force_split && (*force_split)[f] && s.face[f].inside());
    if (amb[f]) ambiguous[n_amb++] = f;
  }
  if (n_amb > 1) {  // by exact face saddle value (ties: lower face first)
    const detail::FaceSaddleOrder order(cell);
    std::stable_sort(ambiguous, ambiguous + n_amb, [&](int a, int b) { return order.less(a, b); });
  }

  // Candidates in the paper's order of preference. kind: 'c' corner apex (6-fold), 'f' face
  // saddle apex, 'b' body saddle apex, 'd' diamond, 'm' Steiner point apex (last resort; arg:
  // steiner_point).
  struct Candidate {
    StdCase c;
    char kind;
    int arg;
  };
  Candidate cand[20 + kSteinerPoints];
  int n = 0;
  const bool split_even = split[0] || split[2] || split[4];
  const bool split_odd = split[1] || split[3] || split[5];
  if (n_amb == 0) {
    if (!split_odd) cand[n++] = {StdCase::i, 'c', 7};
    if (!split_even) cand[n++] = {StdCase::i, 'c', 0};
  } else if (n_amb == 6) {
    cand[n++] = {StdCase::iv, 'd', 0};
  } else {
    const int preferred = n_amb == 3 ? 2 : n_amb - 1;
    cand[n++] = {StdCase::ii, 'f', ambiguous[preferred]};
    for (int i = 0; i < n_amb; ++i)
      if (i != preferred) cand[n++] = {StdCase::ii, 'f', ambiguous[i]};
  }
  for (int f = 0; f < 6; ++f)  // forced (CTD) faces
    if (split[f] && !amb[f]) cand[n++] = {n_amb == 0 ? StdCase::i : StdCase::ii, 'f', f};
  for (int b = 0; b < s.body.count; ++b) cand[n++] = {StdCase::iii, 'b', b};
  const StdCase last_case = n_amb == 0 ? StdCase::i : n_amb == 6 ? StdCase::iv : StdCase::ii;
  cand[n++] = {last_case, 'm', 0};
  const int n_before_octants = n;  // the octant points are tried only against a reference
  for (int k = 1; k < kSteinerPoints; ++k) cand[n++] = {last_case, 'm', k};

  auto build = [&](const Candidate& c) {
    Builder b(cell, s, split,
              c.kind == 'b'   ? c.arg
              : c.kind == 'm' ? kCentre
                              : -1,
              out, c.kind == 'm' ? c.arg : 0);
    switch (c.kind) {
      case 'c':
        build_corner_apex(b, c.arg);
        return true;
      case 'f':
        build_face_apex(b, c.arg);
        return true;
      case 'b':
      case 'm':
        build_point_apex(b);
        return true;
      default:
        break;
    }
    // Six ambiguous faces: TPTD's own decomposition (case iv, or v with body saddles), which splits
    // every face at its saddle as STD does here, and whose diamond is checked to tile (with the
    // topology-matched fallbacks where it cannot be embedded, docs/decomposition.md).
    try {
      decompose_tptd(cell, s, out);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  auto result = [&](const Candidate& c, bool matched) {
    StdResult r;
    r.std_case = c.c;
    r.matched = matched;
    r.apex_face = c.kind == 'f' ? c.arg : -1;
    r.apex_body = c.kind == 'b' ? c.arg : c.kind == 'm' ? 2 : -1;
    return r;
  };

  // Nothing can be ambiguous or tunnelled: the first candidate is the answer.
  const TptdCase tc = classify_tptd(s.face_count, s.body.count);
  const bool trivial = s.face_count == 0 && s.body.count == 0;
  if (trivial || n_before_octants == 1 || std::isnan(w) || tc == TptdCase::impossible) {
    for (int i = 0; i < n_before_octants; ++i)
      if (build(cand[i])) return result(cand[i], i == 0 || trivial || std::isnan(w));
  }
  Decomposition truth;
  try {
    decompose_tptd(cell, s, truth);
  } catch (const std::exception&) {  // no reference: take the first candidate that builds
    for (int i = 0; i < n_before_octants; ++i)
      if (build(cand[i])) return result(cand[i], false);
  }
  // Signs at w by the vertices' exact values (not their rounded doubles: finding FZ2).
  const SignComponents want = exact_sign_components(cell, s, truth, w, -1);
  for (int i = 0; i < n; ++i) {
    if (!build(cand[i])) continue;
    const int centre =
        cand[i].kind == 'm' ? int(out.vertices.size()) - 1 : -1;  // the Steiner point is last
    if (exact_sign_components(cell, s, out, w, centre) == want) return result(cand[i], true);
  }
  for (int i = 0; i < n_before_octants; ++i)
    if (build(cand[i])) return result(cand[i], false);
  return result(cand[0], false);
}

Decomposition decompose_std(const Cell& cell, double w) {
  require_finite(cell);
  if (std::isinf(w)) throw std::invalid_argument("STD isovalue must be finite (or NaN for none)");
  Decomposition d;
  decompose_std(cell, cell_saddles(cell), w, d);
  return d;
}

}  // namespace tptd

namespace tptd {

void decompose_centre_fallback(const Cell& cell, const CellSaddles& saddles, Decomposition& out) {
  std::array<bool, 6> split{};
  for (int f = 0; f < 6; ++f) split[f] = saddles.face[f].inside();
  Builder b(cell, saddles, split, kCentre, out);
  build_point_apex(b);
}

}  // namespace tptd
