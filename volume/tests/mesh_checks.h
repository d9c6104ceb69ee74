#pragma once
// Double-precision checks shared by the volume tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "tptd/geometry.h"
#include "tptd/mesh.h"
#include "tptd/volume.h"

namespace tptd::test {

struct MeshReport {
  double volume = 0, min_volume = INFINITY;
  std::size_t nonpositive = 0, overshared = 0, bad_boundary = 0, boundary = 0;
  std::size_t unused_points = 0;
};

inline bool on_box_plane(const Volume& v, const Point3& a, const Point3& b, const Point3& c) {
  for (int ax = 0; ax < 3; ++ax) {
    const double lo = v.origin[ax], hi = v.origin[ax] + v.spacing[ax] * double(v.dims[ax] - 1);
    if (a[ax] == lo && b[ax] == lo && c[ax] == lo) return true;
    if (a[ax] == hi && b[ax] == hi && c[ax] == hi) return true;
  }
  return false;
}

// Every triangle in at most two tets; a triangle in one tet lies on the box boundary or has all
// three point values equal to alpha, or all equal to beta.
inline MeshReport check_tet_mesh(const TetMesh& m, const Volume& v, double alpha, double beta) {
  MeshReport r;
  std::map<std::array<std::uint32_t, 3>, int> faces;
  std::vector<bool> used(m.points.size());
  for (const auto& t : m.tets) {
    const double vol =
        signed_volume6(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) / 6;
    r.volume += vol;
    r.min_volume = std::min(r.min_volume, vol);
    if (!(vol > 0)) ++r.nonpositive;
    for (int q = 0; q < 4; ++q) used[t[q]] = true;
    for (int q = 0; q < 4; ++q) {
      std::array<std::uint32_t, 3> f{t[(q + 1) % 4], t[(q + 2) % 4], t[(q + 3) % 4]};
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  for (bool u : used) r.unused_points += !u;
  for (const auto& [f, n] : faces) {
    if (n > 2) ++r.overshared;
    if (n != 1) continue;
    ++r.boundary;
    const Point3 &a = m.points[f[0]], &b = m.points[f[1]], &c = m.points[f[2]];
    if (on_box_plane(v, a, b, c)) continue;
    const double fa = m.point_values[f[0]], fb = m.point_values[f[1]], fc = m.point_values[f[2]];
    if ((fa == alpha && fb == alpha && fc == alpha) || (fa == beta && fb == beta && fc == beta))
      continue;
    ++r.bad_boundary;
  }
  return r;
}

inline void expect_conforming(const TetMesh& m, const Volume& v, double alpha, double beta,
                              const std::string& what, MeshReport* out = nullptr) {
  const MeshReport r = check_tet_mesh(m, v, alpha, beta);
  EXPECT_EQ(r.nonpositive, 0u) << what << " (smallest volume " << r.min_volume << ")";
  EXPECT_EQ(r.overshared, 0u) << what;
  EXPECT_EQ(r.bad_boundary, 0u) << what;
  EXPECT_EQ(r.unused_points, 0u) << what;
  EXPECT_EQ(m.point_values.size(), m.points.size()) << what;
  EXPECT_EQ(m.tet_case.size(), m.tets.size()) << what;
  if (out) *out = r;
}

inline double box_volume(const Volume& v) {
  double b = 1;
  for (int a = 0; a < 3; ++a) b *= v.spacing[a] * double(v.dims[a] - 1);
  return b;
}

}  // namespace tptd::test
