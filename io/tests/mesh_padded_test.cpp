// The padded layout of the single-file mesh formats (mesh_layouts.h): a mesh of at least 2^16
// points + cells has each big section start at a multiple of 4096 bytes, the pads being what
// every reader skips (a Gmsh $Comments section, PLY comment lines, `#` lines), and reads back as
// the mesh; a smaller mesh has no pad. Streamed (write_mesh_stream.h) in place on ext4 / XFS,
// by copying elsewhere (tmpfs, or WriteOptions::in_place false): the whole writer's bytes for
// every format, piece and thread count. RegionFile (region_file.h): regions that outgrow their
// room keep their bytes; gaps closed give the bytes in order.
#include <gtest/gtest.h>
#include <linux/magic.h>
#include <stdlib.h>
#include <sys/vfs.h>

#include <cmath>
#include <filesystem>

#include "../src/region_file.h"
#include "io_test_util.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"
#include "tptd/io/write_mesh_stream.h"

namespace tptd::io::test {
namespace {

constexpr std::size_t kAlign = 4096;

// Whether the file system of `dir` inserts and collapses ranges (the streams assemble in place).
bool moves_ranges(const std::string& dir) {
  struct statfs fs;
  if (::statfs(dir.c_str(), &fs) != 0) return false;
  return fs.f_type == EXT4_SUPER_MAGIC || fs.f_type == XFS_SUPER_MAGIC;
}

// A directory on tmpfs (/dev/shm), removed with its contents.
struct ShmDir {
  std::string path;
  ShmDir() {
    char name[] = "/dev/shm/tptd-padded-XXXXXX";
    if (::mkdtemp(name)) path = name;
  }
  ~ShmDir() {
    if (!path.empty()) std::filesystem::remove_all(path);
  }
};

// n x n x n points, the 6 Kuhn tets of each cell, in z order (a z slab's tets are contiguous).
TetMesh cube_tets(std::uint32_t n, bool values, bool cases) {
  TetMesh m;
  auto id = [n](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return (k * n + j) * n + i; };
  for (std::uint32_t k = 0; k < n; ++k)
    for (std::uint32_t j = 0; j < n; ++j)
      for (std::uint32_t i = 0; i < n; ++i) {
        m.points.push_back({i / 3.0, j * 0.7, k + std::sqrt(2.0)});
        if (values) m.point_values.push_back(std::sin(0.3 * i + 0.2 * j + 0.1 * k));
      }
  const int paths[6][2] = {{1, 3}, {2, 3}, {1, 5}, {4, 5}, {2, 6}, {4, 6}};
  for (std::uint32_t k = 1; k < n; ++k)
    for (std::uint32_t j = 1; j < n; ++j)
      for (std::uint32_t i = 1; i < n; ++i) {
        auto c = [&](int b) { return id(i - 1 + (b & 1), j - 1 + (b >> 1 & 1), k - 1 + (b >> 2)); };
        for (const auto& p : paths) {
          m.tets.push_back({c(0), c(p[0]), c(p[1]), c(7)});
          if (cases) m.tet_case.push_back(static_cast<std::uint8_t>(m.tets.size() % 251));
        }
      }
  return m;
}

// Walls y = const of the cube's points, two triangles a cell face, in z order.
TriMesh cube_tris(std::uint32_t n, bool values) {
  TriMesh m;
  const TetMesh t = cube_tets(n, values, false);
  m.points = t.points;
  m.point_values = t.point_values;
  auto id = [n](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return (k * n + j) * n + i; };
  for (std::uint32_t k = 1; k < n; ++k)
    for (std::uint32_t j = 0; j < n; ++j)
      for (std::uint32_t i = 1; i < n; ++i) {
        m.triangles.push_back({id(i - 1, j, k - 1), id(i, j, k - 1), id(i, j, k)});
        m.triangles.push_back({id(i - 1, j, k - 1), id(i, j, k), id(i - 1, j, k)});
      }
  return m;
}

// The pieces of a z sweep in `slabs` slabs: slab s's points are its layers, its cells those
// whose highest vertex is in them (ids global).
template <typename Mesh, typename Cells>
std::vector<Mesh> slabs_of(const Mesh& whole, const Cells& cells, std::uint32_t layer,
                           std::uint32_t layers, std::uint32_t slabs, Cells Mesh::*member) {
  std::vector<Mesh> pieces(slabs);
  std::size_t next = 0;
  for (std::uint32_t s = 0; s < slabs; ++s) {
    const std::uint32_t p0 = layers * s / slabs * layer, p1 = layers * (s + 1) / slabs * layer;
    Mesh& piece = pieces[s];
    piece.points.assign(whole.points.begin() + p0, whole.points.begin() + p1);
    if (!whole.point_values.empty())
      piece.point_values.assign(whole.point_values.begin() + p0, whole.point_values.begin() + p1);
    for (; next < cells.size() && *std::max_element(cells[next].begin(), cells[next].end()) < p1;
         ++next) {
      (piece.*member).push_back(cells[next]);
      if constexpr (std::is_same_v<Mesh, TetMesh>)
        if (!whole.tet_case.empty()) piece.tet_case.push_back(whole.tet_case[next]);
    }
  }
  EXPECT_EQ(next, cells.size());
  return pieces;
}

template <typename Stream, typename Mesh>
void stream_all(Stream& stream, const std::vector<Mesh>& pieces) {
  std::uint64_t first = 0;
  for (const Mesh& p : pieces) {
    stream.add(p, first);
    first += p.points.size();
  }
  stream.commit();
}

// The offset just after the line that starts with `line` (searched from `from`).
std::size_t after_line(const std::string& bytes, const std::string& line, std::size_t from = 0) {
  const std::size_t at = bytes.find("\n" + line, from);
  EXPECT_NE(at, std::string::npos) << line;
  if (at == std::string::npos) return 1;
  return bytes.find('\n', at + 1 + line.size()) + 1;
}

void expect_aligned(std::size_t offset, const char* what) {
  EXPECT_EQ(offset % kAlign, 0u) << what << " starts at " << offset;
}

// Padded: 24^3 points + 23^3 * 6 tets = 86826 items; 32^3 points + 2 * 31^2 * 32 triangles =
// 94272 items.
constexpr std::uint32_t kN = 24, kTriN = 32;

TEST(PaddedLayout, GmshSectionsStartAtMultiplesOf4096AfterCommentSections) {
  TempDir dir;
  const TetMesh m = cube_tets(kN, true, true);
  const std::string np = std::to_string(m.points.size()), nt = std::to_string(m.tets.size());
  write_tet_mesh(dir.file("m.msh"), m, TetFormat::msh41);
  std::string b = read_bytes(dir.file("m.msh"));
  // 4.1: the coordinates after the last node tag, then elements, values, cases.
  const std::size_t tags = after_line(b, "3 1 0 " + np);
  expect_aligned(after_line(b, np, tags - 1), "4.1 coordinates");
  expect_aligned(after_line(b, "3 1 4 " + nt), "4.1 elements");
  expect_aligned(after_line(b, np, b.find("$NodeData")), "4.1 values");
  expect_aligned(after_line(b, nt, b.find("$ElementData")), "4.1 cases");
  for (const char* section : {"$Nodes", "$Elements", "$NodeData", "$ElementData"})
    EXPECT_NE(b.find(std::string("$EndComments\n") + section), std::string::npos) << section;
  EXPECT_EQ(read_tet_mesh(dir.file("m.msh")).tets, m.tets);
  write_tet_mesh(dir.file("m22.msh"), m, TetFormat::msh22);
  b = read_bytes(dir.file("m22.msh"));
  expect_aligned(after_line(b, "$Nodes\n" + np), "2.2 nodes");
  expect_aligned(after_line(b, "$Elements\n" + nt), "2.2 elements");
  const TetMesh back = read_tet_mesh(dir.file("m22.msh"));
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.point_values, m.point_values);
  EXPECT_EQ(back.tet_case, m.tet_case);
}

TEST(PaddedLayout, MeditPlyAndObjSectionsStartAtMultiplesOf4096AfterCommentLines) {
  TempDir dir;
  const TetMesh m = cube_tets(kN, false, true);
  write_tet_mesh(dir.file("m.mesh"), m, TetFormat::medit);
  std::string b = read_bytes(dir.file("m.mesh"));
  expect_aligned(after_line(b, "Vertices\n" + std::to_string(m.points.size())), "vertices");
  expect_aligned(after_line(b, "Tetrahedra\n" + std::to_string(m.tets.size())), "tetrahedra");
  const std::size_t vertices = b.find("\nVertices\n");
  EXPECT_EQ(b[b.rfind('\n', vertices - 1) + 1], '#');  // the pad's last comment line
  EXPECT_EQ(read_tet_mesh(dir.file("m.mesh")).tets, m.tets);

  const TriMesh s = cube_tris(kTriN, true);
  write_tri_mesh(dir.file("s.ply"), s, SurfaceFormat::ply);
  b = read_bytes(dir.file("s.ply"));
  expect_aligned(b.find("end_header\n") + 11, "ply vertices");
  EXPECT_NE(b.find(" \nend_header\n"), std::string::npos);  // after a comment line
  const TriMesh ply = read_tri_mesh(dir.file("s.ply"));
  EXPECT_EQ(ply.points, s.points);
  EXPECT_EQ(ply.triangles, s.triangles);
  write_tri_mesh(dir.file("s.obj"), s, SurfaceFormat::obj);
  b = read_bytes(dir.file("s.obj"));
  expect_aligned(b.find("\nv ") + 1, "obj vertices");
  expect_aligned(b.find("\nf ") + 1, "obj faces");
  EXPECT_EQ(read_tri_mesh(dir.file("s.obj")).triangles, s.triangles);
}

TEST(PaddedLayout, SmallMeshesHaveNoPad) {
  TempDir dir;
  const TetMesh m = cube_tets(20, true, true);  // 8000 points, 41154 tets
  ASSERT_LT(m.points.size() + m.tets.size(), 1u << 16);
  for (const auto& [format, name] :
       {std::pair{TetFormat::msh41, "m.msh"}, std::pair{TetFormat::msh22, "m22.msh"},
        std::pair{TetFormat::medit, "m.mesh"}}) {
    write_tet_mesh(dir.file(name), m, format);
    const std::string b = read_bytes(dir.file(name));
    EXPECT_EQ(b.find("$Comments"), std::string::npos) << name;
    EXPECT_EQ(b.find('#'), std::string::npos) << name;
  }
  write_tri_mesh(dir.file("s.ply"), cube_tris(20, true), SurfaceFormat::ply);
  EXPECT_EQ(read_bytes(dir.file("s.ply")).find("padding"), std::string::npos);
}

// Every single-file format streamed in 1 and 7 slabs on 2 threads and 3 on 1, in place or not,
// into `dir`: the whole writer's bytes, and in_place() as asked and as the file system allows.
void expect_streams_match(const std::string& dir, bool fs_in_place) {
  const TetMesh tets = cube_tets(kN, true, true);
  const TriMesh tris = cube_tris(kTriN, true);
  const std::string whole = dir + "/whole", out = dir + "/out";
  for (bool in_place : {true, false})
    for (const auto& [slabs, threads] : {std::pair{1u, 2u}, std::pair{3u, 1u}, std::pair{7u, 2u}}) {
      const WriteOptions o{threads, false, in_place};
      SCOPED_TRACE("in place " + std::to_string(in_place) + ", " + std::to_string(slabs) +
                   " slabs, " + std::to_string(threads) + " threads");
      const auto tet_pieces = slabs_of(tets, tets.tets, kN * kN, kN, slabs, &TetMesh::tets);
      for (TetFormat f : {TetFormat::msh41, TetFormat::msh22, TetFormat::medit}) {
        write_tet_mesh(whole, tets, f);
        TetFileStream stream(out, f, o);
        EXPECT_EQ(stream.in_place(), in_place && fs_in_place);
        stream_all(stream, tet_pieces);
        EXPECT_TRUE(read_bytes(out) == read_bytes(whole)) << int(f);
      }
      const auto tri_pieces =
          slabs_of(tris, tris.triangles, kTriN * kTriN, kTriN, slabs, &TriMesh::triangles);
      for (SurfaceFormat f : {SurfaceFormat::ply, SurfaceFormat::obj}) {
        write_tri_mesh(whole, tris, f);
        TriFileStream stream(out, f, o);
        EXPECT_EQ(stream.in_place(), in_place && fs_in_place);
        stream_all(stream, tri_pieces);
        EXPECT_TRUE(read_bytes(out) == read_bytes(whole)) << int(f);
      }
    }
  std::filesystem::remove(whole);
  std::filesystem::remove(out);
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // no temporary left
}

TEST(PaddedStream, InPlaceOnExt4OrXfsGivesTheWholeWritersBytes) {
  TempDir dir;
  if (!moves_ranges(dir.path())) GTEST_SKIP() << dir.path() << " is neither ext4 nor XFS";
  expect_streams_match(dir.path(), true);
}

TEST(PaddedStream, CopiedOnTmpfsGivesTheWholeWritersBytes) {
  ShmDir dir;
  if (dir.path.empty()) GTEST_SKIP() << "no /dev/shm";
  struct statfs fs;
  ASSERT_EQ(::statfs(dir.path.c_str(), &fs), 0);
  if (fs.f_type != TMPFS_MAGIC) GTEST_SKIP() << "/dev/shm is not tmpfs";
  expect_streams_match(dir.path, false);
}

TEST(PaddedStream, InPlaceNothingHasANameUntilCommitAndAnAbandonedStreamLeavesNothing) {
  TempDir dir;
  if (!moves_ranges(dir.path())) GTEST_SKIP() << dir.path() << " is neither ext4 nor XFS";
  const TetMesh tets = cube_tets(kN, true, true);
  const auto pieces = slabs_of(tets, tets.tets, kN * kN, kN, 2, &TetMesh::tets);
  write_bytes(dir.file("m.msh"), "old contents");
  {
    TetFileStream stream(dir.file("m.msh"), TetFormat::msh41);
    ASSERT_TRUE(stream.in_place());
    stream.add(pieces[0], 0);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.msh"});
  }
  EXPECT_EQ(read_bytes(dir.file("m.msh")), "old contents");
  {
    TetFileStream stream(dir.file("m.msh"), TetFormat::msh41);
    stream_all(stream, pieces);
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.msh"});
  EXPECT_EQ(read_tet_mesh(dir.file("m.msh")).tets, tets.tets);
}

// ---- RegionFile ----

std::string bytes_of(char c, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(c + i % 7);
  return s;
}

TEST(RegionFile, RegionsOutgrowingTheirRoomKeepTheirBytesAndCloseUpInOrder) {
  TempDir dir;
  if (!moves_ranges(dir.path())) GTEST_SKIP() << dir.path() << " is neither ext4 nor XFS";
  const std::string dest = dir.file("r.bin");
  auto file = detail::RegionFile::open(dest, 3, kAlign);
  ASSERT_TRUE(file);
  const std::string a = bytes_of('a', 3 * kAlign + 5), b = bytes_of('k', 9000),
                    c = bytes_of('A', 5000);
  // The last region first, so that the others grow with data after them (inserted holes).
  file->append(2, c);
  file->flush();
  file->append(1, b.substr(0, 100));
  file->flush();
  file->append(1, b.substr(100));
  file->append(0, a);
  file->flush();
  std::string got;
  file->read(0, [&](const char* d, std::size_t n) { got.append(d, n); });
  EXPECT_EQ(got, a);
  got.clear();
  file->read(1, [&](const char* d, std::size_t n) { got.append(d, n); });
  EXPECT_EQ(got, b);
  // head | a | pad to 4096 | b | pad | c | tail, each region moved up to the end of the gap.
  const std::string head(kAlign, 'H');
  file->write_at(0, head.data(), head.size());
  file->close_up_to(0, kAlign);
  std::uint64_t at = file->start(0) + file->size(0);
  const std::string pad1((kAlign - at % kAlign) % kAlign, '1');
  file->write_at(at, pad1.data(), pad1.size());
  file->close_up_to(1, at + pad1.size());
  at = file->start(1) + file->size(1);
  const std::string pad2((kAlign - at % kAlign) % kAlign, '2');
  file->write_at(at, pad2.data(), pad2.size());
  file->reserve_before(2, at, pad2.size() + 3 * kAlign);  // a gap made larger, then closed
  file->close_up_to(2, at + pad2.size());
  at = file->start(2) + file->size(2);
  file->write_at(at, "end", 3);
  file->publish(at + 3);
  file.reset();
  EXPECT_EQ(read_bytes(dest), head + a + pad1 + b + pad2 + c + "end");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"r.bin"});
}

TEST(RegionFile, DestroyedUnpublishedLeavesNothing) {
  TempDir dir;
  auto file = detail::RegionFile::open(dir.file("r.bin"), 2);
  if (!file) GTEST_SKIP() << "no regions here";
  file->append(0, "abc");
  file->flush();
  EXPECT_TRUE(dir.entries().empty());
  file.reset();
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace tptd::io::test
