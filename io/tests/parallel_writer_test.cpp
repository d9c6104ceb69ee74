// The block-parallel writers: the bytes do not depend on the thread count, multi-block meshes
// parse back to the same mesh, and --compress's zlib VTU reads back (through the VTU reader and
// by inflating each block of the header independently, here).
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <random>

#include "io_test_util.h"
#include "mesh_parsers.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::test {
namespace {

// Enough points and tets for several encoding blocks (2^15 items) and zlib blocks (2^18 bytes).
TetMesh big_tet_mesh(std::size_t nt = 100003) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-1e3, 1e3);
  TetMesh m;
  for (std::size_t i = 0; i < nt + 3; ++i) {
    m.points.push_back({coord(rng), coord(rng) * 1e-9, std::round(coord(rng))});
    m.point_values.push_back(coord(rng) / 7);
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const auto i = static_cast<std::uint32_t>(t);
    m.tets.push_back({i, i + 3, i + 1, i + 2});
    m.tet_case.push_back(static_cast<std::uint8_t>(rng() % 6));
  }
  return m;
}

TriMesh big_tri_mesh(std::size_t nf = 70001) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> coord(-5, 5);
  TriMesh m;
  for (std::size_t i = 0; i < nf + 2; ++i) {
    m.points.push_back({coord(rng), coord(rng), coord(rng)});
    m.point_values.push_back(coord(rng));
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const auto i = static_cast<std::uint32_t>(f);
    m.triangles.push_back({i, i + 2, i + 1});
  }
  return m;
}

TEST(ParallelWriters, TetFilesAreByteIdenticalForAnyThreadCountAndParseBack) {
  TempDir dir;
  const TetMesh m = big_tet_mesh();
  const std::pair<TetFormat, const char*> formats[] = {{TetFormat::vtu, "m.vtu"},
                                                       {TetFormat::msh41, "m.msh"},
                                                       {TetFormat::msh22, "m22.msh"},
                                                       {TetFormat::medit, "m.mesh"}};
  for (const auto& [format, name] : formats) {
    SCOPED_TRACE(name);
    write_tet_mesh(dir.file(name), m, format);  // default: one thread
    const std::string one = read_bytes(dir.file(name));
    for (unsigned threads : {2u, 3u, 8u, 0u}) {
      write_tet_mesh(dir.file(name), m, format, {threads, false});
      EXPECT_EQ(read_bytes(dir.file(name)), one) << threads << " threads";
    }
    TetMesh back;
    switch (format) {
      case TetFormat::vtu:
        back = parse_vtu(one);
        break;
      case TetFormat::msh41:
        back = parse_msh41(one);
        break;
      case TetFormat::msh22:
        back = parse_msh22(one);
        break;
      case TetFormat::medit:
        back = parse_medit(one);
        break;
    }
    EXPECT_EQ(back.points, m.points);
    EXPECT_EQ(back.tets, m.tets);
    EXPECT_EQ(back.tet_case, m.tet_case);
    if (format != TetFormat::medit) {
      EXPECT_EQ(back.point_values, m.point_values);
    }
  }
}

TEST(ParallelWriters, PlyIsByteIdenticalForAnyThreadCountAndParsesBack) {
  TempDir dir;
  const TriMesh m = big_tri_mesh();
  write_tri_mesh(dir.file("s.ply"), m, SurfaceFormat::ply);
  const std::string one = read_bytes(dir.file("s.ply"));
  for (unsigned threads : {2u, 5u}) {
    write_tri_mesh(dir.file("s.ply"), m, SurfaceFormat::ply, {threads, false});
    EXPECT_EQ(read_bytes(dir.file("s.ply")), one) << threads << " threads";
  }
  const TriMesh back = parse_ply(one);
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.point_values, m.point_values);
  EXPECT_EQ(back.triangles, m.triangles);
}

// The bytes after offset `offset` of the appended data, inflated block by block as the VTK header
// (UInt64 nblocks, block size, last partial size, compressed sizes) says.
std::string inflate_vtk_array(const std::string& file, std::size_t offset) {
  const std::size_t start = file.find("<AppendedData encoding=\"raw\">");
  const std::size_t data = file.find('_', start) + 1 + offset;
  auto word = [&](std::size_t i) {
    std::uint64_t v;
    std::memcpy(&v, file.data() + data + 8 * i, 8);
    return v;
  };
  const std::uint64_t nblocks = word(0), block = word(1), last = word(2);
  std::string out;
  std::size_t at = data + 8 * (3 + nblocks);
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    const std::uint64_t csize = word(3 + b);
    uLongf usize = (b + 1 == nblocks && last) ? last : block;
    std::string buf(usize, '\0');
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(buf.data()), &usize,
                         reinterpret_cast<const Bytef*>(file.data() + at), csize),
              Z_OK);
    EXPECT_EQ(usize, (b + 1 == nblocks && last) ? last : block);
    out += buf;
    at += csize;
  }
  return out;
}

TEST(CompressedVtu, ReadsBackThroughTheReaderAndIsIdenticalForAnyThreadCount) {
  TempDir dir;
  const TetMesh m = big_tet_mesh();
  write_tet_mesh(dir.file("z.vtu"), m, TetFormat::vtu, {1, true});
  const std::string one = read_bytes(dir.file("z.vtu"));
  EXPECT_NE(one.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
  for (unsigned threads : {2u, 4u}) {
    write_tet_mesh(dir.file("z.vtu"), m, TetFormat::vtu, {threads, true});
    EXPECT_EQ(read_bytes(dir.file("z.vtu")), one) << threads << " threads";
  }
  const TetMesh back = read_tet_mesh(dir.file("z.vtu"));
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.point_values, m.point_values);
  EXPECT_EQ(back.tets, m.tets);
  EXPECT_EQ(back.tet_case, m.tet_case);
  // The first array (point values, offset 0) spans several blocks and inflates to the raw bytes.
  const std::string values = inflate_vtk_array(one, 0);
  ASSERT_EQ(values.size(), 8 * m.point_values.size());
  EXPECT_EQ(std::memcmp(values.data(), m.point_values.data(), values.size()), 0);
  write_tet_mesh(dir.file("raw.vtu"), m, TetFormat::vtu);
  EXPECT_LT(one.size(), read_bytes(dir.file("raw.vtu")).size());
}

TEST(CompressedVtu, EmptyMeshReadsBackAndOtherFormatsRefuseCompression) {
  TempDir dir;
  write_tet_mesh(dir.file("e.vtu"), TetMesh{}, TetFormat::vtu, {2, true});
  // the reader parses the whole file, then refuses it for being empty (read_mesh.h)
  try {
    read_tet_mesh(dir.file("e.vtu"));
    ADD_FAILURE() << "an empty mesh read without an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty mesh: no tetrahedra (0 points)"), std::string::npos)
        << e.what();
  }
  const TetMesh m = big_tet_mesh(10);
  EXPECT_THROW(write_tet_mesh(dir.file("m.msh"), m, TetFormat::msh41, {1, true}), OutputError);
  EXPECT_THROW(write_tri_mesh(dir.file("s.ply"), big_tri_mesh(3), SurfaceFormat::ply, {1, true}),
               OutputError);
  EXPECT_FALSE(exists(dir.file("m.msh")));
  EXPECT_FALSE(exists(dir.file("s.ply")));
}

}  // namespace
}  // namespace tptd::io::test
