// Test-only writers of the mesh formats other tools write (hand-made bytes, independent of the
// readers): the tetrahedron and the cube of mesh_samples.h.
#include "io_test_util.h"
#include "mesh_samples.h"

namespace tptd::io::test {

std::string binary_ply_cube(bool big, const std::string& coord, const std::string& count_type,
                            const std::string& index_type) {
  std::string s = std::string("ply\nformat ") +
                  (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 8\nproperty " + coord + " x\nproperty " + coord +
                  " y\nproperty " + coord +
                  " z\nproperty double value\nelement edge 1\n"
                  "property int vertex1\nproperty int vertex2\nelement face 6\nproperty list " +
                  count_type + " " + index_type + " vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < kCubePoints.size(); ++i) {
    for (double c : kCubePoints[i]) {
      if (coord == "float")
        put<float>(s, static_cast<float>(c), big);
      else if (coord == "double")
        put<double>(s, c, big);
      else
        put<std::int16_t>(s, static_cast<std::int16_t>(c), big);
    }
    put<double>(s, 0.5 * static_cast<double>(i), big);
  }
  put<std::int32_t>(s, 0, big);
  put<std::int32_t>(s, 1, big);
  for (const auto& q : kCubeQuads) {
    if (count_type == "uchar")
      put<std::uint8_t>(s, 4, big);
    else
      put<std::uint16_t>(s, 4, big);
    for (std::uint32_t v : q) {
      if (index_type == "int")
        put<std::int32_t>(s, static_cast<std::int32_t>(v), big);
      else if (index_type == "uint")
        put<std::uint32_t>(s, v, big);
      else
        put<std::uint8_t>(s, static_cast<std::uint8_t>(v), big);
    }
  }
  return s;
}

std::string stl_ascii_cube() {
  std::string s = "solid cube\n";
  for (const auto& t : kCubeTriangles) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (std::uint32_t v : t) {
      const Point3& p = kCubePoints[v];
      s += "      vertex " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid cube\n";
}

std::string stl_binary_cube(const std::string& header) {
  std::string s = header;
  s.resize(80, ' ');
  put<std::uint32_t>(s, static_cast<std::uint32_t>(kCubeTriangles.size()));
  for (const auto& t : kCubeTriangles) {
    for (int k = 0; k < 3; ++k) put<float>(s, 0);
    for (std::uint32_t v : t)
      for (double c : kCubePoints[v]) put<float>(s, static_cast<float>(c));
    put<std::uint16_t>(s, 0);
  }
  return s;
}

std::string vtk_binary_tet(bool v5) {
  std::string s = std::string("# vtk DataFile Version ") + (v5 ? "5.1" : "3.0") +
                  "\ntet\nBINARY\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n";
  for (const Point3& p : kTetPoints)
    for (double c : p) put<double>(s, c, true);
  // a tet, then a boundary triangle (ignored by a tet mesh)
  if (v5) {
    s += "\nCELLS 3 7\nOFFSETS vtktypeint64\n";
    for (std::int64_t o : {0, 4, 7}) put<std::int64_t>(s, o, true);
    s += "\nCONNECTIVITY vtktypeint64\n";
    for (std::int64_t v : {0, 1, 2, 3, 0, 2, 1}) put<std::int64_t>(s, v, true);
  } else {
    s += "\nCELLS 2 9\n";
    for (std::int32_t v : {4, 0, 1, 2, 3, 3, 0, 2, 1}) put<std::int32_t>(s, v, true);
  }
  s += "\nCELL_TYPES 2\n";
  put<std::int32_t>(s, 10, true);
  put<std::int32_t>(s, 5, true);
  s += "\nPOINT_DATA 4\nSCALARS f float\nLOOKUP_TABLE default\n";
  for (float v : {1.5f, 2.5f, 3.5f, 4.5f}) put<float>(s, v, true);
  return s + "\n";
}

std::string msh22_tet(bool binary) {
  // nodes tagged 10, 20, 30, 40; a point element, a triangle, the tet
  std::string s = std::string("$MeshFormat\n2.2 ") + (binary ? "1" : "0") + " 8\n";
  if (binary) {
    put<std::int32_t>(s, 1);
    s += "\n";
  }
  s += "$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"my volume\"\n$EndPhysicalNames\n$Nodes\n4\n";
  for (int i = 0; i < 4; ++i) {
    const Point3& p = kTetPoints[i];
    if (binary) {
      put<std::int32_t>(s, 10 * (i + 1));
      for (double c : p) put<double>(s, c);
    } else {
      s +=
          std::to_string(10 * (i + 1)) + " " + num(p[0]) + " " + num(p[1]) + " " + num(p[2]) + "\n";
    }
  }
  s += (binary ? "\n" : "") + std::string("$EndNodes\n$Elements\n3\n");
  if (binary) {
    for (auto [type, nodes] :
         {std::pair{15, std::vector<int>{10}}, std::pair{2, std::vector<int>{10, 30, 20}},
          std::pair{4, std::vector<int>{10, 20, 30, 40}}}) {
      put<std::int32_t>(s, type);
      put<std::int32_t>(s, 1);
      put<std::int32_t>(s, 2);
      put<std::int32_t>(s, 100 + type);  // element number
      put<std::int32_t>(s, 1);
      put<std::int32_t>(s, 1);
      for (int n : nodes) put<std::int32_t>(s, n);
    }
    s += "\n";
  } else {
    s += "115 15 2 1 1 10\n102 2 2 1 1 10 30 20\n104 4 2 1 1 10 20 30 40\n";
  }
  s += "$EndElements\n$NodeData\n1\n\"value\"\n1\n0.0\n3\n0\n1\n4\n";
  for (int i = 0; i < 4; ++i) {
    if (binary) {
      put<std::int32_t>(s, 10 * (i + 1));
      put<double>(s, 0.25 * i);
    } else {
      s += std::to_string(10 * (i + 1)) + " " + num(0.25 * i) + "\n";
    }
  }
  s += (binary ? "\n" : "") +
       std::string("$EndNodeData\n$ElementData\n1\n\"case\"\n1\n0\n3\n0\n1\n1\n");
  if (binary) {
    put<std::int32_t>(s, 104);
    put<double>(s, 17);
    s += "\n";
  } else {
    s += "104 17\n";
  }
  return s + "$EndElementData\n";
}

std::string msh41(bool binary, bool big, bool surface) {
  // surface: the cube's quads (type 3) on one surface entity; else the tet plus its triangle
  const auto& pts = surface ? kCubePoints : kTetPoints;
  std::string s = std::string("$MeshFormat\n4.1 ") + (binary ? "1" : "0") + " 8\n";
  if (binary) {
    put<std::int32_t>(s, 1, big);
    s += "\n";
  }
  s += "$EndMeshFormat\n$Entities\n0 0 1 1\n1 0 0 0 1 1 1 0 0\n1 0 0 0 1 1 1 0 1 "
       "1\n$EndEntities\n$Nodes\n";
  auto sz = [&](std::uint64_t v) {
    if (binary)
      put<std::uint64_t>(s, v, big);
    else
      s += std::to_string(v) + " ";
  };
  auto i32 = [&](std::int32_t v) {
    if (binary)
      put<std::int32_t>(s, v, big);
    else
      s += std::to_string(v) + " ";
  };
  auto nl = [&] {
    if (!binary) s += "\n";
  };
  // two node blocks: the first node on a point entity (parametric flag 0), the rest in a volume
  const std::uint64_t n = pts.size();
  sz(2), sz(n), sz(1), sz(2 * n), nl();
  i32(0), i32(1), i32(0), sz(1), nl();
  sz(2), nl();  // tags 2, 4, 6, ...: sparse
  auto xyz = [&](const Point3& p) {
    for (double c : p) {
      if (binary)
        put<double>(s, c, big);
      else
        s += num(c) + " ";
    }
    nl();
  };
  xyz(pts[0]);
  i32(3), i32(1), i32(0), sz(n - 1), nl();
  for (std::uint64_t i = 1; i < n; ++i) sz(2 * (i + 1)), nl();
  for (std::uint64_t i = 1; i < n; ++i) xyz(pts[i]);
  s += (binary ? "\n" : "") + std::string("$EndNodes\n$Elements\n");
  if (surface) {
    sz(1), sz(6), sz(1), sz(6), nl();
    i32(2), i32(1), i32(3), sz(6), nl();
    for (std::uint64_t q = 0; q < 6; ++q) {
      sz(q + 1);
      for (std::uint32_t v : kCubeQuads[q]) sz(2 * (v + 1));
      nl();
    }
  } else {
    sz(2), sz(2), sz(1), sz(2), nl();
    i32(2), i32(1), i32(2), sz(1), nl();
    sz(1), sz(2), sz(6), sz(4), nl();
    i32(3), i32(1), i32(4), sz(1), nl();
    sz(2), sz(2), sz(4), sz(6), sz(8), nl();
  }
  return s + (binary ? "\n" : "") + "$EndElements\n";
}

}  // namespace tptd::io::test
