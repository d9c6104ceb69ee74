// Method C: the Marching Cubes 33 machinery, exact, independent of method M (it never looks at a
// body saddle or at a decomposition).
//
//  1. Corner signs at w, and the exact FACE TEST on every ambiguous face (asymptotic decider: the
//     two positive corners of a face diagonal are joined on the face iff the face saddle value
//     is > w). They give the boundary regions of U+ and U- on the cube's surface (P and N of them)
//     (and, with 3., the MC33 configuration's name: mc33_configuration.cpp).
//  2. The exact INTERIOR TEST, generalised from the cross-section test of Chernyaev (1995) and
//     Lopes & Brodlie (2003): the cross-sections z = t are bilinear functions of (x, y) whose
//     corner values run linearly along the four vertical edges. Between consecutive events (an
//     edge value crossing w, a root of the cross-section face test
//     q(t) = A D - B C) the positive set of the cross-section has a constant structure; linking
//     the components of consecutive pieces that share a positive edge gives the components of
//     U+ (and U-) and the corner partitions. Everything is a sign of a rational (no root is ever
//     computed: the sign sequence of the quadratic q on an interval follows from q at its end
//     points and at its vertex).
//  3. Betti numbers: b0 from 2; b2 = 0; with the MC33 catalogue (every isosurface component in a
//     cell is a disk or a tunnel/annulus), b1(U-) = P - b0(U+) and b1(U+) = N - b0(U-): each
//     tube of U+ joins two positive boundary regions and puts a loop into U-.
#include <algorithm>
#include <map>
#include <string>

#include "cube_faces.h"
#include "exact_number.h"
#include "tptd/verify/topology.h"
#include "union_find.h"

