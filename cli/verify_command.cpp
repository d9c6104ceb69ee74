// tptd verify: the exact certificate of one cell and scheme (verify/), or a seeded fuzz run.
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "args.h"
#include "certificate_report.h"
#include "command.h"
#include "tptd/cases/cell_stream.h"
#include "tptd/verify/certificate.h"

namespace tptd::cli {
namespace {

void print_verify_help() {
  std::printf(
      "usage: tptd verify v0 v1 v2 v3 v4 v5 v6 v7 [--scheme 5fold|6fold|tptd] [--parity 0|1]\n"
      "                   [--json] [--exact]\n"
      "       tptd verify --fuzz N [--seed S] [--scheme ...] [--exact]\n\n"
      "Exact certificate of one cell (corner k at (k&1, (k>>1)&1, (k>>2)&1)) and scheme (default\n"
      "tptd): the exact critical values and PL vertex values cut the isovalue line into open\n"
      "intervals; on each, at one exact rational isovalue, the Betti numbers (b0,b1,b2) of\n"
      "U+ = {F > w}, U- = {F < w} and S = {F = w} and the corner partitions of the trilinear F\n"
      "(stratified Morse theory, cross-checked by the MC33 classification) are compared with the\n"
      "PL interpolant of the decomposition. Also exact validity and the exact TPTD decisions.\n"
      "  --json     one JSON object (keys values, scheme, valid, disagreements, intervals, ...)\n"
      "  --exact    skip the interval filter (exact arithmetic only)\n"
      "  --tets     also print the decomposition (vertices, tets, decisions)\n"
      "  --parity   5-fold pattern (default 0)\n"
      "  --fuzz N   certify N seeded random cells (values uniform in [-1,1)) and compare the two\n"
      "             trilinear methods on every interval; prints failures and a summary\n"
      "exit status: 0 every interval decided and matching and valid, 1 otherwise, 2 bad input\n");
}

int run_fuzz(long n, unsigned long seed, Scheme scheme, bool exact) {
  verify::CertifyOptions opt;
  opt.force_exact = exact;
  long certified = 0, failed = 0, undecided = 0, mc_disagree = 0, intervals = 0;
  std::map<std::string, std::array<long, 2>> by_case;  // exact case (+fallback) -> {cells, failed}
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    const Cell c = cases::random_cell(seed, std::uint64_t(i));  // as tptd prove --random
    const auto cert = verify::certify(c, scheme, opt);
    intervals += long(cert.rows.size());
    if (!cert.mc33_agrees) {
      ++mc_disagree;
      std::printf("M != C: cell");
      for (double v : c.values) std::printf(" %s", format_double(v).c_str());
      std::printf("\n");
    }
    const std::string key =
        cert.exact_case + (cert.decomposition.decisions.fallback ? " (fallback)" : "");
    ++by_case[key][0];
    if (!cert.certified()) ++by_case[key][1];
    if (cert.certified()) {
      ++certified;
    } else if (!cert.all_decided && cert.all_match && cert.validity.ok()) {
      ++undecided;
    } else {
      ++failed;
      if (failed <= 20) {
        std::printf("FAIL (%zu failing intervals%s): cell", cert.failing_rows().size(),
                    cert.validity.ok() ? "" : ", invalid");
        for (double v : c.values) std::printf(" %s", format_double(v).c_str());
        std::printf("\n");
      }
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "%ld cells, scheme %s: %ld certified, %ld failed, %ld undecided, %ld M/C disagreements,"
      " %ld intervals, %.2f s (%.0f certificates/s)\n",
      n, std::string(to_string(scheme)).c_str(), certified, failed, undecided, mc_disagree,
      intervals, s, n / s);
  for (const auto& [k, v] : by_case)
    std::printf("  case %-16s %8ld cells, %6ld not certified\n", k.c_str(), v[0], v[1]);
  return failed || mc_disagree ? 1 : 0;
}

int run_verify(const std::vector<std::string>& args) {
  std::vector<double> values;
  Scheme scheme = Scheme::tptd;
  bool json = false, exact = false, tets = false;
  long fuzz = -1;
  unsigned long seed = 1;
  int parity = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto next = [&](const char* what) -> const std::string& { return option_value(args, i, what); };
    if (is_help(a)) {
      print_verify_help();
      return 0;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--tets") {
      tets = true;
    } else if (a == "--exact") {
      exact = true;
    } else if (a == "--scheme") {
      const std::string& s = next("--scheme");
      if (!parse_scheme(s, scheme) ||
          !(scheme == Scheme::five_fold || scheme == Scheme::six_fold || scheme == Scheme::tptd))
        throw UsageError("--scheme: expected 5fold, 6fold or tptd, got '" + s + "'");
    } else if (a == "--parity") {
      const std::string& s = next("--parity");
      if (s != "0" && s != "1") throw UsageError("--parity: expected 0 or 1");
      parity = s == "1";
    } else if (a == "--fuzz") {
      const double v = parse_finite_double(next("--fuzz"), "--fuzz");
      if (v < 0 || v != double(long(v))) throw UsageError("--fuzz: expected a count");
      fuzz = long(v);
    } else if (a == "--seed") {
      const double v = parse_finite_double(next("--seed"), "--seed");
      if (v < 0 || v != double(long(v)))
        throw UsageError("--seed: expected a non-negative integer");
      seed = (unsigned long)v;
    } else if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.') {
      throw UsageError("unknown option '" + a + "'");
    } else {
      values.push_back(parse_finite_double(a, "value " + std::to_string(values.size())));
    }
  }
  if (fuzz >= 0) {
    if (!values.empty()) throw UsageError("--fuzz takes no cell values");
    return run_fuzz(fuzz, seed, scheme, exact);
  }
  if (values.size() != 8)
    throw UsageError("expected 8 corner values, got " + std::to_string(values.size()));
  Cell cell;
  for (int k = 0; k < 8; ++k) cell.values[k] = values[k];
  verify::CertifyOptions opt;
  opt.force_exact = exact;
  opt.exact_volume = true;
  opt.five_fold_parity = parity;
  const auto cert = verify::certify(cell, scheme, opt);
  if (json)
    std::printf("%s\n", certificate_json(cert).c_str());
  else
    std::printf("%s", certificate_text(cert, tets).c_str());
  return cert.certified() && cert.mc33_agrees ? 0 : 1;
}

}  // namespace

TPTD_COMMAND("verify", "exact certificate: PL vs trilinear topology on every isovalue interval",
             run_verify);

}  // namespace tptd::cli
