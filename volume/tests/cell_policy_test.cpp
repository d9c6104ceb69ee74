// The per-cell policy (volume/src/cell_policy.h): the scheme each cell gets under STD and CTD (the
// rules in volume_mesh.h), the 5-fold parity, and the faces forced by a neighbour's split.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cell_policy.h"
#include "grid_cell.h"
#include "tptd/five_fold.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace {

using namespace tptd;
using namespace tptd::volume;

// Corners 0 and 7 high, the rest low: TPTD case (iii), three face saddles; face 1 is ambiguous at
// -1.2, no face at -0.5, and STD builds the two differently.
const Cell kSaddleCell{{1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}};
const double kLow = -1.2, kHigh = -0.5;

Volume one_cell(const Cell& c) {
  Volume v;
  v.dims = {2, 2, 2};
  v.values.assign(c.values.begin(), c.values.end());
  return v;
}

CellDecomposition decompose_at(const Volume& v, Scheme scheme, PolicyLevels levels,
                               std::size_t i = 0, std::size_t j = 0, std::size_t k = 0,
                               VolumeStats* stats = nullptr) {
  GridCell cell;
  GridCells(v).load(i, j, k, cell);
  CellDecomposition out;
  VolumeStats local;
  CellPolicy(v, scheme, levels).decompose(cell, out, stats ? *stats : local);
  return out;
}

bool is_tptd_code(int code) {
  return code >= 1 && code <= 5;
}
bool is_std_code(int code) {
  return code >= 11 && code <= 14;
}

bool splits_face(const Decomposition& d, int face) {
  for (const Vertex& v : d.vertices)
    if (v.kind == VertexKind::face_saddle && v.index == face) return true;
  return false;
}

TEST(CellPolicy, CtdTakesTptdWhereBothLevelsAreInTheCell) {
  const Volume v = one_cell(kSaddleCell);
  const CellDecomposition got = decompose_at(v, Scheme::ctd, {kLow, kHigh});
  const Decomposition want = decompose_tptd(kSaddleCell);
  EXPECT_EQ(got.code, 3);  // TPTD case (iii)
  EXPECT_EQ(got.code, static_cast<int>(want.decisions.tptd_case));
  EXPECT_EQ(got.d.tets, want.tets);
  EXPECT_FALSE(got.no_surface);
}

TEST(CellPolicy, CtdAndStdTakeStdAtTheOneLevelInTheCell) {
  const Volume v = one_cell(kSaddleCell);
  ASSERT_NE(decompose_std(kSaddleCell, kLow).tets, decompose_std(kSaddleCell, kHigh).tets);
  for (Scheme s : {Scheme::ctd, Scheme::std_single}) {
    // Only alpha in the cell (beta above its largest corner), then only beta.
    const CellDecomposition only_alpha = decompose_at(v, s, {kLow, 2.0});
    EXPECT_TRUE(is_std_code(only_alpha.code)) << int(only_alpha.code);
    EXPECT_EQ(only_alpha.d.tets, decompose_std(kSaddleCell, kLow).tets);
    EXPECT_FALSE(only_alpha.no_surface);
    const CellDecomposition only_beta = decompose_at(v, s, {-3.0, kHigh});
    EXPECT_TRUE(is_std_code(only_beta.code)) << int(only_beta.code);
    EXPECT_EQ(only_beta.d.tets, decompose_std(kSaddleCell, kHigh).tets);
    EXPECT_FALSE(only_beta.no_surface);
  }
}

TEST(CellPolicy, StdTakesAlphaWhereBothLevelsAreInTheCell) {
  const Volume v = one_cell(kSaddleCell);
  const CellDecomposition got = decompose_at(v, Scheme::std_single, {kLow, kHigh});
  EXPECT_TRUE(is_std_code(got.code));
  EXPECT_EQ(got.d.tets, decompose_std(kSaddleCell, kLow).tets);
}

