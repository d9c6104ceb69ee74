#include <algorithm>
#include <chrono>
#include <exception>
#include <iterator>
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

// Whether a run shrinks a failure with `outcome`, having shrunk `shrunk_total` failures and
// `shrunk_of_kind` of its shrink key.
bool shrinks(const RunOptions& o, int shrunk_total, int shrunk_of_kind, const Outcome& outcome) {
  return shrunk_total < o.max_shrink && shrunk_of_kind < 2 &&
         outcome.kind != cases::CheckKind::exception;
}

// The reproducer of a failure not in a corpus file (f.shrunk_cell set).
std::string unwritten_command(const Failure& f, std::uint64_t seed) {
  if (f.outcome.scheme == Scheme::tptd) {
    CorpusEntry e;
    e.scheme = Scheme::tptd;
    e.cell = f.shrunk_cell;
    return reproduce_command(e, "");
  }
  return "tptd fuzz --dist " + std::string(to_string(f.dist)) + " --seed " + std::to_string(seed) +
         " --start " + std::to_string(f.index) + " --cells 1";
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
                {g, std::string(to_string(d)) + " #" + std::to_string(index) + ": " +
                        cases::values_text(fc.cell) + ": " + out.disagreements.front()});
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
      const bool to_shrink = shrinks(o, shrunk_total, shrunk_per_kind[shrink_key], out);
      if (!to_shrink && long(s.listed.size()) >= o.max_listed) continue;
      Failure f;
      f.item = g;
      f.shrink_key = shrink_key;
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
      f.command = f.file.empty() || f.file[0] == '(' ? unwritten_command(f, o.seed)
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

bool same_campaign(const RunOptions& a, const RunOptions& b) {
  return a.dists == b.dists && a.schemes == b.schemes && a.seed == b.seed && a.start == b.start &&
         a.cells == b.cells && a.seconds == b.seconds && a.shards == b.shards &&
         a.max_shrink == b.max_shrink && a.max_listed == b.max_listed;
}

namespace {

template <class T>
std::vector<T> merge_by_item(const std::vector<T>& a, const std::vector<T>& b) {
  std::vector<T> out;
  out.reserve(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out),
             [](const T& x, const T& y) { return x.item < y.item; });
  return out;
}

}  // namespace

bool add(RunSummary& total, const RunSummary& part) {
  const RunOptions& o = total.options;
  total.cells += part.cells;
  total.last_item = std::max(total.last_item, part.last_item);
  total.seconds = std::max(total.seconds, part.seconds);
  total.shrink_seconds += part.shrink_seconds;
  for (const auto& [d, pc] : part.dists) {
    DistCounts& tc = total.dists[d];
    tc.cells += pc.cells;
    tc.seconds += pc.seconds;
    for (const auto& [sc, p] : pc.schemes) {
      SchemeCounts& t = tc.schemes[sc];
      t.checked += p.checked;
      t.certified += p.certified;
      t.failures += p.failures;
      t.disagreements += p.disagreements;
      t.disagreements_certified += p.disagreements_certified;
      t.skipped += p.skipped;
      t.seconds += p.seconds;
    }
    for (const auto& [k, n] : pc.failure_kinds) tc.failure_kinds[k] += n;
  }
  total.failures += part.failures;
  // One run's shrink and listing decisions, replayed on the failures in item order: every failure
  // one run shrinks or lists is listed by its shard (unless that shard ran out of shrink budget).
  std::vector<Failure> merged = merge_by_item(total.listed, part.listed);
  total.listed.clear();
  std::map<std::string, int> shrunk_per_kind;
  int shrunk_total = 0;
  for (auto& f : merged) {
    const bool to_shrink = shrinks(o, shrunk_total, shrunk_per_kind[f.shrink_key], f.outcome);
    if (!to_shrink && long(total.listed.size()) >= o.max_listed) continue;
    if (to_shrink) {
      ++shrunk_total;
      ++shrunk_per_kind[f.shrink_key];
    } else if (f.shrunk || !f.file.empty()) {
      f.shrunk = false;
      f.shrunk_cell = f.cell;
      f.shrunk_outcome = f.outcome;
      f.file.clear();
      f.new_file = false;
      f.command = unwritten_command(f, o.seed);
    }
    total.listed.push_back(std::move(f));
  }
  total.shrunk = shrunk_total;
  total.disagreement_examples =
      merge_by_item(total.disagreement_examples, part.disagreement_examples);
  if (total.disagreement_examples.size() > 20) total.disagreement_examples.resize(20);
  return part.options.max_shrink == 0 || part.shrunk < part.options.max_shrink;
}

RunSummary merge_shards(const std::vector<RunSummary>& shards, bool* listing_exact) {
  RunSummary total;
  bool exact = true;
  if (!shards.empty()) {
    total.options = shards.front().options;
    total.options.shard = 0;
    total.options.shards = 1;
    for (Dist d : total.options.dists)
      for (Scheme sc : total.options.schemes) total.dists[d].schemes[sc];
    for (const auto& s : shards) exact &= add(total, s);
  }
  if (listing_exact) *listing_exact = exact;
  return total;
}

}  // namespace tptd::fuzz
