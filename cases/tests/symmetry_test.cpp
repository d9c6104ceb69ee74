// The 48 cube symmetries and the sign-pattern classes.
#include <gtest/gtest.h>

#include <set>

#include "tptd/cases/symmetry.h"
#include "tptd/cube.h"

using namespace tptd;
using namespace tptd::cases;

TEST(CubeSymmetries, FortyEightDistinctTwentyFourRotations) {
  const auto& g = cube_symmetries();
  ASSERT_EQ(g.size(), 48u);
  std::set<std::array<int, 8>> maps;
  int rotations = 0;
  for (const auto& s : g) {
    maps.insert(s.corner);
    rotations += s.determinant > 0;
    if (s.index < 24) {
      EXPECT_EQ(s.determinant, 1);
    }
  }
  EXPECT_EQ(maps.size(), 48u);
  EXPECT_EQ(rotations, 24);
  EXPECT_EQ(g[0].corner, (std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7}));
}

TEST(CubeSymmetries, GroupClosedWithInverses) {
  for (const auto& a : cube_symmetries()) {
    EXPECT_EQ(compose(a, inverse(a)).index, 0);
    for (const auto& b : cube_symmetries()) {
      const auto& c = compose(a, b);
      EXPECT_EQ(c.determinant, a.determinant * b.determinant);
    }
  }
}

TEST(CubeSymmetries, FacesAndEdgesFollowTheCorners) {
  for (const auto& s : cube_symmetries()) {
    for (int f = 0; f < 6; ++f) {
      std::set<int> img, want;
      for (int c : face_corners_cyclic(f)) img.insert(s.corner[c]);
      for (int c : face_corners_cyclic(s.face[f])) want.insert(c);
      EXPECT_EQ(img, want) << s.name() << " face " << f;
    }
    for (int e = 0; e < 12; ++e) {
      const auto c = cube_edge(e), d = cube_edge(s.edge[e]);
      EXPECT_EQ(std::set<int>({s.corner[c[0]], s.corner[c[1]]}), std::set<int>({d[0], d[1]}));
    }
    // Orientation: the determinant is the sign of the image of the frame at corner 0.
    auto p = [&](int k) { return corner_position(s.corner[k]); };
    const double v = signed_volume6(p(0), p(1), p(2), p(4));
    EXPECT_EQ(v > 0 ? 1 : -1, s.determinant) << s.name();
  }
}

TEST(SignClasses, KnownClassCounts) {
  EXPECT_EQ(sign_class_count(SignGroup::full48), 22);
  EXPECT_EQ(sign_class_count(SignGroup::full48_complement), 14);
  EXPECT_EQ(sign_class_count(SignGroup::rotations_complement), 15);
}

TEST(SignClasses, TransformMapsToRepresentative) {
  for (SignGroup grp :
       {SignGroup::full48, SignGroup::full48_complement, SignGroup::rotations_complement}) {
    int total = 0;
    std::set<int> reps;
    for (const auto& e : sign_classes(grp)) {
      const auto& g = cube_symmetries()[e.to_representative.symmetry];
      EXPECT_EQ(transform_mask(e.mask, g, e.to_representative.complement), e.representative);
      EXPECT_LE(e.representative, e.mask);
      if (reps.insert(e.representative).second) total += e.orbit_size;
      if (grp == SignGroup::rotations_complement) {
        EXPECT_LT(e.to_representative.symmetry, 24);
      }
    }
    EXPECT_EQ(total, 256);
  }
}

TEST(SignClasses, LorensenCases) {
  int count[15] = {};
  for (int m = 0; m < 256; ++m) {
    ASSERT_GE(lorensen_case(m), 0);
    ++count[lorensen_case(m)];
  }
  // Orbit sizes of Lorensen's 15 cases under rotations and complement.
  const int want[15] = {2, 16, 24, 24, 8, 48, 48, 16, 6, 8, 6, 12, 24, 2, 12};
  for (int c = 0; c < 15; ++c) EXPECT_EQ(count[c], want[c]) << "case " << c;
  for (int c = 0; c < 15; ++c) EXPECT_EQ(lorensen_case(lorensen_representative(c)), c);
  // 11 and 14 are mirror images: one class under all 48 symmetries and complement.
  const auto& full = sign_classes(SignGroup::full48_complement);
  EXPECT_EQ(full[lorensen_representative(11)].representative,
            full[lorensen_representative(14)].representative);
}

TEST(SignClasses, CellTransformMovesValuesWithCorners) {
  const Cell c{{1, 2, 3, 4, 5, 6, 7, 8}};
  for (const auto& g : cube_symmetries()) {
    const Cell t = transform_cell(c, g, true);
    for (int k = 0; k < 8; ++k) EXPECT_EQ(t.values[g.corner[k]], -c.values[k]);
  }
}
