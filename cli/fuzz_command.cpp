// tptd fuzz: the cube fuzzer (fuzz/): seeded cells from several distributions, the exact
// certificate of each scheme, shrinking, the failure corpus, replay.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.h"
#include "command.h"
#include "fuzz_merge.h"
#include "fuzz_report.h"
#include "fuzz_volumes.h"
#include "mpi_context.h"
#include "shard_merge.h"
#include "tptd/fuzz/corpus.h"
#include "tptd/fuzz/run.h"

namespace tptd::cli {
namespace {

constexpr const char* kHelp =
    "usage: tptd fuzz [--schemes tptd,std,ctd] [--seconds T | --cells N] [--seed S] [--start I]\n"
    "                 [--shard i/n] [--dist NAME[,NAME...]|all] [--json] [--corpus DIR]\n"
    "                 [--max-shrink K] [--progress | --no-progress] [--no-timing]\n"
    "       tptd fuzz --replay FILE|DIR\n"
    "       tptd fuzz --merge FILE... [--json] [--no-timing]\n"
    "       mpirun -n P tptd fuzz ...   (a TPTD_MPI build: rank r runs shard r/P, rank 0 prints)\n"
    "       tptd fuzz --volumes ...   (whole volumes: tptd fuzz --volumes --help)\n"
    "\n"
    "Seeded cells from several distributions, each checked exactly (the oracle, verify/): TPTD by "
    "its\n"
    "certificate (valid at the exact and at the emitted positions, PL == trilinear topology on "
    "every\n"
    "isovalue interval) with the double decisions compared to the exact ones (a disagreement on a\n"
    "certified cell is counted, not a failure); STD on one seeded isovalue interval, CTD on one\n"
    "seeded pair (cases/ std_check, ctd_check). Failures are shrunk to small reproducers.\n"
    "  --dist L      distributions (default all, cycled): uniform, ints, decimal, perturbed,\n"
    "                extreme, boundary (docs/fuzzing.md)\n"
    "  --schemes L   comma-separated subset of tptd,std,ctd (default all three)\n"
    "  --cells N     global items start..start+N-1 of the unsharded run (default 6000 when no\n"
    "                --seconds); item g is cell g/D of distribution g%D (D distributions)\n"
    "  --seconds T   stop after T seconds (with --cells: whichever comes first)\n"
    "  --seed S      campaign seed (default 1); cell i of (S, dist) never depends on other cells\n"
    "  --start I     first global item (default 0)\n"
    "  --shard i/n   only cells whose index is i mod n: the n shards cover the unsharded run\n"
    "  --corpus DIR  write every shrunk failure to DIR/<scheme>-<hash>.cell (nothing is written\n"
    "                without it; the committed corpus is fuzz/corpus)\n"
    "  --max-shrink K  shrink at most K failures (default 20; the rest are listed as found)\n"
    "  --json        a JSON summary object on stdout instead of the table\n"
    "  --progress    the live status line on stderr even when stderr is not a terminal\n"
    "  --no-timing   leave times and rates out of the summary (same input, same bytes)\n"
    "  --replay P    replay a corpus file or every .cell file of a directory: status fixed "
    "entries\n"
    "                must certify, status open ones must fail exactly as recorded\n"
    "  --merge F...  add up the --json outputs F... of the n shards i/n of one campaign (each\n"
    "                once, same options and seed) and report as the unsharded run would (times\n"
    "                apart; exact unless a shard spent its whole --max-shrink budget: then the\n"
    "                listing may differ, and a note says so on stderr)\n"
    "under mpirun (TPTD_MPI build): rank r of P runs shard r/P (with --shard i/n: shard i + r*n "
    "of\n"
    "n*P, together shard i/n), the ranks' summaries are added up as --merge does and rank 0 alone\n"
    "prints; every rank exits with the campaign's status (--replay, --volumes: not split)\n"
    "exit status: 0 no failure (replay: every entry as recorded), 1 otherwise, 2 bad arguments\n";

int run_replay(const std::string& path) {
  std::vector<std::string> files;
  try {
    files = fuzz::corpus_files(path);
  } catch (const std::exception& e) {
    throw UsageError(std::string("--replay: ") + e.what());
  }
  if (files.empty()) throw UsageError("--replay: no .cell files in '" + path + "'");
  std::vector<fuzz::CorpusEntry> entries;
  for (const auto& f : files) {
    try {
      entries.push_back(fuzz::read_entry(f));
    } catch (const std::exception& e) {
      throw UsageError(std::string("--replay: ") + e.what());
    }
  }
  int bad = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const auto& e = entries[i];
    fuzz::Outcome got;
    const std::string why = fuzz::replay(e, &got);
    if (why.empty()) {
      std::printf("ok   %s (%s, %s%s%s)\n", files[i].c_str(), e.status.c_str(),
                  std::string(cases::to_string(got.kind)).c_str(), e.finding.empty() ? "" : ", ",
                  e.finding.c_str());
    } else {
      ++bad;
      std::printf("FAIL %s: %s\n     reproduce: %s\n", files[i].c_str(), why.c_str(),
                  fuzz::reproduce_command(e, files[i]).c_str());
    }
  }
  std::printf("%zu entries, %d as recorded, %d not\n", files.size(), int(files.size()) - bad, bad);
  return bad ? 1 : 0;
}

std::string report(const fuzz::RunSummary& s, bool json, bool timing) {
  return json ? summary_json(s, timing) : summary_text(s, timing);
}

void note_inexact_listing(bool listing_exact) {
  if (!listing_exact)
    std::fputs(
        "tptd fuzz: a shard spent its whole shrink budget (--max-shrink): the counts are "
        "the campaign's, the listed failures may differ from one run's\n",
        stderr);
}

int run_merge(const std::vector<std::string>& files, bool json, bool timing) {
  try {
    const auto texts = read_shard_files(files);
    std::vector<fuzz::RunSummary> shards;
    for (size_t k = 0; k < texts.size(); ++k) {
      try {
        shards.push_back(read_fuzz_json(texts[k]));
      } catch (const std::exception& e) {
        throw std::runtime_error(files[k] + ": " + e.what());
      }
    }
    bool exact = true;
    const auto merged = merge_fuzz_shards(shards, files, &exact);
    note_inexact_listing(exact);
    std::fputs(report(merged, json, timing).c_str(), stdout);
    return merged.exit_status();
  } catch (const std::exception& e) {
    throw UsageError(std::string("--merge: ") + e.what());
  }
}

// Under mpirun: this rank's part of shard o.shard/o.shards, added up on rank 0.
int run_ranks(fuzz::RunOptions o, bool json, bool timing) {
  const ProcessGroup& group = ProcessGroup::world();
  const int shard = o.shard, shards = o.shards;
  o.shard = shard + group.rank() * shards;
  o.shards = shards * group.size();
  if (group.rank() != 0) o.progress = nullptr;
  const auto texts = group.gather(summary_json(fuzz::run(o), true));
  int status = 0;
  if (group.rank() == 0) {
    try {
      std::vector<fuzz::RunSummary> parts;
      std::vector<std::string> names;
      for (size_t r = 0; r < texts.size(); ++r) {
        parts.push_back(read_fuzz_json(texts[r]));
        names.push_back("rank " + std::to_string(r));
      }
      bool exact = true;
      const auto merged = merge_fuzz_shards(parts, names, &exact, shard, shards);
      note_inexact_listing(exact);
      std::fputs(report(merged, json, timing).c_str(), stdout);
      std::fflush(stdout);
      status = merged.exit_status();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "tptd fuzz: error: %s\n", e.what());
      status = 2;
    }
  }
  return group.broadcast(status);
}

