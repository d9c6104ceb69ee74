// TPTD case (iv): no body saddle, six face saddles. 24 tets:
//  - 8 corner tets: each corner with the saddles of its three faces;
//  - 12 edge tets: each cube edge with the saddles of the two faces that share it;
//  - 4 diamond tets: the octahedron of the six face saddles, split around one of its three
//    diagonals (the segment between the saddles of two opposite faces).
// Every face is covered by its four edge-tet triangles at its saddle: the face rule.
//
// The paper does not say which diagonal. A diagonal whose two saddles are the two biggest (or the
// two smallest) of the six would join two up (down) vertices that the other four separate, so we
// take that one last; otherwise the lowest axis whose tets tile the cube.
//
// For about a quarter of uniformly random case-(iv) cells the corner and edge tets overlap (face
// saddles close to cube edges), so no diamond tiles the cube at all. The diamond is then kept as
// the topological reference and we take the first always-tiling alternative whose PL topology at
// every threshold equals the diamond's: a case (ii) cone from one face saddle (ranks 2, 3, 1, 4, 0,
// 5 in value order), or the case (v) prisms between two opposite face saddles. See
// docs/decomposition.md.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "exact_orientation_memo.h"
#include "exact_predicates.h"
#include "pl_threshold_topology.h"
#include "tptd/cube.h"
#include "tptd_cases.h"
#include "two_apex_prisms.h"

namespace tptd::detail {
namespace {

// Equator faces around axis a, in cyclic order.
std::array<int, 4> equator(int a) {
  const int u = a == 0 ? 1 : 0, w = a == 2 ? 1 : 2;
  return {2 * u, 2 * w, 2 * u + 1, 2 * w + 1};
}

bool diagonal_joins_extremes(const int (&order)[6], int a) {
  auto is_pair = [&](int x, int y) { return (x ^ 1) == y && x / 2 == a; };
  return is_pair(order[0], order[1]) || is_pair(order[4], order[5]);
}

// Insertion sort of a few triangles, in std::array's lexicographic order.
template <std::size_t N>
void sort_triangles(std::array<int, N>* tris, int n) {
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && tris[j] < tris[j - 1]; --j) std::swap(tris[j], tris[j - 1]);
}

}  // namespace

// The diamond's tets at the corners in `corners` (bit k: corner k): each corner tet and the edge
// tets of each corner's edges (once), added to b's tets; `rest` gets the triangles bounding the
// rest of the cube, which cone_rest cones from an apex (a face saddle or a corner outside the
// set). Every chosen corner keeps exactly its diamond neighbourhood. The stars and the rest depend
// only on the set, so the candidates of one set share them.
void add_corner_stars(DecompositionBuilder& b, unsigned corners,
                      std::vector<std::array<int, 3>>& rest) {
  add_corner_stars(b, corners, rest, nullptr);
}

namespace {

// The star tets of the corner set, in the order add_corner_stars adds them, with face_vertex[f]
// the vertex of face f's saddle.
template <class Emit>
void for_each_star_tet(unsigned corners, const int (&face_vertex)[6], Emit&& emit) {
  for (int c = 0; c < 8; ++c) {
    if (!((corners >> c) & 1)) continue;
    const auto f = corner_faces(c);
    emit(c, face_vertex[f[0]], face_vertex[f[1]], face_vertex[f[2]]);
  }
  for (int e = 0; e < 12; ++e) {
    const auto ends = cube_edge(e);
    if (!((corners >> ends[0]) & 1) && !((corners >> ends[1]) & 1)) continue;
    const auto g = edge_faces(e);
    emit(ends[0], ends[1], face_vertex[g[0]], face_vertex[g[1]]);
  }
}

}  // namespace

