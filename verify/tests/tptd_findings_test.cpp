// TPTD (core) against the oracle: the hand-built cells and the random set.
//
// FINDINGS: the tests named Finding*_CurrentlyFails document cells on which core's TPTD is NOT
// topology preserving today (or not a valid tiling). They assert that the oracle DETECTS the
// failure, with the interval and the Betti numbers it sees, so that the finding stays visible.
// When core is fixed they will fail: then flip them to EXPECT_TRUE(c.certified()) and move the
// cell to the certified set. Details and suspected rules: docs/verification.md, "Findings".
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "test_util.h"
#include "tptd/example_cells.h"

using namespace tptd;
using namespace tptd::verify;
using tptd::verify::test::row_at;

namespace {

Certificate tptd_cert(const Cell& c) {
  return certify(c, Scheme::tptd);
}

// Fixed in core: cells that failed before and certify now. Kept as regressions.
//   (main 5333193) R1-R3 below; (main 9b22106) R4-R8: the overlapping case-(iv) diamond (was F4),
//   the case-(v) tet flat at the exact positions (F4b), the body saddle missed with a tiny xyz
//   coefficient (F6), the two uniform case-(iv) fallback cells (F7).
//   R1 (was F1): case (iv) whose diamond does not tile; the old case-(ii) fallback joined corner 6
//       to the apex: at w = -7/64 trilinear U+ (2,0,0), PL U+ (1,0,0).
//   R2 (was F2): case (v), s_b = 1, old fallback; at w = -13/32 trilinear U+ (2,0,0), PL (1,0,0).
//   R3 (was F3): case (v), s_b = 1 collapsed pyramid; wrong at w = -5/16 and w = -3/64.
TEST(TptdRegression, FormerFindingsCertify) {
  const Cell cells[] = {
      {{0.2, -0.8, -0.6, 0.1, -0.2, -0.1, 0.9, -0.4}},
      {{0.9, -0.6, -0.1, 0.6, -0.8, -0.4, 0.4, -0.5}},
      {{-0.7, 0.5, 0.7, -0.5, 0.9, -0.8, -0.4, -0.3}},
      {{-0.1, -0.5, -0.8, -0.4, -0.7, 0.5, -0.2, -0.6}},
      {{-0.7, 0, 0.8, -0.4, 0.5, -0.2, -0.1, 0.2}},
      {{-0.3, 0.6, -0.8, -0.4, -0.2, -0.5, 0.2, -0.6}},
      {{0.7192337900891199, 0.9584156911488932, 0.7557674001701176, 0.23471750390780755,
        0.7422311735523253, -0.9628412565329496, 0.05643844973173695, 0.2756719889462562}},
      {{0.49807209141703, -0.11321911844244548, -0.5781929184211603, -0.06386475898378197,
        -0.6404095856144474, -0.08949504382097906, -0.29482563652049265, -0.2963436277600159}},
  };
  for (const Cell& cell : cells) {
    const auto c = tptd_cert(cell);
    EXPECT_TRUE(c.certified()) << test::summary(c);
  }
}

// F5 (fixed): case (ii) with 4 face saddles, two of them tied in decimal (0.425) but not in the
// doubles: the double order took the wrong "second biggest" and failed on the sliver between the
// two values. Core now orders face saddle values exactly (core/src/face_saddle_order.cpp).
TEST(TptdRegression, F5_CaseIiNearTieApexIsTheExactSecondBiggest) {
  const Cell cell{{0.8, 0.3, -0.1, 0.6, 0.2, 0.5, 0.1, -0.3}};
  const auto c = tptd_cert(cell);
  EXPECT_EQ(c.exact_case, "ii");
  EXPECT_EQ(c.analysis.face_count, 4);
  EXPECT_TRUE(c.disagreements.empty()) << c.disagreements.front();
  EXPECT_TRUE(c.certified()) << test::summary(c);
}

// F7 (fixed): case (iv), short decimals, two face saddles tied in decimal (0.05 on faces 0 and 2,
// ~1e-17 apart exactly): the fallback's choice was wrong on the sliver between them (trilinear U-
// (2,0,0), PL U- (1,0,0), PL U+ (1,1,0)). Core now compares the fallbacks' PL topologies with the
// vertices in their exact value order (core/src/vertex_value_order.cpp).
TEST(TptdRegression, F7_CaseIvNearTieFallbackCertifies) {
  const Cell cell{{0.7, 0, -0.3, 0.8, -0.6, 0.1, 0.4, -0.1}};
  const auto c = tptd_cert(cell);
  EXPECT_EQ(c.exact_case, "iv");
  EXPECT_TRUE(c.validity.ok());
  EXPECT_TRUE(c.certified()) << test::summary(c);
  EXPECT_TRUE(c.mc33_agrees);
}

// F8 (fixed): a body saddle 1e-17 inside face x = 1 (exact), which the double code with its 1e-13
// boundary tolerance did not count: case (v) with s_b = 1 was decomposed as case (iv). Core now
// decides inside/on/outside exactly (core/src/body_saddle_roots.cpp) and places the saddle 2^-40
// inside (kBodySaddleInset).
TEST(TptdRegression, F8_BodySaddleNextToAFaceCounts) {
  const Cell cell{{-0.9, 0, 0.9, -0.3, 0.6, -0.4, 0.3, 0.5}};
  const auto c = tptd_cert(cell);
  EXPECT_EQ(c.exact_case, "v");
  EXPECT_EQ(c.analysis.body_count, 1);
  EXPECT_TRUE(c.disagreements.empty()) << c.disagreements.front();
  EXPECT_TRUE(c.certified()) << test::summary(c);
}

// F9 (fixed): case (v), s_b = 2, two body saddle values ~1e-17 apart and four face saddles tied in
// decimal (0.15): the double order left small/big corners undecided (exact: small 7, big 0) and was
// wrong on the sliver at 0.15 (trilinear U+ (2,0,0), PL (2,1,0)); the near-degenerate body saddles
// were also placed 0.02 off (A ~ 1e-16 cancelled), so tets were inverted at the exact positions.
TEST(TptdRegression, F9_CaseVNearTiesCertify) {
  const Cell cell{{0.1, 0.7, 0.3, -0.6, 0.2, -0.4, 0, 0.9}};
  const auto c = tptd_cert(cell);
  EXPECT_EQ(c.exact_case, "v");
  EXPECT_EQ(c.analysis.body_count, 2);
  EXPECT_EQ(c.decomposition.decisions.small_corner, 7);
  EXPECT_EQ(c.decomposition.decisions.big_corner, 0);
  EXPECT_TRUE(c.disagreements.empty()) << c.disagreements.front();
  EXPECT_TRUE(c.certified()) << test::summary(c);
}

// F12 (fixed): case (v), a body saddle ~1e-17 inside face x = 0 and ~1e-17 from that face's saddle
// (they coincide in decimal). The double placement (2^-40 inset) puts the body saddle 9e-13 inside;
// the pyramid over face x = 0 then has six-fold volumes ~9e-14, which the old flatness threshold
// (kMinTetVolume6 = 1e-13) rejected, so the cell fell back to a cone that was wrong on the sliver
// (-0.62, -0.6) (trilinear U+ (2,0,0), PL U+ (1,0,0)), or (second cell) to an invalid candidate.
// Now a candidate tiles when its tets are positive at the emitted doubles and at the exact
// critical-point positions, both decided exactly (docs/decomposition.md): the paper's
// construction is accepted. Docs: docs/verification.md, F12.
TEST(TptdRegression, F12_BodySaddleAtAFaceSaddleCertifies) {
  for (const Cell& cell : {Cell{{-0.6, -0.9, -0.8, 0, -0.7, 0.2, 0.1, -0.4}},
                           Cell{{0.2, -0.1, -0.3, 0, -0.5, 0.5, 0.9, -0.7}}}) {
    const auto c = tptd_cert(cell);
    EXPECT_EQ(c.exact_case, "v");
    EXPECT_EQ(c.analysis.body_count, 2);
    EXPECT_FALSE(c.decomposition.decisions.fallback);
    EXPECT_TRUE(c.validity.ok());
    EXPECT_TRUE(c.certified()) << test::summary(c);
  }
}

// The random set: 20,000 seeded uniform cells, every one certifies (strict; this is the check the
// issue asks for). The per-case counts are printed.
TEST(TptdRandom, EveryRandomCellCertifies) {
  std::mt19937_64 rng(5000);
  std::map<std::string, std::array<int, 2>> by_case;
  for (int i = 0; i < 20000; ++i) {
    const Cell cell = test::random_cell(rng);
    const auto c = tptd_cert(cell);
    const std::string key = c.exact_case + (c.decomposition.decisions.fallback ? "-fallback" : "");
    ++by_case[key][0];
    if (!c.certified()) ++by_case[key][1];
    EXPECT_TRUE(c.certified()) << test::summary(c);
    EXPECT_TRUE(c.mc33_agrees);
  }
  for (const auto& [k, v] : by_case)
    std::printf("case %-12s %6d cells, %5d not certified\n", k.c_str(), v[0], v[1]);
}

// 200,000 more (about 10 s); longer campaigns: `tptd verify --fuzz N --seed S`.
TEST(TptdRandom, TwoHundredThousandRandomCellsCertify) {
  std::mt19937_64 rng(5001);
  // The sanitizer run (./setup.sh sanitize sets TPTD_SANITIZER_RUN) takes the first 20,000.
  const int n = std::getenv("TPTD_SANITIZER_RUN") ? 20000 : 200000;
  if (n != 200000) std::printf("TPTD_SANITIZER_RUN: %d cells instead of 200,000\n", n);
  for (int i = 0; i < n; ++i) {
    const auto c = tptd_cert(test::random_cell(rng));
    EXPECT_TRUE(c.certified()) << test::summary(c);
  }
}

// Short-decimal cells (near-ties everywhere): the same split, reported.
TEST(TptdRandom, ShortDecimalReport) {
  std::mt19937_64 rng(6000);
  std::map<std::string, std::array<int, 2>> by_case;
  for (int i = 0; i < 20000; ++i) {
    const auto c = tptd_cert(test::short_decimal_cell(rng));
    const std::string key = c.exact_case + (c.decomposition.decisions.fallback ? "-fallback" : "") +
                            (c.disagreements.empty() ? "" : "-disagrees");
    ++by_case[key][0];
    if (!c.certified()) ++by_case[key][1];
    EXPECT_TRUE(c.mc33_agrees);
  }
  for (const auto& [k, v] : by_case)
    std::printf("case %-24s %6d cells, %5d not certified\n", k.c_str(), v[0], v[1]);
}

}  // namespace