int run_fuzz(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "--volumes") return run_fuzz_volumes(args);
  fuzz::RunOptions o;
  bool json = false, timing = true, have_cells = false;
  int progress = isatty(2) ? 1 : 0;
  std::string replay_path;
  std::vector<std::string> merge_files;
  std::string campaign_option;  // the first option that --merge does not take
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](const char* what) -> const std::string& { return option_value(args, i, what); };
    if (a != "--json" && a != "--no-timing" && a != "--merge" && campaign_option.empty())
      campaign_option = a;
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--merge") {
      while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0)
        merge_files.push_back(args[++i]);
      if (merge_files.empty()) throw UsageError("--merge: expected the shards' --json files");
    } else if (a == "--dist") {
      const std::string& v = next("--dist");
      o.dists.clear();
      if (v == "all") {
        o.dists = fuzz::all_distributions();
      } else {
        for (const auto& n : split_commas_list(v)) {
          fuzz::Dist d;
          if (!fuzz::parse_distribution(n, d))
            throw UsageError("--dist: unknown distribution '" + n +
                             "' (uniform, ints, decimal, perturbed, extreme, boundary, all)");
          for (fuzz::Dist e : o.dists)
            if (e == d) throw UsageError("--dist: '" + n + "' given twice");
          o.dists.push_back(d);
        }
      }
    } else if (a == "--schemes") {
      o.schemes.clear();
      for (const auto& n : split_commas_list(next("--schemes"))) {
        Scheme s;
        if (!parse_scheme(n, s) ||
            !(s == Scheme::tptd || s == Scheme::std_single || s == Scheme::ctd))
          throw UsageError("--schemes: expected tptd, std or ctd, got '" + n + "'");
        for (Scheme e : o.schemes)
          if (e == s) throw UsageError("--schemes: '" + n + "' given twice");
        o.schemes.push_back(s);
      }
    } else if (a == "--cells") {
      o.cells = parse_count(next("--cells"), "--cells");
      have_cells = true;
    } else if (a == "--seconds") {
      o.seconds = parse_finite_double(next("--seconds"), "--seconds");
      if (o.seconds <= 0) throw UsageError("--seconds: expected a positive number");
    } else if (a == "--seed") {
      o.seed = std::uint64_t(parse_count(next("--seed"), "--seed"));
    } else if (a == "--start") {
      o.start = parse_count(next("--start"), "--start");
    } else if (a == "--shard") {
      const std::string& s = next("--shard");
      const auto slash = s.find('/');
      if (slash == std::string::npos) throw UsageError("--shard: expected i/n");
      o.shard = int(parse_count(s.substr(0, slash), "--shard i"));
      o.shards = int(parse_count(s.substr(slash + 1), "--shard n"));
      if (o.shards < 1 || o.shard >= o.shards) throw UsageError("--shard: need 0 <= i < n");
    } else if (a == "--corpus") {
      o.corpus_dir = next("--corpus");
    } else if (a == "--max-shrink") {
      o.max_shrink = int(parse_count(next("--max-shrink"), "--max-shrink"));
    } else if (a == "--json") {
      json = true;
    } else if (a == "--progress") {
      progress = 1;
    } else if (a == "--no-progress") {
      progress = 0;
    } else if (a == "--no-timing") {
      timing = false;
    } else if (a == "--replay") {
      replay_path = next("--replay");
    } else {
      throw UsageError("unexpected argument '" + a + "' (tptd fuzz --help)");
    }
  }
  if (!replay_path.empty()) {
    if (args.size() != 2) throw UsageError("--replay takes no other options");
    return run_replay(replay_path);
  }
  if (!merge_files.empty()) {
    if (!campaign_option.empty())
      throw UsageError(
          "--merge takes only --json or --no-timing (the campaign's options come "
          "from the files), not " +
          campaign_option);
    return run_merge(merge_files, json, timing);
  }
  if (o.dists.empty()) throw UsageError("--dist: no distribution");
  if (o.schemes.empty()) throw UsageError("--schemes: no scheme");
  if (!have_cells && o.seconds < 0) o.cells = 6000;
  bool printed = false;
  // Outlives the callback (it is called from fuzz::run, after this block).
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  if (progress) {
    o.progress = [&](const fuzz::RunSummary& s, double elapsed) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(500)) return;
      last = now;
      std::fprintf(stderr, "\r%s\033[K", progress_line(s, elapsed).c_str());
      std::fflush(stderr);
      printed = true;
    };
  }
  if (ProcessGroup::world().distributed()) {
    const int status = run_ranks(o, json, timing);
    if (printed) std::fputs("\n", stderr);
    return status;
  }
  const auto s = fuzz::run(o);
  if (printed) std::fprintf(stderr, "\r%s\033[K\n", progress_line(s, s.seconds).c_str());
  std::fputs((json ? summary_json(s, timing) : summary_text(s, timing)).c_str(), stdout);
  return s.exit_status();
}

}  // namespace

TPTD_COMMAND("fuzz", "the cube fuzzer: seeded cells of several distributions, exact checks, corpus",
             run_fuzz);

}  // namespace tptd::cli
