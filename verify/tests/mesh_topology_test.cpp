// mesh_topology.h on meshes whose topology is known by construction.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tptd/verify/mesh_topology.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

// Unit cubes at integer positions, each split into the six Kuhn tets, positively oriented
// (integer coordinates: the double determinant is exact).
TetMesh cubes(const std::vector<std::array<int, 3>>& at) {
  TetMesh m;
  auto point = [&](int x, int y, int z) {
    m.points.push_back(
        {double(x), double(y), double(z)});  // duplicates merged by the code under test
    m.point_values.push_back(0);
    return std::uint32_t(m.points.size() - 1);
  };
  const int perms[6][3] = {{1, 2, 4}, {1, 4, 2}, {2, 1, 4}, {2, 4, 1}, {4, 1, 2}, {4, 2, 1}};
  for (const auto& c : at)
    for (const auto& p : perms) {
      int mask = 0;
      std::array<std::array<int, 3>, 4> v;
      for (int k = 0; k < 4; ++k) {
        v[k] = {c[0] + (mask & 1), c[1] + ((mask >> 1) & 1), c[2] + ((mask >> 2) & 1)};
        if (k < 3) mask |= p[k];
      }
      auto d = [&](int a, int i) { return double(v[a][i] - v[0][i]); };
      const double det = d(1, 0) * (d(2, 1) * d(3, 2) - d(2, 2) * d(3, 1)) -
                         d(1, 1) * (d(2, 0) * d(3, 2) - d(2, 2) * d(3, 0)) +
                         d(1, 2) * (d(2, 0) * d(3, 1) - d(2, 1) * d(3, 0));
      if (det < 0) std::swap(v[2], v[3]);
      std::array<std::uint32_t, 4> t;
      for (int k = 0; k < 4; ++k) t[k] = point(v[k][0], v[k][1], v[k][2]);
      m.tets.push_back(t);
      m.tet_case.push_back(0);
    }
  return m;
}

// The boundary surface of a set of unit cubes (squares split in two triangles).
TriMesh cube_surfaces(const std::vector<std::array<int, 3>>& at) {
  std::set<std::array<int, 3>> cells(at.begin(), at.end());
  TriMesh m;
  auto point = [&](const std::array<int, 3>& p) {
    m.points.push_back({double(p[0]), double(p[1]), double(p[2])});
    m.point_values.push_back(0);
    return std::uint32_t(m.points.size() - 1);
  };
  for (const auto& c : at)
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {0, 1}) {
        std::array<int, 3> n = c;
        n[axis] += side ? 1 : -1;
        if (cells.count(n)) continue;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::array<std::array<int, 3>, 4> q;
        for (int k = 0; k < 4; ++k) {
          q[k] = c;
          q[k][axis] += side;
          q[k][u] += (k == 1 || k == 2);
          q[k][v] += (k >= 2);
        }
        const std::uint32_t a = point(q[0]), b = point(q[1]), cc = point(q[2]), d = point(q[3]);
        m.triangles.push_back({a, b, cc});
        m.triangles.push_back({a, cc, d});
      }
  return m;
}

// A torus surface: an n x m grid of quads with wrap-around, in R^3.
TriMesh torus(int n, int m) {
  TriMesh t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m;
      t.points.push_back(
          {(3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b)});
      t.point_values.push_back(0);
    }
  auto id = [&](int i, int j) { return std::uint32_t(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      t.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      t.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return t;
}

std::vector<std::array<int, 3>> block_minus_centre() {
  std::vector<std::array<int, 3>> at;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z)
        if (!(x == 1 && y == 1 && z == 1)) at.push_back({x, y, z});
  return at;
}

std::vector<std::array<int, 3>> ring_of_cubes() {
  std::vector<std::array<int, 3>> at;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      if (!(x == 1 && y == 1)) at.push_back({x, y, 0});
  return at;
}

}  // namespace

TEST(MeshTopology, TorusSurfaceIsATorus) {
  const MeshTopology t = mesh_topology(torus(12, 8));
  ASSERT_TRUE(t.betti_claimed) << t.why_not;
  EXPECT_EQ(t.betti, (Betti{1, 2, 1}));
  EXPECT_EQ(t.chi, 0);
  EXPECT_EQ(t.boundary_edges, 0u);
}

