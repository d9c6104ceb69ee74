// VTK XML UnstructuredGrid (.vtu): appended raw binary, optionally zlib-compressed in blocks as
// vtkZLibDataCompressor does. The arrays are encoded on WriteOptions::threads threads
// (parallel_blocks.h), or written straight from memory when that is already the file's bytes.
#include "vtu_writer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

#include <zlib.h>

#include "mesh_out.h"

namespace tptd::io::detail {

namespace {

static_assert(sizeof(std::array<std::uint32_t, 4>) == 16 &&
                  sizeof(std::array<std::uint32_t, 3>) == 12,
              "cells are read as contiguous ids");

// One appended DataArray: `count` items of `item_size` bytes, little-endian. `memory` is the
// payload as it lies in memory when that is already the file's bytes (little-endian host, same
// type), else nullptr and `encode` produces items [first, last).
struct VtuArray {
  std::uint64_t count = 0, item_size = 0;
  const void* memory = nullptr;
  EncodeItems encode;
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
  encode_in_blocks(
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

}  // namespace

VtuMesh vtu_view(const TetMesh& mesh) {
  return {mesh.points,
          mesh.point_values,
          {mesh.tets.empty() ? nullptr : mesh.tets[0].data(), 4 * mesh.tets.size()},
          4,
          10,
          mesh.tet_case};
}

VtuMesh vtu_view(const TriMesh& mesh) {
  return {mesh.points,
          mesh.point_values,
          {mesh.triangles.empty() ? nullptr : mesh.triangles[0].data(), 3 * mesh.triangles.size()},
          3,
          5,
          {}};
}

std::string vtk_file_attributes(const WriteOptions& o) {
  return std::string("version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"") +
         (o.compress ? " compressor=\"vtkZLibDataCompressor\"" : "");
}

void write_vtu(const std::string& path, const VtuMesh& mesh, const WriteOptions& o) {
  const std::uint64_t np = mesh.points.size(), nids = mesh.connectivity.size();
  const std::uint64_t nc = nids / mesh.arity;
  const bool values = mesh.always_values || !mesh.values.empty();
  const bool cases = mesh.always_cases || !mesh.cases.empty();
  // Int32 connectivity/offsets when they fit, Int64 otherwise.
  const bool wide = nids > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()) ||
                    np > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  const std::uint64_t isz = wide ? 8 : 4;
  const char* itype = wide ? "Int64" : "Int32";
  constexpr bool little = std::endian::native == std::endian::little;
  const std::uint64_t arity = mesh.arity;
  const std::uint8_t cell_type = mesh.cell_type;

  std::vector<VtuArray> arrays;  // in appended order
  if (values)
    arrays.push_back({np, 8, little ? mesh.values.data() : nullptr,
                      [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                        for (std::uint64_t i = f; i < l; ++i) append_le(s, mesh.values[i]);
                      }});
  if (cases) arrays.push_back({nc, 1, mesh.cases.data(), nullptr});
  arrays.push_back({np, 24, little ? mesh.points.data() : nullptr,
                    [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                      for (std::uint64_t i = f; i < l; ++i)
                        for (double c : mesh.points[i]) append_le(s, c);
                    }});
  // Indices are < points.size() <= INT32_MAX when not wide: the uint32 bits are the int32's.
  arrays.push_back({nids, isz, little && !wide ? mesh.connectivity.data() : nullptr,
                    [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                      for (std::uint64_t i = f; i < l; ++i) {
                        const std::uint32_t v = mesh.connectivity[i];
                        if (wide)
                          append_le<std::int64_t>(s, v);
                        else
                          append_le<std::int32_t>(s, static_cast<std::int32_t>(v));
                      }
                    }});
  arrays.push_back({nc, isz, nullptr, [&](std::uint64_t f, std::uint64_t l, std::string& s) {
                      for (std::uint64_t c = f + 1; c <= l; ++c) {
                        if (wide)
                          append_le<std::int64_t>(s, static_cast<std::int64_t>(arity * c));
                        else
                          append_le<std::int32_t>(s, static_cast<std::int32_t>(arity * c));
                      }
                    }});
  arrays.push_back({nc, 1, nullptr, [cell_type](std::uint64_t f, std::uint64_t l, std::string& s) {
                      s.append(l - f, static_cast<char>(cell_type));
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

  Out out(path, o);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" " << vtk_file_attributes(o)
      << ">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << u(np) << "\" NumberOfCells=\"" << u(nc) << "\">\n";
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

}  // namespace tptd::io::detail
