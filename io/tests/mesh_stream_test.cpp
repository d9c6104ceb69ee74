// The streamed mesh writers (write_mesh_stream.h): a mesh split into pieces as the streaming sweep
// makes them (piece k's points new, its cells using its own points and the previous piece's)
// and streamed gives the whole writer's bytes for every single-file format, any piece and thread
// count; a stream not committed leaves nothing; bad pieces are OutputErrors. Partitioned VTK: the
// pieces and the index read back (read_mesh.h) as the pieces concatenated, also when two streams
// (two MPI ranks) write disjoint pieces.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "io_test_util.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"
#include "tptd/io/write_mesh_stream.h"

namespace tptd::io::test {
namespace {

// A structured grid of nx * ny points per z layer, nz layers, numbered layer by layer.
struct Grid {
  std::uint32_t nx, ny, nz;
  std::uint32_t id(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return (k * ny + j) * nx + i;
  }
  std::uint32_t layer_points() const { return nx * ny; }
};

std::vector<Point3> grid_points(const Grid& g, std::vector<double>* values) {
  std::vector<Point3> points;
  for (std::uint32_t k = 0; k < g.nz; ++k)
    for (std::uint32_t j = 0; j < g.ny; ++j)
      for (std::uint32_t i = 0; i < g.nx; ++i) {
        // Not round decimals: the text formats' shortest round-trip digits are exercised.
        points.push_back({i * 0.1 - 1.0 / 3, j * 1e-7 + 0.5, std::sqrt(2.0) * k});
        if (values) values->push_back(std::sin(0.37 * i + 0.11 * j) * std::exp(0.01 * k));
      }
  return points;
}

// The Kuhn tetrahedra of every cell, cells in z order: cells between layers k-1 and k come after
// all cells below them, so a z slab's cells form a contiguous run.
TetMesh layered_tets(const Grid& g, bool values, bool cases) {
  TetMesh m;
  m.points = grid_points(g, values ? &m.point_values : nullptr);
  for (std::uint32_t k = 1; k < g.nz; ++k)
    for (std::uint32_t j = 1; j < g.ny; ++j)
      for (std::uint32_t i = 1; i < g.nx; ++i) {
        auto c = [&](int b) {
          return g.id(i - 1 + (b & 1), j - 1 + (b >> 1 & 1), k - 1 + (b >> 2));
        };
        const int paths[6][2] = {{1, 3}, {2, 3}, {1, 5}, {4, 5}, {2, 6}, {4, 6}};
        for (const auto& p : paths) {
          m.tets.push_back({c(0), c(p[0]), c(p[1]), c(7)});
          if (cases) m.tet_case.push_back(static_cast<std::uint8_t>((m.tets.size() * 37) % 256));
        }
      }
  return m;
}

// Triangles of the walls y = const between consecutive layers.
TriMesh layered_tris(const Grid& g, bool values) {
  TriMesh m;
  m.points = grid_points(g, values ? &m.point_values : nullptr);
  for (std::uint32_t k = 1; k < g.nz; ++k)
    for (std::uint32_t j = 0; j < g.ny; ++j)
      for (std::uint32_t i = 1; i < g.nx; ++i) {
        m.triangles.push_back({g.id(i - 1, j, k - 1), g.id(i, j, k - 1), g.id(i, j, k)});
        m.triangles.push_back({g.id(i - 1, j, k - 1), g.id(i, j, k), g.id(i - 1, j, k)});
      }
  return m;
}

template <typename Mesh>
auto& cells(Mesh& m) {
  if constexpr (std::is_same_v<Mesh, TetMesh>)
    return m.tets;
  else
    return m.triangles;
}

struct Piece {
  std::uint64_t first_vertex;
  std::size_t first_cell, cell_count;
};

// The pieces of the sweep in `slabs` slabs of z layers: slab s's points are its layers; its cells
// are those whose highest vertex is in its layers (ids global; they reach one layer down, into
// the slab before). Asserts that the pieces concatenated are the mesh.
template <typename Mesh>
std::vector<Mesh> split_like_sweep(const Mesh& whole, const Grid& g, std::uint32_t slabs) {
  std::vector<Mesh> pieces(slabs);
  auto& whole_cells = cells(const_cast<Mesh&>(whole));
  std::size_t next_cell = 0;
  for (std::uint32_t s = 0; s < slabs; ++s) {
    const std::uint32_t k0 = g.nz * s / slabs, k1 = g.nz * (s + 1) / slabs;
    const std::uint32_t p0 = k0 * g.layer_points(), p1 = k1 * g.layer_points();
    Mesh& piece = pieces[s];
    piece.points.assign(whole.points.begin() + p0, whole.points.begin() + p1);
    if (!whole.point_values.empty())
      piece.point_values.assign(whole.point_values.begin() + p0, whole.point_values.begin() + p1);
    while (next_cell < whole_cells.size()) {
      const auto& c = whole_cells[next_cell];
      const std::uint32_t hi = *std::max_element(c.begin(), c.end());
      const std::uint32_t lo = *std::min_element(c.begin(), c.end());
      if (hi >= p1) break;
      EXPECT_GE(lo + (s ? g.layer_points() : 0), p0) << "a cell reaches past the slab before";
      cells(piece).push_back(c);
      if constexpr (std::is_same_v<Mesh, TetMesh>)
        if (!whole.tet_case.empty()) piece.tet_case.push_back(whole.tet_case[next_cell]);
      ++next_cell;
    }
  }
  EXPECT_EQ(next_cell, whole_cells.size());
  return pieces;
}

template <typename Stream, typename Mesh>
void stream_pieces(Stream& stream, const std::vector<Mesh>& pieces) {
  std::uint64_t first = 0;
  for (const Mesh& p : pieces) {
    stream.add(p, first);
    first += p.points.size();
  }
}

// 40 x 30 points per layer, 12 layers: several 2^15-item encoding blocks of tets in the whole mesh
// and in a piece.
const Grid kGrid{40, 30, 12};

TEST(TetFileStream, CommittedFileIsTheWholeWritersBytesForAnyPiecesAndThreads) {
  TempDir dir;
  struct Variant {
    bool values, cases;
  };
  const std::pair<TetFormat, const char*> formats[] = {
      {TetFormat::msh41, "m.msh"}, {TetFormat::msh22, "m22.msh"}, {TetFormat::medit, "m.mesh"}};
  for (const Variant v : {Variant{true, true}, Variant{false, true}, Variant{true, false}}) {
    const TetMesh whole = layered_tets(kGrid, v.values, v.cases);
    ASSERT_GT(whole.tets.size(), 2u << 15);
    for (const auto& [format, name] : formats) {
      write_tet_mesh(dir.file("whole"), whole, format);
      const std::string expected = read_bytes(dir.file("whole"));
      std::filesystem::remove(dir.file("whole"));
      for (std::uint32_t slabs : {1u, 2u, 5u}) {
        const auto pieces = split_like_sweep(whole, kGrid, slabs);
        for (unsigned threads : {1u, 3u}) {
          SCOPED_TRACE(std::string(name) + " values " + std::to_string(v.values) + " cases " +
                       std::to_string(v.cases) + ", " + std::to_string(slabs) + " pieces, " +
                       std::to_string(threads) + " threads");
          {
            TetFileStream stream(dir.file(name), format, {threads, false});
            stream_pieces(stream, pieces);
            EXPECT_FALSE(exists(dir.file(name)));
            stream.commit();
          }
          EXPECT_EQ(read_bytes(dir.file(name)) == expected, true);
          EXPECT_EQ(dir.entries(), std::vector<std::string>{name});  // no temporary left
          std::filesystem::remove(dir.file(name));
        }
      }
    }
  }
}

TEST(TriFileStream, CommittedFileIsTheWholeWritersBytesForAnyPiecesAndThreads) {
  TempDir dir;
  const Grid grid{300, 4, 40};  // > 2^15 points and triangles
  const std::pair<SurfaceFormat, const char*> formats[] = {{SurfaceFormat::ply, "s.ply"},
                                                           {SurfaceFormat::obj, "s.obj"}};
  for (bool values : {true, false}) {
    const TriMesh whole = layered_tris(grid, values);
    ASSERT_GT(whole.points.size(), 1u << 15);
    for (const auto& [format, name] : formats) {
      write_tri_mesh(dir.file("whole"), whole, format);
      const std::string expected = read_bytes(dir.file("whole"));
      std::filesystem::remove(dir.file("whole"));
      for (std::uint32_t slabs : {1u, 2u, 5u})
        for (unsigned threads : {1u, 3u}) {
          SCOPED_TRACE(std::string(name) + " values " + std::to_string(values) + ", " +
                       std::to_string(slabs) + " pieces, " + std::to_string(threads) + " threads");
          {
            TriFileStream stream(dir.file(name), format, {threads, false});
            stream_pieces(stream, split_like_sweep(whole, grid, slabs));
            stream.commit();
          }
          EXPECT_EQ(read_bytes(dir.file(name)) == expected, true);
          EXPECT_EQ(dir.entries(), std::vector<std::string>{name});
          std::filesystem::remove(dir.file(name));
        }
    }
  }
}

TEST(TetFileStream, EmptyPiecesAndEmptyStreamsGiveTheWholeWritersBytes) {
  TempDir dir;
  const Grid grid{3, 3, 4};
  const TetMesh whole = layered_tets(grid, true, true);
  auto pieces = split_like_sweep(whole, grid, 2);
  pieces.insert(pieces.begin() + 1, TetMesh{});  // between the slabs
  pieces.insert(pieces.begin(), TetMesh{});
  pieces.push_back(TetMesh{});
  for (TetFormat format : {TetFormat::msh41, TetFormat::msh22, TetFormat::medit}) {
    write_tet_mesh(dir.file("whole"), whole, format);
    TetFileStream stream(dir.file("m"), format);
    stream_pieces(stream, pieces);
    stream.commit();
    EXPECT_EQ(read_bytes(dir.file("m")), read_bytes(dir.file("whole")));
    // No piece at all, and only empty pieces: the empty mesh's file.
    write_tet_mesh(dir.file("whole"), TetMesh{}, format);
    TetFileStream none(dir.file("none"), format);
    none.commit();
    EXPECT_EQ(read_bytes(dir.file("none")), read_bytes(dir.file("whole")));
    TetFileStream empties(dir.file("empties"), format);
    empties.add(TetMesh{}, 0);
    empties.add(TetMesh{}, 0);
    empties.commit();
    EXPECT_EQ(read_bytes(dir.file("empties")), read_bytes(dir.file("whole")));
  }
  // A first piece with points and no cells (the sweep's first layer).
  TetMesh only_points;
  only_points.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  only_points.point_values = {1, 2, 3, 4};
  TetMesh rest;
  rest.tets = {{0, 1, 2, 3}};
  rest.tet_case = {9};
  TetMesh joined = only_points;
  joined.tets = rest.tets;
  joined.tet_case = rest.tet_case;
  write_tet_mesh(dir.file("whole.msh"), joined, TetFormat::msh41);
  TetFileStream stream(dir.file("m.msh"), TetFormat::msh41);
  stream.add(only_points, 0);
  stream.add(rest, 4);
  stream.commit();
  EXPECT_EQ(read_bytes(dir.file("m.msh")), read_bytes(dir.file("whole.msh")));
}

TEST(TriFileStream, EmptyPiecesGiveTheWholeWritersBytes) {
  TempDir dir;
  const Grid grid{4, 2, 5};
  const TriMesh whole = layered_tris(grid, true);
  auto pieces = split_like_sweep(whole, grid, 3);
  pieces.insert(pieces.begin() + 2, TriMesh{});
  for (SurfaceFormat format : {SurfaceFormat::ply, SurfaceFormat::obj}) {
    write_tri_mesh(dir.file("whole"), whole, format);
    TriFileStream stream(dir.file("s"), format);
    stream_pieces(stream, pieces);
    stream.commit();
    EXPECT_EQ(read_bytes(dir.file("s")), read_bytes(dir.file("whole")));
  }
}

TEST(TetFileStream, DestroyedWithoutCommitLeavesNothingAndKeepsTheOldFile) {
  TempDir dir;
  const TetMesh whole = layered_tets(kGrid, true, true);
  for (TetFormat format : {TetFormat::msh41, TetFormat::msh22, TetFormat::medit}) {
    {
      TetFileStream stream(dir.file("m"), format, {2, false});
      stream_pieces(stream, split_like_sweep(whole, kGrid, 3));
    }
    EXPECT_TRUE(dir.entries().empty());
  }
  write_bytes(dir.file("m.ply"), "old contents");
  {
    TriFileStream stream(dir.file("m.ply"), SurfaceFormat::ply);
    stream_pieces(stream, split_like_sweep(layered_tris(kGrid, true), kGrid, 2));
  }
  EXPECT_EQ(read_bytes(dir.file("m.ply")), "old contents");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.ply"});
}

TEST(TetFileStream, WhileStreamingOnlyUnnamedTemporariesExist) {
  // The section files are unlinked when made: a killed run leaves nothing in the directory.
  TempDir dir;
  const TetMesh whole = layered_tets(kGrid, true, true);
  TetFileStream stream(dir.file("m.msh"), TetFormat::msh41);
  stream_pieces(stream, split_like_sweep(whole, kGrid, 2));
  EXPECT_TRUE(dir.entries().empty());
  stream.commit();
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.msh"});
}

TEST(TetFileStream, BadPiecesAreOutputErrorsAndWriteNothingOfThem) {
  TempDir dir;
  const Grid grid{3, 3, 4};
  const TetMesh whole = layered_tets(grid, true, true);
  const auto pieces = split_like_sweep(whole, grid, 2);
  const std::string path = dir.file("m.msh");
  TetFileStream stream(path, TetFormat::msh41);
  stream.add(pieces[0], 0);
  const std::uint64_t next = pieces[0].points.size();

  TetMesh bad = pieces[1];
  bad.tets[2][1] = static_cast<std::uint32_t>(next + bad.points.size());  // one past the end
  try {
    stream.add(bad, next);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    const std::string expected = path + ": cell " + std::to_string(pieces[0].tets.size() + 2) +
                                 " refers to point " + std::to_string(next + bad.points.size()) +
                                 " of " + std::to_string(next + bad.points.size());
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_THROW(stream.add(pieces[1], next + 1), OutputError);  // not where the points end
  TetMesh no_values = pieces[1];
  no_values.point_values.clear();  // the first piece had them
  EXPECT_THROW(stream.add(no_values, next), OutputError);
  TetMesh short_values = pieces[1];
  short_values.point_values.pop_back();
  EXPECT_THROW(stream.add(short_values, next), OutputError);
  TetMesh short_cases = pieces[1];
  short_cases.tet_case.pop_back();
  EXPECT_THROW(stream.add(short_cases, next), OutputError);
  TetMesh no_cases = pieces[1];
  no_cases.tet_case.clear();
  EXPECT_THROW(stream.add(no_cases, next), OutputError);

  // None of the bad pieces was written: the good one completes the whole mesh.
  stream.add(pieces[1], next);
  stream.commit();
  write_tet_mesh(dir.file("whole.msh"), whole, TetFormat::msh41);
  EXPECT_EQ(read_bytes(path), read_bytes(dir.file("whole.msh")));
  EXPECT_THROW(stream.add(pieces[1], whole.points.size()), OutputError);  // after commit
  EXPECT_THROW(stream.commit(), OutputError);
}

TEST(TriFileStream, BadIndexIsOutputError) {
  TempDir dir;
  TriFileStream stream(dir.file("s.obj"), SurfaceFormat::obj);
  TriMesh piece;
  piece.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  piece.triangles = {{0, 1, 3}};
  EXPECT_THROW(stream.add(piece, 0), OutputError);
}

TEST(TetFileStream, VtuIsRefusedNamingPvtuAndCompressionIsRefused) {
  TempDir dir;
  try {
    TetFileStream stream(dir.file("m.vtu"), TetFormat::vtu);
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(".pvtu"), std::string::npos) << e.what();
  }
  EXPECT_THROW(TetFileStream(dir.file("m.msh"), TetFormat::msh41, {1, true}), OutputError);
  EXPECT_THROW(TriFileStream(dir.file("m.ply"), SurfaceFormat::ply, {1, true}), OutputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(TetFileStream, MissingDirectoryIsOutputErrorAtConstruction) {
  TempDir dir;
  EXPECT_THROW(TetFileStream(dir.file("no/m.msh"), TetFormat::msh41), OutputError);
  EXPECT_THROW(TriFileStream(dir.file("no/m.ply"), SurfaceFormat::ply), OutputError);
}

TEST(TetFileStream, WriteFailingMidwayIsOutputErrorAndLeavesNothing) {
  // RLIMIT_FSIZE makes write(2) of a section file fail with EFBIG.
  TempDir dir;
  const TetMesh whole = layered_tets(kGrid, true, true);
  rlimit old_limit;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 1 << 16;
  std::string message;
  {
    TetFileStream stream(dir.file("m.mesh"), TetFormat::medit);
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    try {
      stream_pieces(stream, split_like_sweep(whole, kGrid, 2));
    } catch (const OutputError& e) {
      message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old_limit);
    EXPECT_THROW(stream.commit(), OutputError);  // the stream is broken
  }
  ::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message.rfind(dir.file("m.mesh") + ": write", 0), 0u) << message;
  EXPECT_TRUE(dir.entries().empty());
}

// ---- partitioned VTK ----

// Independent pieces (each its own mesh, ids local): slabs of the grid, each with its own copy of
// the layer it shares with the slab before, as a .pvtu's pieces are.
std::vector<TetMesh> independent_tet_pieces(std::uint32_t count) {
  std::vector<TetMesh> pieces;
  for (std::uint32_t s = 0; s < count; ++s) {
    TetMesh m = layered_tets({5, 4, 3}, true, true);
    for (auto& p : m.points) p[2] += 2 * std::sqrt(2.0) * s;
    for (auto& v : m.point_values) v += s;
    for (auto& c : m.tet_case) c = static_cast<std::uint8_t>(c + s);
    pieces.push_back(std::move(m));
  }
  return pieces;
}

std::vector<TriMesh> independent_tri_pieces(std::uint32_t count) {
  std::vector<TriMesh> pieces;
  for (std::uint32_t s = 0; s < count; ++s) {
    TriMesh m = layered_tris({4, 3, 3}, true);
    for (auto& p : m.points) p[2] += 2 * std::sqrt(2.0) * s;
    pieces.push_back(std::move(m));
  }
  return pieces;
}

// The pieces concatenated, each one's ids shifted by the points before it.
template <typename Mesh>
Mesh concatenated(const std::vector<Mesh>& pieces) {
  Mesh all;
  for (const Mesh& p : pieces) {
    const auto offset = static_cast<std::uint32_t>(all.points.size());
    all.points.insert(all.points.end(), p.points.begin(), p.points.end());
    all.point_values.insert(all.point_values.end(), p.point_values.begin(), p.point_values.end());
    for (auto c : cells(const_cast<Mesh&>(p))) {
      for (auto& v : c) v += offset;
      cells(all).push_back(c);
    }
    if constexpr (std::is_same_v<Mesh, TetMesh>)
      all.tet_case.insert(all.tet_case.end(), p.tet_case.begin(), p.tet_case.end());
  }
  return all;
}

void expect_same(const TetMesh& a, const TetMesh& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.point_values, b.point_values);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.tet_case, b.tet_case);
}

void expect_same(const TriMesh& a, const TriMesh& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.point_values, b.point_values);
  EXPECT_EQ(a.triangles, b.triangles);
}

