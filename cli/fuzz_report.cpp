#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "fuzz_report.h"
#include "tptd/cases/text.h"
#include "tptd/text/json_writer.h"
#include "tptd/text/number.h"

namespace tptd::cli {

using namespace tptd::fuzz;
namespace {

std::string kind_text(cases::CheckKind k) {
  return std::string(cases::to_string(k));
}

// "tptd wrong topology" -> count, in the order of those names (as the reports list them).
std::map<std::string, long> failure_kind_names(const DistCounts& dc) {
  std::map<std::string, long> out;
  for (const auto& [key, n] : dc.failure_kinds)
    out[std::string(to_string(key.first)) + " " + kind_text(key.second)] += n;
  return out;
}

std::string rate(long n, double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", s > 0 ? n / s : 0.0);
  return b;
}

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", s);
  return b;
}

std::string schemes_text(const RunOptions& o) {
  std::string t;
  for (Scheme s : o.schemes) t += (t.empty() ? "" : ",") + std::string(to_string(s));
  return t;
}

std::string dists_text(const RunOptions& o) {
  std::string t;
  for (Dist d : o.dists) t += (t.empty() ? "" : ",") + std::string(to_string(d));
  return t;
}

}  // namespace

std::string progress_line(const RunSummary& s, double elapsed) {
  std::ostringstream os;
  os << "fuzz " << seconds_text(elapsed) << " s, " << s.cells << " cells, "
     << rate(s.cells, elapsed) << " cells/s |";
  for (const auto& [d, dc] : s.dists) os << " " << to_string(d) << " " << dc.cells;
  long dis = 0;
  for (const auto& [d, dc] : s.dists)
    for (const auto& [sc, c] : dc.schemes) dis += c.disagreements;
  os << " | failures " << s.failures << ", disagreements " << dis;
  return os.str();
}

std::string summary_text(const RunSummary& s, bool timing) {
  std::ostringstream os;
  const auto& o = s.options;
  os << "tptd fuzz: seed " << o.seed << ", schemes " << schemes_text(o) << ", shard " << o.shard
     << "/" << o.shards << ", items " << o.start << ".." << s.last_item << ", " << s.cells
     << " cells";
  if (timing)
    os << ", " << seconds_text(s.seconds) << " s (" << rate(s.cells, s.seconds) << " cells/s; "
       << s.shrunk << " failures shrunk in " << seconds_text(s.shrink_seconds)
       << " s, left out of the rates below)";
  os << "\n\n";
  char b[256];
  std::snprintf(b, sizeof b, "%-10s %-5s %9s %9s %9s %8s %9s %8s", "dist", "scheme", "checked",
                "certified", "failures", "disagree", "(certif.)", "skipped");
  os << b << (timing ? "    cells/s\n" : "\n");
  for (const auto& [d, dc] : s.dists) {
    for (const auto& [sc, c] : dc.schemes) {
      std::snprintf(b, sizeof b, "%-10s %-5s %9ld %9ld %9ld %8ld %9ld %8ld",
                    std::string(to_string(d)).c_str(), std::string(to_string(sc)).c_str(),
                    c.checked, c.certified, c.failures, c.disagreements, c.disagreements_certified,
                    c.skipped);
      os << b;
      if (timing)
        os << " " << std::string(10 - std::min<size_t>(10, rate(c.checked, c.seconds).size()), ' ')
           << rate(c.checked, c.seconds);
      os << "\n";
    }
    std::snprintf(b, sizeof b, "%-10s %-5s %9ld", std::string(to_string(d)).c_str(), "all",
                  dc.cells);
    os << b;
    if (timing)
      os << std::string(48, ' ')
         << std::string(10 - std::min<size_t>(10, rate(dc.cells, dc.seconds).size()), ' ')
         << rate(dc.cells, dc.seconds);
    os << "\n";
    for (const auto& [k, n] : failure_kind_names(dc))
      os << "             failures " << k << ": " << n << "\n";
  }
  os << "\nfailures: " << s.failures;
  if (s.failures > long(s.listed.size())) os << " (" << s.listed.size() << " listed)";
  os << "\n";
  for (const auto& f : s.listed) {
    os << "  FAIL " << to_string(f.outcome.scheme) << " " << kind_text(f.outcome.kind) << " ["
       << f.variant << " #" << f.index << "]: " << cases::values_text(f.cell) << "\n";
    if (f.shrunk && !(f.shrunk_cell.values == f.cell.values))
      os << "    shrunk to: " << cases::values_text(f.shrunk_cell) << " ("
         << kind_text(f.shrunk_outcome.kind) << ")\n";
    if (!f.shrunk_outcome.detail.empty())
      os << "    " << f.shrunk_outcome.detail.substr(0, 200) << "\n";
    if (!f.file.empty())
      os << "    corpus: " << f.file << (f.new_file ? " (new)" : " (already there)") << "\n";
    os << "    reproduce: " << f.command << "\n";
  }
  if (!s.disagreement_examples.empty()) {
    os << "decision disagreements on certified cells (not failures; first "
       << s.disagreement_examples.size() << "):\n";
    for (const auto& e : s.disagreement_examples) os << "  " << e.text << "\n";
  }
  return os.str();
}

