// CTD catalogue entries: every per-cell choice has a representative, blocks with a pyramid fix
// exist, and every entry passes its check; the block check's trilinear side on blocks whose answer
// is known.
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "tptd/cases/ctd.h"
#include "tptd/cases/mc33.h"
#include "tptd/verify/exact_analysis.h"
#include "tptd/verify/topology.h"

using namespace tptd::cases;

TEST(CtdCatalogue, EveryChoiceHasAnEntryAndEveryEntryPasses) {
  std::set<std::string> labels;
  int blocks = 0;
  for (const auto& e : ctd_entries()) {
    if (std::strcmp(e.kind, "ctd") == 0) {
      labels.insert(e.label);
      EXPECT_EQ(ctd_choice(ctd_entry_cell(e), e.alpha, e.beta), e.label) << e.id;
      const CheckResult check = ctd_cell_check(ctd_entry_cell(e), e.alpha, e.beta);
      EXPECT_TRUE(check.certified()) << e.id << ": " << check.detail;
    } else {
      ASSERT_STREQ(e.kind, "ctd_block");
      ++blocks;
      const BlockCheck b = check_block(e.values, e.alpha, e.beta);
      EXPECT_EQ(b.problem, "") << e.id;
      EXPECT_TRUE(b.conforming) << e.id;
      EXPECT_GE(b.pyramid_fixes, 1) << e.id;
      EXPECT_EQ(b.labels[0].rfind("tptd", 0), 0u) << e.id;
      EXPECT_EQ(b.labels[1].rfind("std", 0), 0u) << e.id;
    }
  }
  for (const char* want :
       {"6fold", "tptd i", "tptd ii", "tptd iii", "std(alpha) i", "std(alpha) ii", "std(alpha) iii",
        "std(beta) i", "std(beta) ii", "std(beta) iii"})
    EXPECT_TRUE(labels.count(want)) << want;
  EXPECT_GE(blocks, 2);
}

TEST(CtdCatalogue, BlockTrilinearSideOnKnownBlocks) {
  // Linear in x: V(alpha, beta) is a slab, contractible (chi 1, b2 0); one cell holds both
  // surfaces.
  std::array<double, 12> lin{};
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) lin[i + 3 * (j + 2 * k)] = i + 0.1 * j + 0.01 * k;
  const BlockCheck b = check_block(lin, 0.25, 0.75);
  EXPECT_EQ(b.problem, "");
  EXPECT_EQ(b.chi_trilinear, 1);
  EXPECT_EQ(b.b2_trilinear, 0);
  EXPECT_EQ(b.pl.b0, 1);
  // Every sample inside: the whole block (chi 1).
  std::array<double, 12> flat{};
  for (int i = 0; i < 12; ++i) flat[i] = 0.5 + 0.01 * i;
  const BlockCheck c = check_block(flat, 0.25, 0.75);
  EXPECT_EQ(c.problem, "");
  EXPECT_EQ(c.chi_trilinear, 1);
  EXPECT_EQ(c.trilinear, (tptd::verify::Betti{1, 0, 0}));
  // A ring made by the gluing: each cell's trilinear V(-0.5, 0.5) has b1 = 0, the block's has b1 =
  // 1 (gluing over the shared face closes a loop through both cells). The trilinear derivation and
  // the PL tets agree.
  const std::array<double, 12> ring{-1, 0, -3, 1, 2, -1, -3, 3, 1, 0, -3, -2};
  for (int c2 = 0; c2 < 2; ++c2) {
    const auto an =
        tptd::verify::analyze_exact(block_cell(ring, c2), nullptr, {false, false, false});
    const auto m = tptd::verify::morse_topology(an);
    const int j1 = interval_containing(an, -0.5), j2 = interval_containing(an, 0.5);
    ASSERT_GE(j1, 0);
    ASSERT_GE(j2, 0);
    EXPECT_EQ(tptd::verify::interval_volume_from(m[j1], m[j2]).b1, 0) << c2;
  }
  const BlockCheck r = check_block(ring, -0.5, 0.5);
  EXPECT_EQ(r.problem, "");
  EXPECT_TRUE(r.trilinear_derived);
  EXPECT_EQ(r.trilinear, (tptd::verify::Betti{1, 1, 0}));
  EXPECT_EQ(r.pl, (MeshBetti{1, 1, 0, 0}));
}
