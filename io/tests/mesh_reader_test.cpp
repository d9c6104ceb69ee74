// read_tet_mesh / read_tri_mesh give back exactly what the writers wrote, read VTK-style files
// written in other layouts, and report bad meshes as InputError.
#include <gtest/gtest.h>

#include <random>

#include "io_test_util.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::test {
namespace {

TetMesh random_tet_mesh(std::size_t nt) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1, 1);
  TetMesh m;
  for (std::size_t i = 0; i < nt + 3; ++i) {
    m.points.push_back({u(rng), u(rng) * 1e-9, u(rng) * 1e9});
    m.point_values.push_back(u(rng));
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const auto a = static_cast<std::uint32_t>(t);
    m.tets.push_back({a + 3, a + 1, a, a + 2});
    m.tet_case.push_back(static_cast<std::uint8_t>(t % 251));
  }
  return m;
}

TEST(ReadTetMesh, VtuWrittenByTptdReadsBackExactly) {
  TempDir dir;
  for (std::size_t nt : {1, 500}) {
    const TetMesh m = random_tet_mesh(nt);
    write_tet_mesh(dir.file("m.vtu"), m, TetFormat::vtu);
    const TetMesh r = read_tet_mesh(dir.file("m.vtu"));
    EXPECT_EQ(r.points, m.points);
    EXPECT_EQ(r.point_values, m.point_values);
    EXPECT_EQ(r.tets, m.tets);
    EXPECT_EQ(r.tet_case, m.tet_case);
  }
  // a mesh without tets is empty: nothing to read (docs/file-formats.md)
  write_tet_mesh(dir.file("e.vtu"), random_tet_mesh(0), TetFormat::vtu);
  EXPECT_THROW(read_tet_mesh(dir.file("e.vtu")), InputError);
}

TEST(ReadTetMesh, AsciiVtuVersion2WithLeadingZeroOffsets) {
  TempDir dir;
  write_bytes(
      dir.file("a.vtu"),
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
      "version=\"2.2\">\n<UnstructuredGrid>\n"
      "<Piece NumberOfPoints=\"5\" NumberOfCells=\"2\">\n"
      "<PointData Scalars=\"f\"><DataArray type=\"Float32\" Name=\"f\" format=\"ascii\">1 2 3 4 "
      "5</DataArray></PointData>\n"
      "<CellData><DataArray type=\"Int32\" Name=\"case\" format=\"ascii\">7 "
      "9</DataArray></CellData>\n"
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">"
      "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1</DataArray></Points>\n"
      "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 1 2 3 "
      "4</DataArray>\n"
      "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">0 4 8</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10 10</DataArray></Cells>\n"
      "</Piece></UnstructuredGrid></VTKFile>\n");
  const TetMesh r = read_tet_mesh(dir.file("a.vtu"));
  ASSERT_EQ(r.points.size(), 5u);
  EXPECT_EQ(r.points[4], (Point3{1, 1, 1}));
  EXPECT_EQ(r.point_values, (std::vector<double>{1, 2, 3, 4, 5}));
  EXPECT_EQ(r.tets, (std::vector<std::array<std::uint32_t, 4>>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
  EXPECT_EQ(r.tet_case, (std::vector<std::uint8_t>{7, 9}));
}

TEST(ReadTetMesh, BadMeshesAreInputErrors) {
  TempDir dir;
  write_tet_mesh(dir.file("m.vtu"), random_tet_mesh(3), TetFormat::vtu);
  std::string good = read_bytes(dir.file("m.vtu"));
  auto expect_error = [&](const std::string& bytes, const std::string& needle) {
    write_bytes(dir.file("b.vtu"), bytes);
    try {
      read_tet_mesh(dir.file("b.vtu"));
      ADD_FAILURE() << "no InputError, expected " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error(good.substr(0, good.size() - 40), "truncated");
  std::string wrong_type = good;
  wrong_type[wrong_type.size() - 31] = 12;  // last cell type: hexahedron
  expect_error(wrong_type, "not a tetrahedron");
  expect_error("<VTKFile type=\"ImageData\"></VTKFile>", "only UnstructuredGrid");
  EXPECT_THROW(read_tet_mesh(dir.file("m.msh")), InputError);
  // every prefix that cuts into the data (the last 30 bytes are the closing tags)
  for (std::size_t len = 0; len + 30 < good.size(); len += 7) {
    write_bytes(dir.file("p.vtu"), good.substr(0, len));
    EXPECT_THROW(read_tet_mesh(dir.file("p.vtu")), InputError) << len;
  }
}

TEST(ReadTriMesh, PlyAndObjWrittenByTptdReadBackExactly) {
  TempDir dir;
  TriMesh m;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 30; ++i) {
    m.points.push_back({u(rng), u(rng), u(rng)});
    m.point_values.push_back(u(rng));
  }
  for (std::uint32_t f = 0; f < 28; ++f) m.triangles.push_back({f, f + 2, f + 1});
  write_tri_mesh(dir.file("s.ply"), m, SurfaceFormat::ply);
  const TriMesh p = read_tri_mesh(dir.file("s.ply"));
  EXPECT_EQ(p.points, m.points);
  EXPECT_EQ(p.point_values, m.point_values);
  EXPECT_EQ(p.triangles, m.triangles);
  write_tri_mesh(dir.file("s.obj"), m, SurfaceFormat::obj);
  const TriMesh o = read_tri_mesh(dir.file("s.obj"));
  EXPECT_EQ(o.points, m.points);
  EXPECT_TRUE(o.point_values.empty());
  EXPECT_EQ(o.triangles, m.triangles);
}

TEST(ReadTriMesh, AsciiPlyAndObjWithSlashesAndNegativeIndices) {
  TempDir dir;
  write_bytes(
      dir.file("a.ply"),
      "ply\nformat ascii 1.0\ncomment x\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_index\n"
      "end_header\n0 0 0 255\n1 0 0 0\n0 1 0 9\n3 0 1 2\n");
  const TriMesh p = read_tri_mesh(dir.file("a.ply"));
  EXPECT_EQ(p.points.size(), 3u);
  EXPECT_TRUE(p.point_values.empty());
  EXPECT_EQ(p.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}}));
  write_bytes(dir.file("a.obj"),
              "o thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf -3 -2 -1\n");
  const TriMesh o = read_tri_mesh(dir.file("a.obj"));
  EXPECT_EQ(o.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {0, 1, 2}}));
  // polygons are fanned from their first vertex
  write_bytes(dir.file("q.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n");
  EXPECT_EQ(read_tri_mesh(dir.file("q.obj")).triangles,
            (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 3}, {0, 3, 2}}));
  write_bytes(dir.file("r.obj"), "v 0 0 0\nf 1 2 3\n");
  EXPECT_THROW(read_tri_mesh(dir.file("r.obj")), InputError);
  write_bytes(dir.file("be.ply"), "ply\nformat binary_big_endian 1.0\nend_header\n");
  EXPECT_THROW(read_tri_mesh(dir.file("be.ply")), InputError);
}

}  // namespace
}  // namespace tptd::io::test

