// Injected faults must be caught.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_util.h"
#include "tptd/five_fold.h"
#include "tptd/six_fold.h"
#include "tptd/tptd.h"

using namespace tptd;
using namespace tptd::verify;
using tptd::verify::test::row_at;

namespace {

const Cell kSeparated{{1, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 1.05}};  // MC33 4.1.1 at w = 0

// 6-fold joins corners 0 and 7 by an edge: wrong exactly where the trilinear U+ keeps {0} and
// {7} apart with nothing else positive, i.e. the interval containing 0 (and only there among
// the case-4 intervals).
TEST(Faults, SixFoldOnAmbiguousCellFailsOnTheRightInterval) {
  const auto c = certify(kSeparated, Scheme::six_fold);
  EXPECT_TRUE(c.validity.ok());
  EXPECT_FALSE(c.certified());
  const IntervalRow* r = row_at(c, 0.0);
  ASSERT_NE(r, nullptr);
  EXPECT_FALSE(r->match);
  EXPECT_EQ(r->trilinear.plus.betti, (Betti{2, 0, 0}));
  EXPECT_EQ(r->pl.plus.betti, (Betti{1, 0, 0}));
  EXPECT_EQ(r->pl.minus.betti, (Betti{1, 1, 0}));  // the PL tube leaves a loop in U-
  // every failing row is one where the two triangulations disagree on connectivity
  for (int j : c.failing_rows()) {
    const auto& row = c.rows[j];
    EXPECT_FALSE(row.pl.same_as(row.trilinear));
  }
  // TPTD on the same cell is right everywhere
  EXPECT_TRUE(certify(kSeparated, Scheme::tptd).certified());
}

// 5-fold, both parities, also fails on an ambiguous cell.
TEST(Faults, FiveFoldFailsOnAmbiguousCell) {
  for (int parity : {0, 1}) {
    CertifyOptions o;
    o.five_fold_parity = parity;
    const auto c = certify(kSeparated, Scheme::five_fold, o);
    EXPECT_TRUE(c.validity.ok()) << test::summary(c);
    EXPECT_FALSE(c.certified());
    EXPECT_FALSE(c.failing_rows().empty());
  }
}

// TPTD with its body saddle left out: the tunnel cell's case-(iii) pyramids coned from the cube
// centre instead of the body saddle (an identity with no exact counterpart, so the oracle uses
// its double position and the exact value there).
TEST(Faults, TptdWithBodySaddleLeftOutFails) {
  const Cell tunnel{{10, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, 10.5}};
  const auto good = certify(tunnel, Scheme::tptd);
  ASSERT_TRUE(good.certified());
  Decomposition d = good.decomposition;
  int body = -1;
  for (int i = 0; i < int(d.vertices.size()); ++i)
    if (d.vertices[i].kind == VertexKind::body_saddle) body = i;
  ASSERT_GE(body, 0);
  d.vertices[body].kind = VertexKind::face_saddle;
  d.vertices[body].index = 99;  // no such face: mapped by its double position
  d.vertices[body].position = {0.5, 0.5, 0.5};
  const auto c = certify(tunnel, d, Scheme::tptd);
  EXPECT_FALSE(c.certified());
  EXPECT_FALSE(c.disagreements.empty());  // the body saddle is missing
  EXPECT_FALSE(c.failing_rows().empty());
}

TEST(Faults, TptdWithFaceSaddleLeftOutFails) {
  // Case (ii) cell with one face saddle; its 6-fold decomposition is TPTD minus the saddle.
  const Cell cell{{-0.5, -0.6, 0.3, -0.7, 0.6, -0.8, 0.4, 0}};
  const auto tptd_cert = certify(cell, Scheme::tptd);
  ASSERT_TRUE(tptd_cert.certified());
  ASSERT_GE(tptd_cert.analysis.face_count, 1);
  const auto c = certify(cell, decompose_six_fold(cell), Scheme::tptd);
  EXPECT_FALSE(c.validity.ok());  // the face rule wants 4 triangles at the saddle
  EXPECT_FALSE(c.certified());
  EXPECT_FALSE(c.disagreements.empty());
}

TEST(Faults, FlippedTetFailsValidity) {
  const Cell cell{{0.8, 0.1, -0.2, -0.5, 0.9, -0.7, -0.8, 0.5}};
  Decomposition d = decompose_tptd(cell);
  std::swap(d.tets[3][0], d.tets[3][1]);
  CertifyOptions o;
  o.exact_volume = true;
  const auto c = certify(cell, d, Scheme::tptd, o);
  EXPECT_FALSE(c.validity.ok());
  EXPECT_EQ(c.validity.exact_positions.non_positive_tets, 1);
  EXPECT_EQ(c.validity.double_positions.non_positive_tets, 1);
  EXPECT_FALSE(c.validity.exact_positions.volume_is_one);
  EXPECT_FALSE(c.certified());
  // filtered path too
  EXPECT_FALSE(certify(cell, d, Scheme::tptd).validity.ok());
}

TEST(Faults, FaceSplitAgainstTheFaceRuleFailsValidity) {
  const Cell cell{{-0.1, 0.7, 0.3, 0.4, -0.2, 0.2, -0.3, -0.8}};  // case (i): Kuhn diagonals
  ASSERT_TRUE(certify(cell, Scheme::tptd).certified());
  const auto c = certify(cell, decompose_five_fold(cell, 0), Scheme::tptd);  // other diagonals
  EXPECT_FALSE(c.validity.combinatorial);
  EXPECT_FALSE(c.validity.ok());
  EXPECT_FALSE(c.certified());
  // and the 6-fold decomposition certified as 5-fold parity 0 breaks that scheme's face rule
  const auto c5 = certify(cell, decompose_six_fold(cell), Scheme::five_fold);
  EXPECT_FALSE(c5.validity.combinatorial);
}

TEST(Faults, MovedSaddlePositionIsCaughtByTheDoubleCheck) {
  const Cell cell{{-0.5, -0.6, 0.3, -0.7, 0.6, -0.8, 0.4, 0}};
  Decomposition d = decompose_tptd(cell);
  for (auto& v : d.vertices)
    if (v.kind == VertexKind::face_saddle) v.position[v.index / 2] += 1e-3;  // off its face
  const auto c = certify(cell, d, Scheme::tptd);
  EXPECT_FALSE(c.validity.ok());
}

}  // namespace
