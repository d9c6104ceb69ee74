// Mesh writers: VTK XML UnstructuredGrid (.vtu, appended raw binary), Gmsh MSH 4.1 and 2.2 (ASCII),
// Medit .mesh (ASCII), binary little-endian PLY, OBJ. All through AtomicFile.
#include "tptd/io/write_mesh.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include "tptd/io/atomic_file.h"

namespace tptd::io {

namespace {

bool ends_with_ci(const std::string& s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    char c = s[s.size() - suffix.size() + i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != suffix[i]) return false;
  }
  return true;
}

// Text and little-endian binary output on top of AtomicFile, through a local buffer.
class Out {
 public:
  explicit Out(const std::string& path) : file_(path) {}
  Out& operator<<(std::string_view s) {
    if (s.size() > kSize - used_) {
      flush();
      if (s.size() > kSize) {
        file_.write(s);
        return *this;
      }
    }
    std::memcpy(buf_ + used_, s.data(), s.size());
    used_ += s.size();
    return *this;
  }
  Out& operator<<(char c) {
    if (used_ == kSize) flush();
    buf_[used_++] = c;
    return *this;
  }
  Out& num(double v) {
    if (kSize - used_ < 32) flush();
    const auto r = std::to_chars(buf_ + used_, buf_ + kSize, v);
    used_ = static_cast<std::size_t>(r.ptr - buf_);
    return *this;
  }
  Out& num(std::uint64_t v) {
    if (kSize - used_ < 24) flush();
    const auto r = std::to_chars(buf_ + used_, buf_ + kSize, v);
    used_ = static_cast<std::size_t>(r.ptr - buf_);
    return *this;
  }
  template <typename T>
  void le(T v) {
    if (kSize - used_ < sizeof(T)) flush();
    unsigned char* b = reinterpret_cast<unsigned char*>(buf_ + used_);
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    used_ += sizeof(T);
  }
  void commit() {
    flush();
    file_.commit();
  }

 private:
  void flush() {
    file_.write(buf_, used_);
    used_ = 0;
  }
  static constexpr std::size_t kSize = 1 << 16;
  AtomicFile file_;
  char buf_[kSize];
  std::size_t used_ = 0;
};

std::string u(std::uint64_t v) { return std::to_string(v); }

template <typename Mesh>
void check_common(const std::string& path, const Mesh& mesh) {
  if (!mesh.point_values.empty() && mesh.point_values.size() != mesh.points.size())
    throw OutputError(path + ": mesh has " + u(mesh.point_values.size()) + " point values for " +
                      u(mesh.points.size()) + " points");
  if (mesh.points.size() > std::numeric_limits<std::uint32_t>::max())
    throw OutputError(path + ": mesh has too many points");
}

template <typename Cells>
void check_indices(const std::string& path, const Cells& cells, std::size_t npoints) {
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::uint32_t v : cells[c])
      if (v >= npoints)
        throw OutputError(path + ": cell " + u(c) + " refers to point " + u(v) + " of " + u(npoints));
}

void check_tet_mesh(const std::string& path, const TetMesh& mesh) {
  check_common(path, mesh);
  if (!mesh.tet_case.empty() && mesh.tet_case.size() != mesh.tets.size())
    throw OutputError(path + ": mesh has " + u(mesh.tet_case.size()) + " case codes for " +
                      u(mesh.tets.size()) + " tets");
  check_indices(path, mesh.tets, mesh.points.size());
}

// ---- VTU ----

