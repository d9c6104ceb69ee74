// Bad mesh files of every format: NaN/Inf coordinates, negative and out-of-range indices, empty
// meshes, truncated files, counts larger than the file can hold, unsupported cells. Each is an
// InputError with a one-line message "<path>: ..." naming the problem; nothing crashes and
// nothing is allocated from an unchecked count (the huge counts below would need terabytes).
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <limits>

#include "io_test_util.h"
#include "mesh_samples.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::test {
namespace {

enum class Kind { tri, tet };

// Writes `bytes` to dir/name, reads it, expects InputError "<path>: ...needle..." on one line.
void expect_error(const TempDir& dir, const std::string& name, const std::string& bytes, Kind kind,
                  const std::string& needle) {
  const std::string path = dir.file(name);
  write_bytes(path, bytes);
  try {
    if (kind == Kind::tri)
      read_tri_mesh(path);
    else
      read_tet_mesh(path);
    ADD_FAILURE() << name << ": no InputError (expected '" << needle << "')";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos)
        << name << ": " << msg << "\nexpected: " << needle;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

const std::string kPlyTri =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
    "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
const std::string kObjTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
const std::string kStlTri =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
    "endloop\nendfacet\nendsolid t\n";
const std::string kVtkTri =
    "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0 1 0 0 0 1 0\n"
    "POLYGONS 1 4\n3 0 1 2\n";
const std::string kMshTet =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 "
    "1\n$EndNodes\n"
    "$Elements\n1\n1 4 2 1 1 1 2 3 4\n$EndElements\n";
const std::string kMsh41Tet =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n0 0 0\n1 0 0\n0 1 "
    "0\n"
    "0 0 1\n$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n";
const std::string kMeditTet =
    "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
    "Tetrahedra\n1\n1 2 3 4 0\nEnd\n";
const std::string kVtuTet =
    "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\"><UnstructuredGrid><Piece "
    "NumberOfPoints=\"4\" "
    "NumberOfCells=\"1\"><Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
    "format=\"ascii\">"
    "0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points><Cells>"
    "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>"
    "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray></Cells></Piece>"
    "</UnstructuredGrid></VTKFile>\n";

TEST(MeshBadInput, TheGoodFilesBelowAreGood) {
  // the bad files are these with one change each
  TempDir dir;
  for (auto [name, bytes] :
       {std::pair{"a.ply", kPlyTri}, {"a.obj", kObjTri}, {"a.stl", kStlTri}, {"a.vtk", kVtkTri}}) {
    write_bytes(dir.file(name), bytes);
    EXPECT_EQ(read_tri_mesh(dir.file(name)).triangles.size(), 1u) << name;
  }
  for (auto [name, bytes] : {std::pair{"a.msh", kMshTet},
                             {"b.msh", kMsh41Tet},
                             {"a.mesh", kMeditTet},
                             {"a.vtu", kVtuTet}}) {
    write_bytes(dir.file(name), bytes);
    EXPECT_EQ(read_tet_mesh(dir.file(name)).tets.size(), 1u) << name;
  }
}

TEST(MeshBadInput, NanAndInfiniteCoordinates) {
  TempDir dir;
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    expect_error(dir, "n.ply", replace(kPlyTri, "1 0 0\n", std::string(bad) + " 0 0\n"), Kind::tri,
                 "point 1 has a coordinate");
    expect_error(dir, "n.obj", replace(kObjTri, "v 1 0 0", std::string("v 1 ") + bad + " 0"),
                 Kind::tri, "point 1 has a coordinate");
    expect_error(dir, "n.stl", replace(kStlTri, "vertex 0 1 0", std::string("vertex 0 1 ") + bad),
                 Kind::tri, "point 2 has a coordinate");
    expect_error(dir, "n.vtk", replace(kVtkTri, "0 0 0 1", std::string(bad) + " 0 0 1"), Kind::tri,
                 "point 0 has a coordinate");
    expect_error(dir, "n.msh", replace(kMshTet, "3 0 1 0", std::string("3 0 ") + bad + " 0"),
                 Kind::tet, "point 2 has a coordinate");
    expect_error(dir, "n.mesh", replace(kMeditTet, "0 0 1 0\n", std::string(bad) + " 0 1 0\n"),
                 Kind::tet, "point 3 has a coordinate");
    expect_error(dir, "n.vtu", replace(kVtuTet, "0 0 0 1", std::string(bad) + " 0 0 1"), Kind::tet,
                 "");
  }
  // binary NaN and infinity
  std::string ply = binary_ply_cube(false, "double", "uchar", "int");
  const std::size_t first = ply.find("end_header\n") + 11;
  std::string nan_ply = ply;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(nan_ply.data() + first + 8, &nan, 8);
  expect_error(dir, "b.ply", nan_ply, Kind::tri, "point 0 has a coordinate that is NaN");
  std::string inf_stl = stl_binary_cube("x");
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(inf_stl.data() + 84 + 12 + 4, &inf, 4);
  expect_error(dir, "b.stl", inf_stl, Kind::tri, "point 0 has a coordinate that is infinite");
}

TEST(MeshBadInput, NegativeAndOutOfRangeIndices) {
  TempDir dir;
  expect_error(dir, "i.ply", replace(kPlyTri, "3 0 1 2", "3 0 1 3"), Kind::tri,
               "face 0 refers to vertex 3 of 3");
  expect_error(dir, "m.ply", replace(kPlyTri, "3 0 1 2", "3 0 -1 2"), Kind::tri,
               "bad vertex index");
  expect_error(dir, "i.obj", replace(kObjTri, "f 1 2 3", "f 1 2 4"), Kind::tri,
               "refers to vertex 3 of 3");
  expect_error(dir, "m.obj", replace(kObjTri, "f 1 2 3", "f 1 2 -4"), Kind::tri,
               "before the first one");
  expect_error(dir, "z.obj", replace(kObjTri, "f 1 2 3", "f 1 2 0"), Kind::tri,
               "malformed OBJ face reference");
  expect_error(dir, "i.vtk", replace(kVtkTri, "3 0 1 2", "3 0 1 7"), Kind::tri,
               "cell 0 refers to vertex 7 of 3");
  expect_error(dir, "m.vtk", replace(kVtkTri, "3 0 1 2", "3 0 -1 2"), Kind::tri, "bad value");
  expect_error(dir, "i.msh", replace(kMshTet, "1 2 3 4\n$End", "1 2 3 5\n$End"), Kind::tet,
               "refers to node 5, which is not in $Nodes");
  expect_error(dir, "m.msh", replace(kMshTet, "1 2 3 4\n$End", "1 2 3 -4\n$End"), Kind::tet,
               "not positive");
  expect_error(dir, "j.msh", replace(kMsh41Tet, "1 1 2 3 4", "1 1 2 3 9"), Kind::tet,
               "refers to node 9");
  expect_error(dir, "i.mesh", replace(kMeditTet, "1 2 3 4 0", "1 2 3 5 0"), Kind::tet,
               "element 0 refers to vertex 4 of 4");
  expect_error(dir, "m.mesh", replace(kMeditTet, "1 2 3 4 0", "1 2 0 4 0"), Kind::tet,
               "indices start at 1");
  expect_error(dir, "i.vtu", replace(kVtuTet, "0 1 2 3<", "0 1 2 4<"), Kind::tet,
               "cell 0 refers to vertex 4 of 4");
  expect_error(dir, "m.vtu", replace(kVtuTet, "0 1 2 3<", "0 -1 2 3<"), Kind::tet, "bad value");
}

TEST(MeshBadInput, EmptyMeshes) {
  TempDir dir;
  expect_error(dir, "e.ply",
               replace(replace(kPlyTri, "element face 1", "element face 0"), "3 0 1 2\n", ""),
               Kind::tri, "empty mesh: no triangles (3 points)");
  expect_error(dir, "e.obj", "# nothing\n", Kind::tri, "empty mesh: no triangles (0 points)");
  expect_error(dir, "e.stl", "solid e\nendsolid e\n", Kind::tri, "empty mesh");
  std::string empty_binary(80, ' ');
  put<std::uint32_t>(empty_binary, 0);
  expect_error(dir, "f.stl", empty_binary, Kind::tri, "empty mesh");
  expect_error(dir, "e.vtk", replace(kVtkTri, "POLYGONS 1 4\n3 0 1 2\n", ""), Kind::tri,
               "empty mesh");
  // points and lines only: nothing a surface takes
  expect_error(dir, "l.vtk", replace(kVtkTri, "POLYGONS 1 4\n3 0 1 2\n", "LINES 1 3\n2 0 1\n"),
               Kind::tri, "empty mesh");
  // a tet mesh file that holds only triangles
  expect_error(dir, "e.msh", replace(kMshTet, "1 4 2 1 1 1 2 3 4", "1 2 2 1 1 1 2 3"), Kind::tet,
               "empty mesh: no tetrahedra");
  expect_error(dir, "e.mesh", replace(kMeditTet, "Tetrahedra\n1\n1 2 3 4 0\n", ""), Kind::tet,
               "empty mesh: no tetrahedra (4 points)");
  TetMesh none;
  write_tet_mesh(dir.file("w.vtu"), none, TetFormat::vtu);
  expect_error(dir, "w.vtu", read_bytes(dir.file("w.vtu")), Kind::tet,
               "empty mesh: no tetrahedra (0 points)");
}

// Where the last token of a text file starts: every shorter prefix lacks something required.
std::size_t last_token_start(const std::string& bytes) {
  std::size_t end = bytes.find_last_not_of(" \n\r");
  while (end > 0 && bytes[end - 1] != ' ' && bytes[end - 1] != '\n') --end;
  return end;
}

// Every prefix of `bytes` shorter than `end` is an InputError with a one-line message.
void expect_prefixes_fail(const std::string& name, const std::string& bytes, Kind kind,
                          std::size_t end) {
  TempDir dir;
  ASSERT_LE(end, bytes.size());
  for (std::size_t len = 0; len < end; ++len) {
    const std::string path = dir.file(name);
    write_bytes(path, bytes.substr(0, len));
    try {
      if (kind == Kind::tri)
        read_tri_mesh(path);
      else
        read_tet_mesh(path);
      ADD_FAILURE() << name << " cut to " << len << " of " << bytes.size()
                    << " bytes read without an error";
      return;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
}

TEST(MeshBadInput, TruncatedFiles) {
  // the text files: up to their last token; binary ones: up to their last byte, or to where the
  // optional sections start (attributes, views), or the closing tags
  for (auto [name, bytes] : {std::pair{"t.ply", kPlyTri}, {"t.vtk", kVtkTri}})
    expect_prefixes_fail(name, bytes, Kind::tri, last_token_start(bytes));
  expect_prefixes_fail("t.stl", kStlTri, Kind::tri,
                       kStlTri.find("endsolid"));  // the name is optional
  for (auto [name, bytes] : {std::pair{"t.msh", kMshTet},
                             {"u.msh", kMsh41Tet},
                             {"t.mesh", replace(kMeditTet, "End\n", "")}})
    expect_prefixes_fail(name, bytes, Kind::tet, last_token_start(bytes));
  const std::string ply = binary_ply_cube(true, "float", "ushort", "uint"),
                    stl = stl_binary_cube("cube");
  expect_prefixes_fail("b.ply", ply, Kind::tri, ply.size() - 1);
  expect_prefixes_fail("b.stl", stl, Kind::tri, stl.size() - 1);
  for (bool v5 : {false, true}) {
    const std::string vtk = vtk_binary_tet(v5);
    expect_prefixes_fail("b.vtk", vtk, Kind::tet, vtk.find("\nPOINT_DATA"));
  }
  const std::string msh22 = msh22_tet(true), msh4 = msh41(true, true, false);
  expect_prefixes_fail("b.msh", msh22, Kind::tet, msh22.find("$EndElements"));
  expect_prefixes_fail("c.msh", msh4, Kind::tet, msh4.size() - 1);
  expect_prefixes_fail("t.vtu", kVtuTet, Kind::tet, kVtuTet.find("</DataArray></Cells>"));
}

TEST(MeshBadInput, CountsLargerThanTheFileAreRefusedBeforeAllocating) {
  TempDir dir;
  const std::string huge = "100000000000000";  // 1e14 items: terabytes if allocated
  expect_error(dir, "h.ply", replace(kPlyTri, "element vertex 3", "element vertex " + huge),
               Kind::tri, "element 'vertex': 100000000000000 promised");
  std::string long_list = binary_ply_cube(false, "float", "ushort", "int");
  const std::size_t faces = long_list.size() - 6 * (2 + 16);
  long_list[faces] = '\xff';
  long_list[faces + 1] = '\xff';
  expect_error(dir, "l.ply", long_list, Kind::tri, "list of face 0: 65535 promised");
  std::string stl = stl_binary_cube("x");
  stl[80] = stl[81] = stl[82] = stl[83] = '\xff';
  expect_error(dir, "h.stl", stl, Kind::tri, "facets: 4294967295 promised");
  expect_error(dir, "h.vtk", replace(kVtkTri, "POINTS 3", "POINTS " + huge), Kind::tri,
               "points: 300000000000000 promised");
  expect_error(dir, "c.vtk", replace(kVtkTri, "POLYGONS 1 4", "POLYGONS 1 " + huge), Kind::tri,
               "promised");
  expect_error(dir, "h.msh", replace(kMshTet, "$Nodes\n4", "$Nodes\n" + huge), Kind::tet,
               "nodes: 100000000000000 promised");
  expect_error(dir, "e.msh", replace(kMshTet, "$Elements\n1", "$Elements\n" + huge), Kind::tet,
               "promised");
  expect_error(dir, "f.msh", replace(kMsh41Tet, "$Nodes\n1 4 1 4", "$Nodes\n1 " + huge + " 1 4"),
               Kind::tet, "promised");
  expect_error(
      dir, "g.msh",
      replace(kMsh41Tet, "$Elements\n1 1 1 1\n3 1 4 1", "$Elements\n1 1 1 1\n3 1 4 " + huge),
      Kind::tet, "more than the 1 elements announced");
  expect_error(dir, "h.mesh", replace(kMeditTet, "Vertices\n4", "Vertices\n" + huge), Kind::tet,
               "promised");
  expect_error(dir, "t.mesh", replace(kMeditTet, "Tetrahedra\n1", "Tetrahedra\n" + huge), Kind::tet,
               "promised");
  expect_error(dir, "h.vtu",
               replace(kVtuTet, "NumberOfPoints=\"4\"", "NumberOfPoints=\"" + huge + "\""),
               Kind::tet, "more than 2^32-1 points");
  expect_error(dir, "k.vtu",
               replace(kVtuTet, "NumberOfPoints=\"4\"", "NumberOfPoints=\"4000000000\""), Kind::tet,
               "truncated data: 12000000000 ascii samples cannot fit");
  expect_error(dir, "c.vtu",
               replace(kVtuTet, "NumberOfCells=\"1\"", "NumberOfCells=\"4000000000\""), Kind::tet,
               "truncated data");
}

TEST(MeshBadInput, UnsupportedCellsAndFormats) {
  TempDir dir;
  expect_error(dir, "x.vtk",
               replace(replace(kVtkTri, "DATASET POLYDATA", "DATASET UNSTRUCTURED_GRID"),
                       "POLYGONS 1 4\n3 0 1 2\n", "CELLS 1 5\n4 0 1 2 0\nCELL_TYPES 1\n9\n"),
               Kind::tet, "empty mesh");  // a quad alone: ignored by a tet mesh
  expect_error(dir, "h.vtu", replace(kVtuTet, ">10<", ">12<"), Kind::tet,
               "a hexahedron (VTK type 12), not a tetrahedron");
  expect_error(dir, "q.vtu", replace(kVtuTet, ">10<", ">24<"), Kind::tet, "quadratic tetrahedron");
  expect_error(dir, "u.vtu", replace(kVtuTet, ">10<", ">200<"), Kind::tet, "unknown VTK type 200");
  expect_error(dir, "h.msh", replace(kMshTet, "1 4 2 1 1 1 2 3 4", "1 7 2 1 1 1 2 3 4 1"),
               Kind::tet, "element 1 is a Gmsh element of type 7");
  expect_error(dir, "s.msh", kMshTet, Kind::tri, "read it as a tetrahedral mesh");
  expect_error(dir, "v.msh", replace(kMshTet, "2.2 0 8", "4.0 0 8"), Kind::tet,
               "version '4.0' is not supported");
  expect_error(dir, "p.mesh",
               replace(kMeditTet, "Tetrahedra\n1\n1 2 3 4 0\n", "Prisms\n1\n1 2 3 4 1 2 0\n"),
               Kind::tet, "Prisms");
  expect_error(dir, "d.mesh", replace(kMeditTet, "Dimension 3", "Dimension 2"), Kind::tet,
               "Dimension 2 is not supported");
  expect_error(dir, "s.vtk", replace(kVtkTri, "POLYDATA", "STRUCTURED_POINTS"), Kind::tri,
               "is not supported");
  expect_error(dir, "f.ply", replace(kPlyTri, "format ascii", "format binary_middle_endian"),
               Kind::tri, "is not supported");
  expect_error(dir, "x.off", "OFF\n", Kind::tri, "unknown surface format");
  expect_error(dir, "x.ply", "ply\n", Kind::tet, "unknown tetrahedral mesh format");
  expect_error(dir, "n.ply", "plyx\n", Kind::tri, "not a PLY file");
  expect_error(dir, "n.msh", "hello\n", Kind::tet, "not a Gmsh MSH file");
  expect_error(dir, "n.vtk", "hello\n", Kind::tet, "not a legacy VTK file");
}

TEST(MeshBadInput, MissingFile) {
  TempDir dir;
  for (const char* name :
       {"no.ply", "no.obj", "no.stl", "no.vtk", "no.vtp", "no.vtu", "no.msh", "no.mesh"}) {
    const std::string path = dir.file(name);
    EXPECT_THROW(read_tri_mesh(path), InputError) << name;
  }
}

}  // namespace
}  // namespace tptd::io::test
