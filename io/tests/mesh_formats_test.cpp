// Hand-written files of every mesh format (a tetrahedron, a cube surface), in the layouts other
// tools write, read back by read_tet_mesh / read_tri_mesh to the meshes of mesh_samples.h.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "mesh_samples.h"
#include "tptd/io/read_mesh.h"

namespace tptd::io::test {
namespace {

TriMesh tri_from(const TempDir& dir, const std::string& name, const std::string& bytes) {
  write_bytes(dir.file(name), bytes);
  return read_tri_mesh(dir.file(name));
}

TetMesh tet_from(const TempDir& dir, const std::string& name, const std::string& bytes) {
  write_bytes(dir.file(name), bytes);
  return read_tet_mesh(dir.file(name));
}

// ---- PLY ----

TEST(ReadPly, AsciiQuadsAreFannedAndOtherPropertiesSkipped) {
  TempDir dir;
  std::string ply =
      "ply\nformat ascii 1.0\ncomment cube\nelement vertex 8\nproperty uchar red\n"
      "property float x\nproperty float y\nproperty float z\nproperty list uchar float uv\n"
      "element face 6\nproperty list uchar int vertex_indices\nproperty int flags\nend_header\n";
  for (const Point3& p : kCubePoints)
    ply += "7 " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " 2 0.5 0.5\n";
  for (const auto& q : kCubeQuads)
    ply += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
           " " + std::to_string(q[3]) + " 9\n";
  const TriMesh m = tri_from(dir, "a.ply", ply);
  expect_cube(m, "ascii ply");
  EXPECT_TRUE(m.point_values.empty());
}

TEST(ReadPly, BinaryBothByteOrdersAnyScalarAndListTypes) {
  TempDir dir;
  for (bool big : {false, true})
    for (const char* coord : {"float", "double", "short"})
      for (const char* count : {"uchar", "ushort"})
        for (const char* index : {"int", "uint", "uchar"}) {
          const std::string label =
              std::string(big ? "be " : "le ") + coord + " " + count + " " + index;
          const TriMesh m = tri_from(dir, "b.ply", binary_ply_cube(big, coord, count, index));
          expect_cube(m, label);
          EXPECT_EQ(m.point_values, (std::vector<double>{0, 0.5, 1, 1.5, 2, 2.5, 3, 3.5})) << label;
        }
}

TEST(ReadPly, Float32CoordinatesAreConvertedExactly) {
  TempDir dir;
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float f[9] = {0.1f, 0.2f, 0.3f, 1e-30f, 3.4e38f, -7.25f, 1.0f / 3.0f, 0, 2};
  for (float v : f) put<float>(s, v);
  put<std::uint8_t>(s, 3);
  for (std::int32_t v : {0, 1, 2}) put<std::int32_t>(s, v);
  const TriMesh m = tri_from(dir, "f.ply", s);
  ASSERT_EQ(m.points.size(), 3u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(m.points[i / 3][i % 3], static_cast<double>(f[i])) << i;
  EXPECT_NE(m.points[0][0], 0.1);  // the float, not the decimal
}

TEST(ReadPly, FacesBeforeVertices) {
  TempDir dir;
  const TriMesh m =
      tri_from(dir, "r.ply",
               "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar uint vertex_index\n"
               "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
               "end_header\n3 2 1 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_EQ(m.triangles, (std::vector<std::array<std::uint32_t, 3>>{{2, 1, 0}}));
  EXPECT_EQ(m.points.size(), 3u);
}

// ---- OBJ ----

TEST(ReadObj, ReferenceFormsNegativeIndicesColorsAndContinuations) {
  TempDir dir;
  std::string obj = "# cube\nmtllib x.mtl\no cube\n";
  for (std::size_t i = 0; i < kCubePoints.size(); ++i) {
    const Point3& p = kCubePoints[i];
    obj += "v " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) +
           (i % 3 == 1   ? " 1.0"
            : i % 3 == 2 ? " 0.5 0.5 0.5"
                         : "") +
           "\n";
  }
  obj += "vt 0 0\nvn 0 0 1\ng faces\nusemtl m\ns off\n";
  obj += "f 1/1/1 3/1/1 4/1/1 2/1/1\n";  // v/vt/vn
  obj += "f 5//1 6//1 8//1 7//1\n";      // v//vn
  obj += "f 1/1 2/1 6/1 5/1\n";          // v/vt
  obj += "f -6 -2 \\\n -1 -5\n";         // negative, continued line: 3 7 8 4
  obj += "f 1 5 7 3\nl 1 2\nf 2 4 8 6\n";
  expect_cube(tri_from(dir, "c.obj", obj), "obj");
}

// ---- STL ----

TEST(ReadStl, AsciiAndBinaryIncludingABinaryHeaderStartingWithSolid) {
  TempDir dir;
  const TriMesh a = tri_from(dir, "a.stl", stl_ascii_cube());
  EXPECT_EQ(a.points.size(), 36u);  // STL shares no points; they are not merged
  expect_cube_by_position(a, "ascii stl");
  expect_cube_by_position(tri_from(dir, "b.stl", stl_binary_cube("binary cube")), "binary stl");
  expect_cube_by_position(tri_from(dir, "c.STL", stl_binary_cube("solid but binary")),
                          "solid binary");
  // two solids in one ascii file
  const TriMesh two = tri_from(dir, "d.stl", stl_ascii_cube() + stl_ascii_cube());
  EXPECT_EQ(two.triangles.size(), 24u);
}

// ---- VTK legacy ----

TEST(ReadVtkLegacy, AsciiPolyDataBothCellLayouts) {
  TempDir dir;
  std::string head = "# vtk DataFile Version 4.2\ncube\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n" +
                     cube_vertex_lines();
  std::string old_cells = "POLYGONS 6 30\n", conn, offsets = "0";
  for (std::size_t q = 0; q < kCubeQuads.size(); ++q) {
    old_cells += "4";
    for (std::uint32_t v : kCubeQuads[q])
      old_cells += " " + std::to_string(v), conn += std::to_string(v) + " ";
    old_cells += "\n";
    offsets += " " + std::to_string(4 * (q + 1));
  }
  const std::string data =
      "VERTICES 1 2\n1 0\nPOINT_DATA 8\nNORMALS n float\n"
      "0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1 0 0 1\nSCALARS value double 1\nLOOKUP_TABLE "
      "default\n"
      "0 1 2 3 4 5 6 7\nCELL_DATA 7\nSCALARS c int\nLOOKUP_TABLE default\n0 0 0 0 0 0 0\n";
  const TriMesh a = tri_from(dir, "a.vtk", head + old_cells + data);
  expect_cube(a, "4.2");
  EXPECT_EQ(a.point_values, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7}));
  std::string v5 = head + "POLYGONS 7 24\nOFFSETS vtktypeint64\n" + offsets +
                   "\nCONNECTIVITY vtktypeint64\n" + conn + "\n" +
                   "POINT_DATA 8\nFIELD FieldData 2\nother 3 8 float\n";
  for (int i = 0; i < 24; ++i) v5 += "1 ";
  v5 += "\nvalue 1 8 double\n7 6 5 4 3 2 1 0\nMETADATA\nINFORMATION 0\n\n";
  v5.replace(v5.find("Version 4.2"), 11, "Version 5.1");
  const TriMesh b = tri_from(dir, "b.vtk", v5);
  expect_cube(b, "5.1");
  EXPECT_EQ(b.point_values, (std::vector<double>{7, 6, 5, 4, 3, 2, 1, 0}));
}

TEST(ReadVtkLegacy, BinaryUnstructuredGridBothLayouts) {
  TempDir dir;
  for (bool v5 : {false, true}) {
    const TetMesh m = tet_from(dir, "t.vtk", vtk_binary_tet(v5));
    expect_tet(m, v5 ? "5.1" : "3.0");
    EXPECT_EQ(m.point_values, (std::vector<double>{1.5, 2.5, 3.5, 4.5}));
    // as a surface the tetrahedron is refused
    EXPECT_THROW(read_tri_mesh(dir.file("t.vtk")), InputError);
  }
}

// ---- VTK XML ----

std::string vtk_xml(const std::string& type, const std::string& piece_attrs,
                    const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"" + type +
         "\" version=\"0.1\" byte_order=\"LittleEndian\">\n<" + type + ">\n<Piece " + piece_attrs +
         ">\n" + body + "</Piece>\n</" + type + ">\n</VTKFile>\n";
}

std::string ascii_array(const std::string& type, const std::string& name, const std::string& values,
                        int components = 1) {
  return "<DataArray type=\"" + type + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
         std::to_string(components) + "\" format=\"ascii\">" + values + "</DataArray>\n";
}

std::string cube_point_text() {
  std::string out;
  for (const Point3& p : kCubePoints) out += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " ";
  return out;
}

TEST(ReadVtkXml, VtpPolysStripsAndIgnoredVerts) {
  TempDir dir;
  std::string conn, offs;
  for (std::size_t q = 0; q < kCubeQuads.size(); ++q) {
    for (std::uint32_t v : kCubeQuads[q]) conn += std::to_string(v) + " ";
    offs += std::to_string(4 * (q + 1)) + " ";
  }
  const std::string body = "<Points>" + ascii_array("Float32", "Points", cube_point_text(), 3) +
                           "</Points>\n<Verts>" + ascii_array("Int32", "connectivity", "0 1") +
                           ascii_array("Int32", "offsets", "1 2") + "</Verts>\n<Polys>" +
                           ascii_array("Int64", "connectivity", conn) +
                           ascii_array("Int64", "offsets", offs) + "</Polys>\n";
  expect_cube(
      tri_from(dir, "c.vtp",
               vtk_xml("PolyData", "NumberOfPoints=\"8\" NumberOfVerts=\"2\" NumberOfPolys=\"6\"",
                       body)),
      "vtp polys");
  // one strip over the z=0 face: 0 1 2 3 -> (0 1 2), (2 1 3)
  const std::string strip = "<Points>" + ascii_array("Float32", "Points", cube_point_text(), 3) +
                            "</Points>\n<Strips>" +
                            ascii_array("Int32", "connectivity", "0 1 2 3") +
                            ascii_array("Int32", "offsets", "4") + "</Strips>\n";
  const TriMesh s = tri_from(
      dir, "s.vtp", vtk_xml("PolyData", "NumberOfPoints=\"8\" NumberOfStrips=\"1\"", strip));
  EXPECT_EQ(s.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {2, 1, 3}}));
}