void write_vtu(const std::string& path, const TetMesh& mesh) {
  const std::uint64_t np = mesh.points.size(), nt = mesh.tets.size();
  const bool values = !mesh.point_values.empty(), cases = !mesh.tet_case.empty();
  // Int32 connectivity/offsets when they fit, Int64 otherwise.
  const bool wide = 4 * nt > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()) ||
                    np > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  const std::uint64_t isz = wide ? 8 : 4;
  const char* itype = wide ? "Int64" : "Int32";
  std::uint64_t offset = 0;
  const std::uint64_t off_value = offset;
  if (values) offset += 8 + 8 * np;
  const std::uint64_t off_case = offset;
  if (cases) offset += 8 + nt;
  const std::uint64_t off_points = offset;
  offset += 8 + 24 * np;
  const std::uint64_t off_conn = offset;
  offset += 8 + 4 * nt * isz;
  const std::uint64_t off_offsets = offset;
  offset += 8 + nt * isz;
  const std::uint64_t off_types = offset;

  Out out(path);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << u(np) << "\" NumberOfCells=\"" << u(nt) << "\">\n";
  if (values)
    out << "      <PointData Scalars=\"value\">\n"
           "        <DataArray type=\"Float64\" Name=\"value\" format=\"appended\" offset=\""
        << u(off_value) << "\"/>\n      </PointData>\n";
  if (cases)
    out << "      <CellData Scalars=\"case\">\n"
           "        <DataArray type=\"UInt8\" Name=\"case\" format=\"appended\" offset=\""
        << u(off_case) << "\"/>\n      </CellData>\n";
  out << "      <Points>\n"
         "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"appended\" offset=\""
      << u(off_points) << "\"/>\n      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"" << itype << "\" Name=\"connectivity\" format=\"appended\" offset=\""
      << u(off_conn) << "\"/>\n"
      << "        <DataArray type=\"" << itype << "\" Name=\"offsets\" format=\"appended\" offset=\""
      << u(off_offsets) << "\"/>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" << u(off_types)
      << "\"/>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";
  if (values) {
    out.le<std::uint64_t>(8 * np);
    for (double v : mesh.point_values) out.le(v);
  }
  if (cases) {
    out.le<std::uint64_t>(nt);
    for (std::uint8_t c : mesh.tet_case) out.le(c);
  }
  out.le<std::uint64_t>(24 * np);
  for (const auto& p : mesh.points)
    for (double c : p) out.le(c);
  out.le<std::uint64_t>(4 * nt * isz);
  for (const auto& t : mesh.tets)
    for (std::uint32_t v : t) {
      if (wide) out.le<std::int64_t>(v);
      else out.le<std::int32_t>(static_cast<std::int32_t>(v));
    }
  out.le<std::uint64_t>(nt * isz);
  for (std::uint64_t c = 1; c <= nt; ++c) {
    if (wide) out.le<std::int64_t>(static_cast<std::int64_t>(4 * c));
    else out.le<std::int32_t>(static_cast<std::int32_t>(4 * c));
  }
  out.le<std::uint64_t>(nt);
  for (std::uint64_t c = 0; c < nt; ++c) out.le<std::uint8_t>(10);
  out << "\n  </AppendedData>\n</VTKFile>\n";
  out.commit();
}

// ---- Gmsh ----

void write_msh_data(Out& out, const char* section, const char* name, std::uint64_t count,
                    bool v41, const auto& value_of) {
  (void)v41;
  out << "$" << section << "\n1\n\"" << name << "\"\n1\n0\n3\n0\n1\n" << u(count) << "\n";
  for (std::uint64_t i = 0; i < count; ++i) {
    out.num(i + 1) << ' ';
    out.num(value_of(i)) << '\n';
  }
  out << "$End" << section << "\n";
}

void write_msh(const std::string& path, const TetMesh& mesh, bool v41) {
  const std::uint64_t np = mesh.points.size(), nt = mesh.tets.size();
  Out out(path);
  out << (v41 ? "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n" : "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  out << "$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n";
  if (v41) {
    // One volume entity (tag 1, physical group 1) holding every node and tet.
    Point3 lo{0, 0, 0}, hi{0, 0, 0};
    if (np) {
      lo = hi = mesh.points[0];
      for (const auto& p : mesh.points)
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
        }
    }
    out << "$Entities\n0 0 0 1\n1 ";
    for (int a = 0; a < 3; ++a) out.num(lo[a]) << ' ';
    for (int a = 0; a < 3; ++a) out.num(hi[a]) << ' ';
    out << "1 1 0\n$EndEntities\n";
    out << "$Nodes\n";
    if (np) {
      out << "1 " << u(np) << " 1 " << u(np) << "\n3 1 0 " << u(np) << "\n";
      for (std::uint64_t i = 1; i <= np; ++i) out.num(i) << '\n';
      for (const auto& p : mesh.points) {
        out.num(p[0]) << ' ';
        out.num(p[1]) << ' ';
        out.num(p[2]) << '\n';
      }
    } else {
      out << "0 0 0 0\n";
    }
    out << "$EndNodes\n$Elements\n";
    if (nt) {
      out << "1 " << u(nt) << " 1 " << u(nt) << "\n3 1 4 " << u(nt) << "\n";
      for (std::uint64_t e = 0; e < nt; ++e) {
        out.num(e + 1);
        for (std::uint32_t v : mesh.tets[e]) out << ' ', out.num(std::uint64_t{v} + 1);
        out << '\n';
      }
    } else {
      out << "0 0 0 0\n";
    }
    out << "$EndElements\n";
  } else {
    out << "$Nodes\n" << u(np) << "\n";
    for (std::uint64_t i = 0; i < np; ++i) {
      out.num(i + 1) << ' ';
      out.num(mesh.points[i][0]) << ' ';
      out.num(mesh.points[i][1]) << ' ';
      out.num(mesh.points[i][2]) << '\n';
    }
    out << "$EndNodes\n$Elements\n" << u(nt) << "\n";
    for (std::uint64_t e = 0; e < nt; ++e) {
      out.num(e + 1) << " 4 2 1 1";
      for (std::uint32_t v : mesh.tets[e]) out << ' ', out.num(std::uint64_t{v} + 1);
      out << '\n';
    }
    out << "$EndElements\n";
  }
  if (!mesh.point_values.empty() && np)
    write_msh_data(out, "NodeData", "value", np, v41, [&](std::uint64_t i) { return mesh.point_values[i]; });
  if (!mesh.tet_case.empty() && nt)
    write_msh_data(out, "ElementData", "case", nt, v41,
                   [&](std::uint64_t i) { return static_cast<std::uint64_t>(mesh.tet_case[i]); });
  out.commit();
}