std::string summary_json(const RunSummary& s, bool timing) {
  const auto& o = s.options;
  using ll = long long;
  // Times to 0.01 s, rates to whole cells per second (as the text table).
  auto seconds = [](double t) { return std::round(t * 100) / 100; };
  auto per_second = [](long n, double t) { return t > 0 ? std::round(n / t) : 0.0; };
  text::JsonWriter j;
  j.begin_object()
      .key("seed")
      .value(ll(o.seed))
      .key("schemes")
      .value(schemes_text(o))
      .key("shard")
      .value(std::to_string(o.shard) + "/" + std::to_string(o.shards))
      .key("dists")
      .value(dists_text(o))
      .key("cells_limit")
      .value(ll(o.cells))
      .key("seconds_limit")
      .value(o.seconds)
      .key("max_shrink")
      .value(o.max_shrink)
      .key("max_listed")
      .value(o.max_listed)
      .key("start")
      .value(ll(o.start))
      .key("last_item")
      .value(ll(s.last_item))
      .key("cells")
      .value(ll(s.cells))
      .key("failures")
      .value(ll(s.failures))
      .key("shrunk")
      .value(s.shrunk);
  if (timing)
    j.key("seconds")
        .value(seconds(s.seconds))
        .key("cells_per_second")
        .value(per_second(s.cells, s.seconds))
        .key("shrink_seconds")
        .value(seconds(s.shrink_seconds));
  j.key("distributions").begin_array();
  for (const auto& [d, dc] : s.dists) {
    j.begin_object().key("name").value(to_string(d)).key("cells").value(ll(dc.cells));
    if (timing)
      j.key("seconds")
          .value(seconds(dc.seconds))
          .key("cells_per_second")
          .value(per_second(dc.cells, dc.seconds));
    j.key("schemes").begin_array();
    for (const auto& [sc, c] : dc.schemes) {
      j.begin_object()
          .key("scheme")
          .value(to_string(sc))
          .key("checked")
          .value(ll(c.checked))
          .key("certified")
          .value(ll(c.certified))
          .key("failures")
          .value(ll(c.failures))
          .key("disagreements")
          .value(ll(c.disagreements))
          .key("disagreements_certified")
          .value(ll(c.disagreements_certified))
          .key("skipped")
          .value(ll(c.skipped));
      if (timing) j.key("checks_per_second").value(per_second(c.checked, c.seconds));
      j.end_object();
    }
    j.end_array().key("failure_kinds").begin_object();
    for (const auto& [k, n] : failure_kind_names(dc)) j.key(k).value(ll(n));
    j.end_object().end_object();
  }
  j.end_array().key("listed").begin_array();
  auto values = [&j](const Cell& c) {
    j.begin_array();
    for (double v : c.values) j.value(v);
    j.end_array();
  };
  auto numbers = [&j](const auto& xs) {
    j.begin_array();
    for (auto x : xs) j.value(x);
    j.end_array();
  };
  for (const auto& f : s.listed) {
    j.begin_object()
        .key("item")
        .value(ll(f.item))
        .key("shrink_key")
        .value(f.shrink_key)
        .key("shrink_done")
        .value(f.shrunk)
        .key("scheme")
        .value(to_string(f.outcome.scheme))
        .key("kind")
        .value(cases::to_string(f.outcome.kind))
        .key("dist")
        .value(to_string(f.dist))
        .key("index")
        .value(ll(f.index))
        .key("variant")
        .value(f.variant)
        .key("values");
    values(f.cell);
    j.key("shrunk");
    values(f.shrunk_cell);
    j.key("shrunk_kind").value(cases::to_string(f.shrunk_outcome.kind)).key("intervals");
    numbers(f.shrunk_outcome.intervals);
    j.key("isovalues");
    numbers(f.shrunk_outcome.isovalues);
    j.key("detail").value(f.shrunk_outcome.detail).key("found_intervals");
    numbers(f.outcome.intervals);
    j.key("found_isovalues");
    numbers(f.outcome.isovalues);
    j.key("found_detail")
        .value(f.outcome.detail)
        .key("file")
        .value(f.file)
        .key("new_file")
        .value(f.new_file)
        .key("command")
        .value(f.command)
        .end_object();
  }
  j.end_array().key("disagreement_examples").begin_array();
  for (const auto& e : s.disagreement_examples) j.value(e.text);
  j.end_array().key("disagreement_items").begin_array();
  for (const auto& e : s.disagreement_examples) j.value(ll(e.item));
  j.end_array().end_object();
  return j.str() + "\n";
}

}  // namespace tptd::cli
