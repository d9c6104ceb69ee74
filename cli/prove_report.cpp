#include "prove_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_checks.h"
#include "tptd/cases/text.h"
#include "tptd/text/json_writer.h"
#include "tptd/text/number.h"
#include "tptd/verify/topology.h"

namespace tptd::cli {
namespace {

using cases::ProveFailure;
using cases::ProveResult;
using cases::SchemeStats;
using text::format_double_fixed;

// One line per finding of a failure: the certificate's failing rows, or what the STD / CTD check
// found where.
std::vector<std::string> lines_of(const ProveFailure& f) {
  std::vector<std::string> lines;
  if (f.scheme == "std") {
    lines.push_back("at isovalue " + format_double_fixed(f.isovalues.at(0)) + ": " + f.detail);
  } else if (f.scheme == "ctd" || f.scheme == "ctd block") {
    std::string block;
    for (double x : f.block_values) block += (block.empty() ? "" : " ") + format_double_fixed(x);
    lines.push_back((block.empty() ? "" : "block " + block + " ") + "V(" +
                    format_double_fixed(f.isovalues.at(0)) + ", " +
                    format_double_fixed(f.isovalues.at(1)) + "): " + f.detail);
  } else {
    for (const auto& r : f.rows)
      lines.push_back(cases::row_text(r) + (r.decided ? "" : " undecided: " + r.note));
    if (f.invalid) lines.push_back("invalid decomposition");
  }
  return lines;
}

std::string required_names(const cases::ProveOptions& o) {
  std::string names;
  for (const auto& n : o.must_pass) names += (names.empty() ? "" : ", ") + n;
  return names;
}

double rate(const SchemeStats& st) {
  return st.seconds > 0 ? st.cells / st.seconds : 0.0;
}

// Markdown table of the per-configuration failure rates, in MC33's order.
std::string configuration_markdown(const ProveResult& r) {
  std::ostringstream os;
  const auto& sch = cases::prove_schemes();
  os << "| configuration | intervals |";
  for (const auto& s : sch) os << " " << s.name << " |";
  os << "\n|---|---|";
  for (size_t s = 0; s < sch.size(); ++s) os << "---|";
  os << "\n";
  std::vector<std::string> names{"0"};
  for (const auto& m : verify::mc33_configuration_names()) names.push_back(m);
  for (const auto& [k, v] : r.configurations)
    if (std::find(names.begin(), names.end(), k) == names.end()) names.push_back(k);
  char buf[64];
  for (const auto& name : names) {
    auto it = r.configurations.find(name);
    if (it == r.configurations.end()) continue;
    const auto& cs = it->second;
    os << "| " << name << " | " << cs.intervals << " |";
    for (size_t s = 0; s < sch.size(); ++s) {
      std::snprintf(buf, sizeof buf, " %ld (%.2f%%) |", cs.failing[s],
                    cs.intervals ? 100.0 * cs.failing[s] / cs.intervals : 0.0);
      os << buf;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace

FailureLines prove_failure_lines(const ProveResult& r) {
  FailureLines lines;
  for (const auto& f : r.failures) lines.push_back(lines_of(f));
  return lines;
}

std::string prove_text(const ProveResult& r) {
  return prove_text(r, prove_failure_lines(r));
}
std::string prove_json(const ProveResult& r) {
  return prove_json(r, prove_failure_lines(r));
}
std::string prove_markdown(const ProveResult& r) {
  return prove_markdown(r, prove_failure_lines(r));
}

std::string prove_text(const ProveResult& r, const FailureLines& lines) {
  std::ostringstream os;
  const auto& sch = cases::prove_schemes();
  const auto& o = r.options;
  os << "tptd prove: " << r.items << " cells (" << (o.catalogue ? "catalogue + " : "")
     << (o.known_gaps ? "known gaps + " : "") << o.random << " random, seed " << o.seed
     << ", shard " << o.shard << "/" << o.shards << "), "
     << format_double_fixed(std::round(r.seconds * 100) / 100) << " s\n\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-8s %9s %10s %9s %10s %10s %9s %11s %10s\n", "scheme", "cells",
                "intervals", "failures", "fail-int", "undecided", "invalid", "degenerate",
                "cells/s");
  os << buf;
  for (size_t s = 0; s < sch.size(); ++s) {
    const auto& st = r.schemes[s];
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10ld %9ld %11ld %10.0f\n",
                  sch[s].name, st.cells, st.intervals, st.failed_cells, st.failing_intervals,
                  st.undecided_cells, st.invalid_cells, st.degenerate_cells, rate(st));
    os << buf;
  }
  if (o.std_single) {
    const auto& st = r.std_stats;
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10ld %9ld %11s %10.0f\n", "std",
                  st.cells, st.intervals, st.failed_cells, st.failed_cells, st.undecided_cells,
                  st.invalid_cells, "-", rate(st));
    os << buf
       << "  (std: one (cell, isovalue) pair per row: every interval of a catalogue entry, one "
          "seeded interval\n"
          "   per random cell; exact positivity, exact volume 1, topology at the isovalue and "
          "the oracle's\n"
          "   STD face rule: "
       << r.std_face_checks << " faces checked, " << r.std_faces_ambiguous
       << " of them ambiguous at w and split)\n";
  }
  if (o.ctd) {
    const auto& st = r.ctd_stats;
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10ld %9s %11s %10.0f\n", "ctd",
                  st.cells, st.intervals, st.failed_cells, st.failed_cells, st.undecided_cells, "-",
                  "-", rate(st));
    os << buf
       << "  (ctd: one (cell, a, b) triple per row: every pair of intervals of a catalogue "
          "entry, one seeded\n"
          "   pair per random cell; the interval-volume tets CTD + Nielson-Sung produce, by "
          "their own Z/2\n"
          "   homology, against the trilinear V(a, b))\n";
    const auto& bs = r.ctd_block_stats;
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10s %9s %11s %10.0f\n", "ctdblock",
                  bs.cells, bs.intervals, bs.failed_cells, bs.failed_cells, "-", "-", "-",
                  rate(bs));
    os << buf << "  (ctdblock: the catalogue's 2-cell TPTD/STD blocks";
    if (o.random_blocks)
      os << " and " << o.random_blocks - r.ctd_random_blocks_skipped << " of " << o.random_blocks
         << " random blocks (the others: degenerate or a threshold at a critical value of B; "
         << r.ctd_random_block_fixes << " pyramid fixes)";
    os << ":\n   conformity, per-cell homology, oracle certificates of both cells, the block's "
          "Betti\n"
          "   numbers against the trilinear block's (Mayer-Vietoris over the shared face))\n";
  }
  os << "\nfailing intervals per MC33 configuration of the interval (failing / intervals):\n";
  std::snprintf(buf, sizeof buf, "  %-40s %10s", "configuration", "intervals");
  os << buf;
  for (const auto& s : sch) {
    std::snprintf(buf, sizeof buf, " %16s", s.name);
    os << buf;
  }
  os << "\n";
  for (const auto& [name, cs] : r.configurations) {
    std::snprintf(buf, sizeof buf, "  %-40s %10ld", name.c_str(), cs.intervals);
    os << buf;
    for (size_t s = 0; s < sch.size(); ++s) {
      const double pct = cs.intervals ? 100.0 * cs.failing[s] / cs.intervals : 0;
      std::snprintf(buf, sizeof buf, " %8ld %6.2f%%", cs.failing[s], pct);
      os << buf;
    }
    os << "\n";
  }
  if (o.std_single) {
    os << "\nSTD per configuration (failing / sampled isovalues):";
    int col = 0;
    for (const auto& [name, v] : r.std_configurations) {
      if (col++ % 4 == 0) os << "\n ";
      std::snprintf(buf, sizeof buf, " %-8s %6ld/%-8ld", name.c_str(), v[1], v[0]);
      os << buf;
    }
    os << "\n";
  }
  long gaps = 0;
  for (const auto& f : r.failures) gaps += f.known_gap;
  const std::string names = required_names(o);
  os << "\nfailures of " << names << ": " << r.failures.size() << " (" << gaps << " known gap, "
     << r.failures.size() - gaps << " new)\n";
  for (size_t k = 0; k < r.failures.size(); ++k) {
    const auto& f = r.failures[k];
    os << "  " << (f.known_gap ? "KNOWN GAP " : "NEW FAILURE ") << f.scheme << " " << f.source
       << " [" << f.variant << "]: " << cases::values_text(f.cell) << "\n";
    if (!(f.shrunk.values == f.cell.values))
      os << "    shrunk to: " << cases::values_text(f.shrunk) << "\n";
    for (const auto& line : lines.at(k)) os << "    interval " << line << "\n";
  }
  if (r.mc_disagreements) {
    os << "method M / method C disagreements: " << r.mc_disagreements << "\n";
    for (const auto& c : r.mc_disagreement_cells)
      os << "  " << c.source << ": " << cases::values_text(c.cell) << "\n";
  }
  if (!o.known_gaps && !cases::known_gap_cells().empty())
    os << "kept failures not run: " << cases::known_gap_cells().size()
       << " catalogue cells on which TPTD is known to fail (tptd prove --known-gaps)\n";
  os << (r.exit_status() ? "NOT PROVEN" : "PROVEN: " + names + " certified on every cell") << "\n";
  return os.str();
}