void add_corner_stars(DecompositionBuilder& b, unsigned corners,
                      std::vector<std::array<int, 3>>& rest, std::vector<int>* opposite) {
  int face_vertex[6];
  for (int f = 0; f < 6; ++f) face_vertex[f] = b.face_saddle(f);
  // The stars' triangles, each with the fourth vertex of its tet, as keys a, b, c, d of 5 bits
  // (a < b < c the triangle), sorted, then walked in order with their multiplicities (as a map
  // would; the order of distinct triangles is that of the triples).
  std::uint32_t keys[4 * 20];  // <= 8 corner tets + 12 edge tets
  int key_count = 0;
  for_each_star_tet(corners, face_vertex, [&](int p, int q, int r, int t) {
    b.add_tet(p, q, r, t);
    int v[4] = {p, q, r, t};
    for (int i = 1; i < 4; ++i)
      for (int j = i; j > 0 && v[j] < v[j - 1]; --j) std::swap(v[j], v[j - 1]);
    for (int skip = 0; skip < 4; ++skip) {
      std::uint32_t key = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) key = key << 5 | std::uint32_t(v[i]);
      keys[key_count++] = key << 5 | std::uint32_t(v[skip]);
    }
  });
  std::sort(keys, keys + key_count);
  rest.clear();
  if (opposite) opposite->clear();
  // The rest is bounded by the stars' inner triangles and the face triangles they do not use.
  for (int i = 0, j = 0; i < key_count; i = j) {
    const std::uint32_t triple = keys[i] >> 5;
    for (j = i + 1; j < key_count && keys[j] >> 5 == triple;) ++j;
    if (j - i != 1) continue;
    const std::array<int, 3> tri{int(triple >> 10), int((triple >> 5) & 31), int(triple & 31)};
    bool on_cube_face = false;
    for (int f = 0; f < 6 && !on_cube_face; ++f) {
      int on = 0;
      for (int v : tri) {
        const auto& vx = b.result().vertices[v];
        on += vx.kind == VertexKind::corner ? ((vx.index >> face_axis(f)) & 1) == face_side(f)
                                            : vx.index == f;
      }
      on_cube_face = on == 3;
    }
    if (!on_cube_face) {
      rest.push_back(tri);
      if (opposite) opposite->push_back(int(keys[i] & 31));
    }
  }
  for (int e = 0; e < 12; ++e) {
    const auto ends = cube_edge(e);
    if (((corners >> ends[0]) & 1) || ((corners >> ends[1]) & 1)) continue;
    for (int g : edge_faces(e)) {
      rest.push_back({ends[0], ends[1], face_vertex[g]});
      if (opposite) opposite->push_back(-1);
    }
  }
}

// Does coning `rest` from corner `apex` give a flat tet: a triangle without the apex on one of the
// apex's faces? Corners and face saddles on a face lie exactly in its plane at the doubles, so
// that tet's exact double sign is 0 and the tiling test rejects the candidate (step 1).
bool corner_cone_is_flat(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                         int apex) {
  for (const auto& t : rest) {
    if (t[0] == apex || t[1] == apex || t[2] == apex) continue;
    for (int axis = 0; axis < 3; ++axis) {
      const int f = 2 * axis + ((apex >> axis) & 1);  // a face of the apex
      bool all_on = true;
      for (int v : t) {
        const Vertex& x = b.vertex(v);
        all_on = all_on &&
                 (x.kind == VertexKind::corner ? ((x.index >> axis) & 1) == face_side(f)
                                               : x.kind == VertexKind::face_saddle && x.index == f);
      }
      if (all_on) return true;
    }
  }
  return false;
}

namespace {

// The exact sign of (p, q, r, s) at the double positions, as add_tet and the tiling test take it.
int double_orientation(const DecompositionBuilder& b, int p, int q, int r, int s) {
  const Point3 &a = b.position(p), &c = b.position(q), &d = b.position(r), &e = b.position(s);
  const double v = signed_volume6(a, c, d, e);
  return std::abs(v) > 1e-14 ? (v > 0 ? 1 : -1) : orient3d_sign(a, c, d, e);
}

}  // namespace

void star_sides(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                const std::vector<int>& opposite, std::vector<signed char>& sides) {
  sides.assign(rest.size(), 0);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const auto& t = rest[i];
    if (opposite[i] >= 0)
      sides[i] = static_cast<signed char>(double_orientation(b, opposite[i], t[0], t[1], t[2]));
  }
}

bool cone_sides_may_tile(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                         const std::vector<int>& opposite, const std::vector<signed char>& sides,
                         int apex, std::vector<signed char>& cone_signs) {
  cone_signs.assign(rest.size(), 0);
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const auto& t = rest[i];
    if (t[0] == apex || t[1] == apex || t[2] == apex) continue;
    const int sa = double_orientation(b, apex, t[0], t[1], t[2]);
    // sides[i] == 0: the star tet is flat, which the tiling test rejects too.
    if (opposite[i] >= 0 && (sa == 0 || sides[i] == 0 || sa == sides[i])) return false;
    cone_signs[i] = static_cast<signed char>(sa);
  }
  return true;
}

bool cone_sides_may_tile(const DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                         const std::vector<int>& opposite, int apex) {
  std::vector<signed char> sides, cone_signs;
  star_sides(b, rest, opposite, sides);
  return cone_sides_may_tile(b, rest, opposite, sides, apex, cone_signs);
}

void cone_rest(DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest, int apex) {
  for (const auto& t : rest)
    if (t[0] != apex && t[1] != apex && t[2] != apex) b.add_tet(apex, t[0], t[1], t[2]);
}

