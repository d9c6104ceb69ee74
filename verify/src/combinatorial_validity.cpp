// The combinatorial half of a certificate's validity (the exact orientations and volumes are in
// exact_analysis.cpp): identities, the gluing of triangles, the face rule on the boundary.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "certificate_parts.h"
#include "cube_faces.h"

namespace tptd::verify::detail {
namespace {

using Tri = std::array<int, 3>;
Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}
// +1 if (a,b,c) is an even permutation of its sorted order.
int parity(const Tri& t) {
  int inv = (t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2]);
  return inv % 2 ? -1 : 1;
}

std::uint64_t tri_key(Tri t) {
  t = sorted(t);
  return (std::uint64_t(t[0]) << 42) | (std::uint64_t(t[1]) << 21) | std::uint64_t(t[2]);
}
std::string tri_text(std::uint64_t k) {
  const std::uint64_t mask = (1u << 21) - 1;
  return "(" + std::to_string(k >> 42) + "," + std::to_string((k >> 21) & mask) + "," +
         std::to_string(k & mask) + ")";
}

// The oracle's own STD face rule: ambiguous at w = exact face saddle strictly inside and corners
// alternating in sign at w (exact double comparisons, F >= w is +).
bool std_face_ambiguous(const ExactAnalysis& a, int f, double w, std::string* problem) {
  if (std::isnan(w)) return false;
  const double q0 = a.corner_values[face_corner_at(f, 0, 0)],
               q1 = a.corner_values[face_corner_at(f, 1, 0)],
               q2 = a.corner_values[face_corner_at(f, 1, 1)],
               q3 = a.corner_values[face_corner_at(f, 0, 1)];
  const bool s0 = q0 >= w, s1 = q1 >= w, s2 = q2 >= w, s3 = q3 >= w;
  const bool alternating = s0 == s2 && s1 == s3 && s0 != s1;
  const bool inside = a.face[f].status == FaceStatus::inside;
  // Alternating corners force the bilinear critical point strictly inside: anything else is an
  // inconsistency of the exact analysis itself.
  if (alternating && !inside && problem)
    *problem = "face " + std::to_string(f) +
               ": corners alternate at the isovalue but the exact face saddle is not inside";
  return alternating && inside;
}

}  // namespace

