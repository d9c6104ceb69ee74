// The oracle's own STD face rule (CertifyOptions::std_isovalue / std_forced): a face is split at
// its face saddle exactly when it is ambiguous at w (or forced by CTD with a saddle inside), else
// along the Kuhn diagonal. Wrongly split faces must fail.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_util.h"
#include "tptd/saddles.h"
#include "tptd/six_fold.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"

namespace tptd::verify {
namespace {

// Face 4 (z = 0; corners 0, 1, 3, 2 in cyclic order) has its saddle at (1/3, 4/9, 0), value 1/3;
// its corners alternate in sign at w = 0.5. The other faces have no saddle inside.
const Cell kCell{{1, -1, -0.5, 2, -2, -2, -2, -2}};

CertifyOptions at(double w) {
  CertifyOptions o;
  o.std_isovalue = w;
  return o;
}

TEST(StdFaceRule, CoreStdSplitsTheAmbiguousFace) {
  const auto c = certify(kCell, Scheme::std_single, at(0.5));
  EXPECT_TRUE(c.validity.combinatorial) << test::summary(c);
  EXPECT_EQ(c.validity.face_rule[4], 'a');
  for (int f : {0, 1, 2, 3, 5}) EXPECT_EQ(c.validity.face_rule[f], 'k') << f;
  const auto* r = test::row_at(c, 0.5);
  ASSERT_NE(r, nullptr);
  EXPECT_TRUE(r->match);
}

TEST(StdFaceRule, UnsplitAmbiguousFaceFails) {
  // The 6-fold splits face 4 along the Kuhn diagonal although it is ambiguous at 0.5.
  const auto c = certify(kCell, decompose_six_fold(kCell), Scheme::std_single, at(0.5));
  EXPECT_FALSE(c.validity.combinatorial);
  EXPECT_FALSE(c.validity.ok());
  bool mentions = false;
  for (const auto& p : c.validity.problems)
    mentions |= p.find("face 4") != std::string::npos || p.find("STD") != std::string::npos;
  EXPECT_TRUE(mentions) << test::summary(c);
}

TEST(StdFaceRule, SplitUnambiguousFaceFails) {
  // STD(0.5) splits face 4; at w = 5 no face is ambiguous, so the same decomposition is wrong
  // there.
  const Decomposition d = decompose_std(kCell, 0.5);
  EXPECT_TRUE(certify(kCell, d, Scheme::std_single, at(0.5)).validity.combinatorial);
  EXPECT_FALSE(certify(kCell, d, Scheme::std_single, at(5)).validity.combinatorial);
  EXPECT_FALSE(
      certify(kCell, d, Scheme::std_single, {}).validity.combinatorial);  // NaN: no isovalue
  // TPTD splits every face with a saddle inside: not STD's rule at 5.
  EXPECT_FALSE(
      certify(kCell, decompose_tptd(kCell), Scheme::std_single, at(5)).validity.combinatorial);
}

TEST(StdFaceRule, ForcedFaces) {
  CertifyOptions o = at(5);
  o.std_forced[4] = true;
  const auto c = certify(kCell, Scheme::std_single, o);  // decompose_std with face 4 forced
  EXPECT_TRUE(c.validity.combinatorial) << test::summary(c);
  EXPECT_EQ(c.validity.face_rule[4], 'f');
  // The forced split is required: an unsplit face 4 fails.
  EXPECT_FALSE(
      certify(kCell, decompose_six_fold(kCell), Scheme::std_single, o).validity.combinatorial);
  // Forcing a face without a saddle changes nothing (Kuhn diagonal).
  o.std_forced = {};
  o.std_forced[0] = true;
  const auto k = certify(kCell, decompose_six_fold(kCell), Scheme::std_single, o);
  EXPECT_TRUE(k.validity.combinatorial) << test::summary(k);
  EXPECT_EQ(k.validity.face_rule[0], 'k');
}

TEST(StdFaceRule, RandomCellsAndIsovalues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uw(-1, 1);
  int ambiguous = 0, forced = 0;
  for (int i = 0; i < 150; ++i) {
    const Cell cell = test::random_cell(rng);
    CertifyOptions o = at(uw(rng));
    for (int f = 0; f < 6; ++f) o.std_forced[f] = (rng() & 3) == 0;
    o.method_c = false;
    const auto c = certify(cell, Scheme::std_single, o);
    EXPECT_TRUE(c.validity.combinatorial) << test::summary(c);
    for (char r : c.validity.face_rule) ambiguous += r == 'a', forced += r == 'f';
  }
  EXPECT_GT(ambiguous, 0);
  EXPECT_GT(forced, 0);
}

}  // namespace
}  // namespace tptd::verify

namespace tptd::verify {
namespace {

// Short decimals (many near-ties, face saddles near edges and corners) with isovalues on the same
// one-digit grid shifted by 0.05, and even integers (plateau edges, ties broken by corner number)
// with half-integer isovalues, with random forced faces: the double STD code must still split
// exactly the faces the exact rule prescribes.
TEST(StdFaceRule, ShortDecimalCells) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> dw(-10, 9);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    Cell cell = test::short_decimal_cell(rng);
    if (i % 2)
      for (double& v : cell.values) v = std::round(v * 10) / 5;  // integers in [-18, 18], plateaus
    CertifyOptions o = at(i % 2 ? dw(rng) + 0.5 : dw(rng) / 10.0 + 0.05);
    for (int f = 0; f < 6; ++f) o.std_forced[f] = (rng() & 3) == 0;
    o.method_c = false;
    const auto c = certify(cell, Scheme::std_single, o);
    EXPECT_TRUE(c.validity.combinatorial) << test::summary(c);
    ++checked;
  }
  EXPECT_EQ(checked, 400);
}

}  // namespace
}  // namespace tptd::verify