void cone_rest_with_signs(DecompositionBuilder& b, const std::vector<std::array<int, 3>>& rest,
                          int apex, const std::vector<signed char>& cone_signs) {
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const auto& t = rest[i];
    if (t[0] != apex && t[1] != apex && t[2] != apex)
      b.add_tet_with_sign(apex, t[0], t[1], t[2], cone_signs[i]);
  }
}

namespace {

// The 14 triangulations of a hexagon with vertices 0..5 in cyclic order, in a fixed order.
std::vector<std::vector<std::array<int, 3>>> triangulate_polygon(const std::vector<int>& poly) {
  if (poly.size() == 3) return {{{poly[0], poly[1], poly[2]}}};
  std::vector<std::vector<std::array<int, 3>>> out;
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {  // the triangle on edge (first, last)
    const std::vector<int> left(poly.begin(), poly.begin() + k + 1),
        right(poly.begin() + k, poly.end());
    const auto L = left.size() >= 3 ? triangulate_polygon(left)
                                    : std::vector<std::vector<std::array<int, 3>>>{{}};
    const auto R = right.size() >= 3 ? triangulate_polygon(right)
                                     : std::vector<std::vector<std::array<int, 3>>>{{}};
    for (const auto& l : L) {
      for (const auto& r : R) {
        auto t = l;
        t.insert(t.end(), r.begin(), r.end());
        t.push_back({poly.front(), poly[k], poly.back()});
        out.push_back(t);
      }
    }
  }
  return out;
}

const std::vector<std::vector<std::array<int, 3>>>& hexagon_triangulations() {
  static const auto all = triangulate_polygon({0, 1, 2, 3, 4, 5});
  return all;
}

// The link of corner c in any decomposition obeying the face rule, as a hexagon: its three edge
// neighbours alternating with the saddles of its three faces.
std::array<int, 6> corner_link(const DecompositionBuilder& b, int c) {
  const auto f = corner_faces(c);  // f[axis]: c's face of that axis
  return {c ^ 1, b.face_saddle(f[2]), c ^ 2, b.face_saddle(f[0]), c ^ 4, b.face_saddle(f[1])};
}

// Two opposite corners c and 7-c, each coned over a triangulation of its link hexagon (so each
// keeps exactly the diamond's neighbours), and the rest of the cube coned from `apex`.
void add_corner_pair_and_cone(DecompositionBuilder& b, int c, int link0, int link1, int apex) {
  std::array<std::array<int, 3>, 8> tris;  // 4 triangles per hexagon triangulation
  int tri_count = 0;
  const int corners[2] = {c, 7 - c}, links[2] = {link0, link1};
  for (int i = 0; i < 2; ++i) {
    const auto h = corner_link(b, corners[i]);
    for (const auto& t : hexagon_triangulations()[links[i]]) {
      b.add_tet(corners[i], h[t[0]], h[t[1]], h[t[2]]);
      std::array<int, 3>& tri = tris[tri_count++];
      tri = {h[t[0]], h[t[1]], h[t[2]]};
      std::sort(tri.begin(), tri.end());
    }
  }
  sort_triangles(tris.data(), tri_count);
  for (int i = 0, j = 0; i < tri_count; i = j) {
    const std::array<int, 3>& tri = tris[i];
    for (j = i + 1; j < tri_count && tris[j] == tri;) ++j;
    if (j - i == 1 && tri[0] != apex && tri[1] != apex && tri[2] != apex)
      b.add_tet(apex, tri[0], tri[1], tri[2]);
  }
  for (int e = 0; e < 12; ++e) {
    const auto ends = cube_edge(e);
    if (ends[0] == c || ends[1] == c || ends[0] == 7 - c || ends[1] == 7 - c) continue;
    for (int g : edge_faces(e)) {
      const int sg = b.face_saddle(g);
      if (ends[0] != apex && ends[1] != apex && sg != apex) b.add_tet(apex, ends[0], ends[1], sg);
    }
  }
}

}  // namespace

