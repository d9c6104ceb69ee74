// Former findings of the proof run about STD and CTD: shrunk counterexamples on which STD at one
// isovalue, or the CTD interval volume, had the wrong topology or an invalid decomposition (STD's
// case (iv) diamond accepted overlapping tets). Fixed in core/src/std_single.cpp; kept as
// regressions, and the ctest cases.prove_std_ctd requires STD and CTD in every proof run.
#include <gtest/gtest.h>

#include "tptd/cases/cell_checks.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"

using namespace tptd;
using namespace tptd::cases;

namespace {

// The first interval where STD fails, or -1.
int first_std_failure(const Cell& c) {
  const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
  for (int j = 0; j <= a.level_count; ++j)
    if (a.isovalue_text[j].empty() && !std_check(c, j).certified()) return j;
  return -1;
}

}  // namespace

TEST(StdCtdRegressions, StdCertifiesOnCaseIvFallbackCells) {
  // Were failures (shrunk by tptd prove from random cells of seed 1: #3884, #7629, #18141, #18921,
  // and the catalogue's "iv fallback (matches)" cell): all TPTD case (iv) cells whose diamond does
  // not tile. STD's case (iv) built its own diamond with a weaker tiling check (same-sign
  // octahedron tets only), which accepted overlapping tets; it now takes TPTD's own checked
  // decomposition.
  for (const Cell& c :
       {Cell{{4, -1, -4, 1, -2, 4, 0.1, -0.1}}, Cell{{1, 0.3, -1, 1, -1, 3, 0.6, 0.3}},
        Cell{{1, -1, -1, -0.4, -2, 1, -0.42, -0.5}}, Cell{{1, -2, -2, 1, -1, 2, -0.2, -0.4}},
        Cell{{-6, -3, 2, -4, -3, -4, -4, 2}},
        // the catalogue's "std iv (unmatched)" cell, at w = -1.9375
        Cell{{-2, -1, -1, -9, 8, -9, -2, -1}}})
    EXPECT_EQ(first_std_failure(c), -1) << "STD fails again on this cell";
}

TEST(StdCtdRegressions, StdVolumeIsValidOnFormerlyInvalidCell) {
  // Random #20 of seed 1: STD's tets at the exact saddle positions did not sum to volume 1 at some
  // isovalue (the overlapping diamond, as above).
  const Cell c{{0.5798080138315134, 0.5552613252910936, -0.6102734446827229, 0.6478682698458864,
                0.5477324702242572, 0.991294118948278, 0.5926407829811042, 0.4710341269804901}};
  const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
  bool invalid = false;
  for (int j = 0; j <= a.level_count; ++j)
    if (a.isovalue_text[j].empty()) invalid |= std_check(c, j).kind == CheckKind::invalid;
  EXPECT_FALSE(invalid) << "STD's decomposition of this cell is invalid again";
}

TEST(StdCtdRegressions, CtdIntervalVolumeRightOnFormerFailures) {
  // Were failures: random #8785 and #5631 of seed 1, and the catalogue's "iv fallback (matches)"
  // cell (CTD uses STD away from cells holding both boundary isosurfaces).
  int failing = 0;
  for (const Cell& c :
       {Cell{{1, -1, -1, 1, -2, 6, 0.2, -0.1}}, Cell{{3, -1, -2, 3, -0.18, -0.17, 4, -0.9}},
        Cell{{-6, -3, 2, -4, -3, -4, -4, 2}}}) {
    const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
    bool any = false;
    for (int j1 = 0; j1 <= a.level_count && !any; ++j1)
      for (int j2 = j1 + 1; j2 <= a.level_count && !any; ++j2)
        if (a.isovalue_text[j1].empty() && a.isovalue_text[j2].empty())
          any = !ctd_check(c, j1, j2).certified();
    failing += any;
  }
  EXPECT_EQ(failing, 0) << "CTD fails again on some of these cells";
}

TEST(StdCtdFindings, StdAndCtdCertifyOnOrdinaryCells) {
  // The checks themselves accept correct decompositions: the MC33 4.1.2 tunnel cell, every
  // interval.
  const Cell c{{8, -2, -1, -4, -2, -1, -4, 8}};
  const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
  for (int j = 0; j <= a.level_count; ++j) {
    if (!a.isovalue_text[j].empty()) continue;
    EXPECT_TRUE(std_check(c, j).certified()) << j << ": " << std_check(c, j).detail;
    for (int j2 = j + 1; j2 <= a.level_count; ++j2)
      if (a.isovalue_text[j2].empty()) {
        EXPECT_TRUE(ctd_check(c, j, j2).certified()) << j << "," << j2;
      }
  }
}

TEST(StdCtdFindings, StdCheckFindsTheIsovaluesIntervalExactly) {
  // Finding FZ3: std_check looked its certificate row up by the rows' double approximations
  // (lower < w < upper); where a level is within an ulp of w (row (1.0999999999999996,
  // 1.0999999999999999) with the exact isovalue 1.0999999999999999) no row passed, "undecided: no
  // interval contains the isovalue". The row is now found from the levels of the numbers both
  // analyses rank. The cells of the corpus entries std-d8fd24dd, std-4eb84993, std-d0f94afd
  // (DBL_MAX).
  struct Item {
    Cell cell;
    int j;
  };
  for (const Item& it :
       {Item{{{-1, 2, -1.0000000000000007, 6, -0.9999999999999997, 6, 2, -1}}, 5},
        Item{{{2, 7, 7, -1, 6.999999999999997, -0.9999999999999997, -1, -2}}, 6},
        Item{{{4, 1.7976931348623157e+308, -4, 4, 2, 0, 1.7976931348623157e+308, 8}}, 8}}) {
    const CheckResult r = std_check(it.cell, it.j);
    EXPECT_TRUE(r.certified()) << it.j << ": " << r.detail;
    // Every interval of the cell is placed (decided one way or the other, never "no interval").
    const auto a = verify::analyze_exact(it.cell, nullptr, {false, false, false});
    for (int j = 0; j <= a.level_count; ++j)
      if (a.isovalue_text[j].empty()) {
        const CheckResult rj = std_check(it.cell, j);
        EXPECT_NE(rj.kind, CheckKind::undecided) << j << ": " << rj.detail;
      }
  }
}

TEST(StdCtdFindings, CtdCheckTakesMethodCWhereMethodMIsUndecided) {
  // Finding FZ-H: on a cell with a constant edge (corners 0 and 2 both 2) method M is undecided on
  // some intervals; ctd_check took M's undecided topology as the trilinear one and reported CTD
  // wrong (V(1.5, 3): "trilinear V (2,0,0)"). It now takes method C there, as the certificate
  // (IntervalRow::trilinear_by_c) and `tptd prove` do; CTD is right on every pair of intervals.
  const Cell c{{2, 0, 2, 1, -2, 1, -1, 0}};
  const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
  const auto m = verify::morse_topology(a);
  int m_undecided = 0, pairs = 0;
  for (int j1 = 0; j1 <= a.level_count; ++j1) {
    if (!a.isovalue_text[j1].empty()) continue;
    m_undecided += !m[j1].decided();
    for (int j2 = j1 + 1; j2 <= a.level_count; ++j2)
      if (a.isovalue_text[j2].empty()) {
        const CheckResult r = ctd_check(c, j1, j2);
        EXPECT_TRUE(r.certified()) << j1 << "," << j2 << ": " << r.detail;
        ++pairs;
      }
  }
  EXPECT_GT(m_undecided, 0)
      << "method M decides every interval of this cell: not the FZ-H situation";
  EXPECT_GE(pairs, 28);
}
