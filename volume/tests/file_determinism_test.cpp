// Files written from 1- and 2-thread runs, and from two runs, are byte-identical (needs the io
// module; skipped without it).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

#include "mesh_checks.h"
#include "tptd/io/read_mesh.h"
#include "tptd/io/write_mesh.h"

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(VolumeFiles, ThreadsAndRunsGiveIdenticalFiles) {
  using namespace tptd;
  using namespace tptd::volume;
  const auto dir =
      std::filesystem::temp_directory_path() / ("tptd_volume_files_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Volume v = make_synthetic("tangle", 24);
  for (Scheme s : {Scheme::tptd, Scheme::ctd, Scheme::six_fold}) {
    std::string first[4];
    for (unsigned threads : {1u, 2u, 2u}) {
      VolumeOptions o;
      o.scheme = s;
      o.threads = threads;
      const TetMesh m = interval_volume(v, -0.5, 0.5, o);
      const TriMesh t = isosurface(v, 0.5, o);
      const std::string names[4] = {"m.vtu", "m.msh", "m.mesh", "s.ply"};
      io::write_tet_mesh((dir / names[0]).string(), m, io::TetFormat::vtu);
      io::write_tet_mesh((dir / names[1]).string(), m, io::TetFormat::msh41);
      io::write_tet_mesh((dir / names[2]).string(), m, io::TetFormat::medit);
      io::write_tri_mesh((dir / names[3]).string(), t, io::SurfaceFormat::ply);
      for (int f = 0; f < 4; ++f) {
        const std::string bytes = slurp(dir / names[f]);
        ASSERT_FALSE(bytes.empty());
        if (first[f].empty())
          first[f] = bytes;
        else
          EXPECT_TRUE(bytes == first[f]) << names[f] << " " << to_string(s) << " " << threads;
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(VolumeFiles, WrittenIntervalVolumeReadsBackConforming) {
  using namespace tptd;
  using namespace tptd::volume;
  const auto dir =
      std::filesystem::temp_directory_path() / ("tptd_volume_rt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Volume v = make_synthetic("random", 10);
  VolumeOptions o;
  o.scheme = Scheme::ctd;
  const TetMesh m = interval_volume(v, 0.4, 0.6, o);
  const std::string path = (dir / "rt.vtu").string();
  io::write_tet_mesh(path, m, io::TetFormat::vtu);
  const TetMesh back = io::read_tet_mesh(path);
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.point_values, m.point_values);
  EXPECT_EQ(back.tets, m.tets);
  EXPECT_EQ(back.tet_case, m.tet_case);
  tptd::test::expect_conforming(back, v, 0.4, 0.6, "read back");
  const TriMesh s = isosurface(v, 0.5, o);
  io::write_tri_mesh((dir / "s.ply").string(), s, io::SurfaceFormat::ply);
  const TriMesh sb = io::read_tri_mesh((dir / "s.ply").string());
  EXPECT_EQ(sb.triangles, s.triangles);
  EXPECT_EQ(sb.points.size(), s.points.size());
  std::filesystem::remove_all(dir);
}

}  // namespace
