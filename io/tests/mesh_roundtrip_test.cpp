// Every mesh tptd writes (write_mesh.h) reads back with the identical points and cells, and with
// the values and case codes where the format carries them.
#include <gtest/gtest.h>

#include <random>

#include "io_test_util.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::test {
namespace {

// Coordinates over many magnitudes (shortest-decimal text must round-trip them exactly).
TetMesh random_tets(std::size_t nt, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  TetMesh m;
  for (std::size_t i = 0; i < nt + 3; ++i) {
    m.points.push_back({u(rng) * 1e-300, u(rng), u(rng) * 1e300});
    m.point_values.push_back(u(rng) / 3);
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const auto a = static_cast<std::uint32_t>(t);
    m.tets.push_back({a, a + 2, a + 1, a + 3});
    m.tet_case.push_back(static_cast<std::uint8_t>((7 * t) % 256));
  }
  return m;
}

TEST(MeshRoundTrip, TetMeshesInEveryWrittenFormat) {
  TempDir dir;
  const TetMesh m = random_tets(300, 3);
  struct Case {
    const char* name;
    TetFormat format;
    bool values, cases;
  };
  for (const Case& c :
       {Case{"m.vtu", TetFormat::vtu, true, true}, Case{"m.msh", TetFormat::msh41, true, true},
        Case{"m22.msh", TetFormat::msh22, true, true},
        Case{"m.mesh", TetFormat::medit, false, false}}) {
    write_tet_mesh(dir.file(c.name), m, c.format);
    const TetMesh r = read_tet_mesh(dir.file(c.name));
    EXPECT_EQ(r.points, m.points) << c.name;
    EXPECT_EQ(r.tets, m.tets) << c.name;
    if (c.values)
      EXPECT_EQ(r.point_values, m.point_values) << c.name;
    else
      EXPECT_TRUE(r.point_values.empty()) << c.name;
    if (c.cases)
      EXPECT_EQ(r.tet_case, m.tet_case) << c.name;
    else
      EXPECT_TRUE(r.tet_case.empty()) << c.name;
  }
}

TEST(MeshRoundTrip, TetMeshWithoutValuesOrCases) {
  TempDir dir;
  TetMesh m = random_tets(5, 4);
  m.point_values.clear();
  m.tet_case.clear();
  for (const char* name : {"m.vtu", "m.msh", "m.mesh"}) {
    write_tet_mesh(dir.file(name), m, tet_format_for(name));
    const TetMesh r = read_tet_mesh(dir.file(name));
    EXPECT_EQ(r.points, m.points) << name;
    EXPECT_EQ(r.tets, m.tets) << name;
    EXPECT_TRUE(r.point_values.empty()) << name;
    EXPECT_TRUE(r.tet_case.empty()) << name;
  }
}

TEST(MeshRoundTrip, SurfacesInEveryWrittenFormat) {
  TempDir dir;
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-5, 5);
  TriMesh m;
  for (int i = 0; i < 200; ++i) {
    m.points.push_back({u(rng), u(rng) * 1e-7, u(rng) * 1e7});
    m.point_values.push_back(u(rng));
  }
  for (std::uint32_t f = 0; f + 2 < 200; ++f) m.triangles.push_back({f + 1, f, f + 2});
  write_tri_mesh(dir.file("s.ply"), m, SurfaceFormat::ply);
  const TriMesh p = read_tri_mesh(dir.file("s.ply"));
  EXPECT_EQ(p.points, m.points);
  EXPECT_EQ(p.point_values, m.point_values);
  EXPECT_EQ(p.triangles, m.triangles);
  write_tri_mesh(dir.file("s.obj"), m, SurfaceFormat::obj);
  const TriMesh o = read_tri_mesh(dir.file("s.obj"));
  EXPECT_EQ(o.points, m.points);
  EXPECT_EQ(o.triangles, m.triangles);
  EXPECT_TRUE(o.point_values.empty());
}

TEST(MeshRoundTrip, BoundaryOfAWrittenTetMeshIsNotReadAsASurface) {
  // a tet mesh file read as a surface is refused, not silently reduced to nothing
  TempDir dir;
  const TetMesh m = random_tets(2, 5);
  for (const char* name : {"m.vtu", "m.msh", "m.mesh"}) {
    write_tet_mesh(dir.file(name), m, tet_format_for(name));
    try {
      read_tri_mesh(dir.file(name));
      ADD_FAILURE() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("read it as a tetrahedral mesh"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace tptd::io::test
