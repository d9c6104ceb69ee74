// Mesh writers: VTK XML UnstructuredGrid (.vtu, appended raw binary, optionally zlib-compressed),
// Gmsh MSH 4.1 and 2.2 (ASCII), Medit .mesh (ASCII), binary little-endian PLY, OBJ. All through
// AtomicFile. The long parts are encoded in fixed blocks of items on WriteOptions::threads threads
// (parallel_blocks.h) and written in order, so the bytes do not depend on the thread count.
#include "tptd/io/write_mesh.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include <thread>
#include <vector>

#include <zlib.h>

#include "parallel_blocks.h"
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
  // An encoded block (or any bytes): through the buffer when small, else straight to the file.
  void bytes(const std::string& block) { *this << std::string_view(block); }
  void bytes(const void* data, std::size_t size) {
    *this << std::string_view(static_cast<const char*>(data), size);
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

std::string u(std::uint64_t v) {
  return std::to_string(v);
}

// Items per encoded block (fixed: the output must not depend on the thread count).
constexpr std::uint64_t kBlockItems = 1 << 15;

unsigned thread_count(const WriteOptions& o) {
  if (o.threads != 0) return o.threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

// Text encoding into a block, as Out::num does (shortest round-trip doubles).
void append_num(std::string& s, double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}
void append_num(std::string& s, std::uint64_t v) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}
template <typename T>
void append_le(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

// Items [0, count) encoded by `encode` in blocks on the options' threads, written to `out` in
// order.
void write_blocks(Out& out, std::uint64_t count, const WriteOptions& o,
                  const detail::EncodeItems& encode) {
  detail::encode_in_blocks(count, kBlockItems, thread_count(o), encode,
                           [&](const std::string& block) { out.bytes(block); });
}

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
        throw OutputError(path + ": cell " + u(c) + " refers to point " + u(v) + " of " +
                          u(npoints));
}

void check_tet_mesh(const std::string& path, const TetMesh& mesh) {
  check_common(path, mesh);
  if (!mesh.tet_case.empty() && mesh.tet_case.size() != mesh.tets.size())
    throw OutputError(path + ": mesh has " + u(mesh.tet_case.size()) + " case codes for " +
                      u(mesh.tets.size()) + " tets");
  check_indices(path, mesh.tets, mesh.points.size());
}

// ---- VTU ----

// One appended DataArray: `count` items of `item_size` bytes, little-endian. `memory` is the
// payload as it lies in memory when that is already the file's bytes (little-endian host, same
// type), else nullptr and `encode` produces items [first, last).
struct VtuArray {
  std::uint64_t count = 0, item_size = 0;
  const void* memory = nullptr;
  detail::EncodeItems encode;
  std::uint64_t bytes() const { return count * item_size; }
};

// Bytes [begin, end) of the array's payload, appended to out.
void append_payload(const VtuArray& a, std::uint64_t begin, std::uint64_t end, std::string& out) {
  if (a.memory) {
    out.append(static_cast<const char*>(a.memory) + begin, end - begin);
    return;
  }
  const std::uint64_t first = begin / a.item_size, last = (end + a.item_size - 1) / a.item_size;
  std::string items;
  a.encode(first, last, items);
  out.append(items, begin - first * a.item_size, end - begin);
}

// Uncompressed block size of the zlib-compressed arrays (VTK's reader takes any size).
constexpr std::uint64_t kZlibBlock = 1 << 18;

// An array compressed as vtkZLibDataCompressor writes it: header (UInt64) number of blocks,
// block size, size of the last block if partial (else 0), each block's compressed size; then the
// blocks (each a zlib stream of its kZlibBlock bytes, compress2 at level 1).
std::string compressed_payload(const VtuArray& a, const WriteOptions& o, const std::string& path) {
  const std::uint64_t total = a.bytes();
  const std::uint64_t nblocks = (total + kZlibBlock - 1) / kZlibBlock;
  std::vector<std::uint64_t> sizes;
  std::string data;
  detail::encode_in_blocks(
      nblocks, 1, thread_count(o),
      [&](std::uint64_t first, std::uint64_t last, std::string& out) {
        std::string raw;
        for (std::uint64_t b = first; b < last; ++b) {
          raw.clear();
          append_payload(a, b * kZlibBlock, std::min(total, (b + 1) * kZlibBlock), raw);
          uLongf n = compressBound(static_cast<uLong>(raw.size()));
          const std::size_t at = out.size();
          out.resize(at + 8 + n);
          if (compress2(reinterpret_cast<Bytef*>(&out[at + 8]), &n,
                        reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                        1) != Z_OK)
            throw OutputError(path + ": zlib compression failed");
          out.resize(at + 8 + n);
          const std::uint64_t size = n;
          std::memcpy(&out[at], &size, 8);  // this process's byte order: read back below
        }
      },
      [&](const std::string& block) {
        std::uint64_t size = 0;
        std::memcpy(&size, block.data(), 8);
        sizes.push_back(size);
        data.append(block, 8, std::string::npos);
      });
  std::string payload;
  append_le<std::uint64_t>(payload, nblocks);
  append_le<std::uint64_t>(payload, kZlibBlock);
  append_le<std::uint64_t>(payload, total % kZlibBlock);
  for (std::uint64_t size : sizes) append_le<std::uint64_t>(payload, size);
  payload += data;
  return payload;
}

void write_vtu(const std::string& path, const TetMesh& mesh, const WriteOptions& o) {
  const std::uint64_t np = mesh.points.size(), nt = mesh.tets.size();
  const bool values = !mesh.point_values.empty(), cases = !mesh.tet_case.empty();
  // Int32 connectivity/offsets when they fit, Int64 otherwise.
  const bool wide = 4 * nt > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()) ||
                    np > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  const std::uint64_t isz = wide ? 8 : 4;
  const char* itype = wide ? "Int64" : "Int32";
  constexpr bool little = std::endian::native == std::endian::little;

  std::vector<VtuArray> arrays;  // in appended order
  if (values)
    arrays.push_back({np, 8, little ? mesh.point_values.data() : nullptr,
                      [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                        for (std::uint64_t i = f; i < l; ++i) append_le(s, mesh.point_values[i]);
                      }});
  if (cases) arrays.push_back({nt, 1, mesh.tet_case.data(), nullptr});
  arrays.push_back({np, 24, little ? mesh.points.data() : nullptr,
                    [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                      for (std::uint64_t i = f; i < l; ++i)
                        for (double c : mesh.points[i]) append_le(s, c);
                    }});
  // Tet indices are < points.size() <= INT32_MAX when not wide: the uint32 bits are the int32's.
  arrays.push_back({4 * nt, isz, little && !wide ? mesh.tets.data() : nullptr,
                    [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                      for (std::uint64_t i = f; i < l; ++i) {
                        const std::uint32_t v = mesh.tets[i / 4][i % 4];
                        if (wide)
                          append_le<std::int64_t>(s, v);
                        else
                          append_le<std::int32_t>(s, static_cast<std::int32_t>(v));
                      }
                    }});
  arrays.push_back({nt, isz, nullptr, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                      for (std::uint64_t c = f + 1; c <= l; ++c) {
                        if (wide)
                          append_le<std::int64_t>(s, static_cast<std::int64_t>(4 * c));
                        else
                          append_le<std::int32_t>(s, static_cast<std::int32_t>(4 * c));
                      }
                    }});
  arrays.push_back({nt, 1, nullptr, [](std::uint64_t f, std::uint64_t l, std::string& s) {
                      s.append(l - f, char(10));
                    }});

  std::vector<std::string> packed;  // compressed payloads, when compressing
  std::vector<std::uint64_t> offsets;
  std::uint64_t offset = 0;
  for (const VtuArray& a : arrays) {
    offsets.push_back(offset);
    if (o.compress) {
      packed.push_back(compressed_payload(a, o, path));
      offset += packed.back().size();
    } else {
      offset += 8 + a.bytes();
    }
  }
  std::size_t next = 0;
  auto off = [&] { return u(offsets[next++]); };

  Out out(path);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\""
      << (o.compress ? " compressor=\"vtkZLibDataCompressor\"" : "") << ">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << u(np) << "\" NumberOfCells=\"" << u(nt) << "\">\n";
  if (values)
    out << "      <PointData Scalars=\"value\">\n"
           "        <DataArray type=\"Float64\" Name=\"value\" format=\"appended\" offset=\""
        << off() << "\"/>\n      </PointData>\n";
  if (cases)
    out << "      <CellData Scalars=\"case\">\n"
           "        <DataArray type=\"UInt8\" Name=\"case\" format=\"appended\" offset=\""
        << off() << "\"/>\n      </CellData>\n";
  out << "      <Points>\n"
         "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
         "format=\"appended\" offset=\""
      << off() << "\"/>\n      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"" << itype
      << "\" Name=\"connectivity\" format=\"appended\" offset=\"" << off() << "\"/>\n";
  out << "        <DataArray type=\"" << itype
      << "\" Name=\"offsets\" format=\"appended\" offset=\"" << off() << "\"/>\n";
  out << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" << off()
      << "\"/>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";
  for (std::size_t i = 0; i < arrays.size(); ++i) {
    const VtuArray& a = arrays[i];
    if (o.compress) {
      out.bytes(packed[i]);
      std::string().swap(packed[i]);
      continue;
    }
    out.le<std::uint64_t>(a.bytes());
    if (a.memory)
      out.bytes(a.memory, a.bytes());
    else
      write_blocks(out, a.count, o, a.encode);
  }
  out << "\n  </AppendedData>\n</VTKFile>\n";
  out.commit();
}

