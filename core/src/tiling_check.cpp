#include "tptd/tiling_check.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "tptd/cube.h"

namespace tptd {
namespace {

using Triangle = std::array<int, 3>;

Triangle sorted(int a, int b, int c) {
  Triangle t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

// Is vertex v on cube face f, judged by identity (not by coordinates)?
bool on_face(const Vertex& v, int f) {
  if (v.kind == VertexKind::corner) return ((v.index >> face_axis(f)) & 1) == face_side(f);
  if (v.kind == VertexKind::face_saddle) return v.index == f;
  return false;
}

int vertex_of(const Decomposition& d, VertexKind kind, int index) {
  for (std::size_t i = 0; i < d.vertices.size(); ++i)
    if (d.vertices[i].kind == kind && d.vertices[i].index == index) return int(i);
  return -1;
}

std::set<Triangle> expected_face_triangles(const Decomposition& d, int f, FaceSplit split,
                                           const CellSaddles* saddles) {
  const auto q = face_corners_cyclic(f);
  std::set<Triangle> out;
  if (split == FaceSplit::tptd_face_rule && saddles && saddles->face[f].inside()) {
    const int s = vertex_of(d, VertexKind::face_saddle, f);
    for (int i = 0; i < 4; ++i) out.insert(sorted(q[i], q[(i + 1) % 4], s));
  } else if (split == FaceSplit::five_fold_0 || split == FaceSplit::five_fold_1) {
    const int want = split == FaceSplit::five_fold_0 ? 1 : 0;
    const int start = (__builtin_popcount(q[0]) & 1) == want ? 0 : 1;  // q[start], q[start+2]
    out.insert(sorted(q[start], q[start + 1], q[(start + 2) % 4]));
    out.insert(sorted(q[start], q[(start + 2) % 4], q[(start + 3) % 4]));
  } else {
    out.insert(sorted(q[0], q[1], q[2]));
    out.insert(sorted(q[0], q[2], q[3]));
  }
  return out;
}

}  // namespace

TilingReport check_tiling(const Decomposition& d, FaceSplit split, const CellSaddles* saddles) {
  TilingReport r;
  std::ostringstream problem;
  double total = 0;
  r.min_volume = INFINITY;
  std::map<Triangle, int> count;
  for (std::size_t t = 0; t < d.tets.size(); ++t) {
    const auto& q = d.tets[t];
    for (int i : q) {
      if (i < 0 || i >= int(d.vertices.size())) {
        r.problem = "tet references a missing vertex";
        return r;
      }
    }
    const double v6 = signed_volume6(d.vertices[q[0]].position, d.vertices[q[1]].position,
                                     d.vertices[q[2]].position, d.vertices[q[3]].position);
    if (!(v6 > 0)) problem << "tet " << t << " not positively oriented (6V=" << v6 << "); ";
    r.min_volume = std::min(r.min_volume, v6 / 6);
    total += v6 / 6;
    count[sorted(q[1], q[2], q[3])]++;
    count[sorted(q[0], q[2], q[3])]++;
    count[sorted(q[0], q[1], q[3])]++;
    count[sorted(q[0], q[1], q[2])]++;
  }
  if (std::abs(total - 1) > 1e-12) problem << "volumes sum to " << total << "; ";
  std::set<Triangle> boundary_seen;
  for (const auto& [tri, n] : count) {
    int face = -1;
    for (int f = 0; f < 6 && face < 0; ++f) {
      if (on_face(d.vertices[tri[0]], f) && on_face(d.vertices[tri[1]], f) &&
          on_face(d.vertices[tri[2]], f))
        face = f;
    }
    if (face >= 0) {
      if (n != 1) problem << "boundary triangle in " << n << " tets; ";
      boundary_seen.insert(tri);
    } else if (n != 2) {
      problem << "interior triangle (" << tri[0] << "," << tri[1] << "," << tri[2] << ") in " << n
              << " tets; ";
    }
  }
  std::set<Triangle> expected;
  for (int f = 0; f < 6; ++f) {
    const auto e = expected_face_triangles(d, f, split, saddles);
    expected.insert(e.begin(), e.end());
  }
  if (expected != boundary_seen) problem << "cube faces not covered by the prescribed triangles; ";
  r.problem = problem.str();
  return r;
}

FaceSplit face_split_of(Scheme scheme, int five_fold_parity) {
  if (scheme == Scheme::five_fold)
    return five_fold_parity & 1 ? FaceSplit::five_fold_1 : FaceSplit::five_fold_0;
  if (scheme == Scheme::six_fold) return FaceSplit::kuhn;
  return FaceSplit::tptd_face_rule;
}

}  // namespace tptd