namespace {

void tally_json(text::JsonWriter& j, const cases::ReferenceTally& t) {
  j.key("comparisons").value(static_cast<long long>(t.comparisons));
  j.key("agreements").value(static_cast<long long>(t.agreements));
  j.key("disagreements").value(static_cast<long long>(t.disagreements));
  j.key("discarded").value(static_cast<long long>(t.discarded));
  j.key("not_representable").value(static_cast<long long>(t.not_representable));
  j.key("critical").value(static_cast<long long>(t.critical));
  j.key("undecided").value(static_cast<long long>(t.undecided));
}

void random_grids_json(text::JsonWriter& j, const fuzz::RandomGridsValidation& v) {
  j.key("random_grids").begin_object();
  j.key("grids").value(static_cast<long long>(v.grids));
  j.key("seed").value(static_cast<long long>(v.seed));
  j.key("seconds").value(v.seconds);
  tally_json(j, v.total);
  j.key("distributions").begin_object();
  for (const auto& d : v.per_distribution) {
    j.key(fuzz::to_string(d.first)).begin_object();
    tally_json(j, d.second);
    j.end_object();
  }
  j.end_object().key("failures").begin_array();
  for (const auto& f : v.total.failures) j.value(f);
  j.end_array().end_object();
}

std::string prove_json(const ProveResult& r, const FailureLines& lines,
                       const fuzz::RandomGridsValidation* grids) {
  const auto& sch = cases::prove_schemes();
  const auto& o = r.options;
  text::JsonWriter j;
  j.begin_object()
      .key("random")
      .value(static_cast<long long>(o.random))
      .key("seed")
      .value(static_cast<long long>(o.seed))
      .key("shard")
      .value(o.shard)
      .key("shards")
      .value(o.shards)
      .key("catalogue")
      .value(o.catalogue)
      .key("known_gaps")
      .value(o.known_gaps)
      .key("random_blocks")
      .value(static_cast<long long>(o.random_blocks))
      .key("std")
      .value(o.std_single)
      .key("ctd")
      .value(o.ctd)
      .key("shrink")
      .value(o.shrink)
      .key("max_shrunk")
      .value(o.max_shrunk)
      .key("require")
      .begin_array();
  for (const auto& n : o.must_pass) j.value(n);
  j.end_array()
      .key("cells")
      .value(static_cast<long long>(r.items))
      .key("seconds")
      .value(r.seconds)
      .key("schemes")
      .begin_array();
  // The columns of one scheme; std, ctd and ctd blocks count cells, not intervals, and have no
  // per-interval undecided or degenerate counts.
  auto scheme = [&j](const char* name, const SchemeStats& st, long failing_intervals,
                     long undecided, long undecided_intervals, long invalid, long degenerate) {
    j.begin_object()
        .key("scheme")
        .value(name)
        .key("cells")
        .value(static_cast<long long>(st.cells))
        .key("intervals")
        .value(static_cast<long long>(st.intervals))
        .key("failures")
        .value(static_cast<long long>(st.failed_cells))
        .key("failing_intervals")
        .value(static_cast<long long>(failing_intervals))
        .key("undecided")
        .value(static_cast<long long>(undecided))
        .key("undecided_intervals")
        .value(static_cast<long long>(undecided_intervals))
        .key("invalid")
        .value(static_cast<long long>(invalid))
        .key("degenerate")
        .value(static_cast<long long>(degenerate));
  };
  for (size_t s = 0; s < sch.size(); ++s) {
    const auto& st = r.schemes[s];
    scheme(sch[s].name, st, st.failing_intervals, st.undecided_cells, st.undecided_intervals,
           st.invalid_cells, st.degenerate_cells);
    j.key("seconds").value(st.seconds).end_object();
  }
  const auto& ss = r.std_stats;
  scheme("std", ss, ss.failed_cells, ss.undecided_cells, ss.undecided_cells, ss.invalid_cells, 0);
  j.key("face_checks")
      .value(static_cast<long long>(r.std_face_checks))
      .key("faces_ambiguous")
      .value(static_cast<long long>(r.std_faces_ambiguous))
      .key("seconds")
      .value(ss.seconds)
      .end_object();
  scheme("ctd", r.ctd_stats, r.ctd_stats.failed_cells, 0, 0, 0, 0);
  j.key("seconds").value(r.ctd_stats.seconds).end_object();
  scheme("ctd_block", r.ctd_block_stats, r.ctd_block_stats.failed_cells, 0, 0, 0, 0);
  j.key("seconds").value(r.ctd_block_stats.seconds).end_object();
  j.end_array().key("std_configurations").begin_object();
  for (const auto& [name, v] : r.std_configurations)
    j.key(name)
        .begin_object()
        .key("sampled")
        .value(static_cast<long long>(v[0]))
        .key("failing")
        .value(static_cast<long long>(v[1]))
        .end_object();
  j.end_object().key("configurations").begin_object();
  for (const auto& [name, cs] : r.configurations) {
    j.key(name).begin_object().key("intervals").value(static_cast<long long>(cs.intervals));
    j.key("failing").begin_object();
    for (size_t s = 0; s < sch.size(); ++s)
      j.key(sch[s].name).value(static_cast<long long>(cs.failing[s]));
    j.end_object().end_object();
  }
  j.end_object()
      .key("random_block_fixes")
      .value(static_cast<long long>(r.ctd_random_block_fixes))
      .key("random_blocks_skipped")
      .value(static_cast<long long>(r.ctd_random_blocks_skipped))
      .key("failures")
      .begin_array();
  for (size_t k = 0; k < r.failures.size(); ++k) {
    const auto& f = r.failures[k];
    j.begin_object()
        .key("item")
        .value(static_cast<long long>(f.item))
        .key("shrinkable")
        .value(f.shrinkable)
        .key("source")
        .value(f.source)
        .key("scheme")
        .value(f.scheme)
        .key("variant")
        .value(f.variant)
        .key("known_gap")
        .value(f.known_gap)
        .key("values")
        .begin_array();
    for (double v : f.cell.values) j.value(v);
    j.end_array().key("shrunk").begin_array();
    for (double v : f.shrunk.values) j.value(v);
    j.end_array().key("intervals").begin_array();
    for (const auto& line : lines.at(k)) j.value(line);
    j.end_array().end_object();
  }
  j.end_array()
      .key("mc_disagreements")
      .value(static_cast<long long>(r.mc_disagreements))
      .key("mc_disagreement_cells")
      .begin_array();
  for (const auto& c : r.mc_disagreement_cells) {
    j.begin_object()
        .key("item")
        .value(static_cast<long long>(c.item))
        .key("source")
        .value(c.source)
        .key("values")
        .begin_array();
    for (double v : c.cell.values) j.value(v);
    j.end_array().end_object();
  }
  j.end_array();
  if (grids) random_grids_json(j, *grids);
  j.key("exit_status").value(grids ? random_grids_exit_status(r, *grids) : r.exit_status());
  j.end_object();
  return j.str() + "\n";
}

}  // namespace

