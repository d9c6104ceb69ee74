// tptd demo: every single-cell scheme on the built-in example cells, with a summary table.
#include <algorithm>
#include <cstdio>
#include <string>

#include "args.h"
#include "command.h"
#include "tptd/example_cells.h"
#include "tptd/five_fold.h"
#include "tptd/saddles.h"
#include "tptd/six_fold.h"
#include "tptd/tiling_check.h"
#include "tptd/tptd.h"

namespace tptd::cli {
namespace {

constexpr const char* kHelp =
    "usage: tptd demo\n"
    "\n"
    "Runs 5-fold, 6-fold and TPTD on the built-in example cells (at least one per TPTD case,\n"
    "including s_f = 6 with s_b = 0, 1 and 2, and the cells where the paper's construction does\n"
    "not tile and TPTD falls back) and prints, per cell and scheme, the tet count and the tiling\n"
    "check (positive tets, volumes summing to 1, faces split as prescribed, interior triangles\n"
    "shared by two tets). Exit status 1 if any check fails.\n";

int run_demo(const std::vector<std::string>& args) {
  for (const auto& a : args) {
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    throw UsageError("unexpected argument '" + a + "' (tptd demo --help)");
  }
  int width = 4;
  for (const auto& ex : example_cells()) width = std::max(width, int(ex.name.size()));
  std::printf("%-*s %3s %3s %-4s | %-14s | %-14s | %-14s\n", width, "cell", "s_f", "s_b", "case",
              "5fold tets", "6fold tets", "tptd tets");
  std::printf("%s\n", std::string(width + 4 + 4 + 5 + 3 * 17, '-').c_str());
  int failures = 0;
  Decomposition d;
  for (const auto& ex : example_cells()) {
    const CellSaddles s = cell_saddles(ex.cell);
    std::string cols[3];
    const Scheme schemes[3] = {Scheme::five_fold, Scheme::six_fold, Scheme::tptd};
    for (int i = 0; i < 3; ++i) {
      if (schemes[i] == Scheme::five_fold) decompose_five_fold(ex.cell, 0, d);
      if (schemes[i] == Scheme::six_fold) decompose_six_fold(ex.cell, d);
      if (schemes[i] == Scheme::tptd) decompose_tptd(ex.cell, s, d);
      const TilingReport r = check_tiling(d, face_split_of(schemes[i], 0), &s);
      if (!r.problem.empty()) ++failures;
      double volume = 0;
      for (const auto& t : d.tets) {
        volume += signed_volume6(d.vertices[t[0]].position, d.vertices[t[1]].position,
                                 d.vertices[t[2]].position, d.vertices[t[3]].position) /
                  6;
      }
      char buf[64];
      std::snprintf(buf, sizeof buf, "%2zu vol %-6.4g%s", d.tets.size(), volume,
                    r.problem.empty() ? "ok" : "BAD");
      cols[i] = buf;
    }
    std::printf("%-*.*s %3d %3d %-4s | %-14s | %-14s | %-14s\n", width, int(ex.name.size()),
                ex.name.data(), s.face_count, s.body.count,
                std::string(to_string(classify_tptd(s.face_count, s.body.count))).c_str(),
                cols[0].c_str(), cols[1].c_str(), cols[2].c_str());
  }
  std::printf("\n%s: %d of %zu decompositions failed the tiling check\n",
              failures ? "FAILED" : "all ok", failures, 3 * example_cells().size());
  return failures ? 1 : 0;
}

}  // namespace

TPTD_COMMAND("demo", "every scheme on the built-in example cells, with a summary table", run_demo);

}  // namespace tptd::cli
