// The catalogue: every MC33 configuration has a representative whose method C label is confirmed by
// method M; labels are invariant under rotations and complement; TPTD variants are what they say;
// the kept failures still fail (so that fixing one shows up here).
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <set>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/symmetry.h"
#include "tptd/verify/certificate.h"

using namespace tptd;
using namespace tptd::cases;

TEST(Catalogue, EveryMc33ConfigurationHasAConfirmedRepresentative) {
  std::set<std::string> found;
  for (const auto& e : catalogue_cells()) {
    if (std::string(e.kind) != "mc33") continue;
    const auto r = mc33_at(e.cell, e.isovalue);
    EXPECT_EQ(r.name, e.label) << e.id;
    EXPECT_TRUE(r.confirmed) << e.id;
    EXPECT_EQ(r.topology.surface, verify::mc33_expected_surface(e.label)) << e.id;
    found.insert(e.label);
  }
  for (const auto& n : verify::mc33_configuration_names())
    EXPECT_TRUE(found.count(n)) << "missing " << n;
}

TEST(Catalogue, Mc33LabelsInvariantUnderRotationsAndComplement) {
  for (const auto& e : catalogue_cells()) {
    if (std::string(e.kind) != "mc33") continue;
    for (const auto& g : cube_symmetries())
      for (bool comp : {false, true}) {
        const Cell t = transform_cell(e.cell, g, comp);
        const auto r = mc33_at(t, comp ? -e.isovalue : e.isovalue);
        std::string want = e.label;
        // Mirror images: 11 <-> 14 and 12.2 <-> 12.3 under a reflection.
        if (g.determinant < 0) {
          if (want == "12.2")
            want = "12.3";
          else if (want == "12.3")
            want = "12.2";
          else if (want == "11")
            want = "14";
          else if (want == "14")
            want = "11";
        }
        EXPECT_EQ(r.name, want) << e.id << " under " << g.name() << (comp ? " and complement" : "");
        EXPECT_TRUE(r.confirmed);
      }
  }
}

// The oracle's namer classifies sign patterns with its own rotation table; cases' symmetry group
// (symmetry.cpp) is built independently: they must agree on all 256 patterns.
TEST(Catalogue, OracleLorensenCaseAgreesWithTheSymmetryClasses) {
  verify::Topology none;  // the surface does not enter the Lorensen case
  const std::array<int, 6> no_ambiguous_face{-1, -1, -1, -1, -1, -1};
  for (int m = 0; m < 256; ++m)
    EXPECT_EQ(verify::mc33_configuration(m, no_ambiguous_face, none).lorensen, lorensen_case(m))
        << "mask " << m;
}

TEST(Catalogue, OracleNamesEveryIntervalOfRandomCells) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-1, 1);
  int listed = 0;
  for (int i = 0; i < 3000; ++i) {
    Cell c;
    for (double& v : c.values) v = d(rng);
    const auto a = verify::analyze_exact(c, nullptr, {false, false, false});
    const auto tc = verify::mc33_topology(a);
    const auto tm = verify::morse_topology(a);
    for (int j = 0; j <= a.level_count; ++j) {
      const auto m = verify::mc33_configuration(a, j, tc[j]);
      EXPECT_TRUE(m.listed()) << m.name;
      listed += m.listed();
      EXPECT_TRUE(tm[j].same_as(tc[j]));
    }
  }
  EXPECT_GT(listed, 0);
}

TEST(Catalogue, RegressionsAreInTheCatalogue) {
  int n = 0;
  for (const auto& e : catalogue_cells()) n += std::string(e.kind) == "regression";
  EXPECT_GE(n, 5);
}

TEST(Catalogue, TptdEntriesAreTheirVariantAndCertify) {
  for (const auto& e : catalogue_cells()) {
    if (std::string(e.kind) == "tptd") {
      EXPECT_EQ(tptd_variant(e.cell), e.label) << e.id;
    }
    EXPECT_EQ(tptd_failure(e.cell), "") << e.id;
  }
}

// These document failures of core's TPTD (reported, not fixed here). When core fixes one, this test
// fails: then move the cell into the catalogue proper by re-running `tptd cases search --write`.
TEST(Catalogue, KeptFailuresStillFail) {
  for (const auto& e : known_gap_cells()) {
    EXPECT_NE(tptd_failure(e.cell), "") << e.id << " now certifies";
    const std::string kind = e.kind;
    EXPECT_TRUE(kind == "known_gap" || kind == "counterexample") << e.id;
    if (kind == "known_gap") {
      const auto c = verify::certify(e.cell, Scheme::tptd);
      EXPECT_TRUE(c.decomposition.decisions.fallback &&
                  !c.decomposition.decisions.fallback_matches_reference)
          << e.id;
    }
  }
}

TEST(Shrink, FindsFewerDigitsAndKeepsThePredicate) {
  const Cell c{{0.83, -0.271, -0.4, -0.9, -0.35, -0.66, -0.12, 0.777}};
  const std::string want = mc33_at(c, 0).name;
  ASSERT_EQ(want.substr(0, 3), "4.1");
  const Cell s = shrink(c, [&](const Cell& t) { return mc33_at(t, 0).name == want; });
  EXPECT_EQ(mc33_at(s, 0).name, want);
  EXPECT_LT(simplicity(s).decimals, simplicity(c).decimals);
}
