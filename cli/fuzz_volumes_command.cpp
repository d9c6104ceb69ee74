// tptd fuzz --volumes: seeded small volumes through the extractors and the exact global
// certificate (fuzz/volumes.h); this file parses the arguments and formats the summary.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "args.h"
#include "fuzz_volumes.h"
#include "tptd/fuzz/volumes.h"
#include "tptd/text/json_writer.h"

namespace tptd::cli {
namespace {

constexpr const char* kHelp =
    "usage: tptd fuzz --volumes [--count N | --seconds T] [--seed S] [--start I]\n"
    "                 [--dist NAME[,NAME...]|all] [--max-shrink K] [--corpus DIR] [--json]\n"
    "                 [--no-timing]\n"
    "       tptd fuzz --volumes --replay FILE|DIR\n"
    "\n"
    "Seeded volumes of 2..8 samples per axis, values from the cell fuzzer's distributions, "
    "through\n"
    "the extractors and `tptd certify`'s exact global check: the TPTD and STD isosurfaces at the\n"
    "midpoint of two samples, the TPTD and CTD interval volumes between two more (a critical "
    "value\n"
    "is moved to the nearest regular one). A failure is shrunk to the smallest failing sub-block\n"
    "and printed as a reproducer (dims, values, check).\n"
    "  --count N     global items start..start+N-1 (default 60); item g is volume g/D of\n"
    "                distribution g%D (D distributions)\n"
    "  --seconds T   stop after T seconds (with --count: whichever comes first)\n"
    "  --max-shrink K  shrink at most K failures (default 5)\n"
    "  --corpus DIR  write every shrunk failure to DIR/volume-<scheme>-<hash>.vol (status open)\n"
    "  --replay P    replay a .vol file or every .vol file of a directory: open entries must fail\n"
    "                with the recorded reason, fixed ones must certify\n"
    "exit status: 0 no failure, 1 a failure, 2 bad arguments\n";

long count_arg(const std::string& s, const char* what) {
  const double v = parse_finite_double(s, what);
  if (v < 0 || v != double(long(v))) throw UsageError(std::string(what) + ": expected a count");
  return long(v);
}

// Every .vol file of a directory (sorted), or the one file.
std::vector<std::string> case_files(const std::string& path) {
  std::vector<std::string> files;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    for (const auto& e : std::filesystem::directory_iterator(path, ec))
      if (e.path().extension() == ".vol") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  return files;
}

int run_replay(const std::string& path) {
  const std::vector<std::string> files = case_files(path);
  if (files.empty()) throw UsageError("--replay: no .vol files in '" + path + "'");
  std::vector<fuzz::VolumeCase> cases;
  for (const auto& f : files) {
    try {
      cases.push_back(fuzz::read_volume_case(f));
    } catch (const std::exception& e) {
      throw UsageError(std::string("--replay: ") + e.what());
    }
  }
  int bad = 0;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string why = fuzz::replay_volume_case(cases[i]);
    if (why.empty()) {
      std::printf("ok   %s (%s, %s%s%s)\n", files[i].c_str(), cases[i].status.c_str(),
                  cases[i].reason.c_str(), cases[i].finding.empty() ? "" : ", ",
                  cases[i].finding.c_str());
    } else {
      ++bad;
      std::printf("FAIL %s: %s\n", files[i].c_str(), why.c_str());
    }
  }
  std::printf("%zu entries, %d as recorded, %d not\n", files.size(), int(files.size()) - bad, bad);
  return bad ? 1 : 0;
}

}  // namespace