template <typename Mesh>
void add_independent(PvtuStream& stream, const std::vector<Mesh>& pieces, std::size_t from,
                     std::size_t to) {
  for (std::size_t i = from; i < to; ++i) stream.add(pieces[i], 0);
}

TEST(PvtuStream, PiecesAndIndexReadBackAsThePiecesConcatenated) {
  for (bool compress : {false, true}) {
    SCOPED_TRACE(compress ? "compressed" : "raw");
    TempDir dir;
    const auto pieces = independent_tet_pieces(3);
    const std::string index = dir.file("out.pvtu");
    {
      PvtuStream stream(index, 0, {2, compress});
      add_independent(stream, pieces, 0, pieces.size());
      EXPECT_EQ(stream.piece_count(), 3u);
      stream.commit();
    }
    write_pvtu_index(index, 3, PvtuCells::tets, {1, compress});
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"out", "out.pvtu"}));
    const std::vector<std::string> names = {"out_00000.vtu", "out_00001.vtu", "out_00002.vtu"};
    std::vector<std::string> in_dir;
    for (const auto& e : std::filesystem::directory_iterator(dir.file("out")))
      in_dir.push_back(e.path().filename().string());
    std::sort(in_dir.begin(), in_dir.end());
    EXPECT_EQ(in_dir, names);
    EXPECT_EQ(pvtu_piece_path(index, 2), dir.file("out/out_00002.vtu"));
    // Each piece is the whole writer's .vtu of it.
    write_tet_mesh(dir.file("p1.vtu"), pieces[1], TetFormat::vtu, {1, compress});
    EXPECT_EQ(read_bytes(dir.file("out/out_00001.vtu")), read_bytes(dir.file("p1.vtu")));
    expect_same(read_tet_mesh(index), concatenated(pieces));
    const std::string text = read_bytes(index);
    EXPECT_NE(text.find("<VTKFile type=\"PUnstructuredGrid\""), std::string::npos);
    EXPECT_NE(text.find("<PDataArray type=\"Float64\" Name=\"value\"/>"), std::string::npos);
    EXPECT_NE(text.find("<PDataArray type=\"UInt8\" Name=\"case\"/>"), std::string::npos);
    EXPECT_NE(text.find("<Piece Source=\"out/out_00002.vtu\"/>"), std::string::npos);
  }
}

