#include "volume_stats.h"

#include <cstdarg>
#include <cstdio>

#include "tptd/text/json_writer.h"
#include "tptd/text/number.h"

namespace tptd::cli {
namespace {

using text::format_double;
using ull = unsigned long long;

[[gnu::format(printf, 2, 3)]] void appendf(std::string& out, const char* format, ...) {
  char buffer[512];
  va_list list;
  va_start(list, format);
  const int n = std::vsnprintf(buffer, sizeof buffer, format, list);
  va_end(list);
  if (n < 0) return;
  if (static_cast<std::size_t>(n) < sizeof buffer) {
    out.append(buffer, static_cast<std::size_t>(n));
    return;
  }
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  va_start(list, format);
  std::vsnprintf(big.data(), big.size(), format, list);
  va_end(list);
  big.pop_back();
  out += big;
}

std::string source_of(const VolumeArgs& a) {
  return a.synthetic.empty() ? a.input : "synthetic:" + a.synthetic;
}

std::string stats_json(const StatsReport& r) {
  const VolumeArgs& a = *r.args;
  const volume::VolumeStats& s = *r.stats;
  auto count = [](std::uint64_t n) { return static_cast<long long>(n); };
  text::JsonWriter j(text::JsonWriter::Spacing::spaced);
  j.begin_object();
  j.key("command").value(r.command).key("input").value(source_of(a));
  j.key("dims").begin_array();
  for (std::size_t d : r.dims) j.value(count(d));
  j.end_array();
  j.key("scheme").value(to_string(a.scheme));
  if (r.show_interval) j.key("alpha").value(a.alpha).key("beta").value(a.beta);
  if (a.have_iso) j.key("iso").value(a.iso);
  j.key("threads").value(count(s.threads)).key("cells").value(count(s.cells));
  j.key("cells_met").value(count(s.cells_met)).key("cells_per_case").begin_object();
  for (int c = 0; c < volume::kCaseCodes; ++c) {
    if (volume::case_code_name(c).empty() || s.cells_per_case[c] == 0) continue;
    j.key(volume::case_code_name(c)).value(count(s.cells_per_case[c]));
  }
  j.end_object();
  j.key("tets").value(count(s.tets)).key("triangles").value(count(s.triangles));
  j.key("vertices").value(count(s.vertices)).key("tptd_fallbacks").value(count(s.tptd_fallbacks));
  j.key("std_unmatched").value(count(s.std_unmatched));
  j.key("pyramid_fixes").value(count(s.pyramid_fixes));
  j.key("cells_no_surface").value(count(s.cells_no_surface));
  j.key("std_forced_apex").value(count(s.std_forced_apex));
  j.key("seconds").begin_object().key("read").value(r.seconds_read);
  j.key("extract").value(s.seconds_extract).key("merge").value(s.seconds_merge);
  j.key("write").value(r.seconds_write).end_object();
  if (r.stream.streamed) {
    j.key("stream").begin_object().key("slabs").value(count(r.stream.slabs));
    j.key("slab_layers").value(count(r.stream.slab_layers));
    j.key("ranks").value(count(r.stream.ranks)).end_object();
  }
  if (!a.output.empty()) j.key("output").value(a.output);
  j.end_object();
  return j.str() + "\n";
}

std::string stats_table(const StatsReport& r) {
  const VolumeArgs& a = *r.args;
  const volume::VolumeStats& s = *r.stats;
  const auto& dims = r.dims;
  std::string o;
  appendf(o, "tptd %.*s: %s, %zux%zux%zu samples, scheme %s", int(r.command.size()),
          r.command.data(), source_of(a).c_str(), dims[0], dims[1], dims[2],
          std::string(to_string(a.scheme)).c_str());
  if (r.show_interval)
    appendf(o, ", interval [%s, %s]", format_double(a.alpha).c_str(),
            format_double(a.beta).c_str());
  if (a.have_iso) appendf(o, ", iso %s", format_double(a.iso).c_str());
  appendf(o, "\n\n  %-10s %12s %8s\n", "case", "cells", "share");
  for (int c = 0; c < volume::kCaseCodes; ++c) {
    if (volume::case_code_name(c).empty() || s.cells_per_case[c] == 0) continue;
    appendf(o, "  %-10s %12llu %7.2f%%\n", volume::case_code_name(c).c_str(),
            ull(s.cells_per_case[c]),
            s.cells_met ? 100.0 * double(s.cells_per_case[c]) / double(s.cells_met) : 0.0);
  }
  appendf(o, "  %-10s %12llu %7.2f%%   (of %llu cells)\n\n", "met", ull(s.cells_met),
          s.cells ? 100.0 * double(s.cells_met) / double(s.cells) : 0.0, ull(s.cells));
  if (s.tets) appendf(o, "  tets       %12llu\n", ull(s.tets));
  if (s.triangles) appendf(o, "  triangles  %12llu\n", ull(s.triangles));
  appendf(o, "  vertices   %12llu\n", ull(s.vertices));
  if (s.pyramid_fixes) appendf(o, "  CTD pyramid fixes %5llu\n", ull(s.pyramid_fixes));
  if (s.std_forced_apex)
    appendf(o, "  STD cells built from a forced face's saddle %llu\n", ull(s.std_forced_apex));
  if (s.cells_no_surface)
    appendf(o, "  std i cells holding no boundary surface (6-fold) %llu\n",
            ull(s.cells_no_surface));
  if (s.std_unmatched)
    appendf(o, "  STD cells without a TPTD-matching candidate %llu\n", ull(s.std_unmatched));
  if (s.tptd_fallbacks)
    appendf(o, "  WARNING: %llu cells where TPTD failed, decomposed by the centre fallback\n",
            ull(s.tptd_fallbacks));
  appendf(o, "\n  time: read %.3f s, extract %.3f s (%u threads), merge %.3f s, write %.3f s\n",
          r.seconds_read, s.seconds_extract, s.threads, s.seconds_merge, r.seconds_write);
  const double t = s.seconds_extract + s.seconds_merge;
  if (t > 0 && s.tets) appendf(o, "  %.2f million tets/s\n", double(s.tets) / t / 1e6);
  if (r.stream.streamed)
    appendf(o, "  streamed: %llu slabs of %zu cell layers, %u rank%s\n", ull(r.stream.slabs),
            r.stream.slab_layers, r.stream.ranks, r.stream.ranks == 1 ? "" : "s");
  if (!a.output.empty()) appendf(o, "  wrote %s\n", a.output.c_str());
  return o;
}

}  // namespace

std::string format_stats(const StatsReport& r) {
  switch (r.args->stats) {
    case StatsFormat::table:
      return stats_table(r);
    case StatsFormat::json:
      return stats_json(r);
    case StatsFormat::none:
      break;
  }
  return "";
}

}  // namespace tptd::cli