namespace {

// The diamond's 24 tets as add_diamond lists them: the 8 corner tets, the 12 edge tets, then the
// octahedron's four tets around the diagonal of `axis`; face_vertex[f] is face f's saddle.
template <class Emit>
void for_each_diamond_tet(int axis, const int (&face_vertex)[6], Emit&& emit) {
  for (int k = 0; k < 8; ++k) {
    const auto f = corner_faces(k);
    emit(k, face_vertex[f[0]], face_vertex[f[1]], face_vertex[f[2]]);
  }
  for (int e = 0; e < 12; ++e) {
    const auto c = cube_edge(e);
    const auto f = edge_faces(e);
    emit(c[0], c[1], face_vertex[f[0]], face_vertex[f[1]]);
  }
  const auto e = equator(axis);
  for (int i = 0; i < 4; ++i)
    emit(face_vertex[2 * axis], face_vertex[2 * axis + 1], face_vertex[e[i]],
         face_vertex[e[(i + 1) % 4]]);
}

// The sign of each listed tet with every face saddle at its face centre, where the diamond tiles
// (the coordinates are 0, 1/2 and 1, so the double determinants are exact; none is 0).
using DiamondSigns = std::array<std::array<signed char, 24>, 3>;
const DiamondSigns& diamond_reference_signs() {
  static const DiamondSigns signs = [] {
    DiamondSigns out{};
    const int face_vertex[6] = {8, 9, 10, 11, 12, 13};
    auto at = [](int v) { return v < 8 ? corner_position(v) : face_point(v - 8, 0.5, 0.5); };
    for (int axis = 0; axis < 3; ++axis) {
      int t = 0;
      for_each_diamond_tet(axis, face_vertex, [&](int p, int q, int r, int u) {
        const double v = signed_volume6(at(p), at(q), at(r), at(u));
        out[axis][t++] = static_cast<signed char>(v > 0 ? 1 : v < 0 ? -1 : 0);
      });
    }
    return out;
  }();
  return signs;
}

void face_vertices(const DecompositionBuilder& b, int (&face_vertex)[6]) {
  for (int f = 0; f < 6; ++f) face_vertex[f] = b.face_saddle(f);
}

}  // namespace

int diamond_reference_match(const DecompositionBuilder& b, int axis) {
  // Reference: every face saddle at its face centre, where the diamond tiles.
  int face_vertex[6];
  face_vertices(b, face_vertex);
  std::array<int, 4> tets[24];
  int n = 0;
  for_each_diamond_tet(axis, face_vertex, [&](int p, int q, int r, int u) {
    tets[n++] = {p, q, r, u};
  });
  const auto& ref = diamond_reference_signs()[axis];
  int match = 1;
  // The octahedron's tets (which can fail) first, then the corner and edge tets.
  for (int k = 0; k < 24; ++k) {
    const int t = (k + 20) % 24;
    // Positions in the unit cube: above 1e-14 the double sign is the exact one (add_tet).
    const double v = signed_volume6(b.position(tets[t][0]), b.position(tets[t][1]),
                                    b.position(tets[t][2]), b.position(tets[t][3]));
    if (!(std::abs(v) > 1e-14) || ref[t] == 0) {
      match = 0;
    } else if ((v > 0) != (ref[t] > 0)) {
      return -1;
    }
  }
  return match;
}

void add_diamond(DecompositionBuilder& b, int axis) {
  int face_vertex[6];
  face_vertices(b, face_vertex);
  for_each_diamond_tet(axis, face_vertex,
                       [&](int p, int q, int r, int u) { b.add_tet(p, q, r, u); });
}

// Every tet's exact double sign is then its reference sign, which add_tet would compute.
void add_diamond_with_reference_signs(DecompositionBuilder& b, int axis) {
  int face_vertex[6];
  face_vertices(b, face_vertex);
  const auto& ref = diamond_reference_signs()[axis];
  int t = 0;
  for_each_diamond_tet(axis, face_vertex, [&](int p, int q, int r, int u) {
    b.add_tet_with_sign(p, q, r, u, ref[t++]);
  });
}

