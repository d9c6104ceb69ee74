#include "mesh_samples.h"

#include <gtest/gtest.h>

#include <charconv>

namespace tptd::io::test {

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string cube_vertex_lines(const std::string& prefix, const std::string& suffix) {
  std::string out;
  for (const Point3& p : kCubePoints)
    out += prefix + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + suffix + "\n";
  return out;
}

void expect_cube(const TriMesh& m, const std::string& label) {
  EXPECT_EQ(m.points, kCubePoints) << label;
  EXPECT_EQ(m.triangles, kCubeTriangles) << label;
}

void expect_cube_by_position(const TriMesh& m, const std::string& label) {
  ASSERT_EQ(m.triangles.size(), kCubeTriangles.size()) << label;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(m.triangles[t][k], m.points.size()) << label;
      EXPECT_EQ(m.points[m.triangles[t][k]], kCubePoints[kCubeTriangles[t][k]])
          << label << " " << t;
    }
}

void expect_tet(const TetMesh& m, const std::string& label) {
  EXPECT_EQ(m.points, kTetPoints) << label;
  ASSERT_EQ(m.tets.size(), 1u) << label;
  EXPECT_EQ(m.tets[0], kTet) << label;
}

}  // namespace tptd::io::test
