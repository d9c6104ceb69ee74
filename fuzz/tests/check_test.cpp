// The per-cell checks.
#include <gtest/gtest.h>

#include "tptd/cases/cell_checks.h"
#include "tptd/fuzz/check.h"

using namespace tptd;
using namespace tptd::fuzz;

// An integer cell with a constant edge (corners 0 and 2 both 2): method M is undecided on some
// intervals (degenerate Morse data), method C decides. The CTD check takes C there, as the
// certificate and `tptd prove` do, and CTD is right on every pair of intervals. cases::ctd_check
// once took M's undecided topology as if it were decided and reported CTD wrong (finding FZ-H, e.g.
// V(1.5, 3) = {F >= 1.5}, one component along the constant edge, "trilinear V (2,0,0)"); the
// fuzzer's check is now cases::ctd_check itself.
TEST(Check, CtdOnADegenerateCellUsesMethodCWhereMIsUndecided) {
  const Cell c{{2, 0, 2, 1, -2, 1, -1, 0}};
  const auto js = checkable_intervals(c);
  ASSERT_GE(js.size(), 8u);
  for (size_t a = 0; a < js.size(); ++a)
    for (size_t b = a + 1; b < js.size(); ++b) {
      const Outcome o = check_ctd(c, js[a], js[b]);
      EXPECT_FALSE(o.failed()) << js[a] << "," << js[b] << ": " << cases::to_string(o.kind) << " "
                               << o.detail;
      EXPECT_TRUE(o.degenerate);
      EXPECT_TRUE(cases::ctd_check(c, js[a], js[b]).certified()) << js[a] << "," << js[b];
    }
}

TEST(Check, KindsOfTheThreeSchemes) {
  const Cell good{{1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}};
  EXPECT_FALSE(check_tptd(good).failed());
  const auto js = checkable_intervals(good);
  ASSERT_GE(js.size(), 2u);
  EXPECT_FALSE(check_std(good, js[1]).failed());
  EXPECT_FALSE(check_ctd(good, js[0], js[1]).failed());
  EXPECT_EQ(check_std(good, 999).kind, cases::CheckKind::error);
  EXPECT_EQ(check_ctd(good, js[1], js[0]).kind, cases::CheckKind::error);
  const Outcome s = check_std(good, js[1]);
  ASSERT_EQ(s.isovalues.size(), 1u);
}
