// The layouts of Gmsh MSH 4.1 and 2.2, Medit .mesh, binary PLY and OBJ (mesh_layouts.h): the
// texts between the sections and each section's item encoder.
#include "mesh_layouts.h"

#include <algorithm>
#include <limits>

#include "mesh_out.h"

namespace tptd::io::detail {

void MeshTotals::add_bounds(const std::vector<Point3>& points) {
  if (points.empty()) return;
  if (!has_bounds) lo = hi = points[0];
  has_bounds = true;
  for (const auto& p : points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
}

MeshTotals totals_of(const TetMesh& mesh, bool bounds) {
  MeshTotals t;
  if (bounds) t.add_bounds(mesh.points);
  t.points = mesh.points.size();
  t.cells = mesh.tets.size();
  t.values = !mesh.point_values.empty();
  t.cases = !mesh.tet_case.empty();
  return t;
}

MeshTotals totals_of(const TriMesh& mesh, bool bounds) {
  MeshTotals t;
  if (bounds) t.add_bounds(mesh.points);
  t.points = mesh.points.size();
  t.cells = mesh.triangles.size();
  t.values = !mesh.point_values.empty();
  return t;
}

std::uint64_t item_count(ItemsOf items, const TetMesh& mesh) {
  switch (items) {
    case ItemsOf::points:
      return mesh.points.size();
    case ItemsOf::values:
      return mesh.point_values.size();
    case ItemsOf::cells:
      return mesh.tets.size();
    case ItemsOf::cases:
      return mesh.tet_case.size();
  }
  return 0;
}

std::uint64_t item_count(ItemsOf items, const TriMesh& mesh) {
  switch (items) {
    case ItemsOf::points:
      return mesh.points.size();
    case ItemsOf::values:
      return mesh.point_values.size();
    case ItemsOf::cells:
      return mesh.triangles.size();
    case ItemsOf::cases:
      return 0;
  }
  return 0;
}

std::uint64_t item_count(ItemsOf items, const MeshTotals& t) {
  switch (items) {
    case ItemsOf::points:
      return t.points;
    case ItemsOf::values:
      return t.values ? t.points : 0;
    case ItemsOf::cells:
      return t.cells;
    case ItemsOf::cases:
      return t.cases ? t.cells : 0;
  }
  return 0;
}

namespace {

using TetPiece = PieceAt<TetMesh>;
using TriPiece = PieceAt<TriMesh>;

// "x y z\n" of a point.
void append_point_line(std::string& s, const Point3& p) {
  append_num(s, p[0]);
  s += ' ';
  append_num(s, p[1]);
  s += ' ';
  append_num(s, p[2]);
  s += '\n';
}

// ---- Gmsh ----

const char* const kMshHead41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n";
const char* const kMshHead22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n";

std::string msh_data_head(const char* section, const char* name, std::uint64_t count) {
  return std::string("$") + section + "\n1\n\"" + name + "\"\n1\n0\n3\n0\n1\n" + u(count) + "\n";
}

// The texts after the elements: the NodeData "value" and ElementData "case" wrappers.
// step 0: before the values, 1: between values and cases, 2: after the cases.
std::string msh_data_text(int step, const MeshTotals& t) {
  const bool values = t.values && t.points, cases = t.cases && t.cells;
  switch (step) {
    case 0:
      return "$EndElements\n" + (values ? msh_data_head("NodeData", "value", t.points) : "");
    case 1:
      return std::string(values ? "$EndNodeData\n" : "") +
             (cases ? msh_data_head("ElementData", "case", t.cells) : "");
    default:
      return cases ? "$EndElementData\n" : "";
  }
}

void msh_value_lines(const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
  for (std::uint64_t i = f; i < l; ++i) {
    append_num(s, p.first_vertex + i + 1);
    s += ' ';
    append_num(s, p.mesh.point_values[i]);
    s += '\n';
  }
}

void msh_case_lines(const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
  for (std::uint64_t e = f; e < l; ++e) {
    append_num(s, p.first_cell + e + 1);
    s += ' ';
    append_num(s, std::uint64_t{p.mesh.tet_case[e]});
    s += '\n';
  }
}

// " a b c d\n": the tet's nodes (1-based).
void append_tet_nodes(std::string& s, const std::array<std::uint32_t, 4>& tet) {
  for (std::uint32_t v : tet) {
    s += ' ';
    append_num(s, std::uint64_t{v} + 1);
  }
  s += '\n';
}

std::string msh41_text(std::size_t i, const MeshTotals& t) {
  switch (i) {
    case 0: {
      // One volume entity (tag 1, physical group 1) holding every node and tet.
      std::string s = std::string(kMshHead41) + "$Entities\n0 0 0 1\n1 ";
      for (int a = 0; a < 3; ++a) append_num(s, t.lo[a]), s += ' ';
      for (int a = 0; a < 3; ++a) append_num(s, t.hi[a]), s += ' ';
      s += "1 1 0\n$EndEntities\n$Nodes\n";
      const std::string np = u(t.points);
      s += t.points ? "1 " + np + " 1 " + np + "\n3 1 0 " + np + "\n" : "0 0 0 0\n";
      return s;
    }
    case 1:
      return "";
    case 2: {
      const std::string nt = u(t.cells);
      return "$EndNodes\n$Elements\n" +
             (t.cells ? "1 " + nt + " 1 " + nt + "\n3 1 4 " + nt + "\n" : "0 0 0 0\n");
    }
    default:
      return msh_data_text(static_cast<int>(i) - 3, t);
  }
}

const Layout<TetMesh> kMsh41{
    {{ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          append_num(s, p.first_vertex + i + 1);
          s += '\n';
        }
      },
      true},
     {ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) append_point_line(s, p.mesh.points[i]);
      }},
     {ItemsOf::cells,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t e = f; e < l; ++e) {
          append_num(s, p.first_cell + e + 1);
          append_tet_nodes(s, p.mesh.tets[e]);
        }
      }},
     {ItemsOf::values, msh_value_lines},
     {ItemsOf::cases, msh_case_lines}},
    msh41_text,
    true};

