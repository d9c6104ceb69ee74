// TPTD case (v): six face saddles and one or two body saddles.
//
// Two body saddles (paper, Fig. 5): the saddle values sort as three small face saddles < small body
// saddle (apex A0) < big body saddle (apex A1) < three big face saddles. Pick an axis whose two
// faces hold one small (face f) and one big (face f') face saddle. Pyramid A0 over f, pyramid A1
// over f'. The rest is four prisms, one per lateral face g, with end triangles (A0, edge f∩g) and
// (A1, edge f'∩g); a prism is coned from the saddle of g. The four quads (p, q, A1, A0) between
// neighbouring prisms, one per lateral cube edge p-q (p on f, q on f'), are split by the diagonal
// q-A0 or p-A1: the small corner (adjacent to the three small face saddles) is never joined to A1
// and the big corner never to A0 (paper). The paper leaves the other two quads free ("two types of
// decomposition of a prism"): we take q-A0 on both, and if that does not tile, the first other
// combination (in a fixed order) that does.
//
// One body saddle B (the paper's sentence is cut off; our rule, see docs/decomposition.md): the
// other critical point of F lies outside the cube; it is the body saddle that left, and as it
// crossed the boundary it coincided with the saddle of the face it crossed. So that face f_c is
// "collapsed": its face saddle takes the place of the departed apex (the pyramid over f_c has no
// volume, the prisms reach f_c's saddle directly). B is the small apex if the departed partner is
// the bigger critical point, else the big apex. f_c's saddle is then never the smallest or biggest
// of the six face saddles, as the paper requires (it always has rank 2 or 3).
//
// If no choice tiles the cell (a body saddle very close to a face, say), the paper's construction
// is kept as the reference: among tiling alternatives (cones from a body saddle, "corner cap" cones
// for a body saddle next to a corner, the prisms on other axes) we take the first whose PL topology
// at every threshold equals the reference's (decisions.fallback).
#include <cmath>

#include "exact_predicates.h"
#include "pl_threshold_topology.h"
#include "tptd/cube.h"
#include "tptd_cases.h"
#include "two_apex_prisms.h"

namespace tptd::detail {
namespace {

// Corner adjacent to the three given faces, or -1 if they are not one per axis.
int corner_of(const int (&faces)[3]) {
  int seen = 0, corner = 0;
  for (int f : faces) {
    seen |= 1 << face_axis(f);
    corner |= face_side(f) << face_axis(f);
  }
  return seen == 7 ? corner : -1;
}

// The first cube face that the ray from `from` (inside) towards `to` crosses.
int exit_face(const Point3& from, const Point3& to) {
  int face = -1;
  double best = INFINITY;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = to[axis] - from[axis];
    if (d == 0) continue;
    const int side = d > 0 ? 1 : 0;
    const double t = (side - from[axis]) / d;
    if (t < best) {
      best = t;
      face = 2 * axis + side;
    }
  }
  return face;
}

// A body saddle next to a corner (it can even lie beyond the triangle of that corner's face
// saddles): the corner's cap, the six face triangles at corner c, coned from `near`, and the rest
// of the cube coned from `far`. Both apexes are interior, so the cap always tiles its part.
void add_corner_cap_cones(DecompositionBuilder& b, int c, int near, int far) {
  for (int f : corner_faces(c)) {
    for (int axis = 0; axis < 3; ++axis) {
      if (axis == face_axis(f)) continue;
      const int n = c ^ (1 << axis);
      b.add_tet(near, c, n, b.face_saddle(f));
      b.add_tet(far, near, n, b.face_saddle(f));  // the cap's inner side, seen from `far`
    }
  }
  for (int f = 0; f < 6; ++f) {
    const auto q = face_corners_cyclic(f);
    for (int i = 0; i < 4; ++i) {
      const int a = q[i], d = q[(i + 1) % 4];
      if (a == c || d == c) continue;
      b.add_tet(far, a, d, b.face_saddle(f));
    }
  }
}

}  // namespace