TEST(PvtuStream, TrianglePiecesAreVtkTrianglesAndReadBack) {
  TempDir dir;
  const auto pieces = independent_tri_pieces(2);
  const std::string index = dir.file("iso.pvtu");
  {
    PvtuStream stream(index, 0);
    add_independent(stream, pieces, 0, 2);
    stream.commit();
  }
  write_pvtu_index(index, 2, PvtuCells::triangles);
  expect_same(read_tri_mesh(index), concatenated(pieces));
  expect_same(read_tri_mesh(pvtu_piece_path(index, 1)), pieces[1]);
  EXPECT_EQ(read_bytes(index).find("case"), std::string::npos);
  // The types array (last appended array, one byte per cell) holds VTK_TRIANGLE = 5.
  const std::string piece = read_bytes(pvtu_piece_path(index, 0));
  const std::size_t ncells = pieces[0].triangles.size();
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  ASSERT_GT(piece.size(), ncells + tail.size());
  EXPECT_EQ(piece.substr(piece.size() - tail.size() - ncells, ncells), std::string(ncells, '\5'));
  EXPECT_THROW(read_tet_mesh(index), InputError);  // no tetrahedra in it
}

TEST(PvtuStream, TwoStreamsAsTwoRanksAndAnIndexReadBack) {
  TempDir dir;
  const auto pieces = independent_tet_pieces(5);
  const std::string index = dir.file("run.pvtu");
  {
    PvtuStream rank0(index, 0, {1, false});
    PvtuStream rank1(index, 3, {2, false});
    add_independent(rank1, pieces, 3, 5);  // the ranks work at the same time
    add_independent(rank0, pieces, 0, 3);
    rank1.commit();
    rank0.commit();
  }
  write_pvtu_index(index, 5, PvtuCells::tets);
  expect_same(read_tet_mesh(index), concatenated(pieces));
}

