// Mesh writers: what is written parses back to the same mesh (counts, points, values, tets,
// cases), output is byte-identical for identical meshes, and writes are atomic.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <random>

#include "io_test_util.h"
#include "mesh_parsers.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::test {
namespace {

TetMesh sample_tet_mesh(std::size_t nt = 50) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coord(-100, 100);
  TetMesh m;
  const std::size_t np = nt + 3;
  for (std::size_t i = 0; i < np; ++i) {
    m.points.push_back({coord(rng), coord(rng) * 1e-3, coord(rng) * 1e7});
    m.point_values.push_back(coord(rng) / 3);
  }
  m.points[0] = {0.1, -0.0, 1.0 / 3};
  for (std::size_t t = 0; t < nt; ++t) {
    m.tets.push_back({static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(t + 1),
                      static_cast<std::uint32_t>(t + 2), static_cast<std::uint32_t>(t + 3)});
    m.tet_case.push_back(static_cast<std::uint8_t>((t * 7) % 256));
  }
  m.tet_case[0] = 255;
  return m;
}

TriMesh sample_tri_mesh(std::size_t nf = 40) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-5, 5);
  TriMesh m;
  for (std::size_t i = 0; i < nf + 2; ++i) {
    m.points.push_back({coord(rng), coord(rng), coord(rng)});
    m.point_values.push_back(coord(rng));
  }
  for (std::size_t f = 0; f < nf; ++f)
    m.triangles.push_back({static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(f + 2),
                           static_cast<std::uint32_t>(f + 1)});
  return m;
}

void expect_same_tets(const TetMesh& a, const TetMesh& b, bool values, bool cases) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
  if (values) {
    EXPECT_EQ(a.point_values, b.point_values);
  }
  if (cases) {
    EXPECT_EQ(a.tet_case, b.tet_case);
  }
}

TetMesh parse_tet(TetFormat f, const std::string& bytes) {
  switch (f) {
    case TetFormat::vtu:
      return parse_vtu(bytes);
    case TetFormat::msh41:
      return parse_msh41(bytes);
    case TetFormat::msh22:
      return parse_msh22(bytes);
    case TetFormat::medit:
      return parse_medit(bytes);
  }
  return {};
}

const std::pair<TetFormat, const char*> kTetFormats[] = {{TetFormat::vtu, "m.vtu"},
                                                         {TetFormat::msh41, "m.msh"},
                                                         {TetFormat::msh22, "m22.msh"},
                                                         {TetFormat::medit, "m.mesh"}};

TEST(FormatForPath, TetExtensionsCaseInsensitiveAndMsh22OnRequest) {
  EXPECT_EQ(tet_format_for("a/b.vtu"), TetFormat::vtu);
  EXPECT_EQ(tet_format_for("B.VTU"), TetFormat::vtu);
  EXPECT_EQ(tet_format_for("x.msh"), TetFormat::msh41);
  EXPECT_EQ(tet_format_for("x.msh", true), TetFormat::msh22);
  EXPECT_EQ(tet_format_for("x.mesh"), TetFormat::medit);
  EXPECT_THROW(tet_format_for("x.ply"), OutputError);
  EXPECT_THROW(tet_format_for("vtu"), OutputError);
  EXPECT_EQ(surface_format_for("s.ply"), SurfaceFormat::ply);
  EXPECT_EQ(surface_format_for("s.OBJ"), SurfaceFormat::obj);
  try {
    surface_format_for("out/s.vtu");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("out/s.vtu: ", 0), 0u) << e.what();
  }
}

TEST(TetMeshWriters, EveryFormatParsesBackToTheSameMesh) {
  TempDir dir;
  const TetMesh m = sample_tet_mesh();
  for (const auto& [format, name] : kTetFormats) {
    SCOPED_TRACE(name);
    write_tet_mesh(dir.file(name), m, format);
    const TetMesh back = parse_tet(format, read_bytes(dir.file(name)));
    // Medit has no point values
    expect_same_tets(m, back, format != TetFormat::medit, true);
  }
}

TEST(TetMeshWriters, EmptyMeshAndMeshWithoutValuesOrCases) {
  TempDir dir;
  TetMesh bare = sample_tet_mesh(5);
  bare.point_values.clear();
  bare.tet_case.clear();
  for (const TetMesh& m : {TetMesh{}, bare})
    for (const auto& [format, name] : kTetFormats) {
      SCOPED_TRACE(name);
      write_tet_mesh(dir.file(name), m, format);
      const TetMesh back = parse_tet(format, read_bytes(dir.file(name)));
      expect_same_tets(m, back, false, false);
      EXPECT_TRUE(back.point_values.empty());
    }
  write_tet_mesh(dir.file("bare.vtu"), bare, TetFormat::vtu);
  const std::string vtu = read_bytes(dir.file("bare.vtu"));
  EXPECT_EQ(vtu.find("Name=\"value\""), std::string::npos);
  EXPECT_EQ(vtu.find("Name=\"case\""), std::string::npos);
}