void tptd_case_v_two_pyramids(const CellSaddles& s, DecompositionBuilder& b) {
  int order[6];
  faces_by_saddle_value(b.cell(), s, order);
  const int small3[3] = {order[0], order[1], order[2]};
  const int big3[3] = {order[3], order[4], order[5]};
  auto rank = [&](int face) {
    for (int i = 0; i < 6; ++i)
      if (order[i] == face) return i;
    return -1;
  };
  TwoApexPlan base{};
  base.small_corner = corner_of(small3);
  base.big_corner = corner_of(big3);

  TwoApexPlan plans[6];  // the paper's choices, preferred first (at most one per face)
  int plan_count = 0;
  if (s.body.count == 2) {
    for (int f = 0; f < 6; ++f) {
      if (rank(f) > 2 || rank(opposite_face(f)) < 3) continue;
      TwoApexPlan p = base;
      p.small_face = f;
      p.apex_small = b.body_saddle(0);
      p.apex_big = b.body_saddle(1);
      plans[plan_count++] = p;
    }
  } else {
    int collapsed = -1;
    bool body_is_small = true;
    if (s.body.has_partner) {
      // Exact (body_saddle_exit_face.cpp); the double ray test only if the root is not a
      // closed-form one.
      collapsed = s.body.root[0] == 0 || s.body.root[0] == 1
                      ? body_saddle_exit_face(b.cell(), s.body.root[0])
                      : exit_face(s.body.position[0], s.body.partner_position);
      body_is_small = s.body.partner_is_big;
    } else {  // h == 0: no partner; the usual picture, the smallest big face collapsed
      collapsed = order[3];
    }
    TwoApexPlan p = base;
    if (body_is_small) {
      p.small_face = opposite_face(collapsed);
      p.apex_small = b.body_saddle(0);
      p.apex_big = b.face_saddle(collapsed);
      p.big_collapsed = true;
    } else {
      p.small_face = collapsed;
      p.apex_small = b.face_saddle(collapsed);
      p.apex_big = b.body_saddle(0);
      p.small_collapsed = true;
    }
    plans[plan_count++] = p;
  }

  Decomposition& out = b.result();
  auto record = [&](const TwoApexPlan& p) {
    auto& d = out.decisions;
    d.small_pyramid_face = p.small_face;
    d.big_pyramid_face = opposite_face(p.small_face);
    d.collapsed_face = p.small_collapsed ? p.small_face : p.big_collapsed ? d.big_pyramid_face : -1;
    d.small_corner = p.small_corner;
    d.big_corner = p.big_corner;
  };
  for (int k = 0; k < plan_count; ++k) {
    const TwoApexPlan& plan = plans[k];
    if (build_first_tiling_two_apex_prisms(plan, b) >= 0) {
      record(plan);
      return;
    }
  }

  // Nothing the paper allows tiles this cell: keep its first plan as the topological reference.
  out.tets.clear();
  if (plan_count > 0) build_two_apex_prisms(plans[0], b);
  const ThresholdTopology reference = b.threshold_topology();
  out.decisions.fallback = true;
  out.decisions.fallback_matches_reference = false;
  out.decisions.small_corner = base.small_corner;
  out.decisions.big_corner = base.big_corner;
  std::vector<std::vector<std::array<int, 4>>> candidates;
  for (int apex = 0; apex < s.body.count; ++apex) {
    out.tets.clear();
    const int v = b.body_saddle(apex);
    for (int f = 0; f < 6; ++f) b.cone_over_face(v, f);
    candidates.push_back(out.tets);
  }
  if (s.body.count == 2) {
    for (int c = 0; c < 8; ++c) {
      for (int near = 0; near < 2; ++near) {
        out.tets.clear();
        add_corner_cap_cones(b, c, b.body_saddle(near), b.body_saddle(1 - near));
        candidates.push_back(out.tets);
      }
    }
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      for (unsigned mask = 0; mask < 16; ++mask) {
        TwoApexPlan p = base;
        p.small_face = 2 * axis + side;
        p.free_mask = mask;
        const int other = opposite_face(p.small_face);
        if (s.body.count == 2) {
          p.apex_small = b.body_saddle(0);
          p.apex_big = b.body_saddle(1);
        } else {
          p.apex_small = b.body_saddle(0);
          p.apex_big = b.face_saddle(other);
          p.big_collapsed = true;
        }
        out.tets.clear();
        build_two_apex_prisms(p, b);
        candidates.push_back(out.tets);
      }
    }
  }
  const std::vector<std::array<int, 4>>* first_valid = nullptr;
  for (const auto& c : candidates) {
    out.tets = c;
    if (!tets_tile_cube(out, b.exact_positions())) continue;
    if (!first_valid) first_valid = &c;
    if (b.threshold_topology_equals(reference)) {
      out.decisions.fallback_matches_reference = true;
      return;
    }
  }
  // Nothing matched: the first candidate that tiles, else the cone from body saddle 0 (which tiles
  // the cube, if possibly with very flat tets when the saddle is next to a face).
  out.tets = first_valid ? *first_valid : candidates.front();
}

}  // namespace tptd::detail
