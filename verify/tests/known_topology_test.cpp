// Cubes whose topology is known by hand, from the definition.
#include <gtest/gtest.h>

#include "test_util.h"

using namespace tptd;
using namespace tptd::verify;
using tptd::verify::test::row_at;

namespace {

// MC33 case 4: corners 0 and 7 positive at w = 0, the other six negative (all distinct).
// F at the centre is the mean of the corners: negative for the "separated" cell, positive for
// the "tunnel" cell. F restricted to the main diagonal is a cubic; where it stays positive the
// two corners are joined through the interior:
//   4.1.1 (separated): U+ = two balls {0}, {7}; U- connected, no loop; S = two disks.
//   4.1.2 (tunnel):    U+ = one tube 0-7;       U- a solid torus (b1 = 1); S = an annulus.
const Cell kSeparated{{1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}};
const Cell kTunnel{{10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5}};

TEST(KnownTopology, Mc33Case411TwoDisks) {
  const auto c = certify(kSeparated, Scheme::tptd);
  const IntervalRow* r = row_at(c, 0.0);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->trilinear.plus.betti, (Betti{2, 0, 0}));
  EXPECT_EQ(r->trilinear.minus.betti, (Betti{1, 0, 0}));
  EXPECT_EQ(r->trilinear.surface, (Betti{2, 0, 0}));
  EXPECT_EQ(r->trilinear.plus.corners, (CornerPartition{0, -1, -1, -1, -1, -1, -1, 7}));
  EXPECT_TRUE(r->mc33_agrees);
  EXPECT_EQ(r->mc33_configuration, "4.1.1");
  EXPECT_TRUE(r->match);
  EXPECT_TRUE(c.certified()) << test::summary(c);
}

TEST(KnownTopology, Mc33Case412Annulus) {
  const auto c = certify(kTunnel, Scheme::tptd);
  const IntervalRow* r = row_at(c, 0.0);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->trilinear.plus.betti, (Betti{1, 0, 0}));
  EXPECT_EQ(r->trilinear.minus.betti, (Betti{1, 1, 0}));
  EXPECT_EQ(r->trilinear.surface, (Betti{1, 1, 0}));
  EXPECT_EQ(r->trilinear.plus.corners, (CornerPartition{0, -1, -1, -1, -1, -1, -1, 0}));
  EXPECT_TRUE(r->mc33_agrees);
  EXPECT_EQ(r->mc33_configuration, "4.1.2");
  EXPECT_TRUE(r->match);
  EXPECT_TRUE(c.certified()) << test::summary(c);
}

// MC33 case 3: corners 0 and 3, a diagonal of face 4 (z = 0), positive at w = 0, the others
// negative. The face's bilinear saddle value (v0 v3 - v1 v2) / (v0 + v3 - v1 - v2) decides: above
// w the two positive corners are joined on the face (3.2, S one disk), below they are not (3.1,
// S two disks).
TEST(KnownTopology, Mc33Case3IsNamedByTheFaceTest) {
  const Cell joined{{1, -0.5, -0.6, 1.05, -1.1, -1.2, -1.3, -1.4}};    // saddle 0.75/3.15 > 0
  const Cell separate{{1, -2.0, -2.1, 1.05, -1.1, -1.2, -1.3, -1.4}};  // saddle -3.15/6.15 < 0
  const auto cj = certify(joined, Scheme::tptd);
  const auto cs = certify(separate, Scheme::tptd);
  const IntervalRow* rj = row_at(cj, 0.0);
  const IntervalRow* rs = row_at(cs, 0.0);
  ASSERT_NE(rj, nullptr);
  ASSERT_NE(rs, nullptr);
  EXPECT_EQ(rj->mc33_configuration, "3.2");
  EXPECT_EQ(rj->trilinear.surface, (Betti{1, 0, 0}));
  EXPECT_EQ(rs->mc33_configuration, "3.1");
  EXPECT_EQ(rs->trilinear.surface, (Betti{2, 0, 0}));
  // Below every corner value nothing is negative: no surface, configuration 0.
  EXPECT_EQ(cj.rows.front().mc33_configuration, "0");
}