TEST(PvtuStream, EmptyPieceIsWrittenAndReadBack) {
  TempDir dir;
  auto pieces = independent_tet_pieces(2);
  pieces.insert(pieces.begin() + 1, TetMesh{});
  const std::string index = dir.file("e.pvtu");
  {
    PvtuStream stream(index, 0);
    add_independent(stream, pieces, 0, 3);
    stream.commit();
  }
  write_pvtu_index(index, 3, PvtuCells::tets);
  EXPECT_TRUE(exists(pvtu_piece_path(index, 1)));
  expect_same(read_tet_mesh(index), concatenated(pieces));
}

TEST(PvtuStream, WithoutCommitNothingIsLeft) {
  TempDir dir;
  {
    PvtuStream stream(dir.file("out.pvtu"), 0);
    add_independent(stream, independent_tet_pieces(2), 0, 2);
  }
  EXPECT_TRUE(dir.entries().empty());
  // A directory that was there stays, with what other streams put in it.
  std::filesystem::create_directory(dir.file("out"));
  write_bytes(dir.file("out/other.vtu"), "x");
  {
    PvtuStream stream(dir.file("out.pvtu"), 4);
    add_independent(stream, independent_tri_pieces(1), 0, 1);
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out"});
  EXPECT_TRUE(exists(dir.file("out/other.vtu")));
  EXPECT_FALSE(exists(dir.file("out/out_00004.vtu")));
}

TEST(PvtuStream, BadUseIsOutputError) {
  TempDir dir;
  EXPECT_THROW(PvtuStream(dir.file("out.vtu"), 0), OutputError);
  EXPECT_THROW(PvtuStream(dir.file(".pvtu"), 0), OutputError);
  EXPECT_THROW(PvtuStream(dir.file("no/out.pvtu"), 0), OutputError);
  EXPECT_THROW(write_pvtu_index(dir.file("out.vtu"), 1, PvtuCells::tets), OutputError);
  const auto tets = independent_tet_pieces(1);
  PvtuStream stream(dir.file("out.pvtu"), 0);
  EXPECT_THROW(stream.add(tets[0], 5), OutputError);  // not independent
  TetMesh bad = tets[0];
  bad.tets[0][0] = static_cast<std::uint32_t>(bad.points.size());
  EXPECT_THROW(stream.add(bad, 0), OutputError);
  TetMesh no_values = tets[0];
  no_values.point_values.clear();
  EXPECT_THROW(stream.add(no_values, 0), OutputError);
  TetMesh no_cases = tets[0];
  no_cases.tet_case.clear();
  EXPECT_THROW(stream.add(no_cases, 0), OutputError);
  stream.add(tets[0], 0);
  EXPECT_THROW(stream.add(independent_tri_pieces(1)[0], 0), OutputError);  // cells mixed
  EXPECT_EQ(stream.piece_count(), 1u);
}

TEST(PvtuReader, MissingPieceOrNoPiecesIsInputError) {
  TempDir dir;
  const std::string index = dir.file("m.pvtu");
  write_pvtu_index(index, 2, PvtuCells::tets);
  EXPECT_THROW(read_tet_mesh(index), InputError);  // the pieces were never written
  write_pvtu_index(index, 0, PvtuCells::tets);
  EXPECT_THROW(read_tet_mesh(index), InputError);
  write_bytes(index, "<VTKFile type=\"UnstructuredGrid\"></VTKFile>");
  EXPECT_THROW(read_tet_mesh(index), InputError);
}

}  // namespace
}  // namespace tptd::io::test

