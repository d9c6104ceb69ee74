// tptd prove: the proof-of-correctness run (cases/prove.h).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.h"
#include "command.h"
#include "mpi_context.h"
#include "prove_merge.h"
#include "prove_report.h"
#include "shard_merge.h"
#include "tptd/cases/prove.h"
#include "tptd/fuzz/reference_grids.h"

namespace tptd::cli {
namespace {

constexpr const char* kHelp =
    "usage: tptd prove [--random N] [--seed S] [--shard i/n] [--json | --markdown] [--known-gaps]\n"
    "                  [--no-catalogue] [--no-shrink] [--require LIST] [--random-blocks N]\n"
    "                  [--random-grids N]\n"
    "       tptd prove --merge FILE... [--json | --markdown]\n"
    "       mpirun -n P tptd prove ...   (a TPTD_MPI build: rank r runs shard r/P, rank 0 "
    "prints)\n"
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
    "  --merge F...  add up the --json outputs F... of the n shards i/n of one campaign (each\n"
    "                once, same options and seed) and report as the unsharded run would (times\n"
    "                apart: the longest shard's wall clock, per-scheme times added up)\n"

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
    "  --random-grids N  also validate the exact global topology (tptd certify's, verify/) on N\n"
    "                seeded random grids (2..6 samples per axis, the values of the fuzzer's\n"
    "                distributions but extreme; one isovalue and one interval volume each) "
    "against\n"
    "                the independent brute-force reference (docs/verification.md); the tally is\n"
    "                printed after the tables (--json: \"random_grids\"); a disagreement or an\n"
    "                undecided grid makes the exit status 1. Not with --shard, --merge or mpirun\n"
    "                (exit 2). About 0.2 s per grid\n"
    "  --json        one JSON object instead of the tables\n"
    "  --markdown    the tables in Markdown (docs/proof.md)\n"
    "  --require L   comma-separated schemes that must pass (default tptd,std,ctd; e.g. 6fold to\n"
    "                see the failure listing and shrinking at work)\n"
    "under mpirun (TPTD_MPI build): rank r of P runs shard r/P (with --shard i/n: shard i + r*n "
    "of\n"
    "n*P, together shard i/n), the ranks' results are added up as --merge does and rank 0 alone\n"
    "prints; every rank exits with the campaign's status\n"
    "exit status: 0 every required scheme certified on every cell (and methods M and C agree, and\n"
    "the random grids agree with the reference), 1 otherwise, 2 bad arguments\n";

std::string report(const ProveShard& s, bool json, bool markdown) {
  return json       ? prove_json(s.result, s.lines)
         : markdown ? prove_markdown(s.result, s.lines)
                    : prove_text(s.result, s.lines);
}

int run_merge(const std::vector<std::string>& files, bool json, bool markdown) {
  std::vector<ProveShard> shards;
  try {
    const auto texts = read_shard_files(files);
    for (size_t k = 0; k < texts.size(); ++k) {
      try {
        shards.push_back(read_prove_json(texts[k]));
      } catch (const std::exception& e) {
        throw std::runtime_error(files[k] + ": " + e.what());
      }
    }
    const ProveShard merged = merge_prove_shards(shards, files);
    std::fputs(report(merged, json, markdown).c_str(), stdout);
    return merged.result.exit_status();
  } catch (const std::exception& e) {
    throw UsageError(std::string("--merge: ") + e.what());
  }
}

// Under mpirun: this rank's part of shard o.shard/o.shards, added up on rank 0.
int run_ranks(cases::ProveOptions o, bool json, bool markdown) {
  const ProcessGroup& group = ProcessGroup::world();
  const int shard = o.shard, shards = o.shards;
  o.shard = shard + group.rank() * shards;
  o.shards = shards * group.size();
  const auto texts = group.gather(prove_json(cases::prove(o)));
  int status = 0;
  if (group.rank() == 0) {
    try {
      std::vector<ProveShard> parts;
      std::vector<std::string> names;
      for (size_t r = 0; r < texts.size(); ++r) {
        parts.push_back(read_prove_json(texts[r]));
        names.push_back("rank " + std::to_string(r));
      }
      const ProveShard merged = merge_prove_shards(parts, names, shard, shards);
      std::fputs(report(merged, json, markdown).c_str(), stdout);
      std::fflush(stdout);
      status = merged.result.exit_status();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tptd prove: error: %s\n", e.what());
      status = 2;
    }
  }
  return group.broadcast(status);
}

int run_prove(const std::vector<std::string>& args) {
  cases::ProveOptions o;
  bool json = false, markdown = false;
  std::vector<std::string> merge_files;
  long random_grids = 0;
  std::string campaign_option;  // the first option that --merge does not take
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](const char* what) -> const std::string& { return option_value(args, i, what); };
    if (a != "--json" && a != "--markdown" && a != "--merge" && campaign_option.empty())
      campaign_option = a;
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--merge") {
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
        merge_files.push_back(args[++i]);
      if (merge_files.empty()) throw UsageError("--merge: expected the shards' --json files");
    } else if (a == "--random") {
      o.random = parse_count(next("--random"), "--random");
    } else if (a == "--random-blocks") {
      o.random_blocks = long(parse_count(next("--random-blocks"), "--random-blocks"));
    } else if (a == "--random-grids") {
      random_grids = long(parse_count(next("--random-grids"), "--random-grids"));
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
  if (random_grids > 0) {
    if (!merge_files.empty())
      throw UsageError("--random-grids cannot be merged (not with --merge)");
    if (o.shards > 1) throw UsageError("--random-grids cannot be sharded (not with --shard)");
    if (ProcessGroup::world().distributed())
      throw UsageError("--random-grids cannot be sharded (not under mpirun)");
  }
  if (!merge_files.empty()) {
    if (!campaign_option.empty())
      throw UsageError(
          "--merge takes only --json or --markdown (the campaign's options come "
          "from the files), not " +
          campaign_option);
    return run_merge(merge_files, json, markdown);
  }
  if (ProcessGroup::world().distributed()) return run_ranks(o, json, markdown);
  const auto r = cases::prove(o);
  if (random_grids == 0) {
    const std::string text = json ? prove_json(r) : markdown ? prove_markdown(r) : prove_text(r);
    std::fputs(text.c_str(), stdout);
    return r.exit_status();
  }
  const fuzz::RandomGridsValidation v = fuzz::validate_random_grids(random_grids, o.seed);
  const std::string text = json       ? prove_json(r, v)
                           : markdown ? prove_markdown(r) + random_grids_table(v, true)
                                      : prove_text(r) + random_grids_table(v, false);
  std::fputs(text.c_str(), stdout);
  return random_grids_exit_status(r, v);
}

}  // namespace

TPTD_COMMAND("prove", "proof run: exact certificates of TPTD on the catalogue and random cells",
             run_prove);

}  // namespace tptd::cli
