// Large writes on several threads (AtomicFile's pwrite pieces) give the bytes written in order,
// a failure in any piece is an OutputError that leaves nothing, and WriteOptions::fsync decides
// whether the writers fsync.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "io_test_util.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/write_mesh.h"

namespace tptd::io::test {
namespace {

std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::string s(n, '\0');
  for (std::size_t i = 0; i + 8 <= n; i += 8) {
    const std::uint64_t v = rng();
    for (int b = 0; b < 8; ++b) s[i + b] = static_cast<char>(v >> (8 * b));
  }
  return s;
}

TetMesh chain_of_tets(std::size_t nt) {
  TetMesh m;
  for (std::size_t i = 0; i < nt + 3; ++i) {
    m.points.push_back({double(i), double(i % 7) * 0.5, -double(i % 13)});
    m.point_values.push_back(double(i % 101) / 3);
  }
  for (std::size_t t = 0; t < nt; ++t) {
    const auto a = static_cast<std::uint32_t>(t);
    m.tets.push_back({a, a + 1, a + 2, a + 3});
    m.tet_case.push_back(static_cast<std::uint8_t>(t % 251));
  }
  return m;
}

TEST(ParallelWrite, LargeWritesOnAnyThreadCountGiveTheBytesInOrder) {
  // A small head (the pieces start at an unaligned offset), two writes above the parallel
  // threshold (16 MiB) with partial last pieces, a buffered tail.
  const std::string head = "header of 19 bytes\n";
  const std::string big1 = random_bytes((40u << 20) + 12345, 1);
  const std::string big2 = random_bytes((17u << 20) + 3, 2);
  const std::string tail = "tail";
  const std::string expected = head + big1 + tail + big2 + tail;
  TempDir dir;
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    const std::string path = dir.file("f" + std::to_string(threads));
    AtomicFile f(path, threads);
    f.write(head);
    f.write(big1.data(), big1.size());
    f.write(tail);
    f.write(big2.data(), big2.size());
    f.write(tail);
    f.commit();
    EXPECT_TRUE(read_bytes(path) == expected) << threads << " threads";
  }
}

TEST(ParallelWrite, RunsOfBlocksOnAnyThreadCountGiveTheBlocksInOrder) {
  // Blocks of uneven sizes (as text blocks are), 9 MB in all: written on the file's threads.
  std::vector<std::string> blocks;
  std::string expected = "head";
  for (unsigned i = 0; i < 11; ++i) {
    blocks.push_back(random_bytes((i % 4 + 1) * 200000 + 8 * i, 10 + i));
    expected += blocks.back();
  }
  expected += "tail";
  TempDir dir;
  for (unsigned threads : {1u, 2u, 3u}) {
    const std::string path = dir.file("b" + std::to_string(threads));
    AtomicFile f(path, threads);
    f.write("head");
    f.write_all(blocks.data(), blocks.size());
    f.write("tail");
    f.commit();
    EXPECT_TRUE(read_bytes(path) == expected) << threads << " threads";
  }
}

TEST(ParallelWrite, FailingPieceIsOutputErrorAndLeavesTheOldFile) {
  // RLIMIT_FSIZE at 20 MiB: the pieces past it fail (EFBIG) on whichever thread writes them.
  TempDir dir;
  const std::string path = dir.file("m.bin");
  write_bytes(path, "old contents");
  rlimit old_limit;
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 20u << 20;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message;
  try {
    AtomicFile f(path, 2);
    const std::string big = random_bytes(48u << 20, 3);
    f.write(big.data(), big.size());
    f.commit();
  } catch (const OutputError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(message.rfind(path + ": write failed", 0), 0u) << message;
  EXPECT_EQ(read_bytes(path), "old contents");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.bin"});
}

TEST(ParallelWrite, EncodedFormatsOfALargeMeshAreTheSameOnOneAndTwoThreads) {
  // 600 k tets: the encoded sections go out in windows of blocks of several MB.
  const TetMesh m = chain_of_tets(600000);
  TempDir dir;
  WriteOptions one, two;
  one.threads = 1;
  two.threads = 2;
  for (const char* name : {"m.msh", "m.mesh"}) {
    const TetFormat format = tet_format_for(name);
    write_tet_mesh(dir.file(std::string("1") + name), m, format, one);
    write_tet_mesh(dir.file(std::string("2") + name), m, format, two);
    const std::string a = read_bytes(dir.file(std::string("1") + name));
    EXPECT_GT(a.size(), 20u << 20) << name;
    EXPECT_TRUE(a == read_bytes(dir.file(std::string("2") + name))) << name;
  }
}

TEST(ParallelWrite, VtuOfALargeMeshIsTheSameOnOneAndTwoThreads) {
  // 1.5 M tets: the points (36 MB) and connectivity (24 MB) go out in parallel pieces.
  const TetMesh m = chain_of_tets(1500000);
  TempDir dir;
  WriteOptions one, two;
  one.threads = 1;
  two.threads = 2;
  write_tet_mesh(dir.file("1.vtu"), m, TetFormat::vtu, one);
  write_tet_mesh(dir.file("2.vtu"), m, TetFormat::vtu, two);
  const std::string a = read_bytes(dir.file("1.vtu")), b = read_bytes(dir.file("2.vtu"));
  EXPECT_GT(a.size(), 60u << 20);
  EXPECT_TRUE(a == b);
}

TEST(WriteOptionsFsync, FalseWritesTheSameFileWithoutAnFsync) {
  const TetMesh m = chain_of_tets(2000);
  TempDir dir;
  WriteOptions synced, unsynced;
  unsynced.fsync = false;
  for (const char* name : {"m.vtu", "m.msh", "m.mesh"}) {
    const TetFormat format = tet_format_for(name);
    const std::uint64_t before = fsync_calls();
    write_tet_mesh(dir.file(std::string("a") + name), m, format, unsynced);
    EXPECT_EQ(fsync_calls(), before) << name;
    write_tet_mesh(dir.file(std::string("b") + name), m, format, synced);
    EXPECT_EQ(fsync_calls(), before + 1) << name;
    EXPECT_TRUE(read_bytes(dir.file(std::string("a") + name)) ==
                read_bytes(dir.file(std::string("b") + name)))
        << name;
  }
  const std::uint64_t before = fsync_calls();
  write_file_atomically(dir.file("s.json"), "{}\n", false);
  EXPECT_EQ(fsync_calls(), before);
  EXPECT_EQ(read_bytes(dir.file("s.json")), "{}\n");
}

}  // namespace
}  // namespace tptd::io::test