TEST(ReadVtkXml, VtuTrianglesAsSurfaceAndMixedCellsAsTetMesh) {
  TempDir dir;
  std::string conn, offs, types;
  for (std::size_t q = 0; q < kCubeQuads.size(); ++q) {
    for (std::uint32_t v : kCubeQuads[q]) conn += std::to_string(v) + " ";
    offs += std::to_string(4 * (q + 1)) + " ";
    types += "9 ";
  }
  const std::string cells = "<Points>" + ascii_array("Float64", "Points", cube_point_text(), 3) +
                            "</Points>\n<Cells>" + ascii_array("Int32", "connectivity", conn) +
                            ascii_array("Int32", "offsets", offs) +
                            ascii_array("UInt8", "types", types) + "</Cells>\n";
  expect_cube(
      tri_from(dir, "q.vtu",
               vtk_xml("UnstructuredGrid", "NumberOfPoints=\"8\" NumberOfCells=\"6\"", cells)),
      "vtu quads");
  std::string tet_points;
  for (const Point3& p : kTetPoints)
    tet_points += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " ";
  const std::string mixed = "<Points>" + ascii_array("Float64", "Points", tet_points, 3) +
                            "</Points>\n<Cells>" +
                            ascii_array("Int32", "connectivity", "0 2 1 0 1 2 3 3") +
                            ascii_array("Int32", "offsets", "3 7 8") +
                            ascii_array("UInt8", "types", "5 10 1") + "</Cells>\n";
  const TetMesh t = tet_from(
      dir, "m.vtu", vtk_xml("UnstructuredGrid", "NumberOfPoints=\"4\" NumberOfCells=\"3\"", mixed));
  expect_tet(t, "mixed vtu");
  EXPECT_TRUE(t.tet_case.empty());
}