namespace tptd::verify {
namespace {

using detail::face_cycle;
using detail::IA;
using detail::Q;
using detail::sign_of;
using detail::UnionFind;

struct Undecided {
  std::string why;
};

template <class FT>
struct Slab {
  std::array<double, 8> v;
  FT w;
  // Edge e (0..3) runs from corner e (z=0) to corner e+4 (z=1); square position (e&1, e>>1).
  FT val(int e, const FT& t) const { return FT(v[e]) + (FT(v[e + 4]) - FT(v[e])) * t - w; }
  FT q(const FT& t) const { return val(0, t) * val(3, t) - val(1, t) * val(2, t); }
  // q(t) = qa t^2 + qb t + qc
  void q_coeffs(FT& qa, FT& qb, FT& qc) const {
    auto lin = [&](int e, FT& c0, FT& c1) {
      c0 = FT(v[e]) - w;
      c1 = FT(v[e + 4]) - FT(v[e]);
    };
    FT a0, a1, b0, b1, c0, c1, d0, d1;
    lin(0, a0, a1);
    lin(1, b0, b1);
    lin(2, c0, c1);
    lin(3, d0, d1);
    qa = a1 * d1 - b1 * c1;
    qb = a0 * d1 + a1 * d0 - b0 * c1 - b1 * c0;
    qc = a0 * d0 - b0 * c0;
  }
  // Sign of q just right (dir=+1) or left (dir=-1) of t.
  int q_sign_near(const FT& t, int dir) const {
    FT qa, qb, qc;
    q_coeffs(qa, qb, qc);
    const int s0 = sign_of(qa * t * t + qb * t + qc);
    if (s0) return s0;
    const int s1 = sign_of(FT(2) * qa * t + qb);
    if (s1) return s1 * dir;
    return sign_of(qa);  // second derivative: even
  }
};

// The positive / negative components of one cross-section: label per edge (square corner).
struct SliceStructure {
  std::array<int, 4> sign;   // +1 / -1 per edge
  std::array<int, 4> label;  // component label (equal labels: one component)
};

SliceStructure slice_structure(const std::array<int, 4>& s, int qsign) {
  SliceStructure r;
  r.sign = s;
  UnionFind uf(4);
  // square sides: 0-1, 1-3, 3-2, 2-0
  const int sides[4][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}};
  for (auto& sd : sides)
    if (s[sd[0]] == s[sd[1]]) uf.unite(sd[0], sd[1]);
  const bool ambiguous = s[0] == s[3] && s[1] == s[2] && s[0] != s[1];
  if (ambiguous) {
    // q > 0: diagonal {0,3} of the positive... q = A D - B C; if A, D > 0 the positive diagonal
    // {0,3} is joined iff q > 0; if B, C > 0 the positive diagonal {1,2} is joined iff q < 0.
    // The other diagonal (negative) is joined exactly when the positive one is not.
    // Either way {0,3} is the joined diagonal exactly when q > 0.
    const bool join03 = qsign > 0;
    if (join03)
      uf.unite(0, 3);
    else
      uf.unite(1, 2);
  }
  for (int e = 0; e < 4; ++e) r.label[e] = int(uf.find(e));
  return r;
}

template <class FT>
struct McResult {
  std::array<int, 8> plus_class{}, minus_class{};  // union-find class per corner, -1 if not in set
  int plus_components = 0, minus_components = 0;
};

template <class FT>
McResult<FT> interior(const std::array<double, 8>& v, const FT& w) {
  Slab<FT> sl{v, w};
  // Breakpoints: edge roots strictly inside (0,1).
  std::vector<FT> bp;
  for (int e = 0; e < 4; ++e) {
    const FT lo = FT(v[e]) - w, hi = FT(v[e + 4]) - w;
    const int s0 = sign_of(lo), s1 = sign_of(hi);
    if (s0 != s1) bp.push_back(lo / (lo - hi));
  }
  std::vector<int> order(bp.size());
  for (size_t i = 0; i < bp.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return a != b && sign_of(bp[a] - bp[b]) < 0; });
  std::vector<FT> pts{FT(0)};
  for (int i : order)
    if (pts.size() == 1 || sign_of(bp[i] - pts.back()) != 0) pts.push_back(bp[i]);
  pts.push_back(FT(1));
  // Pieces: (edge signs, q sign) in order of t.
  std::vector<SliceStructure> pieces;
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const FT mid = (pts[i] + pts[i + 1]) / FT(2);
    std::array<int, 4> s;
    for (int e = 0; e < 4; ++e) s[e] = sign_of(sl.val(e, mid));
    const bool ambiguous = s[0] == s[3] && s[1] == s[2] && s[0] != s[1];
    if (!ambiguous) {
      pieces.push_back(slice_structure(s, 0));
      continue;
    }
    FT qa, qb, qc;
    sl.q_coeffs(qa, qb, qc);
    const int s1 = sl.q_sign_near(pts[i], +1), s2 = sl.q_sign_near(pts[i + 1], -1);
    std::vector<int> seq{s1};
    if (s1 != s2) {
      seq.push_back(s2);
    } else if (sign_of(qa) != 0) {
      const FT tv = -qb / (FT(2) * qa);
      if (sign_of(tv - pts[i]) > 0 && sign_of(pts[i + 1] - tv) > 0) {
        const int sv = sign_of(qa * tv * tv + qb * tv + qc);
        if (sv == 0)
          throw Undecided{"cross-section face test has a double root (critical isovalue)"};
        if (sv != s1) {
          seq.push_back(sv);
          seq.push_back(s1);
        }
      }
    }
    for (int qs : seq) pieces.push_back(slice_structure(s, qs));
  }
  // Union-find over (piece, component) for each sign.
  McResult<FT> r;
  for (int sign : {+1, -1}) {
    UnionFind uf;
    std::vector<std::array<int, 4>> node(pieces.size());
    for (size_t p = 0; p < pieces.size(); ++p) {
      std::map<int, int> by_label;
      for (int e = 0; e < 4; ++e) {
        node[p][e] = -1;
        if (pieces[p].sign[e] != sign) continue;
        auto it = by_label.find(pieces[p].label[e]);
        if (it == by_label.end()) it = by_label.emplace(pieces[p].label[e], int(uf.add())).first;
        node[p][e] = it->second;
      }
      if (p > 0)
        for (int e = 0; e < 4; ++e)
          if (node[p][e] >= 0 && node[p - 1][e] >= 0) uf.unite(node[p][e], node[p - 1][e]);
    }
    auto& cls = sign > 0 ? r.plus_class : r.minus_class;
    cls.fill(-1);
    for (int e = 0; e < 4; ++e) {
      if (node.front()[e] >= 0) cls[e] = int(uf.find(node.front()[e]));
      if (node.back()[e] >= 0) cls[e + 4] = int(uf.find(node.back()[e]));
    }
    (sign > 0 ? r.plus_components : r.minus_components) = int(uf.count());
  }
  return r;
}