// ---- Gmsh ----

void write_msh_data(Out& out, const char* section, const char* name, std::uint64_t count,
                    const WriteOptions& o, const auto& value_of) {
  out << "$" << section << "\n1\n\"" << name << "\"\n1\n0\n3\n0\n1\n" << u(count) << "\n";
  write_blocks(out, count, o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
    for (std::uint64_t i = f; i < l; ++i) {
      append_num(s, i + 1);
      s += ' ';
      append_num(s, value_of(i));
      s += '\n';
    }
  });
  out << "$End" << section << "\n";
}

// "x y z\n" of a point.
void append_point_line(std::string& s, const Point3& p) {
  append_num(s, p[0]);
  s += ' ';
  append_num(s, p[1]);
  s += ' ';
  append_num(s, p[2]);
  s += '\n';
}

void write_msh(const std::string& path, const TetMesh& mesh, bool v41, const WriteOptions& o) {
  const std::uint64_t np = mesh.points.size(), nt = mesh.tets.size();
  Out out(path);
  out << (v41 ? "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
              : "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  out << "$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n";
  auto tet_line = [&](std::string& s, std::uint64_t e) {
    for (std::uint32_t v : mesh.tets[e]) {
      s += ' ';
      append_num(s, std::uint64_t{v} + 1);
    }
    s += '\n';
  };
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
      write_blocks(out, np, o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f + 1; i <= l; ++i) {
          append_num(s, i);
          s += '\n';
        }
      });
      write_blocks(out, np, o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) append_point_line(s, mesh.points[i]);
      });
    } else {
      out << "0 0 0 0\n";
    }
    out << "$EndNodes\n$Elements\n";
    if (nt) {
      out << "1 " << u(nt) << " 1 " << u(nt) << "\n3 1 4 " << u(nt) << "\n";
      write_blocks(out, nt, o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t e = f; e < l; ++e) {
          append_num(s, e + 1);
          tet_line(s, e);
        }
      });
    } else {
      out << "0 0 0 0\n";
    }
    out << "$EndElements\n";
  } else {
    out << "$Nodes\n" << u(np) << "\n";
    write_blocks(out, np, o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
      for (std::uint64_t i = f; i < l; ++i) {
        append_num(s, i + 1);
        s += ' ';
        append_point_line(s, mesh.points[i]);
      }
    });
    out << "$EndNodes\n$Elements\n" << u(nt) << "\n";
    write_blocks(out, nt, o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
      for (std::uint64_t e = f; e < l; ++e) {
        append_num(s, e + 1);
        s += " 4 2 1 1";
        tet_line(s, e);
      }
    });
    out << "$EndElements\n";
  }
  if (!mesh.point_values.empty() && np)
    write_msh_data(out, "NodeData", "value", np, o,
                   [&](std::uint64_t i) { return mesh.point_values[i]; });
  if (!mesh.tet_case.empty() && nt)
    write_msh_data(out, "ElementData", "case", nt, o,
                   [&](std::uint64_t i) { return static_cast<std::uint64_t>(mesh.tet_case[i]); });
  out.commit();
}