namespace tptd::io::test {
namespace {

// Garbled copies of written meshes: a mesh or an InputError, never a crash or another exception.
TEST(ReadMeshFuzz, GarbledFilesNeverCrash) {
  TempDir dir;
  TetMesh t = random_tet_mesh(6);
  write_tet_mesh(dir.file("m.vtu"), t, TetFormat::vtu);
  TriMesh s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  s.point_values = {1, 2, 3, 4};
  s.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}};
  write_tri_mesh(dir.file("s.ply"), s, SurfaceFormat::ply);
  write_tri_mesh(dir.file("s.obj"), s, SurfaceFormat::obj);
  std::mt19937 rng(77);
  for (const char* name : {"m.vtu", "s.ply", "s.obj"}) {
    const std::string good = read_bytes(dir.file(name));
    const std::string path = dir.file(std::string("g-") + name);
    for (int trial = 0; trial < 400; ++trial) {
      std::string g = good;
      for (int e = 0; e < 1 + static_cast<int>(rng() % 3); ++e) {
        const std::size_t at = rng() % g.size();
        if (rng() % 2)
          g[at] = static_cast<char>(rng());
        else
          g[at] = "0123456789 \n-=\"<>/e."[rng() % 21];
      }
      write_bytes(path, g);
      try {
        if (name[0] == 'm') {
          const TetMesh r = read_tet_mesh(path);
          for (const auto& tet : r.tets)
            for (auto v : tet) ASSERT_LT(v, r.points.size());
        } else {
          const TriMesh r = read_tri_mesh(path);
          for (const auto& tri : r.triangles)
            for (auto v : tri) ASSERT_LT(v, r.points.size());
        }
      } catch (const InputError&) {
      }
    }
  }
}

}  // namespace
}  // namespace tptd::io::test