void check_combinatorics(const Decomposition& d, Scheme scheme, const CertifyOptions& opt,
                         const ExactAnalysis& a, Validity& v) {
  const int parity5 = opt.five_fold_parity;
  v.combinatorial = true;
  auto problem = [&](std::string s) {
    v.combinatorial = false;
    v.problems.push_back(std::move(s));
  };
  const int n = int(d.vertices.size());
  // identity -> vertex: corners 0..7, face saddles 0..5, body saddles 0..1; anything else is
  // only checked for duplicates.
  std::array<int, 16> id;
  id.fill(-1);
  std::vector<std::pair<int, int>> others;
  for (int i = 0; i < n; ++i) {
    const Vertex& vx = d.vertices[i];
    const int base = vx.kind == VertexKind::corner        ? 0
                     : vx.kind == VertexKind::face_saddle ? 8
                                                          : 14;
    const int count = vx.kind == VertexKind::corner        ? 8
                      : vx.kind == VertexKind::face_saddle ? 6
                                                           : 2;
    if (vx.index >= 0 && vx.index < count) {
      if (id[base + vx.index] >= 0)
        problem("two vertices with the same identity (vertex " + std::to_string(i) + ")");
      id[base + vx.index] = i;
    } else {
      const std::pair<int, int> key{int(vx.kind), vx.index};
      if (std::find(others.begin(), others.end(), key) != others.end())
        problem("two vertices with the same identity (vertex " + std::to_string(i) + ")");
      others.push_back(key);
    }
  }
  for (int k = 0; k < 8; ++k)
    if (id[k] != k) problem("corner " + std::to_string(k) + " is not vertex " + std::to_string(k));
  if (!v.combinatorial) return;
  std::vector<std::pair<std::uint64_t, int>> tris;  // (sorted triangle, orientation parity)
  tris.reserve(4 * d.tets.size());
  for (const auto& t : d.tets) {
    for (int x : t)
      if (x < 0 || x >= n) {
        problem("tet references a missing vertex");
        return;
      }
    const int a0 = t[0], b = t[1], c = t[2], e = t[3];
    for (Tri f : {Tri{b, c, e}, Tri{a0, e, c}, Tri{a0, b, e}, Tri{a0, c, b}}) {
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
        problem("a tet repeats a vertex");
        return;
      }
      tris.push_back({tri_key(f), parity(f)});
    }
  }
  std::sort(tris.begin(), tris.end());
  // Prescribed boundary triangles.
  std::vector<std::pair<std::uint64_t, int>> prescribed;  // (sorted triangle, face)
  for (int f = 0; f < 6; ++f) {
    const int q0 = face_corner_at(f, 0, 0), q1 = face_corner_at(f, 1, 0),
              q2 = face_corner_at(f, 1, 1), q3 = face_corner_at(f, 0, 1);
    bool split = false;
    if (scheme == Scheme::tptd)
      split = a.face[f].status == FaceStatus::inside ||
              a.face[f].inside_by_ties;  // exact face rule (ties broken by corner number)
    char rule = split ? 's' : 'k';
    if (scheme == Scheme::std_single) {
      std::string inconsistent;
      const bool amb = std_face_ambiguous(a, f, opt.std_isovalue, &inconsistent);
      if (!inconsistent.empty()) problem(inconsistent);
      const bool forced =
          opt.std_forced[f] && (a.face[f].status == FaceStatus::inside || a.face[f].inside_by_ties);
      split = amb || forced;
      rule = amb ? 'a' : forced ? 'f' : 'k';
    }
    bool kuhn = true;  // diagonal q0-q2 (lowest to highest corner)
    // 5-fold: every face diagonal is an edge of the central tet ({1,2,4,7} for parity 0): on the
    // faces x=0, y=0, z=0 that is the non-Kuhn diagonal, on x=1, y=1, z=1 the Kuhn one (and the
    // other way round for parity 1), so that neighbours of opposite parity agree.
    if (scheme == Scheme::five_fold) kuhn = (f % 2 == 1) == (parity5 == 0);
    if (!split && !kuhn) rule = 'o';
    v.face_rule[f] = rule;
    if (split) {
      const int s = id[8 + f];
      if (s < 0) {
        problem("face " + std::to_string(f) +
                " has a face saddle (exact) but the decomposition lacks it");
        continue;
      }
      for (Tri t : {Tri{s, q0, q1}, Tri{s, q1, q2}, Tri{s, q2, q3}, Tri{s, q3, q0}})
        prescribed.push_back({tri_key(t), f});
    } else if (kuhn) {
      prescribed.push_back({tri_key({q0, q1, q2}), f});
      prescribed.push_back({tri_key({q0, q2, q3}), f});
    } else {
      prescribed.push_back({tri_key({q0, q1, q3}), f});
      prescribed.push_back({tri_key({q1, q2, q3}), f});
    }
  }
  std::sort(prescribed.begin(), prescribed.end());
  auto is_prescribed = [&](std::uint64_t k) {
    const auto it = std::lower_bound(prescribed.begin(), prescribed.end(), std::make_pair(k, -1));
    return it != prescribed.end() && it->first == k;
  };
  for (size_t i = 0; i < tris.size();) {
    size_t j = i;
    while (j < tris.size() && tris[j].first == tris[i].first) ++j;
    const std::uint64_t k = tris[i].first;
    if (j - i == 1) {
      if (!is_prescribed(k))
        problem("boundary triangle " + tri_text(k) + " is not prescribed by the face rule" +
                (scheme == Scheme::std_single ? " (STD at the isovalue)" : ""));
    } else if (j - i == 2) {
      if (tris[i].second == tris[i + 1].second)
        problem("an interior triangle is seen twice with the same orientation");
      if (is_prescribed(k)) problem("a prescribed face triangle is interior");
    } else {
      problem("a triangle is shared by " + std::to_string(j - i) + " tets");
    }
    i = j;
  }
  for (const auto& [k, f] : prescribed) {
    const auto it = std::lower_bound(tris.begin(), tris.end(), std::make_pair(k, -2));
    const bool once =
        it != tris.end() && it->first == k && (it + 1 == tris.end() || (it + 1)->first != k);
    if (!once)
      problem("prescribed triangle on face " + std::to_string(f) + " is not a boundary triangle");
  }
  // Double positions of boundary vertices: on their face plane, face saddles strictly inside the
  // face (so that the prescribed triangles tile the face and the volume sum is implied).
  for (const Vertex& vx : d.vertices) {
    if (vx.kind == VertexKind::corner) {
      for (int i = 0; i < 3; ++i)
        if (vx.position[i] != double((vx.index >> i) & 1))
          problem("a corner's double position is not the corner");
    } else if (vx.kind == VertexKind::face_saddle && vx.index >= 0 && vx.index < 6) {
      const int f = vx.index;
      const auto fa = free_axes(f);
      if (vx.position[f / 2] != double(f % 2) ||
          !(vx.position[fa[0]] > 0 && vx.position[fa[0]] < 1) ||
          !(vx.position[fa[1]] > 0 && vx.position[fa[1]] < 1))
        problem("face saddle " + std::to_string(f) +
                ": double position not strictly inside its face");
    }
  }
}

}  // namespace tptd::verify::detail