CornerPartition canonical(const std::array<int, 8>& cls) {
  CornerPartition p{-1, -1, -1, -1, -1, -1, -1, -1};
  for (int k = 0; k < 8; ++k) {
    if (cls[k] < 0) continue;
    for (int j = 0; j <= k; ++j)
      if (cls[j] == cls[k]) {
        p[k] = std::int8_t(j);
        break;
      }
  }
  return p;
}

// Boundary regions from corner signs and the exact face tests.
int boundary_regions(const ExactAnalysis& a, int j, int sign) {
  UnionFind uf(8);
  auto up = [&](int k) { return a.corner_level[k] >= j ? 1 : -1; };
  for (int f = 0; f < 6; ++f) {
    const auto c = face_cycle(f);
    for (int i = 0; i < 4; ++i) {
      const int x = c[i], y = c[(i + 1) % 4];
      if (up(x) == sign && up(y) == sign) uf.unite(x, y);
    }
    const bool ambiguous = up(c[0]) == up(c[2]) && up(c[1]) == up(c[3]) && up(c[0]) != up(c[1]);
    if (ambiguous) {
      // Face test: the positive diagonal is joined on the face iff the face saddle value is > w;
      // otherwise the negative one is.
      const bool pos_joined = a.face[f].level >= j;
      const int pos = up(c[0]) > 0 ? 0 : 1;
      if (sign > 0 && pos_joined) uf.unite(c[pos], c[pos + 2]);
      if (sign < 0 && !pos_joined) uf.unite(c[1 - pos], c[1 - pos + 2]);
    }
  }
  int n = 0;
  for (int k = 0; k < 8; ++k)
    if (up(k) == sign && int(uf.find(k)) == k) ++n;
  return n;
}

template <class FT>
Topology classify(const ExactAnalysis& a, const Cell& cell, int j, const FT& w) {
  const McResult<FT> r = interior<FT>(cell.values, w);
  Topology t;
  const int P = boundary_regions(a, j, +1), N = boundary_regions(a, j, -1);
  t.plus.betti.b0 = r.plus_components;
  t.minus.betti.b0 = r.minus_components;
  t.plus.betti.b1 = N - r.minus_components;
  t.minus.betti.b1 = P - r.plus_components;
  t.plus.corners = canonical(r.plus_class);
  t.minus.corners = canonical(r.minus_class);
  t.surface = surface_from(t.plus, t.minus);
  if (t.plus.betti.b1 < 0 || t.minus.betti.b1 < 0) {
    t.plus.decided = t.minus.decided = false;
    t.reason = "method C inconsistent: more components than boundary regions";
  }
  return t;
}

std::vector<Topology> topology_of_every_interval(const ExactAnalysis& a, const Cell& cell) {
  const detail::FenvGuard fenv_guard;
  std::vector<Topology> rows(a.level_count + 1);
  for (int j = 0; j <= a.level_count; ++j) {
    try {
      if (a.isovalue_text[j].empty()) {
        try {
          CGAL::Protect_FPU_rounding<true> protect;
          rows[j] = classify<IA>(a, cell, j, IA(a.isovalue[j]));
          continue;
        } catch (const CGAL::Uncertain_conversion_exception&) {
        }
        rows[j] = classify<Q>(a, cell, j, Q(a.isovalue[j]));
      } else {
        rows[j] = classify<Q>(a, cell, j, Q(a.isovalue_text[j]));
      }
    } catch (const Undecided& u) {
      rows[j] = Topology{};
      rows[j].plus.decided = rows[j].minus.decided = false;
      rows[j].reason = u.why;
    }
  }
  return rows;
}

}  // namespace

std::vector<Topology> mc33_topology(const ExactAnalysis& a) {
  Cell cell;
  cell.values = a.corner_values;
  return topology_of_every_interval(a, cell);
}

}  // namespace tptd::verify