namespace tptd::io::test {
namespace {

// Out::spool's copy: from a file in the same directory (copy_file_range) and from a memfd (on
// another file system: copy_file_range or, where the kernel refuses, the buffered copy).
TEST(AtomicFileAppend, AppendFileCopiesTheOtherFilesBytesAfterWhatWasWritten) {
  TempDir dir;
  std::string payload;
  for (unsigned i = 0; i < 3000000; ++i) payload += static_cast<char>('a' + (i * 7919u) % 26);
  write_bytes(dir.file("src"), payload);
  const int same_fs = ::open(dir.file("src").c_str(), O_RDONLY | O_CLOEXEC);
  const int memfd = ::memfd_create("tptd-test", MFD_CLOEXEC);
  ASSERT_GE(same_fs, 0);
  ASSERT_GE(memfd, 0);
  ASSERT_EQ(::write(memfd, payload.data(), payload.size()), static_cast<ssize_t>(payload.size()));
  for (int fd : {same_fs, memfd}) {
    AtomicFile out(dir.file("out"));
    out.write("head:");
    out.append_file(fd, payload.size() - 5);
    out.write(":tail");
    out.commit();
    EXPECT_EQ(
        read_bytes(dir.file("out")) == "head:" + payload.substr(0, payload.size() - 5) + ":tail",
        true);
  }
  ::close(same_fs);
  ::close(memfd);
}

}  // namespace
}  // namespace tptd::io::test