std::string msh22_text(std::size_t i, const MeshTotals& t) {
  switch (i) {
    case 0:
      return std::string(kMshHead22) + "$Nodes\n" + u(t.points) + "\n";
    case 1:
      return "$EndNodes\n$Elements\n" + u(t.cells) + "\n";
    default:
      return msh_data_text(static_cast<int>(i) - 2, t);
  }
}

const Layout<TetMesh> kMsh22{
    {{ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          append_num(s, p.first_vertex + i + 1);
          s += ' ';
          append_point_line(s, p.mesh.points[i]);
        }
      }},
     {ItemsOf::cells,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t e = f; e < l; ++e) {
          append_num(s, p.first_cell + e + 1);
          s += " 4 2 1 1";
          append_tet_nodes(s, p.mesh.tets[e]);
        }
      }},
     {ItemsOf::values, msh_value_lines},
     {ItemsOf::cases, msh_case_lines}},
    msh22_text};

// ---- Medit ----

std::string medit_text(std::size_t i, const MeshTotals& t) {
  switch (i) {
    case 0:
      return "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" + u(t.points) + "\n";
    case 1:
      return "\nTetrahedra\n" + u(t.cells) + "\n";
    default:
      return "\nEnd\n";
  }
}

const Layout<TetMesh> kMedit{
    {{ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          const auto& x = p.mesh.points[i];
          append_num(s, x[0]);
          s += ' ';
          append_num(s, x[1]);
          s += ' ';
          append_num(s, x[2]);
          s += " 0\n";
        }
      }},
     {ItemsOf::cells,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        // Medit's element reference is the case code (0 without codes).
        for (std::uint64_t e = f; e < l; ++e) {
          for (std::uint32_t v : p.mesh.tets[e]) {
            append_num(s, std::uint64_t{v} + 1);
            s += ' ';
          }
          append_num(s, std::uint64_t{p.mesh.tet_case.empty() ? 0u : p.mesh.tet_case[e]});
          s += '\n';
        }
      }}},
    medit_text};

// ---- surfaces ----

std::string ply_text(std::size_t i, const MeshTotals& t) {
  if (i != 0) return "";
  // uint indices past 2^31-1 points; the bytes of an index are the same either way.
  const bool wide = t.points > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  return "ply\nformat binary_little_endian 1.0\ncomment written by tptd\nelement vertex " +
         u(t.points) + "\nproperty double x\nproperty double y\nproperty double z\n" +
         (t.values ? "property double value\n" : "") + "element face " + u(t.cells) +
         "\nproperty list uchar " + (wide ? "uint" : "int") + " vertex_indices\nend_header\n";
}

const Layout<TriMesh> kPly{
    {{ItemsOf::points,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        const bool values = !p.mesh.point_values.empty();
        for (std::uint64_t i = f; i < l; ++i) {
          for (double c : p.mesh.points[i]) append_le(s, c);
          if (values) append_le(s, p.mesh.point_values[i]);
        }
      }},
     {ItemsOf::cells,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          append_le<std::uint8_t>(s, 3);
          for (std::uint32_t v : p.mesh.triangles[i]) append_le<std::uint32_t>(s, v);
        }
      }}},
    ply_text};

std::string obj_text(std::size_t i, const MeshTotals& t) {
  if (i != 0) return "";
  return "# written by tptd: " + u(t.points) + " vertices, " + u(t.cells) + " triangles\n";
}

const Layout<TriMesh> kObj{
    {{ItemsOf::points,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          s += "v ";
          append_point_line(s, p.mesh.points[i]);
        }
      }},
     {ItemsOf::cells,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          s += 'f';
          for (std::uint32_t v : p.mesh.triangles[i]) {
            s += ' ';
            append_num(s, std::uint64_t{v} + 1);
          }
          s += '\n';
        }
      }}},
    obj_text};

}  // namespace

const Layout<TetMesh>& tet_layout(TetFormat format) {
  switch (format) {
    case TetFormat::msh41:
      return kMsh41;
    case TetFormat::msh22:
      return kMsh22;
    case TetFormat::medit:
      return kMedit;
    case TetFormat::vtu:
      break;
  }
  throw OutputError("internal: .vtu has no section layout");
}

const Layout<TriMesh>& tri_layout(SurfaceFormat format) {
  switch (format) {
    case SurfaceFormat::ply:
      return kPly;
    case SurfaceFormat::obj:
      break;
  }
  return kObj;
}

}  // namespace tptd::io::detail
