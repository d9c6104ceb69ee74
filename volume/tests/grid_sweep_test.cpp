// The grid traversal (volume/src/grid_sweep.h) with a toy per-cell functor, against a plain loop
// that numbers vertices in order of first use: every cell once, in order, vertices shared across
// layers and chunks, the same mesh for every thread count; a chunk lists its boundary vertices.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "grid_sweep.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

Volume test_volume() {
  Volume v;
  v.dims = {5, 4, 9};
  for (std::size_t n = 0; n < 5 * 4 * 9; ++n) v.values.push_back(std::cos(double(n) * 0.37));
  return v;
}

// Cell (i, j, k) gives one tet: its corners 0 and 7, and the centres of its bottom and top faces
// (shared with the cells below and above). Its case code is its number in sweep order mod 251.
struct ToyCells {
  const Volume* v;
  long throw_at = -1;  // a cell number, or -1

  std::uint64_t sample(std::size_t i, std::size_t j, std::size_t k) const {
    return i + v->dims[0] * (j + v->dims[1] * k);
  }
  VertexKey face_key(std::size_t i, std::size_t j, std::size_t k) const {
    return {kFaceTag | (2 * v->values.size() + sample(i, j, k)), ~0ull};
  }
  long number(std::size_t i, std::size_t j, std::size_t k) const {
    return long(i + (v->dims[0] - 1) * (j + (v->dims[1] - 1) * k));
  }

  void operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out) {
    if (number(i, j, k) == throw_at) throw std::runtime_error("toy cell failed");
    const std::uint64_t s0 = sample(i, j, k), s7 = sample(i + 1, j + 1, k + 1);
    const Point3 p0{double(i), double(j), double(k)}, p7{double(i + 1), double(j + 1), k + 1.0};
    const std::uint32_t c0 = out.corner(s0, p0, v->values[s0]);
    const std::uint32_t c7 = out.corner(s7, p7, v->values[s7]);
    auto face = [&](std::size_t z, std::uint8_t flags) {
      return out.shared(face_key(i, j, z), flags, double(z), [&] {
        return Point3{i + 0.5, j + 0.5, double(z)};
      });
    };
    const std::uint32_t bottom = face(k, kBottomPlane), top = face(k + 1, kTopPlane);
    out.mesh().tets.push_back({c0, c7, bottom, top});
    out.mesh().cases.push_back(std::uint8_t(number(i, j, k) % 251));
    ++out.mesh().stats.cells_met;
  }
};

// The same cells by a plain loop: ids in order of first use.
TetMesh reference_mesh(const Volume& v) {
  const ToyCells toy{&v};
  TetMesh m;
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::uint32_t> ids;
  auto id = [&](const VertexKey& key, const Point3& p, double value) {
    const auto [it, fresh] = ids.emplace(std::pair{key.hi, key.lo}, std::uint32_t(ids.size()));
    if (fresh) {
      m.points.push_back(p);
      m.point_values.push_back(value);
    }
    return it->second;
  };
  for (std::size_t k = 0; k + 1 < v.dims[2]; ++k)
    for (std::size_t j = 0; j + 1 < v.dims[1]; ++j)
      for (std::size_t i = 0; i + 1 < v.dims[0]; ++i) {
        const std::uint64_t s0 = toy.sample(i, j, k), s7 = toy.sample(i + 1, j + 1, k + 1);
        const std::uint32_t c0 = id({s0, ~0ull}, {double(i), double(j), double(k)}, v.values[s0]);
        const std::uint32_t c7 =
            id({s7, ~0ull}, {double(i + 1), double(j + 1), k + 1.0}, v.values[s7]);
        const std::uint32_t bottom =
            id(toy.face_key(i, j, k), {i + 0.5, j + 0.5, double(k)}, double(k));
        const std::uint32_t top =
            id(toy.face_key(i, j, k + 1), {i + 0.5, j + 0.5, k + 1.0}, k + 1.0);
        m.tets.push_back({c0, c7, bottom, top});
        m.tet_case.push_back(std::uint8_t(toy.number(i, j, k) % 251));
      }
  return m;
}

TEST(GridSweep, EveryThreadCountGivesTheMeshOfOnePlainSweep) {
  const Volume v = test_volume();
  const TetMesh want = reference_mesh(v);
  ASSERT_EQ(want.tets.size(), 4u * 3 * 8);
  for (unsigned threads : {1u, 2u, 3u, 5u, 8u}) {
    TetMesh got;
    VolumeStats stats;
    for_each_cell([&] { return ToyCells{&v}; }, v, MeshOutput{&got, nullptr}, &stats,
                  Parallel{threads, nullptr});
    EXPECT_EQ(got.points, want.points) << threads;
    EXPECT_EQ(got.point_values, want.point_values) << threads;
    EXPECT_EQ(got.tets, want.tets) << threads;
    EXPECT_EQ(got.tet_case, want.tet_case) << threads;
    EXPECT_EQ(stats.cells, 96u);
    EXPECT_EQ(stats.cells_met, 96u);
    EXPECT_EQ(stats.tets, want.tets.size());
    EXPECT_EQ(stats.vertices, want.points.size());
    EXPECT_EQ(stats.threads, threads);
  }
}

