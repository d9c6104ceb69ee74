// CTD and STD volumes decide single-isovalue questions exactly (finding FZ2, docs/fuzzing.md): the
// whole-volume side of std_exact_decisions_test (core/tests/): interval volumes clip and
// isosurfaces march saddles by their exact values. The expected topologies are the oracle's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <set>
#include <vector>

#include "tptd/cell.h"
#include "tptd/volume/volume_mesh.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

// Components (b0) and Euler characteristic (b0 - b1 + b2) of a tet mesh's simplicial complex.
std::pair<int, int> components_and_euler(const TetMesh& m) {
  std::vector<int> parent(m.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::set<std::uint32_t> verts;
  std::set<std::array<std::uint32_t, 2>> edges;
  std::set<std::array<std::uint32_t, 3>> faces;
  for (auto t : m.tets) {
    std::sort(t.begin(), t.end());
    for (int i = 0; i < 4; ++i) {
      verts.insert(t[i]);
      parent[find(int(t[i]))] = find(int(t[0]));
      for (int j = i + 1; j < 4; ++j) {
        edges.insert({t[i], t[j]});
        for (int k = j + 1; k < 4; ++k) faces.insert({t[i], t[j], t[k]});
      }
    }
  }
  std::set<int> roots;
  for (auto v : verts) roots.insert(find(int(v)));
  return {int(roots.size()),
          int(verts.size()) - int(edges.size()) + int(faces.size()) - int(m.tets.size())};
}

// The FZ2 CTD cells (and F10's ctd-3c0c0c71) as one-cell volumes: the interval volume's
// components and Euler characteristic are the trilinear V(a, b)'s (the oracle's Betti numbers in
// the corpus notes). A face saddle value within an ulp of a threshold used to be clipped by its
// rounded double value.
TEST(StdExactDecisions, CtdIntervalVolumesClipSaddlesByTheirExactValues) {
  struct Item {
    const char* id;
    Cell cell;
    double a, b;
    int b0, euler;
  };
  const Item items[] = {
      {"ctd-b6cdb3b3", {{-0.7, 0.9, 0.5, -1, 0.6, -0.6, -0.3, 1}}, 0, 0.042857142857142864, 2, 2},
      {"ctd-f3a269b3",
       {{2, -1, -1, 2.9999999999999996, -1, 3, 2, -4}},
       -2,
       0.19999999999999996,
       3,
       3},
      {"ctd-521f6d4c",
       {{-7.000000000000003, -1.5e-323, -4, -7.000000000000003, 0, -4, -6.999999999999997, 1}},
       -7,
       -4.9,
       2,
       2},
      {"ctd-8a09bfc5",
       {{-1, -0.8333333333333333, -0.7, 0.9, 1, 0.6, 0.5, -0.7}},
       -2,
       -0.01428571428571426,
       1,
       1},
      {"ctd-3c0c0c71",
       {{1, -1, -1, 1.6197048700677688e-300, -1, 2, 1, -1e-300}},
       1.8665272370064378e-301,
       1.4932217896051502e-300,
       1,
       1},
  };
  for (const auto& it : items) {
    Volume v;
    v.dims = {2, 2, 2};
    v.values.assign(it.cell.values.begin(), it.cell.values.end());
    VolumeOptions o;
    o.scheme = Scheme::ctd;
    const TetMesh m = interval_volume(v, it.a, it.b, o);
    const auto [b0, euler] = components_and_euler(m);
    EXPECT_EQ(b0, it.b0) << it.id;
    EXPECT_EQ(euler, it.euler) << it.id;
  }
}

}  // namespace

namespace {

// Components and Euler characteristic of a triangle mesh's simplicial complex.
std::pair<int, int> surface_components_and_euler(const tptd::TriMesh& m) {
  std::vector<int> parent(m.points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::set<std::uint32_t> verts;
  std::set<std::array<std::uint32_t, 2>> edges;
  for (auto t : m.triangles) {
    std::sort(t.begin(), t.end());
    for (int i = 0; i < 3; ++i) {
      verts.insert(t[i]);
      parent[find(int(t[i]))] = find(int(t[0]));
      for (int j = i + 1; j < 3; ++j) edges.insert({t[i], t[j]});
    }
  }
  std::set<int> roots;
  for (auto v : verts) roots.insert(find(int(v)));
  return {int(roots.size()), int(verts.size()) - int(edges.size()) + int(m.triangles.size())};
}

// The isosurface of std-378f9f32 at w = 2 - 2^-52 with STD: two disks, as the trilinear level set
// (the oracle's S = (2,0,0) on that interval). Face 2's saddle is marched by its exact side (below
// w), not by its double value (w itself, which marching counts as inside).
TEST(StdExactDecisions, StdIsosurfaceMarchesSaddlesByTheirExactSide) {
  const tptd::Cell c{{-3, 7, 7, -3, 6.999999999999999, -3, -5, -1}};
  tptd::Volume v;
  v.dims = {2, 2, 2};
  v.values.assign(c.values.begin(), c.values.end());
  tptd::volume::VolumeOptions o;
  o.scheme = tptd::Scheme::std_single;
  const tptd::TriMesh m = tptd::volume::isosurface(v, 1.9999999999999998, o);
  const auto [b0, euler] = surface_components_and_euler(m);
  EXPECT_EQ(b0, 2);
  EXPECT_EQ(euler, 2);
}

}  // namespace
