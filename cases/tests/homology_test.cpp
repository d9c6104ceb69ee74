#include <gtest/gtest.h>

#include "tptd/cases/homology.h"

using tptd::cases::MeshBetti;
using tptd::cases::tet_mesh_homology;

TEST(Homology, OneTetIsABall) {
  EXPECT_EQ(tet_mesh_homology(4, {{0, 1, 2, 3}}), (MeshBetti{1, 0, 0, 0}));
}

TEST(Homology, TwoSeparateTets) {
  EXPECT_EQ(tet_mesh_homology(8, {{0, 1, 2, 3}, {4, 5, 6, 7}}), (MeshBetti{2, 0, 0, 0}));
}

TEST(Homology, RingOfTetsHasALoop) {
  // Tets glued along edges around a cycle: 0-1-2-3-0 loop via tets {i, i+1, a_i, b_i}.
  std::vector<std::array<std::uint32_t, 4>> t;
  std::uint32_t next = 4;
  for (std::uint32_t i = 0; i < 4; ++i) t.push_back({i, (i + 1) % 4, next++, next++});
  EXPECT_EQ(tet_mesh_homology(next, t), (MeshBetti{1, 1, 0, 0}));
}

namespace {
// 3x3x3 unit cubes (Kuhn-split) on a 4x4x4 point grid, minus the listed ones.
std::vector<std::array<std::uint32_t, 4>> cubes(bool skip_centre, bool skip_column) {
  const int kuhn[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                          {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  std::vector<std::array<std::uint32_t, 4>> t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        if (skip_centre && i == 1 && j == 1 && k == 1) continue;
        if (skip_column && i == 1 && j == 1) continue;
        auto id = [&](int c) {
          return std::uint32_t((i + (c & 1)) +
                               4 * ((j + ((c >> 1) & 1)) + 4 * (k + ((c >> 2) & 1))));
        };
        for (const auto& q : kuhn) t.push_back({id(q[0]), id(q[1]), id(q[2]), id(q[3])});
      }
  return t;
}
}  // namespace

TEST(Homology, CubeOfCubesIsABall) {
  EXPECT_EQ(tet_mesh_homology(64, cubes(false, false)), (MeshBetti{1, 0, 0, 0}));
}
TEST(Homology, HollowCubeHasACavity) {
  EXPECT_EQ(tet_mesh_homology(64, cubes(true, false)), (MeshBetti{1, 0, 1, 0}));
}
TEST(Homology, CubeWithAHoleThroughIsASolidTorus) {
  EXPECT_EQ(tet_mesh_homology(64, cubes(false, true)), (MeshBetti{1, 1, 0, 0}));
}