int run_fuzz_volumes(const std::vector<std::string>& args) {
  fuzz::VolumeRunOptions o;
  bool json = false, timing = true, have_count = false;
  std::string replay;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--volumes") {
    } else if (a == "--count") {
      o.volumes = count_arg(option_value(args, i, a), "--count");
      have_count = true;
    } else if (a == "--seconds") {
      o.seconds = parse_finite_double(option_value(args, i, a), "--seconds");
      if (o.seconds <= 0) throw UsageError("--seconds: expected a positive number");
    } else if (a == "--seed") {
      o.seed = std::uint64_t(count_arg(option_value(args, i, a), "--seed"));
    } else if (a == "--start") {
      o.start = count_arg(option_value(args, i, a), "--start");
    } else if (a == "--max-shrink") {
      o.max_shrink = int(count_arg(option_value(args, i, a), "--max-shrink"));
    } else if (a == "--dist") {
      const std::string v = option_value(args, i, a) + ",";
      o.dists.clear();
      for (std::size_t at = 0, comma; (comma = v.find(',', at)) != std::string::npos;
           at = comma + 1) {
        const std::string name = v.substr(at, comma - at);
        if (name == "all") {
          o.dists = fuzz::all_distributions();
          continue;
        }
        fuzz::Dist d;
        if (!fuzz::parse_distribution(name, d))
          throw UsageError("--dist: unknown distribution '" + name + "'");
        o.dists.push_back(d);
      }
    } else if (a == "--corpus") {
      o.corpus_dir = option_value(args, i, a);
    } else if (a == "--replay") {
      replay = option_value(args, i, a);
    } else if (a == "--json") {
      json = true;
    } else if (a == "--no-timing") {
      timing = false;
    } else {
      throw UsageError("unexpected argument '" + a + "' (tptd fuzz --volumes --help)");
    }
  }
  if (!replay.empty()) return run_replay(replay);
  if (o.dists.empty()) throw UsageError("--dist: no distribution");
  if (!have_count && o.seconds >= 0) o.volumes = -1;
  const bool tty = isatty(2) != 0;
  if (tty)
    o.progress = [](const fuzz::VolumeRunSummary& s) {
      std::fprintf(stderr, "\rtptd fuzz --volumes: %ld volumes, %ld checks, %ld failures",
                   s.volumes, s.checks, s.failures);
      std::fflush(stderr);
    };
  const fuzz::VolumeRunSummary s = fuzz::run_volumes(o);
  if (tty) std::fprintf(stderr, "\r%70s\r", "");
  if (json) {
    text::JsonWriter j;
    j.begin_object();
    j.key("command").value("fuzz --volumes");
    j.key("seed").value(static_cast<long long>(o.seed));
    j.key("volumes").value(static_cast<long long>(s.volumes));
    j.key("samples").value(static_cast<long long>(s.samples));
    j.key("checks").value(static_cast<long long>(s.checks));
    j.key("certified").value(static_cast<long long>(s.certified));
    j.key("failures").value(static_cast<long long>(s.failures));
    j.key("moved").value(static_cast<long long>(s.moved));
    j.key("skipped").value(static_cast<long long>(s.skipped));
    j.key("failed_non_finite").value(static_cast<long long>(s.failed_non_finite));
    j.key("failed_not_manifold").value(static_cast<long long>(s.failed_not_manifold));
    j.key("failed_betti").value(static_cast<long long>(s.failed_betti));
    j.key("failed_thin_interval").value(static_cast<long long>(s.failed_thin_interval));
    j.key("dists").begin_object();
    for (std::size_t d = 0; d < o.dists.size(); ++d) {
      j.key(fuzz::to_string(o.dists[d])).begin_object();
      j.key("volumes").value(static_cast<long long>(s.per_dist_volumes[d]));
      j.key("failures").value(static_cast<long long>(s.per_dist_failures[d]));
      j.end_object();
    }
    j.end_object();
    j.key("failures_found").begin_array();
    for (const auto& f : s.failures_found) j.value(fuzz::volume_case_text(fuzz::volume_case(f)));
    j.end_array();
    if (timing) j.key("seconds").value(s.seconds);
    j.end_object();
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf(
        "tptd fuzz --volumes: seed %llu, %ld volumes (%ld samples), %ld checks: %ld certified, "
        "%ld failed; %ld values moved off critical values, %ld checks skipped\n",
        static_cast<unsigned long long>(o.seed), s.volumes, s.samples, s.checks, s.certified,
        s.failures, s.moved, s.skipped);
    if (s.failures)
      std::printf(
          "  failures: %ld non-finite coordinates, %ld not a manifold, %ld other Betti numbers; "
          "%ld of them intervals narrower than the doubles resolve\n",
          s.failed_non_finite, s.failed_not_manifold, s.failed_betti, s.failed_thin_interval);
    for (std::size_t d = 0; d < o.dists.size(); ++d)
      std::printf("  %-10s %6ld volumes %6ld failures\n",
                  std::string(fuzz::to_string(o.dists[d])).c_str(), s.per_dist_volumes[d],
                  s.per_dist_failures[d]);
    for (const auto& f : s.failures_found)
      std::printf("FAIL%s\n%s", f.shrunk ? " (shrunk)" : "",
                  fuzz::volume_case_text(fuzz::volume_case(f)).c_str());
    for (const auto& f : s.corpus_files) std::printf("  corpus: %s\n", f.c_str());
    if (timing) std::printf("  %.2f s\n", s.seconds);
  }
  return s.exit_status();
}

}  // namespace tptd::cli
