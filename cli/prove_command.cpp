// tptd prove: the proof-of-correctness run (cases/prove.h).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "args.h"
#include "command.h"
#include "prove_report.h"
#include "tptd/cases/prove.h"

namespace tptd::cli {
namespace {

constexpr const char* kHelp =
    "usage: tptd prove [--random N] [--seed S] [--shard i/n] [--json | --markdown] [--known-gaps]\n"
    "                  [--no-catalogue] [--no-shrink] [--require LIST] [--random-blocks N]\n"
    "\n"
    "Exact certificates (the oracle, verify/) of TPTD on every catalogue entry (cases/: one cell "
    "per\n"
    "MC33 configuration and per TPTD case and sub-choice) and on N seeded random cells (values\n"
    "uniform in [-1, 1); cell i depends only on S and i). Every isovalue interval of every cell "
    "is\n"
    "certified: the PL Betti numbers and corner partitions of U+, U- and S equal the trilinear "
    "ones.\n"
    "6-fold and 5-fold (both parities) are measured on the same cells: their failure rates per "
    "MC33\n"
    "configuration are expected to be non-zero. Every TPTD failure is listed (known gaps, the\n"
    "documented case (iv)/(v) fallbacks without a matching alternative, separately from new ones)\n"
    "and shrunk to a small counterexample.\n"
    "  --random N    random cells (default 0)\n"
    "  --seed S      campaign seed (default 1)\n"
    "  --shard i/n   only items whose index (catalogue first, then random cells) is i mod n; the "
    "n\n"
    "                shards of a campaign together cover exactly the unsharded run\n"
    "  --known-gaps  also the known-gap cells of the catalogue (they fail)\n"
    "  --no-std      skip STD (certified at single isovalues: every interval of a catalogue "
    "entry,\n"
    "                one seeded interval per random cell)\n"
    "  --no-ctd      skip CTD (the interval-volume tets of V(a, b) on every pair of intervals of "
    "a\n"
    "                catalogue entry, one seeded pair per random cell, by their own homology)\n"
    "  --random-blocks N  also N seeded random 2-cell CTD blocks (values uniform in [-1, 1), "
    "every\n"
    "                other block integers in [-9, 9]; A holds both thresholds, at A's exact\n"
    "                isovalues, preferring pairs where B holds exactly one; checked like the\n"
    "                catalogue's blocks)\n"
    "  --json        one JSON object instead of the tables\n"
    "  --markdown    the tables in Markdown (docs/proof.md)\n"
    "  --require L   comma-separated schemes that must pass (default tptd,std,ctd; e.g. 6fold to\n"
    "                see the failure listing and shrinking at work)\n"
    "exit status: 0 every required scheme certified on every cell (and methods M and C agree),\n"
    "1 otherwise, 2 bad arguments\n";

int run_prove(const std::vector<std::string>& args) {
  cases::ProveOptions o;
  bool json = false, markdown = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](const char* what) -> const std::string& { return option_value(args, i, what); };
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--random") {
      o.random = parse_count(next("--random"), "--random");
    } else if (a == "--random-blocks") {
      o.random_blocks = long(parse_count(next("--random-blocks"), "--random-blocks"));
    } else if (a == "--seed") {
      o.seed = std::uint64_t(parse_count(next("--seed"), "--seed"));
    } else if (a == "--shard") {
      const std::string& s = next("--shard");
      const auto slash = s.find('/');
      if (slash == std::string::npos) throw UsageError("--shard: expected i/n");
      o.shard = int(parse_count(s.substr(0, slash), "--shard i"));
      o.shards = int(parse_count(s.substr(slash + 1), "--shard n"));
      if (o.shards < 1 || o.shard >= o.shards) throw UsageError("--shard: need 0 <= i < n");
    } else if (a == "--json") {
      json = true;
    } else if (a == "--markdown") {
      markdown = true;
    } else if (a == "--known-gaps") {
      o.known_gaps = true;
    } else if (a == "--no-catalogue") {
      o.catalogue = false;
    } else if (a == "--require") {
      o.must_pass.clear();
      const std::string& list = next("--require");
      size_t p = 0;
      while (p <= list.size()) {
        const size_t q = std::min(list.find(',', p), list.size());
        const std::string name = list.substr(p, q - p);
        bool known = name == "std" || name == "ctd";
        for (const auto& s : cases::prove_schemes()) known |= name == s.name;
        if (!known)
          throw UsageError("--require: unknown scheme '" + name +
                           "' (tptd, 6fold, 5fold/0, 5fold/1, std, ctd)");
        o.must_pass.push_back(name);
        p = q + 1;
      }
    } else if (a == "--no-ctd") {
      o.ctd = false;
    } else if (a == "--no-std") {
      o.std_single = false;
    } else if (a == "--no-shrink") {
      o.shrink = false;
    } else {
      throw UsageError("unexpected argument '" + a + "' (tptd prove --help)");
    }
  }
  const auto r = cases::prove(o);
  const std::string report = json ? prove_json(r) : markdown ? prove_markdown(r) : prove_text(r);
  std::fputs(report.c_str(), stdout);
  return r.exit_status();
}

}  // namespace

TPTD_COMMAND("prove", "proof run: exact certificates of TPTD on the catalogue and random cells",
             run_prove);

}  // namespace tptd::cli
