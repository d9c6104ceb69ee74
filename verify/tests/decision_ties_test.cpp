// The oracle's comparison of core's TPTD decisions with the exact ones accepts core's convention
// for face saddles on a face's boundary (F11, ExactFace::inside_by_ties): a critical point exactly
// on a face edge of two equal corners, kept as a face saddle by the tie-break by corner number, as
// the exact face rule check already does. It used to count only saddles strictly inside and
// reported "case (ii): apex face has no exact face saddle" on ~10% of integer cells, all of them
// certified.
#include <gtest/gtest.h>

#include <algorithm>

#include "tptd/verify/certificate.h"

using namespace tptd;
using namespace tptd::verify;

namespace {

int by_ties(const Certificate& c) {
  int n = 0;
  for (const auto& f : c.analysis.face) n += f.inside_by_ties;
  return n;
}

}  // namespace

TEST(DecisionTies, CaseIiApexOnATieBrokenFaceSaddleIsNoDisagreement) {
  // Integer cells whose case (ii) apex is a face saddle kept by the tie-break (one strictly inside
  // face saddle and one or two on a face edge).
  for (const Cell& c : {Cell{{-2, -3, -2, -3, -3, -3, -3, -2}}, Cell{{3, 1, 3, -3, 2, 2, 2, 3}},
                        Cell{{-2, 2, 3, -1, -2, 0, 1, 0}}}) {
    const Certificate cert = certify(c, Scheme::tptd);
    ASSERT_TRUE(cert.certified());
    EXPECT_EQ(cert.decomposition.decisions.tptd_case, TptdCase::ii);
    const int apex = cert.decomposition.decisions.apex_face;
    ASSERT_GE(apex, 0);
    EXPECT_TRUE(cert.analysis.face[apex].inside_by_ties)
        << "the apex is not a tie-broken face saddle";
    EXPECT_GT(by_ties(cert), 0);
    EXPECT_TRUE(cert.disagreements.empty()) << cert.disagreements.front();
  }
}

TEST(DecisionTies, SecondBiggestCountsTieBrokenFaceSaddles) {
  // Three or four face saddles with the tie-broken ones: core takes the second biggest of all it
  // counts; the oracle orders the same set by exact value (a tie-broken saddle's value is that of
  // its edge's two equal corners).
  for (const Cell& c : {Cell{{-1, 1, -2, 0, 1, 0, -3, 0}}, Cell{{-1, 0, 0, -2, 3, -2, 1, 1}},
                        Cell{{1, 3, -2, 3, 2, 3, 2, 0}}}) {
    const Certificate cert = certify(c, Scheme::tptd);
    ASSERT_TRUE(cert.certified());
    EXPECT_EQ(cert.decomposition.decisions.tptd_case, TptdCase::ii);
    EXPECT_GE(cert.analysis.face_count + by_ties(cert), 3);
    EXPECT_TRUE(cert.disagreements.empty()) << cert.disagreements.front();
  }
}

TEST(DecisionTies, AnApexWithoutAnyFaceSaddleIsStillADisagreement) {
  // The comparison is not loosened: a decomposition whose apex face has no face saddle at all
  // (neither strictly inside nor kept by the tie-break) is reported.
  const Cell c{{-2, -3, -2, -3, -3, -3, -3, -2}};
  Certificate cert = certify(c, Scheme::tptd);
  Decomposition d = cert.decomposition;
  int other = -1;
  for (int f = 0; f < 6; ++f)
    if (cert.analysis.face[f].status != FaceStatus::inside && !cert.analysis.face[f].inside_by_ties)
      other = f;
  ASSERT_GE(other, 0);
  d.decisions.apex_face = other;
  const Certificate bad = certify(c, d, Scheme::tptd);
  EXPECT_TRUE(
      std::any_of(bad.disagreements.begin(), bad.disagreements.end(), [](const std::string& s) {
        return s.find("apex face has no exact face saddle") != std::string::npos;
      }));
}
