// Marching tetrahedra: closed, consistently oriented surfaces with shared vertices.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "mesh_checks.h"
#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

// Directed edges: in a closed, consistently oriented surface each directed edge appears once and
// its reverse once. Edges on the box boundary may be open.
void expect_oriented_manifold(const TriMesh& m, const Volume& v, const std::string& what) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : m.triangles)
    for (int q = 0; q < 3; ++q) ++edges[{t[q], t[(q + 1) % 3]}];
  std::size_t bad = 0;
  for (const auto& [e, n] : edges) {
    if (n != 1) {
      ++bad;
      continue;
    }
    if (edges.count({e.second, e.first})) continue;
    const Point3 &a = m.points[e.first], &b = m.points[e.second];
    if (!tptd::test::on_box_plane(v, a, b, b)) ++bad;
  }
  EXPECT_EQ(bad, 0u) << what;
}

TEST(Isosurface, SphereIsClosedAndOrientedOutwards) {
  const Volume v = make_synthetic("sphere", 33);
  for (Scheme s :
       {Scheme::five_fold, Scheme::six_fold, Scheme::tptd, Scheme::std_single, Scheme::ctd}) {
    VolumeOptions o;
    o.scheme = s;
    const TriMesh m = isosurface(v, 0.0, o);
    ASSERT_GT(m.triangles.size(), 100u);
    expect_oriented_manifold(m, v, std::string(to_string(s)));
    // Enclosed volume by the divergence theorem: positive with outward normals.
    double vol = 0;
    for (const auto& t : m.triangles) {
      const Point3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
      vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
              a[2] * (b[0] * c[1] - b[1] * c[0])) /
             6;
    }
    const double exact = 4.0 / 3.0 * std::numbers::pi * 0.216;
    EXPECT_NEAR(vol, exact, 0.01 * exact) << to_string(s);
    for (double f : m.point_values) EXPECT_EQ(f, 0.0);
  }
}

TEST(Isosurface, ComplexFieldsAreManifold) {
  for (auto [name, n, w] : {std::tuple{"tangle", 24, 0.0}, std::tuple{"random", 10, 0.5},
                            std::tuple{"marschner-lobb", 24, 0.5}}) {
    const Volume v = make_synthetic(name, n);
    for (Scheme s : {Scheme::six_fold, Scheme::tptd, Scheme::std_single}) {
      VolumeOptions o;
      o.scheme = s;
      expect_oriented_manifold(isosurface(v, w, o), v,
                               std::string(name) + " " + std::string(to_string(s)));
    }
  }
}

}  // namespace