// ---- Medit ----

void write_medit(const std::string& path, const TetMesh& mesh) {
  Out out(path);
  out << "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" << u(mesh.points.size()) << "\n";
  for (const auto& p : mesh.points) {
    out.num(p[0]) << ' ';
    out.num(p[1]) << ' ';
    out.num(p[2]) << " 0\n";
  }
  out << "\nTetrahedra\n" << u(mesh.tets.size()) << "\n";
  for (std::size_t e = 0; e < mesh.tets.size(); ++e) {
    for (std::uint32_t v : mesh.tets[e]) out.num(std::uint64_t{v} + 1) << ' ';
    out.num(std::uint64_t{mesh.tet_case.empty() ? 0u : mesh.tet_case[e]}) << '\n';
  }
  out << "\nEnd\n";
  out.commit();
}

// ---- surfaces ----

void write_ply(const std::string& path, const TriMesh& mesh) {
  const bool values = !mesh.point_values.empty();
  const bool wide = mesh.points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  Out out(path);
  out << "ply\nformat binary_little_endian 1.0\ncomment written by tptd\nelement vertex "
      << u(mesh.points.size()) << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (values) out << "property double value\n";
  out << "element face " << u(mesh.triangles.size()) << "\nproperty list uchar "
      << (wide ? "uint" : "int") << " vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    for (double c : mesh.points[i]) out.le(c);
    if (values) out.le(mesh.point_values[i]);
  }
  for (const auto& t : mesh.triangles) {
    out.le<std::uint8_t>(3);
    for (std::uint32_t v : t) {
      if (wide) out.le<std::uint32_t>(v);
      else out.le<std::int32_t>(static_cast<std::int32_t>(v));
    }
  }
  out.commit();
}

void write_obj(const std::string& path, const TriMesh& mesh) {
  Out out(path);
  out << "# written by tptd: " << u(mesh.points.size()) << " vertices, " << u(mesh.triangles.size())
      << " triangles\n";
  for (const auto& p : mesh.points) {
    out << "v ";
    out.num(p[0]) << ' ';
    out.num(p[1]) << ' ';
    out.num(p[2]) << '\n';
  }
  for (const auto& t : mesh.triangles) {
    out << 'f';
    for (std::uint32_t v : t) out << ' ', out.num(std::uint64_t{v} + 1);
    out << '\n';
  }
  out.commit();
}

}  // namespace

TetFormat tet_format_for(const std::string& path, bool msh22) {
  if (ends_with_ci(path, ".vtu")) return TetFormat::vtu;
  if (ends_with_ci(path, ".msh")) return msh22 ? TetFormat::msh22 : TetFormat::msh41;
  if (ends_with_ci(path, ".mesh")) return TetFormat::medit;
  throw OutputError(path + ": unknown tetrahedral mesh format (expected .vtu, .msh or .mesh)");
}

SurfaceFormat surface_format_for(const std::string& path) {
  if (ends_with_ci(path, ".ply")) return SurfaceFormat::ply;
  if (ends_with_ci(path, ".obj")) return SurfaceFormat::obj;
  throw OutputError(path + ": unknown surface format (expected .ply or .obj)");
}

void write_tet_mesh(const std::string& path, const TetMesh& mesh, TetFormat format) {
  check_tet_mesh(path, mesh);
  switch (format) {
    case TetFormat::vtu: write_vtu(path, mesh); return;
    case TetFormat::msh41: write_msh(path, mesh, true); return;
    case TetFormat::msh22: write_msh(path, mesh, false); return;
    case TetFormat::medit: write_medit(path, mesh); return;
  }
  throw OutputError(path + ": unknown tetrahedral mesh format");
}

void write_tri_mesh(const std::string& path, const TriMesh& mesh, SurfaceFormat format) {
  check_common(path, mesh);
  check_indices(path, mesh.triangles, mesh.points.size());
  switch (format) {
    case SurfaceFormat::ply: write_ply(path, mesh); return;
    case SurfaceFormat::obj: write_obj(path, mesh); return;
  }
  throw OutputError(path + ": unknown surface format");
}

}  // namespace tptd::io