// ---- Gmsh ----

TEST(ReadMsh, Version22AsciiAndBinaryWithSparseTagsAndViews) {
  TempDir dir;
  for (bool binary : {false, true}) {
    const TetMesh m = tet_from(dir, "t.msh", msh22_tet(binary));
    const std::string label = binary ? "2.2 binary" : "2.2 ascii";
    expect_tet(m, label);
    EXPECT_EQ(m.point_values, (std::vector<double>{0, 0.25, 0.5, 0.75})) << label;
    EXPECT_EQ(m.tet_case, (std::vector<std::uint8_t>{17})) << label;
  }
}

TEST(ReadMsh, Version41AsciiAndBinaryBothByteOrders) {
  TempDir dir;
  for (bool binary : {false, true})
    for (bool big : {false, true}) {
      if (big && !binary) continue;
      const std::string label = std::string(binary ? "binary " : "ascii ") + (big ? "be" : "le");
      expect_tet(tet_from(dir, "t.msh", msh41(binary, big, false)), label);
      expect_cube(tri_from(dir, "c.msh", msh41(binary, big, true)), label);
    }
}

// ---- Medit ----

TEST(ReadMedit, TetWithBoundaryTrianglesAndCubeQuads) {
  TempDir dir;
  std::string tet = "MeshVersionFormatted 1\n# a comment\nDimension\n3\nVertices\n4\n";
  for (const Point3& p : kTetPoints) tet += num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + " 3\n";
  tet += "Triangles\n1\n1 3 2 5\nCorners\n1\n1\nTetrahedra\n1\n1 2 3 4 9\nEnd\n";
  const TetMesh t = tet_from(dir, "t.mesh", tet);
  expect_tet(t, "medit tet");
  EXPECT_TRUE(t.tet_case.empty());  // refs are labels, not case codes
  std::string cube = "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n" +
                     cube_vertex_lines("", " 0") + "Quadrilaterals\n6\n";
  for (const auto& q : kCubeQuads)
    cube += std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
            std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + " 1\n";
  expect_cube(tri_from(dir, "c.mesh", cube + "Edges\n1\n1 2 0\nEnd\n"), "medit quads");
}

}  // namespace
}  // namespace tptd::io::test
