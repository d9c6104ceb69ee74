#include "two_apex_prisms.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "exact_predicates.h"
#include "tptd/cube.h"

namespace tptd::detail {

namespace {

// p_a1[c] for each corner c on the plan's face f: the quad of the lateral edge at c takes the
// diagonal p-A1 (else q-A0).
void quad_diagonals(const TwoApexPlan& p, bool (&p_a1)[8]) {
  const int f = p.small_face, a = face_axis(f);
  int k = 0;
  for (int c = 0; c < 8; ++c) {
    p_a1[c] = false;
    if (((c >> a) & 1) != face_side(f)) continue;
    const int q = c ^ (1 << a);
    if (c == p.small_corner) {
      p_a1[c] = false;
    } else if (q == p.big_corner) {
      p_a1[c] = true;
    } else {
      p_a1[c] = (p.free_mask >> k) & 1;
    }
    ++k;
  }
}

// The prism tets of the plan (everything but the pyramids), in the order they are added, as
// listed before orientation: emit(a, b, c, d, quad) with quad the corner on f whose quad diagonal
// the tet depends on, or -1.
template <class Emit>
void for_each_prism_tet(const TwoApexPlan& p, const DecompositionBuilder& b, const bool (&p_a1)[8],
                        Emit&& emit) {
  const int f = p.small_face, a = face_axis(f);
  const int A0 = p.apex_small, A1 = p.apex_big;
  for (int g = 0; g < 6; ++g) {
    if (face_axis(g) == a) continue;
    const int sg = b.face_saddle(g);
    int on_f[2], on_fb[2], nf = 0, nfb = 0;
    for (int c : face_corners_cyclic(g)) {
      if (((c >> a) & 1) == face_side(f))
        on_f[nf++] = c;
      else
        on_fb[nfb++] = c;
    }
    emit(sg, on_f[0], on_f[1], A0, -1);
    emit(sg, on_fb[0], on_fb[1], A1, -1);
    for (int c : on_f) {
      const int q = c ^ (1 << a);
      if (p_a1[c]) {
        emit(sg, c, q, A1, c);
        emit(sg, c, A1, A0, c);
      } else {
        emit(sg, c, q, A0, c);
        emit(sg, q, A1, A0, c);
      }
    }
  }
}

// Where the plan's vertices sit in the reference configuration in which every quad combination
// tiles: face saddles at their face centres, A0 (A1) a quarter of the way from the cube centre
// to f (f') unless it is a face saddle.
Point3 reference_position(const TwoApexPlan& p, const DecompositionBuilder& b, int v) {
  const Vertex& x = b.vertex(v);
  if (x.kind == VertexKind::corner) return x.position;
  Point3 r{0.5, 0.5, 0.5};
  const int towards = x.kind == VertexKind::face_saddle ? x.index
                      : v == p.apex_small               ? p.small_face
                                                        : opposite_face(p.small_face);
  r[face_axis(towards)] = face_side(towards) ? (x.kind == VertexKind::face_saddle ? 1 : 0.75)
                                             : (x.kind == VertexKind::face_saddle ? 0 : 0.25);
  return r;
}

// The status of a part (the fixed tets, or one quad's tets for one diagonal): all certainly
// oriented as in the reference, some certainly not, or neither.
enum Part : unsigned char { kPartCertain = 0, kPartUnsure = 1, kPartRejected = 2 };

struct TwoApexParts {
  unsigned char fixed = kPartCertain;
  unsigned char quad[8][2] = {};
};

TwoApexParts two_apex_parts(const TwoApexPlan& p, const DecompositionBuilder& b) {
  Point3 ref[32];
  const int n = int(b.vertex_count());
  for (int v = 0; v < n && v < 32; ++v) ref[v] = reference_position(p, b, v);
  TwoApexParts parts;
  for (int option = 0; option < 2; ++option) {
    bool p_a1[8];
    for (bool& x : p_a1) x = option == 1;
    for_each_prism_tet(p, b, p_a1, [&](int s, int c, int d, int e, int quad) {
      if (quad < 0 && option == 1) return;  // the fixed tets once
      unsigned char& part = quad < 0 ? parts.fixed : parts.quad[quad][option];
      const int m = reference_orientation_match(b.position(s), b.position(c), b.position(d),
                                                b.position(e), ref[s], ref[c], ref[d], ref[e]);
      part = std::max<unsigned char>(part, m > 0   ? kPartCertain
                                           : m < 0 ? kPartRejected
                                                   : kPartUnsure);
    });
  }
  return parts;
}

// The worst status of the parts of mask m.
unsigned char mask_status(const TwoApexParts& parts, TwoApexPlan p, unsigned m) {
  p.free_mask = m;
  bool p_a1[8];
  quad_diagonals(p, p_a1);
  const int a = face_axis(p.small_face);
  unsigned char status = parts.fixed;
  for (int c = 0; c < 8; ++c)
    if (((c >> a) & 1) == face_side(p.small_face))
      status = std::max(status, parts.quad[c][p_a1[c]]);
  return status;
}

}  // namespace

int reference_orientation_match(const Point3& a, const Point3& b, const Point3& c, const Point3& d,
                                const Point3& ra, const Point3& rb, const Point3& rc,
                                const Point3& rd) {
  // Positions in the unit cube: above 1e-14 the double sign is the exact one (add_tet).
  const double v = signed_volume6(a, b, c, d);
  if (!(std::abs(v) > 1e-14)) return 0;
  const double r = signed_volume6(ra, rb, rc, rd);
  if (r == 0) return 0;
  return (v > 0) == (r > 0) ? 1 : -1;
}

void build_two_apex_prisms(const TwoApexPlan& p, DecompositionBuilder& b) {
  const int f = p.small_face, fb = opposite_face(f);
  if (!p.small_collapsed) b.cone_over_face(p.apex_small, f);
  if (!p.big_collapsed) b.cone_over_face(p.apex_big, fb);
  bool p_a1[8];
  quad_diagonals(p, p_a1);
  for_each_prism_tet(p, b, p_a1, [&](int s, int c, int d, int e, int) { b.add_tet(s, c, d, e); });
}

unsigned two_apex_masks_that_may_tile(const TwoApexPlan& p, const DecompositionBuilder& b) {
  const TwoApexParts parts = two_apex_parts(p, b);
  unsigned masks = 0;
  for (unsigned m = 0; m < 16; ++m)
    masks |= unsigned(mask_status(parts, p, m) != kPartRejected) << m;
  return masks;
}

int build_first_tiling_two_apex_prisms(TwoApexPlan p, DecompositionBuilder& b) {
  const TwoApexParts parts = two_apex_parts(p, b);
  for (unsigned m = 0; m < 16; ++m) {
    const unsigned char status = mask_status(parts, p, m);
    if (status == kPartRejected) continue;
    p.free_mask = m;
    b.result().tets.clear();
    build_two_apex_prisms(p, b);
    if (status == kPartCertain ? tets_positive_at_exact_positions(b.result(), *b.exact_positions())
                               : tets_tile_cube(b.result(), b.exact_positions()))
      return int(m);
  }
  return -1;
}

namespace {

// A triangle as a sorted key of three vertex numbers (< 2^16 each) and the parity of the
// permutation that sorts it.
std::pair<std::uint64_t, int> oriented_key(int a, int b, int c) {
  int parity = 0;
  if (a > b) std::swap(a, b), parity ^= 1;
  if (b > c) std::swap(b, c), parity ^= 1;
  if (a > b) std::swap(a, b), parity ^= 1;
  return {(std::uint64_t(a) << 32) | (std::uint64_t(b) << 16) | std::uint64_t(c), parity};
}

std::uint64_t key_of(int a, int b, int c) {
  return oriented_key(a, b, c).first;
}

}  // namespace

namespace {

// Step 2 of tets_tile_cube for at most 32 vertices and 128 tets: the same conditions, checked in
// an open-addressing table on the stack instead of sorted vectors.
template <int kLogSlots>
bool boundary_is_face_rule_small(const Decomposition& d, const std::array<int, 6>& face_vertex) {
  // 2^kLogSlots > 4 tets + 24 triangles: the table never fills (the callers choose the size).
  constexpr int kSlots = 1 << kLogSlots;
  // Per slot: key + 1 (bits 0-14 hold a << 10 | b << 5 | c, sorted; 0 = empty), count (bits
  // 16-17, saturating at 3), parity of the first occurrence (bit 18), prescribed (bit 19).
  std::uint32_t slot[kSlots] = {};
  auto find = [&](std::uint32_t key) -> std::uint32_t& {
    std::uint32_t i = (key * 2654435761u) >> (32 - kLogSlots);
    while (slot[i] != 0 && (slot[i] & 0xffff) != key + 1) i = (i + 1) & (kSlots - 1);
    if (slot[i] == 0) slot[i] = key + 1;
    return slot[i];
  };
  auto packed = [](int a, int b, int c, int* parity) {
    *parity = 0;
    if (a > b) std::swap(a, b), *parity ^= 1;
    if (b > c) std::swap(b, c), *parity ^= 1;
    if (a > b) std::swap(a, b), *parity ^= 1;
    return std::uint32_t(a) << 10 | std::uint32_t(b) << 5 | std::uint32_t(c);
  };
  int prescribed = 0, parity = 0;
  auto prescribe = [&](int a, int b, int c) {
    find(packed(a, b, c, &parity)) |= 1u << 19;
    ++prescribed;
  };
  for (int f = 0; f < 6; ++f) {
    const auto q = face_corners_cyclic(f);
    if (face_vertex[f] >= 0) {
      for (int i = 0; i < 4; ++i) prescribe(q[i], q[(i + 1) % 4], face_vertex[f]);
    } else {
      prescribe(q[0], q[1], q[2]);
      prescribe(q[0], q[2], q[3]);
    }
  }
  auto add = [&](int a, int b, int c) {
    std::uint32_t& e = find(packed(a, b, c, &parity));
    const std::uint32_t count = (e >> 16) & 3;
    if (count == 0)
      e |= std::uint32_t(parity) << 18;
    else if (count == 1 && int((e >> 18) & 1) == parity)
      return false;  // same orientation twice
    if (count < 3) e += 1u << 16;
    return true;
  };
  for (const auto& t : d.tets) {
    const int a = t[0], b = t[1], c = t[2], e = t[3];
    if (a == b || a == c || a == e || b == c || b == e || c == e) return false;
    if (!add(b, c, e) || !add(a, e, c) || !add(a, b, e) || !add(a, c, b)) return false;
  }
  int boundary = 0;
  for (std::uint32_t e : slot) {
    if (e == 0) continue;
    const std::uint32_t count = (e >> 16) & 3;
    const bool is_prescribed = (e >> 19) & 1;
    if (count == 1) {
      if (!is_prescribed) return false;
      ++boundary;
    } else if (count == 2) {
      if (is_prescribed) return false;
    } else if (count != 0) {
      return false;
    }
  }
  return boundary == prescribed;
}

}  // namespace

bool tets_positive_at_exact_positions(const Decomposition& d, const ExactVertexPositions& exact) {
  for (const auto& q : d.tets)
    if (exact.orient(q[0], q[1], q[2], q[3]) != 1) return false;
  return true;
}

bool tets_tile_cube(const Decomposition& d, const ExactVertexPositions* exact) {
  const int n = int(d.vertices.size());
  // 1. Every tet positively oriented at the emitted doubles (exact sign; no volume threshold).
  for (const auto& q : d.tets) {
    for (int i : q)
      if (i < 0 || i >= n) return false;
    const Point3 &a = d.vertices[q[0]].position, &b = d.vertices[q[1]].position,
                 &c = d.vertices[q[2]].position, &e = d.vertices[q[3]].position;
    // Positions are in the unit cube: above 1e-14 the double sign is exact
    // (decomposition_builder.cpp).
    const double v = signed_volume6(a, b, c, e);
    if (v < -1e-14 || (v <= 1e-14 && orient3d_sign(a, b, c, e) != 1)) return false;
  }
  // 2. The oriented boundary of the tets is the cube's surface, split by the face rule: every
  //    prescribed face triangle in exactly one tet, every other triangle in exactly two, with
  //    opposite induced orientations. With every tet positive, that makes the tets cover every
  //    point of the cube exactly once (the degree of the map is the winding number of its
  //    boundary, 1 inside): no overlap, no gap, whatever the volumes add up to.
  std::array<int, 6> face_vertex;
  face_vertex.fill(-1);
  for (int i = 0; i < n; ++i)
    if (d.vertices[i].kind == VertexKind::face_saddle) face_vertex[d.vertices[i].index] = i;
  if (n <= 32 && d.tets.size() <= 128) {
    // 256 slots up to 40 tets (at most 184 triangles; the case iv/v constructions), else 1024.
    const bool small = d.tets.size() <= 40;
    if (!(small ? boundary_is_face_rule_small<8>(d, face_vertex)
                : boundary_is_face_rule_small<10>(d, face_vertex)))
      return false;
    return !exact || tets_positive_at_exact_positions(d, *exact);
  }
  std::vector<std::uint64_t> prescribed;
  prescribed.reserve(24);
  for (int f = 0; f < 6; ++f) {
    const auto q = face_corners_cyclic(f);
    if (face_vertex[f] >= 0) {
      for (int i = 0; i < 4; ++i)
        prescribed.push_back(key_of(q[i], q[(i + 1) % 4], face_vertex[f]));
    } else {
      prescribed.push_back(key_of(q[0], q[1], q[2]));
      prescribed.push_back(key_of(q[0], q[2], q[3]));
    }
  }
  std::sort(prescribed.begin(), prescribed.end());
  std::vector<std::pair<std::uint64_t, int>> tris;
  tris.reserve(4 * d.tets.size());
  for (const auto& t : d.tets) {
    const int a = t[0], b = t[1], c = t[2], e = t[3];
    if (a == b || a == c || a == e || b == c || b == e || c == e) return false;
    tris.push_back(oriented_key(b, c, e));
    tris.push_back(oriented_key(a, e, c));
    tris.push_back(oriented_key(a, b, e));
    tris.push_back(oriented_key(a, c, b));
  }
  std::sort(tris.begin(), tris.end());
  std::size_t boundary = 0;
  for (std::size_t i = 0; i < tris.size();) {
    std::size_t j = i;
    while (j < tris.size() && tris[j].first == tris[i].first) ++j;
    const bool is_prescribed =
        std::binary_search(prescribed.begin(), prescribed.end(), tris[i].first);
    if (j - i == 1) {
      if (!is_prescribed) return false;
      ++boundary;
    } else if (j - i == 2) {
      if (is_prescribed || tris[i].second == tris[i + 1].second) return false;
    } else {
      return false;
    }
    i = j;
  }
  if (boundary != prescribed.size()) return false;
  return !exact || tets_positive_at_exact_positions(d, *exact);
}

}  // namespace tptd::detail