// ---- Medit ----

void write_medit(const std::string& path, const TetMesh& mesh, const WriteOptions& o) {
  Out out(path);
  out << "MeshVersionFormatted 2\n\nDimension 3\n\nVertices\n" << u(mesh.points.size()) << "\n";
  write_blocks(out, mesh.points.size(), o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
    for (std::uint64_t i = f; i < l; ++i) {
      const auto& p = mesh.points[i];
      append_num(s, p[0]);
      s += ' ';
      append_num(s, p[1]);
      s += ' ';
      append_num(s, p[2]);
      s += " 0\n";
    }
  });
  out << "\nTetrahedra\n" << u(mesh.tets.size()) << "\n";
  write_blocks(out, mesh.tets.size(), o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
    for (std::uint64_t e = f; e < l; ++e) {
      for (std::uint32_t v : mesh.tets[e]) {
        append_num(s, std::uint64_t{v} + 1);
        s += ' ';
      }
      append_num(s, std::uint64_t{mesh.tet_case.empty() ? 0u : mesh.tet_case[e]});
      s += '\n';
    }
  });
  out << "\nEnd\n";
  out.commit();
}

// ---- surfaces ----

void write_ply(const std::string& path, const TriMesh& mesh, const WriteOptions& o) {
  const bool values = !mesh.point_values.empty();
  const bool wide =
      mesh.points.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  Out out(path);
  out << "ply\nformat binary_little_endian 1.0\ncomment written by tptd\nelement vertex "
      << u(mesh.points.size()) << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (values) out << "property double value\n";
  out << "element face " << u(mesh.triangles.size()) << "\nproperty list uchar "
      << (wide ? "uint" : "int") << " vertex_indices\nend_header\n";
  write_blocks(out, mesh.points.size(), o, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
    for (std::uint64_t i = f; i < l; ++i) {
      for (double c : mesh.points[i]) append_le(s, c);
      if (values) append_le(s, mesh.point_values[i]);
    }
  });
  write_blocks(out, mesh.triangles.size(), o,
               [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                 for (std::uint64_t i = f; i < l; ++i) {
                   append_le<std::uint8_t>(s, 3);
                   for (std::uint32_t v : mesh.triangles[i]) {
                     if (wide)
                       append_le<std::uint32_t>(s, v);
                     else
                       append_le<std::int32_t>(s, static_cast<std::int32_t>(v));
                   }
                 }
               });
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