TEST(CellPolicy, NoLevelInTheCellGivesTheSixFoldWithoutSurface) {
  const Volume v = one_cell(kSaddleCell);
  ASSERT_NE(decompose_std(kSaddleCell, NAN).tets, decompose_std(kSaddleCell, kLow).tets);
  for (Scheme s : {Scheme::ctd, Scheme::std_single}) {
    const CellDecomposition got = decompose_at(v, s, {-5.0, 5.0});
    EXPECT_EQ(got.code, kStdCaseBase + 1);  // STD case (i)
    EXPECT_TRUE(got.no_surface);
    EXPECT_EQ(got.d.tets, decompose_std(kSaddleCell, NAN).tets);
  }
  // decompose and isosurface: one level, (w, NaN).
  const CellDecomposition none = decompose_at(v, Scheme::ctd, {NAN, NAN});
  EXPECT_TRUE(none.no_surface);
  const CellDecomposition one = decompose_at(v, Scheme::ctd, {kLow, NAN});
  EXPECT_FALSE(one.no_surface);
  EXPECT_EQ(one.d.tets, decompose_std(kSaddleCell, kLow).tets);
}

TEST(CellPolicy, FiveFoldParityFollowsTheCellIndex) {
  Volume v;
  v.dims = {3, 3, 2};
  for (std::size_t n = 0; n < 18; ++n) v.values.push_back(std::sin(double(n) * 1.7));
  for (std::size_t j = 0; j < 2; ++j)
    for (std::size_t i = 0; i < 2; ++i) {
      GridCell cell;
      GridCells(v).load(i, j, 0, cell);
      const int parity = int((i + j) % 2);
      const CellDecomposition got = decompose_at(v, Scheme::five_fold, {}, i, j, 0);
      EXPECT_EQ(got.d.tets, decompose_five_fold(cell.cell, parity).tets) << i << " " << j;
      EXPECT_NE(got.d.tets, decompose_five_fold(cell.cell, 1 - parity).tets);
    }
}

// Two cells along x sharing face x = 1 (cell A's face 1, cell B's face 0), whose corners alternate
// 1, -1, -1, 1: a face saddle of value 0 inside. A holds alpha = 1.5 only (its largest corner is
// 2), B holds alpha and `b_max`. The shared face is not ambiguous at 1.5 (every corner below).
Volume two_cells(double b_max) {
  Volume v;
  v.dims = {3, 2, 2};
  // Sample (x, y, z) at x + 3y + 6z.
  v.values = {2, 1, b_max, 0.5, -1, -0.9, 0.5, -1, -0.8, 0.2, 1, -0.7};
  return v;
}

TEST(CellPolicy, CtdForcesTheSharedFaceItsTptdNeighbourSplits) {
  const PolicyLevels levels{1.5, 3.0};
  // B holds both levels: TPTD there, which splits every face with a saddle inside.
  const CellDecomposition a = decompose_at(two_cells(4.0), Scheme::ctd, levels);
  EXPECT_EQ(a.forced_faces, 1);
  EXPECT_TRUE(splits_face(a.d, 1));
  EXPECT_TRUE(is_std_code(a.code));
  const CellDecomposition b = decompose_at(two_cells(4.0), Scheme::ctd, levels, 1, 0, 0);
  EXPECT_TRUE(is_tptd_code(b.code));
  EXPECT_TRUE(splits_face(b.d, 0));
  // B holds only alpha: STD(1.5) there too, and neither splits the face.
  const CellDecomposition alone = decompose_at(two_cells(2.5), Scheme::ctd, levels);
  EXPECT_EQ(alone.forced_faces, 0);
  EXPECT_FALSE(splits_face(alone.d, 1));
  // Under STD, B holding both levels is STD(alpha): nothing to force.
  const CellDecomposition std_a = decompose_at(two_cells(4.0), Scheme::std_single, levels);
  EXPECT_EQ(std_a.forced_faces, 0);
  EXPECT_FALSE(splits_face(std_a.d, 1));
}

TEST(CellPolicy, CountsMetCellsAndStdFiguresOnlyUnderStdOrCtd) {
  const Volume v = two_cells(4.0);
  const PolicyLevels levels{1.5, 3.0};
  const CellDecomposition a = decompose_at(v, Scheme::ctd, levels);
  VolumeStats ctd_stats, tptd_stats;
  CellPolicy(v, Scheme::ctd, levels).count_met(a, ctd_stats);
  EXPECT_EQ(ctd_stats.cells_met, 1u);
  EXPECT_EQ(ctd_stats.cells_per_case[a.code], 1u);
  EXPECT_EQ(ctd_stats.pyramid_fixes, 1u);
  CellPolicy(v, Scheme::tptd, levels).count_met(a, tptd_stats);
  EXPECT_EQ(tptd_stats.cells_met, 1u);
  EXPECT_EQ(tptd_stats.pyramid_fixes, 0u);
}

}  // namespace
