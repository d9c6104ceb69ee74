#include <cstdio>
#include <map>
#include <sstream>

#include "tptd/cases/text.h"
#include "tptd/fuzz/run.h"
#include "tptd/text/json_writer.h"
#include "tptd/text/number.h"

namespace tptd::fuzz {
namespace {

using text::json_string;

std::string kind_text(cases::CheckKind k) { return std::string(cases::to_string(k)); }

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

std::string values_json(const Cell& c) {
  std::string t = "[";
  for (size_t k = 0; k < 8; ++k) t += (k ? "," : "") + text::format_double_fixed(c.values[k]);
  return t + "]";
}

std::string ints_json(const std::vector<int>& v) {
  std::string t = "[";
  for (size_t k = 0; k < v.size(); ++k) t += (k ? "," : "") + std::to_string(v[k]);
  return t + "]";
}

std::string doubles_json(const std::vector<double>& v) {
  std::string t = "[";
  for (size_t k = 0; k < v.size(); ++k) t += (k ? "," : "") + text::format_double_fixed(v[k]);
  return t + "]";
}

}  // namespace

std::string progress_line(const RunSummary& s, double elapsed) {
  std::ostringstream os;
  os << "fuzz " << seconds_text(elapsed) << " s, " << s.cells << " cells, " << rate(s.cells, elapsed) << " cells/s |";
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
  os << "tptd fuzz: seed " << o.seed << ", schemes " << schemes_text(o) << ", shard " << o.shard << "/" << o.shards
     << ", items " << o.start << ".." << s.last_item << ", " << s.cells << " cells";
  if (timing)
    os << ", " << seconds_text(s.seconds) << " s (" << rate(s.cells, s.seconds) << " cells/s; " << s.shrunk
       << " failures shrunk in " << seconds_text(s.shrink_seconds) << " s, left out of the rates below)";
  os << "\n\n";
  char b[256];
  std::snprintf(b, sizeof b, "%-10s %-5s %9s %9s %9s %8s %9s %8s", "dist", "scheme", "checked", "certified", "failures",
                "disagree", "(certif.)", "skipped");
  os << b << (timing ? "    cells/s\n" : "\n");
  for (const auto& [d, dc] : s.dists) {
    for (const auto& [sc, c] : dc.schemes) {
      std::snprintf(b, sizeof b, "%-10s %-5s %9ld %9ld %9ld %8ld %9ld %8ld", std::string(to_string(d)).c_str(),
                    std::string(to_string(sc)).c_str(), c.checked, c.certified, c.failures, c.disagreements,
                    c.disagreements_certified, c.skipped);
      os << b;
      if (timing) os << " " << std::string(10 - std::min<size_t>(10, rate(c.checked, c.seconds).size()), ' ')
                     << rate(c.checked, c.seconds);
      os << "\n";
    }
    std::snprintf(b, sizeof b, "%-10s %-5s %9ld", std::string(to_string(d)).c_str(), "all", dc.cells);
    os << b;
    if (timing) os << std::string(48, ' ') << std::string(10 - std::min<size_t>(10, rate(dc.cells, dc.seconds).size()), ' ')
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
       << f.variant << " #" << f.index
       << "]: " << cases::values_text(f.cell) << "\n";
    if (f.shrunk && !(f.shrunk_cell.values == f.cell.values))
      os << "    shrunk to: " << cases::values_text(f.shrunk_cell) << " ("
         << kind_text(f.shrunk_outcome.kind) << ")\n";
    if (!f.shrunk_outcome.detail.empty()) os << "    " << f.shrunk_outcome.detail.substr(0, 200) << "\n";
    if (!f.file.empty()) os << "    corpus: " << f.file << (f.new_file ? " (new)" : " (already there)") << "\n";
    os << "    reproduce: " << f.command << "\n";
  }
  if (!s.disagreement_examples.empty()) {
    os << "decision disagreements on certified cells (not failures; first " << s.disagreement_examples.size() << "):\n";
    for (const auto& e : s.disagreement_examples) os << "  " << e << "\n";
  }
  return os.str();
}

std::string summary_json(const RunSummary& s, bool timing) {
  std::ostringstream os;
  const auto& o = s.options;
  os << "{\"seed\":" << o.seed << ",\"schemes\":" << json_string(schemes_text(o)) << ",\"shard\":"
     << json_string(std::to_string(o.shard) + "/" + std::to_string(o.shards)) << ",\"start\":" << o.start
     << ",\"last_item\":" << s.last_item << ",\"cells\":" << s.cells << ",\"failures\":" << s.failures;
  os << ",\"shrunk\":" << s.shrunk;
  if (timing)
    os << ",\"seconds\":" << seconds_text(s.seconds) << ",\"cells_per_second\":" << rate(s.cells, s.seconds)
       << ",\"shrink_seconds\":" << seconds_text(s.shrink_seconds);
  os << ",\"distributions\":[";
  bool first = true;
  for (const auto& [d, dc] : s.dists) {
    os << (first ? "" : ",") << "{\"name\":" << json_string(to_string(d)) << ",\"cells\":" << dc.cells;
    first = false;
    if (timing) os << ",\"seconds\":" << seconds_text(dc.seconds) << ",\"cells_per_second\":" << rate(dc.cells, dc.seconds);
    os << ",\"schemes\":[";
    bool f2 = true;
    for (const auto& [sc, c] : dc.schemes) {
      os << (f2 ? "" : ",") << "{\"scheme\":" << json_string(to_string(sc)) << ",\"checked\":" << c.checked
         << ",\"certified\":" << c.certified << ",\"failures\":" << c.failures << ",\"disagreements\":" << c.disagreements
         << ",\"disagreements_certified\":" << c.disagreements_certified << ",\"skipped\":" << c.skipped;
      if (timing) os << ",\"checks_per_second\":" << rate(c.checked, c.seconds);
      os << "}";
      f2 = false;
    }
    os << "],\"failure_kinds\":{";
    f2 = true;
    for (const auto& [k, n] : failure_kind_names(dc)) {
      os << (f2 ? "" : ",") << json_string(k) << ":" << n;
      f2 = false;
    }
    os << "}}";
  }
  os << "],\"listed\":[";
  first = true;
  for (const auto& f : s.listed) {
    os << (first ? "" : ",") << "{\"scheme\":" << json_string(to_string(f.outcome.scheme))
       << ",\"kind\":" << json_string(kind_text(f.outcome.kind)) << ",\"dist\":" << json_string(to_string(f.dist))
       << ",\"index\":" << f.index << ",\"variant\":" << json_string(f.variant) << ",\"values\":" << values_json(f.cell)
       << ",\"shrunk\":" << values_json(f.shrunk_cell) << ",\"shrunk_kind\":" << json_string(kind_text(f.shrunk_outcome.kind))
       << ",\"intervals\":" << ints_json(f.shrunk_outcome.intervals)
       << ",\"isovalues\":" << doubles_json(f.shrunk_outcome.isovalues) << ",\"detail\":" << json_string(f.shrunk_outcome.detail)
       << ",\"file\":" << json_string(f.file) << ",\"command\":" << json_string(f.command) << "}";
    first = false;
  }
  os << "],\"disagreement_examples\":[";
  first = true;
  for (const auto& e : s.disagreement_examples) {
    os << (first ? "" : ",") << json_string(e);
    first = false;
  }
  os << "]}\n";
  return os.str();
}

}  // namespace tptd::fuzz