TEST(TetMeshWriters, IdenticalMeshesGiveByteIdenticalFiles) {
  TempDir dir;
  const TetMesh m = sample_tet_mesh(200);
  for (const auto& [format, name] : kTetFormats) {
    SCOPED_TRACE(name);
    write_tet_mesh(dir.file(std::string("a-") + name), m, format);
    write_tet_mesh(dir.file(std::string("b-") + name), sample_tet_mesh(200), format);
    EXPECT_EQ(read_bytes(dir.file(std::string("a-") + name)),
              read_bytes(dir.file(std::string("b-") + name)));
  }
}

TEST(TetMeshWriters, VtuDeclaresTetraCellsAndExpectedArrays) {
  TempDir dir;
  write_tet_mesh(dir.file("m.vtu"), sample_tet_mesh(3), TetFormat::vtu);
  const std::string s = read_bytes(dir.file("m.vtu"));
  EXPECT_EQ(s.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0), 0u);
  EXPECT_NE(s.find("<DataArray type=\"Float64\" Name=\"value\""), std::string::npos);
  EXPECT_NE(s.find("<DataArray type=\"UInt8\" Name=\"case\""), std::string::npos);
  EXPECT_NE(s.find("<DataArray type=\"Int32\" Name=\"connectivity\""), std::string::npos);
}

TEST(TetMeshWriters, MshHasPhysicalVolumeAndDataSections) {
  TempDir dir;
  for (const auto& [format, name] : {kTetFormats[1], kTetFormats[2]}) {
    write_tet_mesh(dir.file(name), sample_tet_mesh(3), format);
    const std::string s = read_bytes(dir.file(name));
    EXPECT_NE(s.find("$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n"), std::string::npos);
    EXPECT_NE(s.find("$NodeData\n1\n\"value\"\n"), std::string::npos);
    EXPECT_NE(s.find("$ElementData\n1\n\"case\"\n"), std::string::npos);
  }
}

