#include <chrono>
#include <exception>
#include <map>

#include "tptd/cases/text.h"
#include "tptd/fuzz/corpus.h"
#include "tptd/fuzz/run.h"

namespace tptd::fuzz {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Seeded interval choices for std (one interval) and ctd (two), among the checkable ones.
bool pick_std(const std::vector<int>& js, std::uint64_t h, int* j) {
  if (js.empty()) return false;
  *j = js[size_t(h % js.size())];
  return true;
}

bool pick_ctd(const std::vector<int>& js, std::uint64_t h, int* j1, int* j2) {
  if (js.size() < 2) return false;
  size_t a = size_t(h % js.size()), b = size_t((h >> 32) % js.size());
  if (a == b) b = (a + 1) % js.size();
  *j1 = js[std::min(a, b)];
  *j2 = js[std::max(a, b)];
  return true;
}

}  // namespace

RunSummary run(const RunOptions& o) {
  RunSummary s;
  s.options = o;
  s.options.progress = nullptr;
  for (Dist d : o.dists)
    for (Scheme sc : o.schemes) s.dists[d].schemes[sc];
  const long D = long(o.dists.size());
  const auto t0 = Clock::now();
  std::map<std::string, int> shrunk_per_kind;  // "dist scheme kind" -> failures shrunk
  int shrunk_total = 0;
  for (long g = o.start;; ++g) {
    if (o.cells >= 0 && g >= o.start + o.cells) break;
    if (o.seconds >= 0 && since(t0) >= o.seconds) break;
    const Dist d = o.dists[size_t(g % D)];
    const std::uint64_t index = std::uint64_t(g / D);
    if (long(index % std::uint64_t(o.shards)) != o.shard) continue;
    const auto tc = Clock::now();
    const FuzzCell fc = fuzz_cell(d, o.seed, index);
    DistCounts& dc = s.dists[d];
    ++dc.cells;
    ++s.cells;
    s.last_item = g;
    std::vector<int> js;
    bool have_js = false;
    double shrink_in_cell = 0;  // kept out of the rates
    for (Scheme sc : o.schemes) {
      const auto ts = Clock::now();
      SchemeCounts& cnt = dc.schemes[sc];
      Outcome out;
      bool ran = true;
      if (sc == Scheme::tptd) {
        out = check_tptd(fc.cell);
      } else {
        if (!have_js) {
          js = checkable_intervals(fc.cell);
          have_js = true;
        }
        int j1 = 0, j2 = 0;
        if (sc == Scheme::std_single) {
          ran = pick_std(js, cell_key(d, o.seed, index, 0x737464), &j1);
          if (ran) out = check_std(fc.cell, j1);
        } else {
          ran = pick_ctd(js, cell_key(d, o.seed, index, 0x637464), &j1, &j2);
          if (ran) out = check_ctd(fc.cell, j1, j2);
        }
      }
      if (!ran) {
        ++cnt.skipped;
        cnt.seconds += since(ts);
        continue;
      }
      ++cnt.checked;
      if (!out.disagreements.empty()) {
        ++cnt.disagreements;
        if (!out.failed()) {
          ++cnt.disagreements_certified;
          if (s.disagreement_examples.size() < 20)
            s.disagreement_examples.push_back(
                std::string(to_string(d)) + " #" + std::to_string(index) + ": " +
                cases::values_text(fc.cell) + ": " + out.disagreements.front());
        }
      }
      if (!out.failed()) {
        ++cnt.certified;
        cnt.seconds += since(ts);
        continue;
      }
      ++cnt.failures;
      ++s.failures;
      ++dc.failure_kinds[{sc, out.kind}];
      cnt.seconds += since(ts);
      // Shrinking is bounded: per run, and to two per (distribution, scheme, kind, ...) so that one
      // frequent failure does not eat the budget of the others. Failures to shrink are always
      // listed; the others while the list has room.
      // For tptd the key also holds the exact case and what the first decision disagreement is
      // about ("case (ii)", "body saddles", ...), so that different findings get shrunk.
      std::string shrink_key = std::string(to_string(d)) + " " + std::string(to_string(sc)) + " " +
                               std::string(cases::to_string(out.kind));
      if (sc == Scheme::tptd) {
        shrink_key += " " + out.exact_case;
        if (!out.disagreements.empty())
          shrink_key +=
              " " + out.disagreements.front().substr(0, out.disagreements.front().find(':'));
      }
      const bool to_shrink = shrunk_total < o.max_shrink && shrunk_per_kind[shrink_key] < 2 &&
                             out.kind != cases::CheckKind::exception;
      if (!to_shrink && long(s.listed.size()) >= o.max_listed) continue;
      Failure f;
      f.dist = d;
      f.index = index;
      f.variant = fc.variant;
      f.cell = fc.cell;
      f.outcome = out;
      f.shrunk_cell = fc.cell;
      f.shrunk_outcome = out;
      if (to_shrink) {
        ++shrunk_total;
        ++shrunk_per_kind[shrink_key];
        const auto t_shrink = Clock::now();
        try {
          f.shrunk_cell = shrink_failure(fc.cell, out, &f.shrunk_outcome);
          f.shrunk = true;
        } catch (const std::exception&) {
          f.shrunk_cell = fc.cell;
          f.shrunk_outcome = out;
        }
        const double ds = since(t_shrink);
        s.shrink_seconds += ds;
        shrink_in_cell += ds;
      }
      CorpusEntry e;
      e.scheme = sc;
      e.cell = f.shrunk_cell;
      e.intervals = f.shrunk_outcome.intervals;
      e.isovalues = f.shrunk_outcome.isovalues;
      e.kind = f.shrunk_outcome.kind;
      e.status = "open";
      e.from = std::string(to_string(d)) + " seed " + std::to_string(o.seed) + " index " +
               std::to_string(index);
      if (!(f.shrunk_cell.values == fc.cell.values)) e.original = fc.cell;
      e.note = fc.variant + (f.shrunk ? "" : " (not shrunk)") + "; " +
               f.shrunk_outcome.detail.substr(0, 300);
      if (!f.shrunk_outcome.disagreements.empty())
        e.note += "; decisions: " + f.shrunk_outcome.disagreements.front();
      // Only shrunk failures go to the corpus (the others are listed with their reproducer).
      if (!o.corpus_dir.empty() && f.shrunk) {
        try {
          f.file = write_entry(o.corpus_dir, e, &f.new_file);
        } catch (const std::exception& ex) {
          f.file = std::string("(not written: ") + ex.what() + ")";
        }
      }
      f.command =
          f.file.empty() || f.file[0] == '('
              ? (sc == Scheme::tptd ? reproduce_command(e, "")
                                    : "tptd fuzz --dist " + std::string(to_string(d)) + " --seed " +
                                          std::to_string(o.seed) + " --start " +
                                          std::to_string(index) + " --cells 1")
              : reproduce_command(e, f.file);
      s.listed.push_back(std::move(f));
    }
    dc.seconds += since(tc) - shrink_in_cell;
    if (o.progress) o.progress(s, since(t0));
  }
  s.seconds = since(t0);
  s.shrunk = shrunk_total;
  return s;
}

}  // namespace tptd::fuzz