std::string prove_markdown(const ProveResult& r, const FailureLines& failure_lines) {
  std::ostringstream os;
  const auto& sch = cases::prove_schemes();
  const auto& o = r.options;
  os << "`tptd prove --random " << o.random << " --seed " << o.seed
     << (o.random_blocks ? " --random-blocks " + std::to_string(o.random_blocks) : "")
     << (o.shards > 1 ? " --shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) : "")
     << "`: " << r.items << " cells (" << (o.catalogue ? "the catalogue and " : "") << o.random
     << " random cells), " << format_double_fixed(std::round(r.seconds)) << " s.\n\n"
     << "| scheme | cells | intervals | failing cells | failing intervals | undecided | invalid | "
        "degenerate | cells/s |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  char buf[64];
  for (size_t s = 0; s < sch.size(); ++s) {
    const auto& st = r.schemes[s];
    std::snprintf(buf, sizeof buf, "%.0f", rate(st));
    os << "| " << sch[s].name << " | " << st.cells << " | " << st.intervals << " | "
       << st.failed_cells << " | " << st.failing_intervals << " | " << st.undecided_cells << " | "
       << st.invalid_cells << " | " << st.degenerate_cells << " | " << buf << " |\n";
  }
  if (o.std_single) {
    const auto& st = r.std_stats;
    std::snprintf(buf, sizeof buf, "%.0f", rate(st));
    os << "| std (single isovalues) | " << st.cells << " | " << st.intervals << " | "
       << st.failed_cells << " | " << st.failed_cells << " | " << st.undecided_cells << " | "
       << st.invalid_cells << " | - | " << buf << " |\n";
    if (o.ctd) {
      const auto& ct = r.ctd_stats;
      std::snprintf(buf, sizeof buf, "%.0f", rate(ct));
      os << "| ctd (interval volumes) | " << ct.cells << " | " << ct.intervals << " | "
         << ct.failed_cells << " | " << ct.failed_cells << " | 0 | - | - | " << buf << " |\n";
      const auto& bs = r.ctd_block_stats;
      std::snprintf(buf, sizeof buf, "%.0f", rate(bs));
      os << "| ctd blocks (2 cells) | " << bs.cells << " | " << bs.intervals << " | "
         << bs.failed_cells << " | " << bs.failed_cells << " | - | - | - | " << buf << " |\n";
    }
    os << "\nCTD: every pair of intervals (a, b) of a catalogue entry, one seeded pair per random "
          "cell and the\n"
          "CTD catalogue's one-cell entries at their (alpha, beta); the interval-volume tets of "
          "V(a, b) that\n"
          "CTD + Nielson-Sung produce on the cell (a one-cell volume), by their own Z/2 "
          "simplicial homology,\n"
          "against the trilinear V(a, b). CTD blocks: the catalogue's 2-cell TPTD/STD blocks "
          "(docs/cases.md)";
    if (o.random_blocks)
      os << " and " << o.random_blocks - r.ctd_random_blocks_skipped << " of " << o.random_blocks
         << " random blocks (the others: a degenerate cell or a\nthreshold at a critical value "
            "of cell B; "
         << r.ctd_random_block_fixes << " pyramid fixes in the checked ones)";
    os << ".\n";
    os << "\nSTD is certified at single isovalues (every interval of a catalogue entry, one "
          "seeded interval\n"
          "per random cell): exact positivity of its tets, exact volume 1, the topology at the "
          "isovalue and\n"
          "the oracle's own STD face rule (every face split at its saddle exactly when ambiguous "
          "at w, else\n"
          "along the Kuhn diagonal; "
       << r.std_face_checks << " faces checked, " << r.std_faces_ambiguous
       << " ambiguous). Per configuration (failing / sampled):";
    for (const auto& [name, v] : r.std_configurations)
      os << " " << name << ": " << v[1] << "/" << v[0] << ";";
    os << "\n";
  }
  os << "\nFailing intervals per MC33 configuration of the interval (method C at the interval's "
        "exact\n"
        "isovalue), failing / intervals:\n\n"
     << configuration_markdown(r);
  os << "\nFailures of the required schemes (" << required_names(o) << "): " << r.failures.size()
     << (r.failures.size() > 25 ? " (the first 25 listed)" : "") << "\n\n";
  for (size_t i = 0; i < r.failures.size() && i < 25; ++i) {
    const auto& f = r.failures[i];
    const auto& lines = failure_lines.at(i);
    os << "- " << f.scheme << (f.known_gap ? ", known gap, " : ", ") << f.source << " ["
       << f.variant << "]: `" << cases::values_text(f.cell) << "`"
       << (f.shrunk.values == f.cell.values ? ""
                                            : " shrunk to `" + cases::values_text(f.shrunk) + "`")
       << (lines.empty() ? "" : "; " + lines[0]) << "\n";
  }
  return os.str();
}

std::string prove_json(const ProveResult& r, const FailureLines& lines) {
  return prove_json(r, lines, nullptr);
}

std::string prove_json(const ProveResult& r, const fuzz::RandomGridsValidation& grids) {
  return prove_json(r, prove_failure_lines(r), &grids);
}

int random_grids_exit_status(const ProveResult& r, const fuzz::RandomGridsValidation& v) {
  return std::max(r.exit_status(), v.passed() ? 0 : 1);
}

std::string random_grids_table(const fuzz::RandomGridsValidation& v, bool markdown) {
  std::ostringstream os;
  os << "\n"
     << (markdown ? "Validation" : "validation")
     << " of the exact global topology against the brute-force reference: " << v.grids
     << " random grids, seed " << v.seed << ", "
     << format_double_fixed(std::round(v.seconds * 100) / 100) << " s\n\n";
  const char* names[] = {"distribution", "comparisons", "agree",    "disagree",
                         "discarded",    "not-repr",    "critical", "undecided"};
  char buf[256];
  auto row = [&](const std::string& name, const cases::ReferenceTally& t) {
    if (markdown) {
      os << "| " << name << " | " << t.comparisons << " | " << t.agreements << " | "
         << t.disagreements << " | " << t.discarded << " | " << t.not_representable << " | "
         << t.critical << " | " << t.undecided << " |\n";
      return;
    }
    std::snprintf(buf, sizeof buf, "%-12s %11ld %9ld %9ld %9ld %9ld %9ld %9ld\n", name.c_str(),
                  t.comparisons, t.agreements, t.disagreements, t.discarded, t.not_representable,
                  t.critical, t.undecided);
    os << buf;
  };
  if (markdown) {
    os << "|";
    for (const char* n : names) os << " " << n << " |";
    os << "\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
  } else {
    std::snprintf(buf, sizeof buf, "%-12s %11s %9s %9s %9s %9s %9s %9s\n", names[0], names[1],
                  names[2], names[3], names[4], names[5], names[6], names[7]);
    os << buf;
  }
  for (const auto& d : v.per_distribution) row(std::string(fuzz::to_string(d.first)), d.second);
  row("all", v.total);
  os << (markdown ? "\n" : "")
     << "  (one isovalue and one interval per grid; discarded: the reference did not converge;\n"
        "   critical: the method named the isovalue critical, compared at its regular "
        "neighbour)\n";
  for (size_t i = 0; i < v.total.failures.size() && i < 25; ++i)
    os << (markdown ? "- " : "  ") << v.total.failures[i] << "\n";
  os << (v.passed() ? "VALIDATED: " : "NOT VALIDATED: ") << v.total.comparisons << " comparisons, "
     << v.total.disagreements << " disagreements, " << v.total.undecided << " undecided\n";
  return os.str();
}

}  // namespace tptd::cli