// Any split into chunks, with fewer threads than chunks (a merged chunk's emptied mesh is reused
// for a later chunk, so nothing may be left in it) and the worker that finishes a chunk merging.
TEST(GridSweep, EveryChunkSplitGivesTheMeshOfOnePlainSweep) {
  const Volume v = test_volume();
  const TetMesh want = reference_mesh(v);
  for (unsigned threads : {1u, 2u, 3u})
    for (std::size_t chunks = 1; chunks <= 8; ++chunks) {
      TetMesh got;
      VolumeStats stats;
      Parallel parallel{threads, nullptr};
      parallel.chunks = chunks;
      for_each_cell([&] { return ToyCells{&v}; }, v, MeshOutput{&got, nullptr}, &stats, parallel);
      EXPECT_EQ(got.points, want.points) << threads << " " << chunks;
      EXPECT_EQ(got.point_values, want.point_values) << threads << " " << chunks;
      EXPECT_EQ(got.tets, want.tets) << threads << " " << chunks;
      EXPECT_EQ(got.tet_case, want.tet_case) << threads << " " << chunks;
      EXPECT_EQ(stats.cells_met, 96u) << threads << " " << chunks;
      EXPECT_EQ(stats.vertices, want.points.size()) << threads << " " << chunks;
    }
}

TEST(GridSweep, ChunkCountIsOneOnOneThreadAndAtMostOnePerLayer) {
  EXPECT_EQ(chunk_count(1, 315), 1u);
  EXPECT_EQ(chunk_count(0, 315), 1u);
  EXPECT_EQ(chunk_count(2, 315), 32u);  // 2 * 16 chunks of 6 layers or more
  EXPECT_EQ(chunk_count(2, 180), 30u);  // 6 layers each
  EXPECT_EQ(chunk_count(2, 20), 8u);    // never fewer than 4 per thread
  EXPECT_EQ(chunk_count(2, 5), 5u);     // one layer each
  EXPECT_EQ(chunk_count(8, 1), 1u);
  for (unsigned threads = 1; threads <= 16; ++threads)
    for (std::size_t layers = 1; layers <= 400; ++layers) {
      const std::size_t c = chunk_count(threads, layers);
      EXPECT_GE(c, 1u);
      EXPECT_LE(c, layers);
      if (threads > 1 && layers > 1) {
        EXPECT_GE(c, std::min<std::size_t>(layers, threads));
      }
    }
}

TEST(GridSweep, AChunkListsTheVerticesOnItsBottomAndTopPlanes) {
  const Volume v = test_volume();
  ToyCells toy{&v};
  ChunkVertices vertices(v.dims[0], v.dims[1]);
  ChunkMesh mesh;
  std::atomic<std::uint64_t> done{0};
  const LayerRange layers{2, 5};
  for_each_cell(toy, v, layers, vertices, mesh, done, Sequential{});
  EXPECT_EQ(done.load(), 3u * 4 * 3);
  EXPECT_EQ(mesh.tets.size(), 3u * 4 * 3);
  // On plane z = 2: the cells' corner 0 and bottom face centre; on z = 5: corner 7 and top face.
  std::set<std::pair<std::uint64_t, std::uint64_t>> want_bottom, want_top;
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 4; ++i) {
      want_bottom.insert({toy.sample(i, j, 2), ~0ull});
      want_bottom.insert({toy.face_key(i, j, 2).hi, ~0ull});
      want_top.insert({toy.sample(i + 1, j + 1, 5), ~0ull});
      want_top.insert({toy.face_key(i, j, 5).hi, ~0ull});
    }
  auto keys_at = [&](const KeyedIds& list, double z) {
    std::set<std::pair<std::uint64_t, std::uint64_t>> keys;
    for (const auto& [key, id] : list) {
      keys.insert({key.hi, key.lo});
      EXPECT_EQ(mesh.points.at(id)[2], z);
    }
    EXPECT_EQ(keys.size(), list.size());
    return keys;
  };
  EXPECT_EQ(keys_at(mesh.bottom, 2.0), want_bottom);
  EXPECT_EQ(keys_at(mesh.top, 5.0), want_top);
}

TEST(GridSweep, AFunctorsExceptionReachesTheCaller) {
  const Volume v = test_volume();
  for (unsigned threads : {1u, 3u}) {
    TetMesh got;
    EXPECT_THROW(for_each_cell(
                     [&] {
                       return ToyCells{&v, 50};
                     },
                     v, MeshOutput{&got, nullptr}, nullptr, Parallel{threads, nullptr}),
                 std::runtime_error)
        << threads;
  }
}

}  // namespace