TEST(KnownTopology, BelowAndAboveEverything) {
  for (const Cell& cell : {kSeparated, kTunnel}) {
    const auto c = certify(cell, Scheme::six_fold);
    const auto& lo = c.rows.front();
    const auto& hi = c.rows.back();
    EXPECT_EQ(lo.trilinear.plus.betti, (Betti{1, 0, 0}));
    EXPECT_EQ(lo.trilinear.minus.betti, (Betti{0, 0, 0}));
    EXPECT_EQ(lo.trilinear.surface, (Betti{0, 0, 0}));
    EXPECT_EQ(hi.trilinear.plus.betti, (Betti{0, 0, 0}));
    EXPECT_EQ(hi.trilinear.minus.betti, (Betti{1, 0, 0}));
    EXPECT_TRUE(lo.match && hi.match);
  }
}

// The interval volume from the rows: V(a,b) for a in the U- = 1 ball interval and b above
// everything is a ball minus a ball cap: connected, no holes.
TEST(KnownTopology, IntervalVolume) {
  const auto c = certify(kTunnel, Scheme::tptd);
  const auto& at_a = *row_at(c, -1.55);  // only corner 6 below
  const auto& at_b = c.rows.back();
  EXPECT_EQ(interval_volume_from(at_a.trilinear, at_b.trilinear), (Betti{1, 0, 0}));
  // a below everything, b = 0 (the tunnel): V = {F <= 0} = U- closure: a solid torus
  EXPECT_EQ(interval_volume_from(c.rows.front().trilinear, row_at(c, 0.0)->trilinear),
            (Betti{1, 1, 0}));
  // a = 0 and b above everything: V = {F >= 0}: the tube
  EXPECT_EQ(interval_volume_from(row_at(c, 0.0)->trilinear, at_b.trilinear), (Betti{1, 0, 0}));
  EXPECT_EQ(interval_volume_from(row_at(c, 0.0)->pl, at_b.pl), (Betti{1, 0, 0}));
}

// One cube per TPTD case (short decimals, found by search); each certifies.
struct CaseCell {
  const char* name;
  Cell cell;
  const char* exact_case;
  int face_saddles, body_saddles;
};
const CaseCell kCases[] = {
    {"i", {{-0.1, 0.7, 0.3, 0.4, -0.2, 0.2, -0.3, -0.8}}, "i", 0, 0},
    {"ii", {{-0.5, -0.6, 0.3, -0.7, 0.6, -0.8, 0.4, 0}}, "ii", -1, 0},
    {"iii", {{0.8, 0.1, -0.2, -0.5, 0.9, -0.7, -0.8, 0.5}}, "iii", -1, 1},
    {"iii_tunnel", {{10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5}}, "iii", 3, 1},
    {"iv", {{-0.2, 0.7, 0.3, -0.3, 0.9, -0.6, -0.5, 0.5}}, "iv", 6, 0},
    {"v_two_body", {{-0.8, 0.6, 0.8, -0.1, -0.4, -0.5, -0.6, 0.1}}, "v", 6, 2},
    {"v_one_body", {{-0.4, 0.9, 0.1, -0.7, 0.6, -0.9, -0.8, -0.2}}, "v", 6, 1},
};

TEST(KnownTopology, OneCubePerTptdCaseCertifies) {
  for (const auto& k : kCases) {
    SCOPED_TRACE(k.name);
    const auto c = certify(k.cell, Scheme::tptd);
    EXPECT_EQ(c.exact_case, k.exact_case);
    if (k.face_saddles >= 0) {
      EXPECT_EQ(c.analysis.face_count, k.face_saddles);
    }
    EXPECT_EQ(c.analysis.body_count, k.body_saddles);
    EXPECT_TRUE(c.validity.ok());
    EXPECT_TRUE(c.disagreements.empty());
    EXPECT_TRUE(c.mc33_agrees);
    EXPECT_TRUE(c.certified()) << test::summary(c);
    // the exact-only path gives the same certificate
    CertifyOptions exact;
    exact.force_exact = true;
    exact.exact_volume = true;
    const auto e = certify(k.cell, Scheme::tptd, exact);
    EXPECT_TRUE(e.certified());
    EXPECT_EQ(e.validity.exact_positions.volume_text, "1");
    EXPECT_EQ(e.validity.double_positions.volume_text, "1");
    ASSERT_EQ(e.rows.size(), c.rows.size());
  }
}

}  // namespace