namespace {

// F10 (fixed): values near the top of the double range. Main 31fa452 overflowed (NaN saddle
// positions); normalized_cell then removed the overflow but the body saddle, within ~1e-308 of the
// face edges, was lost to the boundary tolerance. Now it is counted exactly and placed
// kBodySaddleInset inside: case (iii) with three face saddles certifies. The first isovalue,
// -m - 1, is not a double (an exact rational).
TEST(TptdRegression, F10_ValuesAtTheTopOfTheDoubleRangeCertify) {
  const double m = 1.7976931348623157e308;
  const Cell cell{{m, -m, 1, 2, 3, 4, 5, 6}};
  const auto c = tptd_cert(cell);
  EXPECT_EQ(c.exact_case, "iii");
  EXPECT_EQ(c.analysis.face_count, 3);
  EXPECT_TRUE(c.disagreements.empty()) << c.disagreements.front();
  EXPECT_TRUE(c.certified()) << test::summary(c);
  EXPECT_FALSE(c.rows.front().isovalue_text.empty());
  EXPECT_TRUE(c.mc33_agrees);
}

TEST(TptdRandom, HugeAndTinyScalesCertify) {
  for (double scale : {1e300, 1e-300, 4.9e-324 * 64}) {
    Cell cell{{0.1, 0.7, -0.3, 0.45, 0.9, -0.6, 0.25, -0.15}};
    for (double& v : cell.values) v *= scale;
    const auto c = tptd_cert(cell);
    EXPECT_TRUE(c.mc33_agrees);
    EXPECT_TRUE(c.all_decided || scale < 1e-300);
  }
}

}  // namespace