TEST(TetMeshWriters, InvalidMeshIsOutputErrorAndWritesNothing) {
  TempDir dir;
  TetMesh m = sample_tet_mesh(4);
  m.tets[2][1] = static_cast<std::uint32_t>(m.points.size());
  EXPECT_THROW(write_tet_mesh(dir.file("m.vtu"), m, TetFormat::vtu), OutputError);
  m = sample_tet_mesh(4);
  m.tet_case.pop_back();
  EXPECT_THROW(write_tet_mesh(dir.file("m.vtu"), m, TetFormat::vtu), OutputError);
  m = sample_tet_mesh(4);
  m.point_values.pop_back();
  EXPECT_THROW(write_tet_mesh(dir.file("m.msh"), m, TetFormat::msh41), OutputError);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(SurfaceWriters, PlyAndObjParseBack) {
  TempDir dir;
  const TriMesh m = sample_tri_mesh();
  write_tri_mesh(dir.file("s.ply"), m, SurfaceFormat::ply);
  const TriMesh ply = parse_ply(read_bytes(dir.file("s.ply")));
  EXPECT_EQ(ply.points, m.points);
  EXPECT_EQ(ply.point_values, m.point_values);
  EXPECT_EQ(ply.triangles, m.triangles);
  write_tri_mesh(dir.file("s.obj"), m, SurfaceFormat::obj);
  const TriMesh obj = parse_obj(read_bytes(dir.file("s.obj")));
  EXPECT_EQ(obj.points, m.points);
  EXPECT_EQ(obj.triangles, m.triangles);
}

TEST(SurfaceWriters, EmptySurfaceAndDeterminism) {
  TempDir dir;
  write_tri_mesh(dir.file("e.ply"), TriMesh{}, SurfaceFormat::ply);
  EXPECT_TRUE(parse_ply(read_bytes(dir.file("e.ply"))).points.empty());
  write_tri_mesh(dir.file("e.obj"), TriMesh{}, SurfaceFormat::obj);
  EXPECT_TRUE(parse_obj(read_bytes(dir.file("e.obj"))).points.empty());
  for (auto [format, name] :
       {std::pair{SurfaceFormat::ply, "ply"}, std::pair{SurfaceFormat::obj, "obj"}}) {
    write_tri_mesh(dir.file(std::string("a.") + name), sample_tri_mesh(), format);
    write_tri_mesh(dir.file(std::string("b.") + name), sample_tri_mesh(), format);
    EXPECT_EQ(read_bytes(dir.file(std::string("a.") + name)),
              read_bytes(dir.file(std::string("b.") + name)));
  }
  TriMesh bad = sample_tri_mesh(3);
  bad.triangles[1][2] = 1000;
  EXPECT_THROW(write_tri_mesh(dir.file("bad.ply"), bad, SurfaceFormat::ply), OutputError);
  EXPECT_FALSE(exists(dir.file("bad.ply")));
}

// ---- atomicity ----

void expect_message_starts_with_path(const std::function<void()>& f, const std::string& path) {
  try {
    f();
    ADD_FAILURE() << "no OutputError";
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(AtomicOutput, MissingDirectoryIsOutputErrorAndLeavesNothing) {
  TempDir dir;
  const std::string path = dir.file("no/such/dir/m.vtu");
  expect_message_starts_with_path([&] { write_tet_mesh(path, sample_tet_mesh(), TetFormat::vtu); },
                                  path);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(AtomicOutput, ParentThatIsAFileIsOutputError) {
  TempDir dir;
  write_bytes(dir.file("plain"), "x");
  const std::string path = dir.file("plain/m.ply");
  expect_message_starts_with_path(
      [&] { write_tri_mesh(path, sample_tri_mesh(), SurfaceFormat::ply); }, path);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain"});
}

TEST(AtomicOutput, UnwritableLocationIsOutputErrorAndLeavesNothing) {
  // /proc accepts no new files, even for root (who ignores directory permission bits, so a chmod'ed
  // directory would prove nothing in CI).
  expect_message_starts_with_path(
      [&] { write_tet_mesh("/proc/tptd-test.vtu", sample_tet_mesh(), TetFormat::vtu); },
      "/proc/tptd-test.vtu");
  // A "directory" that is a regular file cannot hold the temporary file either, even for root.
  TempDir dir;
  write_bytes(dir.file("plain"), "not a directory");
  const std::string path = dir.file("plain/m.vtu");
  expect_message_starts_with_path([&] { write_tet_mesh(path, sample_tet_mesh(), TetFormat::vtu); },
                                  path);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain"});
  EXPECT_EQ(read_bytes(dir.file("plain")), "not a directory");
}

TEST(AtomicOutput, DestinationThatIsADirectoryIsOutputError) {
  TempDir dir;
  ::mkdir(dir.file("d.vtu").c_str(), 0755);
  expect_message_starts_with_path(
      [&] { write_tet_mesh(dir.file("d.vtu"), sample_tet_mesh(), TetFormat::vtu); },
      dir.file("d.vtu"));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"d.vtu"});
}

TEST(AtomicOutput, AbandonedWriteRemovesTempFileAndKeepsExistingDestination) {
  TempDir dir;
  const std::string path = dir.file("m.vtu");
  write_bytes(path, "old contents");
  {
    AtomicFile f(path);
    f.write("partial new contents");
    EXPECT_TRUE(exists(f.temp_path()));
    EXPECT_EQ(dir.entries().size(), 2u);
    // destroyed without commit, as when an exception unwinds
  }
  EXPECT_EQ(read_bytes(path), "old contents");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.vtu"});
}

TEST(AtomicOutput, WriteFailingMidwayRemovesTempFileAndKeepsExistingDestination) {
  // RLIMIT_FSIZE makes write(2) fail with EFBIG part way through a large mesh.
  TempDir dir;
  const std::string path = dir.file("m.vtu");
  write_bytes(path, "old contents");
  rlimit old_limit;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  std::string message;
  try {
    write_tet_mesh(path, sample_tet_mesh(100000), TetFormat::vtu);
  } catch (const OutputError& e) {
    threw = true;
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(message.rfind(path + ": write failed", 0), 0u) << message;
  EXPECT_EQ(read_bytes(path), "old contents");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.vtu"});
}

TEST(AtomicOutput, SuccessfulWriteReplacesDestinationAndLeavesNoTempFile) {
  TempDir dir;
  const std::string path = dir.file("stats.json");
  write_bytes(path, "old");
  write_file_atomically(path, "{\"tets\": 1}\n");
  EXPECT_EQ(read_bytes(path), "{\"tets\": 1}\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"stats.json"});
  struct stat st;
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST(AtomicOutput, CheckOutputWritableFailsFastAndLeavesNothing) {
  TempDir dir;
  EXPECT_NO_THROW(check_output_writable(dir.file("ok.vtu")));
  write_bytes(dir.file("old.vtu"), "old");
  EXPECT_NO_THROW(check_output_writable(dir.file("old.vtu")));
  EXPECT_EQ(read_bytes(dir.file("old.vtu")), "old");
  expect_message_starts_with_path([&] { check_output_writable(dir.file("missing/x.vtu")); },
                                  dir.file("missing/x.vtu"));
  expect_message_starts_with_path([&] { check_output_writable(dir.path()); }, dir.path());
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"old.vtu"});
}

TEST(AtomicOutput, RelativePathInCurrentDirectory) {
  TempDir dir;
  char cwd[4096];
  ASSERT_NE(::getcwd(cwd, sizeof cwd), nullptr);
  ASSERT_EQ(::chdir(dir.path().c_str()), 0);
  write_tri_mesh("rel.obj", sample_tri_mesh(2), SurfaceFormat::obj);
  ASSERT_EQ(::chdir(cwd), 0);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"rel.obj"});
}

}  // namespace
}  // namespace tptd::io::test