TEST(MeshTopology, CubeSurfaceIsASphereAndAnOpenBoxADisk) {
  const MeshTopology s = mesh_topology(cube_surfaces({{0, 0, 0}}));
  ASSERT_TRUE(s.betti_claimed) << s.why_not;
  EXPECT_EQ(s.betti, (Betti{1, 0, 1}));
  EXPECT_EQ(s.vertices, 8u);  // 24 input points merged by exact coordinates
  TriMesh open = cube_surfaces({{0, 0, 0}});
  open.triangles.resize(open.triangles.size() - 2);  // drop one square
  const MeshTopology d = mesh_topology(open);
  ASSERT_TRUE(d.betti_claimed);
  EXPECT_EQ(d.betti, (Betti{1, 0, 0}));
  EXPECT_EQ(d.boundary_edges, 4u);
}

TEST(MeshTopology, SolidWithACavityAndASolidTorus) {
  // 26 cubes around an empty centre: a thick sphere (1, 0, 1); its surface two spheres.
  const MeshTopology c = mesh_topology(cubes(block_minus_centre()));
  ASSERT_TRUE(c.betti_claimed) << c.why_not;
  EXPECT_EQ(c.betti, (Betti{1, 0, 1}));
  EXPECT_EQ(c.inverted_tets, 0u);
  EXPECT_EQ(c.flat_tets, 0u);
  const MeshTopology cs = mesh_topology(cube_surfaces(block_minus_centre()));
  ASSERT_TRUE(cs.betti_claimed);
  EXPECT_EQ(cs.betti, (Betti{2, 0, 2}));
  // Eight cubes around a hole: a solid torus (1, 1, 0); its surface a torus.
  const MeshTopology r = mesh_topology(cubes(ring_of_cubes()));
  ASSERT_TRUE(r.betti_claimed) << r.why_not;
  EXPECT_EQ(r.betti, (Betti{1, 1, 0}));
  EXPECT_EQ(mesh_topology(cube_surfaces(ring_of_cubes())).betti, (Betti{1, 2, 1}));
}

TEST(MeshTopology, TwoCubesSharingAnEdgeAreNonManifold) {
  const std::vector<std::array<int, 3>> pair{{0, 0, 0}, {1, 1, 0}};
  const MeshTopology t = mesh_topology(cubes(pair));
  EXPECT_FALSE(t.betti_claimed);
  EXPECT_EQ(t.non_manifold_vertices, 2u);  // the two ends of the shared edge
  EXPECT_EQ(t.non_manifold_triangles, 0u);
  const MeshTopology s = mesh_topology(cube_surfaces(pair));
  EXPECT_FALSE(s.betti_claimed);
  EXPECT_EQ(s.non_manifold_edges, 1u);  // the shared edge is in four triangles
  EXPECT_FALSE(s.why_not.empty());
}

TEST(MeshTopology, InvertedFlatAndBadInputAreCounted) {
  TetMesh m = cubes({{0, 0, 0}});
  std::swap(m.tets[0][0], m.tets[0][1]);
  m.points.push_back({0.5, 0.5, 0.5});
  m.point_values.push_back(0);
  const std::uint32_t extra = std::uint32_t(m.points.size() - 1);
  m.tets.push_back({m.tets[1][0], m.tets[1][1], m.tets[1][2], m.tets[1][2]});  // degenerate
  m.tets.push_back({0, 0, 0, extra});
  const MeshTopology t = mesh_topology(m);
  EXPECT_EQ(t.inverted_tets, 1u);
  EXPECT_EQ(t.degenerate_elements, 2u);
  // Flat: four coplanar points.
  TetMesh flat;
  flat.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.tets = {{0, 1, 2, 3}};
  EXPECT_EQ(mesh_topology(flat).flat_tets, 1u);
  TetMesh bad = flat;
  bad.tets = {{0, 1, 2, 9}};
  EXPECT_EQ(mesh_topology(bad).bad_indices, 1u);
  EXPECT_FALSE(mesh_topology(bad).betti_claimed);
}