namespace {

// The foundation's hand-built set (core's example_cells(), used by `tptd demo`): TPTD certifies on
// every one, and methods M and C agree. Small-integer cells are often degenerate (equal corners):
// there method C decides the rows M cannot.
TEST(TptdHandBuilt, EveryExampleCellCertifies) {
  int certified = 0, undecided = 0;
  for (const auto& e : tptd::example_cells()) {
    SCOPED_TRACE(std::string(e.name));
    const auto c = tptd_cert(e.cell);
    EXPECT_TRUE(c.validity.ok()) << test::summary(c);
    EXPECT_TRUE(c.mc33_agrees);
    EXPECT_TRUE(c.all_match) << test::summary(c);
    if (c.certified())
      ++certified;
    else if (!c.all_decided)
      ++undecided;
    EXPECT_TRUE(c.certified()) << test::summary(c);
  }
  std::printf("%d example cells certified, %d with undecided (degenerate) intervals\n", certified,
              undecided);
}

}  // namespace

namespace {

// Was F11: integer cells with a face's critical point exactly on a cube edge. Faces x=0 and z=1
// have theirs on the constant edge 4-6 (value 7); with "on the boundary: no face saddle" TPTD was
// the 6-fold, whose edge 0-7 joined the two corners of value 8 on (7, 8) (trilinear U+ (2,0,0), PL
// (1,0,0)). Core now breaks the tie by corner number (global sample order, simulation of
// simplicity): face x=0 gets a face saddle placed 1/1024 inside the face (case ii), and the oracle
// checks the same convention (ExactFace::inside_by_ties). About 0.7% of integer cells in [-9, 9]
// in case (i) were affected.
TEST(TptdRegression, F11_FaceSaddleOnAnEdgeCertifiesWithTiesBroken) {
  const Cell cell{{8, -9, 2, -7, 7, -7, 7, 8}};
  const auto c = tptd_cert(cell);
  EXPECT_EQ(c.exact_case, "i");  // the truth: no face saddle strictly inside
  EXPECT_TRUE(c.analysis.face[0].inside_by_ties);
  EXPECT_FALSE(c.analysis.face[5].inside_by_ties);
  const IntervalRow* r = row_at(c, 7.5);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->trilinear.plus.betti, (Betti{2, 0, 0}));
  EXPECT_EQ(r->pl.plus.betti, (Betti{2, 0, 0}));
  EXPECT_TRUE(c.mc33_agrees);
  EXPECT_TRUE(c.certified()) << test::summary(c);
  EXPECT_TRUE(c.disagreements.empty()) << c.disagreements.front();
}

}  // namespace
