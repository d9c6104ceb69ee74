// The outcome kinds of the STD and CTD checks: set by the checks themselves, never read off their
// messages.
#include <gtest/gtest.h>

#include "tptd/cases/cell_checks.h"
#include "tptd/cases/ctd.h"
#include "tptd/verify/exact_analysis.h"

using namespace tptd;
using namespace tptd::cases;

TEST(CellChecks, KindNamesRoundTrip) {
  const CheckKind all[] = {
      CheckKind::certified, CheckKind::invalid,         CheckKind::wrong_topology,
      CheckKind::undecided, CheckKind::mc_disagreement, CheckKind::exception,
      CheckKind::error};
  for (CheckKind k : all) {
    CheckKind back = CheckKind::certified;
    ASSERT_TRUE(parse_check_kind(to_string(k), back)) << to_string(k);
    EXPECT_EQ(back, k);
  }
  EXPECT_EQ(to_string(CheckKind::wrong_topology), "wrong topology");  // the corpus files' spelling
  CheckKind k;
  EXPECT_FALSE(parse_check_kind("wrong", k));
  EXPECT_FALSE(parse_check_kind("", k));
}

TEST(CellChecks, ChecksThatDoNotApplySaySoByKind) {
  const Cell good{{1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}};
  const CheckResult no_interval = std_check(good, 999);
  EXPECT_EQ(no_interval.kind, CheckKind::error);
  EXPECT_FALSE(no_interval.detail.empty());
  EXPECT_EQ(ctd_check(good, 1, 0).kind, CheckKind::error);
  // Thresholds that are no exact isovalues of the cell's intervals.
  EXPECT_EQ(ctd_cell_check(good, 0.123456789, 0.5).kind, CheckKind::error);
  // A degenerate cell (a constant edge): the one-cell CTD entry check does not apply.
  EXPECT_EQ(ctd_cell_check(Cell{{2, 0, 2, 1, -2, 1, -1, 0}}, 0.5, 1.5).kind, CheckKind::undecided);
}

TEST(CellChecks, CertifiedHasNoDetail) {
  const Cell good{{1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}};
  const auto a = verify::analyze_exact(good, nullptr, {false, false, false});
  int checked = 0;
  for (int j = 0; j <= a.level_count; ++j) {
    if (!a.isovalue_text[j].empty()) continue;
    const CheckResult r = std_check(good, j);
    EXPECT_TRUE(r.certified()) << j << ": " << r.detail;
    EXPECT_EQ(r.detail, "");
    ++checked;
  }
  EXPECT_GE(checked, 2);
}
