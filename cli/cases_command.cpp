// tptd cases: the case catalogue (cases/): search for representatives, regenerate the tables,
// census of (s_f, s_b) over random cells.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "args.h"
#include "command.h"
#include "tptd/cases/catalogue.h"
#include "tptd/cases/ctd.h"
#include "tptd/cases/tables.h"

namespace tptd::cli {
namespace {

constexpr const char* kHelp =
    "usage: tptd cases regenerate [--root DIR]\n"
    "       tptd cases search [--seed S] [--budget N] [--write DIR]\n"
    "       tptd cases search-ctd [--seed S] [--budget N] [--write DIR]\n"
    "       tptd cases census [--cells N] [--seed S]\n"
    "\n"
    "regenerate  writes the generated tables (cases/tables/*.csv, *.json) and docs/cases.md under\n"
    "            DIR (the project's root; default the current directory). Deterministic.\n"
    "search      finds a representative cell for every MC33 configuration (isovalue 0, method C\n"
    "            confirmed by method M) and every TPTD case / sub-choice, shrunk to short "
    "decimals;\n"
    "            prints them; with --write, writes DIR/cases/src/generated/catalogue_cells.inc.\n"
    "            N: samples per sign pattern and digit count (default 20000).\n"
    "search-ctd  finds one integer cell per CTD per-cell choice (tptd / std(alpha) / std(beta) "
    "case /\n"
    "            6fold) and 2-cell blocks where a TPTD cell forces a face of an STD cell (the "
    "pyramid\n"
    "            fix); with --write, writes DIR/cases/src/generated/ctd_cells.inc. N: cells tried\n"
    "            (blocks: 4 N; default 20000).\n"
    "census      counts (s_f, s_b) exactly (oracle) and in double (core) over N random cells of\n"
    "            each of two families (uniform in [-1,1); integers in [-9,9]); reports every\n"
    "            combination the paper says cannot occur (s_f = 5; s_b = 2 with s_f < 6).\n"
    "            Exit status 1 if any such combination is met.\n";

int run_cases(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("expected regenerate, search or census (tptd cases --help)");
  if (is_help(args[0])) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const std::string sub = args[0];
  std::string root = ".", write;
  unsigned long seed = 1, budget = 20000, cells = 1000000;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](const char* what) -> const std::string& { return option_value(args, i, what); };
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--root" && sub == "regenerate") {
      root = next("--root");
    } else if (a == "--write" && (sub == "search" || sub == "search-ctd")) {
      write = next("--write");
    } else if (a == "--seed" && sub != "regenerate") {
      seed = (unsigned long)parse_count(next("--seed"), "--seed");
    } else if (a == "--budget" && (sub == "search" || sub == "search-ctd")) {
      budget = (unsigned long)parse_count(next("--budget"), "--budget");
    } else if (a == "--cells" && sub == "census") {
      cells = (unsigned long)parse_count(next("--cells"), "--cells");
    } else {
      throw UsageError("unexpected argument '" + a + "' (tptd cases --help)");
    }
  }
  if (sub == "regenerate") {
    const auto files = cases::generate_tables();
    for (const auto& f : files) {
      const std::string path = root + "/" + f.path;
      if (!cases::write_file(path, f.content)) {
        std::fprintf(stderr, "tptd cases: cannot write %s\n", path.c_str());
        return 2;
      }
      std::printf("wrote %s (%zu bytes)\n", f.path.c_str(), f.content.size());
    }
    return 0;
  }
  if (sub == "search") {
    const auto rep = cases::search_catalogue(
        seed, long(budget), [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); });
    const std::string src = cases::catalogue_source(rep, seed, long(budget));
    std::fputs(src.c_str(), stdout);
    std::printf(
        "// %ld cells tried; %zu MC33 configurations, %zu TPTD variants, %zu known gaps, %zu "
        "counterexamples\n",
        rep.cells_tried, rep.mc33.size(), rep.tptd.size(), rep.known_gaps.size(),
        rep.counterexamples.size());
    for (const auto& u : rep.unlisted)
      std::printf("// unlisted configuration met: %s\n", u.c_str());
    if (!write.empty()) {
      const std::string path = write + "/cases/src/generated/catalogue_cells.inc";
      if (!cases::write_file(path, src)) {
        std::fprintf(stderr, "tptd cases: cannot write %s\n", path.c_str());
        return 2;
      }
      std::fprintf(stderr, "wrote %s\n", path.c_str());
    }
    return 0;
  }
  if (sub == "search-ctd") {
    const std::string src = cases::search_ctd(
        seed, long(budget), [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); });
    std::fputs(src.c_str(), stdout);
    if (!write.empty()) {
      const std::string path = write + "/cases/src/generated/ctd_cells.inc";
      if (!cases::write_file(path, src)) {
        std::fprintf(stderr, "tptd cases: cannot write %s\n", path.c_str());
        return 2;
      }
      std::fprintf(stderr, "wrote %s\n", path.c_str());
    }
    return 0;
  }
  if (sub == "census") {
    const auto c = cases::census(seed, long(cells));
    std::fputs(cases::census_text(c).c_str(), stdout);
    return c.impossible_exact + c.impossible_double > 0 ? 1 : 0;
  }
  throw UsageError("unknown subcommand '" + sub + "' (tptd cases --help)");
}

}  // namespace

TPTD_COMMAND("cases",
             "the case catalogue: regenerate tables, search representatives, (s_f,s_b) census",
             run_cases);

}  // namespace tptd::cli