void write_tet_mesh(const std::string& path, const TetMesh& mesh, TetFormat format,
                    const WriteOptions& options) {
  check_tet_mesh(path, mesh);
  if (options.compress && format != TetFormat::vtu)
    throw OutputError(path + ": compression is only available for .vtu output");
  switch (format) {
    case TetFormat::vtu:
      write_vtu(path, mesh, options);
      return;
    case TetFormat::msh41:
      write_msh(path, mesh, true, options);
      return;
    case TetFormat::msh22:
      write_msh(path, mesh, false, options);
      return;
    case TetFormat::medit:
      write_medit(path, mesh, options);
      return;
  }
  throw OutputError(path + ": unknown tetrahedral mesh format");
}

void write_tri_mesh(const std::string& path, const TriMesh& mesh, SurfaceFormat format,
                    const WriteOptions& options) {
  check_common(path, mesh);
  check_indices(path, mesh.triangles, mesh.points.size());
  if (options.compress) throw OutputError(path + ": compression is only available for .vtu output");
  switch (format) {
    case SurfaceFormat::ply:
      write_ply(path, mesh, options);
      return;
    case SurfaceFormat::obj:
      write_obj(path, mesh);
      return;
  }
  throw OutputError(path + ": unknown surface format");
}

}  // namespace tptd::io