void tptd_case_iv_diamond(const CellSaddles& s, DecompositionBuilder& b) {
  int order[6];
  faces_by_saddle_value(b.cell(), s, order);
  Decomposition& out = b.result();
  int axes[3], n = 0;
  for (int a = 0; a < 3; ++a)
    if (!diagonal_joins_extremes(order, a)) axes[n++] = a;
  for (int a = 0; a < 3; ++a)
    if (diagonal_joins_extremes(order, a)) axes[n++] = a;
  for (int a : axes) {
    const int match = diamond_reference_match(b, a);
    if (match < 0) continue;  // certainly does not tile
    out.tets.clear();
    if (match > 0)
      add_diamond_with_reference_signs(b, a);
    else
      add_diamond(b, a);
    // match > 0: the oriented tets are the reference's, which tile; only the exact signs remain.
    if (match > 0 ? tets_positive_at_exact_positions(out, *b.exact_positions())
                  : tets_tile_cube(out, b.exact_positions())) {
      out.decisions.diamond_axis = a;
      return;
    }
  }

  out.tets.clear();
  add_diamond(b, axes[0]);
  const ThresholdTopology reference = b.threshold_topology();
  out.decisions.fallback = true;
  for (int r : {2, 3, 1, 4, 0, 5}) {
    out.tets.clear();
    b.cone_from_face_saddle(order[r]);
    if (b.threshold_topology_equals(reference)) {  // a face-apex cone always tiles
      out.decisions.apex_face = order[r];
      out.decisions.fallback_matches_reference = true;
      return;
    }
  }
  // Corner sets by increasing size, then in numeric order (with the empty set and a face-saddle
  // apex this repeats the plain cones above, harmlessly).
  static const std::vector<unsigned> corner_sets = [] {
    std::vector<unsigned> sets;
    for (int size = 0; size <= 8; ++size)
      for (unsigned set = 0; set < 256; ++set)
        if (__builtin_popcount(set) == size) sets.push_back(set);
    return sets;
  }();
  // tets_tile_cube(out, exact), with each exact orientation computed once for all candidates.
  ExactOrientationMemo exact_signs(*b.exact_positions());
  auto tiles = [&] { return tets_tile_cube(out, nullptr) && exact_signs.all_positive(out.tets); };
  std::vector<std::array<int, 4>> star_tets;
  std::vector<std::array<int, 3>> rest;
  std::vector<int> opposite;
  std::vector<signed char> sides, cone_signs;
  rest.reserve(4 * 20 + 24);
  opposite.reserve(4 * 20 + 24);
  for (unsigned set : corner_sets) {
    out.tets.clear();
    add_corner_stars(b, set, rest, &opposite);
    star_sides(b, rest, opposite, sides);
    star_tets = out.tets;
    // Apexes: the face saddles in rank order, then the corners outside the set.
    for (int r = 0; r < 14; ++r) {
      static constexpr int kRankOrder[6] = {2, 3, 1, 4, 0, 5};
      const int apex = r < 6 ? b.face_saddle(order[kRankOrder[r]]) : r - 6;
      if (r >= 6 && ((set >> apex) & 1)) continue;
      if (r >= 6 && corner_cone_is_flat(b, rest, apex)) continue;  // would not tile
      if (!cone_sides_may_tile(b, rest, opposite, sides, apex, cone_signs))
        continue;  // would not tile
      out.tets = star_tets;
      cone_rest_with_signs(b, rest, apex, cone_signs);
      // Both tests are exact and free of side effects; the topology, which rejects most of the
      // candidates left, first.
      if (b.threshold_topology_equals(reference) && tiles()) {
        out.decisions.apex_face = r < 6 ? order[kRankOrder[r]] : -1;
        out.decisions.fallback_matches_reference = true;
        return;
      }
    }
  }
  // Two opposite corners with any triangulation of their links (the diamond's own is one of the
  // 14).
  const int link_count = int(hexagon_triangulations().size());
  for (int c = 0; c < 4; ++c) {
    for (int l0 = 0; l0 < link_count; ++l0) {
      for (int l1 = 0; l1 < link_count; ++l1) {
        for (int r = 0; r < 14; ++r) {
          static constexpr int kRankOrder[6] = {2, 3, 1, 4, 0, 5};
          const int apex = r < 6 ? b.face_saddle(order[kRankOrder[r]]) : r - 6;
          if (apex == c || apex == 7 - c) continue;
          out.tets.clear();
          add_corner_pair_and_cone(b, c, l0, l1, apex);
          if (tiles() && b.threshold_topology_equals(reference)) {
            out.decisions.apex_face = r < 6 ? order[kRankOrder[r]] : -1;
            out.decisions.fallback_matches_reference = true;
            return;
          }
        }
      }
    }
  }
  for (int a = 0; a < 3; ++a) {
    for (unsigned mask = 0; mask < 16; ++mask) {
      TwoApexPlan p;
      p.small_face = 2 * a;
      p.apex_small = b.face_saddle(2 * a);
      p.apex_big = b.face_saddle(2 * a + 1);
      p.small_collapsed = p.big_collapsed = true;
      p.free_mask = mask;
      out.tets.clear();
      build_two_apex_prisms(p, b);
      if (tiles() && b.threshold_topology_equals(reference)) {
        out.decisions.small_pyramid_face = 2 * a;
        out.decisions.big_pyramid_face = 2 * a + 1;
        out.decisions.fallback_matches_reference = true;
        return;
      }
    }
  }
  // No alternative matched: the case (ii) cone from the median face saddle (always tiles).
  out.tets.clear();
  out.decisions.apex_face = order[2];
  b.cone_from_face_saddle(order[2]);
}

}  // namespace tptd::detail
