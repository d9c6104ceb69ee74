#include "tptd/cases/prove.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <iterator>
#include <utility>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_checks.h"
#include "tptd/cases/cell_stream.h"
#include "tptd/cases/ctd.h"
#include "tptd/verify/certificate.h"
#include "tptd/verify/topology.h"

namespace tptd::cases {

const std::vector<ProveScheme>& prove_schemes() {
  static const std::vector<ProveScheme> s = {
      {Scheme::tptd, 0, "tptd"},
      {Scheme::six_fold, 0, "6fold"},
      {Scheme::five_fold, 0, "5fold/0"},
      {Scheme::five_fold, 1, "5fold/1"},
  };
  return s;
}

bool ProveResult::must_pass(size_t s) const {
  return must_pass(prove_schemes()[s].name);
}

bool ProveResult::must_pass(const std::string& name) const {
  return std::find(options.must_pass.begin(), options.must_pass.end(), name) !=
         options.must_pass.end();
}

int ProveResult::exit_status() const {
  if (must_pass("ctd") &&
      (ctd_stats.failed_cells || ctd_stats.undecided_cells || ctd_block_stats.failed_cells))
    return 1;
  if (must_pass("std") && (std_stats.failed_cells || std_stats.undecided_cells)) return 1;
  const auto& sch = prove_schemes();
  for (size_t i = 0; i < sch.size() && i < schemes.size(); ++i)
    if (must_pass(i) && (schemes[i].failed_cells || schemes[i].undecided_cells)) return 1;
  return mc_disagreements ? 1 : 0;
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

const verify::AnalysisOptions kCellOnly{false, false, false};

bool fails(const verify::Certificate& c) {
  return !c.validity.ok() || !c.failing_rows().empty();
}

// The failures of the must-pass schemes: the one place that records them and spends the run's
// shrink budget (options.max_shrunk, in the order the failures are met).
class FailureLog {
 public:
  using StillFails = std::function<bool(const Cell&)>;
  FailureLog(const ProveOptions& o, ProveResult& r) : options_(o), result_(r) {}

  // A failure of `scheme` on `cell` from `source`, under the --require name `required`: recorded
  // when that scheme must pass, then shrunk while the budget lasts if `still_fails` is given.
  // Returns the record for the caller to complete, or nullptr when the scheme need not pass.
  ProveFailure* add(const std::string& required, std::string scheme, long item, std::string source,
                    const Cell& cell, bool with_variant, const StillFails& still_fails = {}) {
    if (!result_.must_pass(required)) return nullptr;
    ProveFailure f;
    f.item = item;
    f.shrinkable = bool(still_fails);
    f.source = std::move(source);
    f.scheme = std::move(scheme);
    f.cell = f.shrunk = cell;
    if (with_variant) f.variant = tptd_variant(cell);
    if (options_.shrink && f.shrinkable && shrunk_ < options_.max_shrunk) {
      ++shrunk_;
      f.shrunk = shrink(cell, still_fails);
    }
    result_.failures.push_back(std::move(f));
    return &result_.failures.back();
  }

 private:
  const ProveOptions& options_;
  ProveResult& result_;
  int shrunk_ = 0;
};

// One cell of the run: a catalogue entry (every interval checked) or a random cell (one seeded
// choice of intervals); g is its global item index.
struct Item {
  long g = 0;
  std::string source;
  Cell cell;
  bool catalogue = false;
};

// What the TPTD certificate says about the cell's intervals with an exact dyadic isovalue whose
// methods M and C agree: where the STD and CTD checks run.
struct TptdIntervals {
  std::vector<double> isovalue;
  std::vector<std::string> configuration;  // MC33 configuration of the interval
  std::vector<verify::Topology> topology;  // the certificate's trilinear topology
  std::vector<int> index;                  // the interval's index
  verify::ExactAnalysis analysis;          // the TPTD certificate's analysis
  size_t size() const { return isovalue.size(); }
};

// Tallies one scheme's certificate into its SchemeStats and the per-configuration counts.
void tally_certificate(const verify::Certificate& c, size_t s, const Item& item, ProveResult& res,
                       TptdIntervals& tptd, bool& any_undecided) {
  SchemeStats& st = res.schemes[s];
  ++st.cells;
  st.intervals += long(c.rows.size());
  if (!c.analysis.degeneracies.empty()) ++st.degenerate_cells;
  if (!c.validity.ok()) ++st.invalid_cells;
  for (const auto& r : c.rows) {
    if (!r.decided) {
      ++st.undecided_intervals;
      any_undecided = true;
      continue;
    }
    if (!r.match) ++st.failing_intervals;
    if (!r.mc33_agrees) {
      if (s == 0) {
        ++res.mc_disagreements;
        if (res.mc_disagreement_cells.size() < 20)
          res.mc_disagreement_cells.push_back({item.source, item.cell, item.g});
      }
      continue;
    }
    const std::string name = verify::mc33_configuration(c.analysis, r.index, r.trilinear).name;
    if (s == 0 && r.isovalue_text.empty()) {
      tptd.isovalue.push_back(r.isovalue);
      tptd.configuration.push_back(name);
      tptd.topology.push_back(r.trilinear);
      tptd.index.push_back(r.index);
    }
    ConfigStats& cs = res.configurations[name];
    if (cs.failing.empty()) cs.failing.assign(prove_schemes().size(), 0);
    if (s == 0) ++cs.intervals;
    if (!r.match) ++cs.failing[s];
  }
  if (s == 0) tptd.analysis = c.analysis;
}

// TPTD, 6-fold and both 5-folds: the oracle's certificate of every interval.
TptdIntervals certify_schemes(const Item& item, ProveResult& res, FailureLog& log) {
  const auto& sch = prove_schemes();
  TptdIntervals tptd;
  verify::CertifyOptions copt;
  for (size_t s = 0; s < sch.size(); ++s) {
    copt.five_fold_parity = sch[s].parity;
    const auto ts = Clock::now();
    const auto c = verify::certify(item.cell, sch[s].scheme, copt);
    res.schemes[s].seconds += since(ts);
    bool any_undecided = false;
    tally_certificate(c, s, item, res, tptd, any_undecided);
    const bool failed = fails(c);
    if (failed)
      ++res.schemes[s].failed_cells;
    else if (any_undecided)
      ++res.schemes[s].undecided_cells;
    if (!failed && !any_undecided) continue;
    const Scheme scheme = sch[s].scheme;
    FailureLog::StillFails still_fails;
    if (failed)
      still_fails = [scheme, copt](const Cell& t) {
        const auto ct = verify::certify(t, scheme, copt);
        return ct.analysis.degeneracies.empty() && fails(ct);
      };
    ProveFailure* f =
        log.add(sch[s].name, sch[s].name, item.g, item.source, item.cell, true, still_fails);
    if (!f) continue;
    f->known_gap =
        c.decomposition.decisions.fallback && !c.decomposition.decisions.fallback_matches_reference;
    for (const auto& r : c.rows)
      if (!r.decided || !r.match) f->rows.push_back(r);
    f->invalid = !c.validity.ok();
  }
  return tptd;
}

// CTD on pairs of intervals: every pair of a catalogue entry, one seeded pair of a random cell.
void check_ctd_pairs(const Item& item, const TptdIntervals& tptd, const ProveOptions& o,
                     ProveResult& res, FailureLog& log) {
  std::vector<std::pair<size_t, size_t>> pick;
  if (item.catalogue) {
    for (size_t j1 = 0; j1 < tptd.size(); ++j1)
      for (size_t j2 = j1 + 1; j2 < tptd.size(); ++j2) pick.push_back({j1, j2});
  } else {
    const std::uint64_t h = splitmix64(o.seed ^ 0x637464ull ^ std::uint64_t(item.g));
    size_t j1 = size_t(h % tptd.size()), j2 = size_t((h >> 32) % tptd.size());
    if (j1 == j2) j2 = (j1 + 1) % tptd.size();
    pick.push_back({std::min(j1, j2), std::max(j1, j2)});
  }
  for (const auto& pair : pick) {
    // Plain variables, not structured bindings: C++20 clang-14 cannot capture bindings in lambdas.
    const size_t j1 = pair.first, j2 = pair.second;
    const double a = tptd.isovalue[j1], b = tptd.isovalue[j2];
    const auto ts = Clock::now();
    const CheckResult check = ctd_check_at(item.cell, a, b, tptd.topology[j1], tptd.topology[j2]);
    res.ctd_stats.seconds += since(ts);
    ++res.ctd_stats.cells;
    ++res.ctd_stats.intervals;
    if (check.certified()) continue;
    ++res.ctd_stats.failed_cells;
    ProveFailure* f =
        log.add("ctd", "ctd", item.g, item.source, item.cell, true, [j1, j2](const Cell& t) {
          const auto an = verify::analyze_exact(t, nullptr, kCellOnly);
          if (!an.degeneracies.empty() || j2 > size_t(an.level_count) ||
              !an.isovalue_text[j1].empty() || !an.isovalue_text[j2].empty())
            return false;
          const auto m = verify::morse_topology(an);
          if (!m[j1].decided() || !m[j2].decided()) return false;
          return !ctd_check_at(t, an.isovalue[j1], an.isovalue[j2], m[j1], m[j2]).certified();
        });
    if (!f) continue;
    f->isovalues = {a, b};
    f->detail = check.detail;
  }
}

// STD at single isovalues: every interval of a catalogue entry, one seeded interval of a random
// cell.
void check_std_isovalues(const Item& item, const TptdIntervals& tptd, const ProveOptions& o,
                         ProveResult& res, FailureLog& log) {
  std::vector<size_t> pick;
  if (item.catalogue) {
    for (size_t j = 0; j < tptd.size(); ++j) pick.push_back(j);
  } else {
    pick.push_back(size_t(splitmix64(o.seed ^ 0x737464ull ^ std::uint64_t(item.g)) % tptd.size()));
  }
  for (size_t j : pick) {
    const auto ts = Clock::now();
    std::array<long, 2> faces{};
    const CheckResult check = std_check_at(item.cell, tptd.analysis, tptd.index[j], &faces);
    res.std_face_checks += faces[0];
    res.std_faces_ambiguous += faces[1];
    res.std_stats.seconds += since(ts);
    ++res.std_stats.cells;
    ++res.std_stats.intervals;
    auto& cs = res.std_configurations[tptd.configuration[j]];
    ++cs[0];
    if (check.certified()) continue;
    ++cs[1];
    if (check.kind == CheckKind::undecided)
      ++res.std_stats.undecided_cells;
    else
      ++res.std_stats.failed_cells;
    if (check.kind == CheckKind::invalid) ++res.std_stats.invalid_cells;
    // The shrunk cell keeps the failure at the same interval index (the levels move with the
    // values).
    ProveFailure* f =
        log.add("std", "std", item.g, item.source, item.cell, true, [j](const Cell& t) {
          const auto an = verify::analyze_exact(t, nullptr, kCellOnly);
          if (!an.degeneracies.empty() || j > size_t(an.level_count) ||
              !an.isovalue_text[j].empty())
            return false;
          return !std_check_at(t, an, int(j)).certified();
        });
    if (!f) continue;
    f->isovalues = {tptd.isovalue[j]};
    f->detail = check.detail;
  }
}

// The CTD catalogue's cells and 2-cell blocks (cases/src/generated/ctd_cells.inc), items
// first_g, first_g + 1, ...
void check_ctd_catalogue(long first_g, const ProveOptions& o, ProveResult& res, FailureLog& log) {
  const auto entries = ctd_entries();
  for (size_t e = 0; e < entries.size(); ++e) {
    if ((first_g + long(e)) % o.shards != o.shard) continue;
    ++res.items;
    const CtdEntry& en = entries[e];
    const bool block = std::string(en.kind) == "ctd_block";
    const auto ts = Clock::now();
    std::string problem;
    if (block) {
      problem = check_block(en.values, en.alpha, en.beta).problem;
      res.std_face_checks += 6;  // cell B's STD face rule (forced face) is checked by the oracle
    } else {
      problem = ctd_cell_check(ctd_entry_cell(en), en.alpha, en.beta).detail;
    }
    SchemeStats& st = block ? res.ctd_block_stats : res.ctd_stats;
    st.seconds += since(ts);
    ++st.cells;
    ++st.intervals;
    if (problem.empty()) continue;
    ++st.failed_cells;
    const Cell cell = block ? block_cell(en.values, 0) : ctd_entry_cell(en);
    ProveFailure* f =
        log.add("ctd", block ? "ctd block" : "ctd", first_g + long(e), en.id, cell, false);
    if (!f) continue;
    f->isovalues = {en.alpha, en.beta};
    f->detail = problem;
  }
}

// Random block i of the run: 12 samples, uniform in [-1, 1) (52-bit dyadics) for even i,
// integers in [-9, 9] for odd i; h continues the block's stream.
std::array<double, 12> random_block(std::uint64_t seed, long i, std::uint64_t& h) {
  h = splitmix64(seed ^ 0x626c6f636bull ^ std::uint64_t(i));
  std::array<double, 12> v;
  for (auto& x : v) {
    h = splitmix64(h);
    x = i % 2 ? double(std::int64_t(h % 19) - 9) : double(h >> 11) * 0x1p-52 - 1.0;
  }
  return v;
}

// Seeded random 2-cell CTD blocks, items first_g, first_g + 1, ...: thresholds two of cell A's
// exact isovalues strictly inside its value range, preferring pairs where cell B holds exactly
// one (an STD cell next to A's TPTD: where the pyramid fix can happen).
void check_random_blocks(long first_g, const ProveOptions& o, ProveResult& res, FailureLog& log) {
  for (long i = 0; i < o.random_blocks; ++i) {
    if ((first_g + i) % o.shards != o.shard) continue;
    ++res.items;
    std::uint64_t h;
    const std::array<double, 12> v = random_block(o.seed, i, h);
    const Cell a = block_cell(v, 0);
    const auto an = verify::analyze_exact(a, nullptr, kCellOnly);
    std::vector<int> inside;
    const auto [lo, hi] = std::minmax_element(a.values.begin(), a.values.end());
    for (int j = 0; j <= an.level_count; ++j)
      if (an.isovalue_text[j].empty() && an.isovalue[j] > *lo && an.isovalue[j] < *hi)
        inside.push_back(j);
    if (!an.degeneracies.empty() || inside.size() < 2) {
      ++res.ctd_random_blocks_skipped;
      continue;
    }
    const Cell bcell = block_cell(v, 1);
    auto holds = [&](double w) {
      bool below = false, above = false;
      for (double x : bcell.values) (x < w ? below : above) = true;
      return below && above;
    };
    std::vector<std::pair<int, int>> pairs, preferred;
    for (size_t p = 0; p < inside.size(); ++p)
      for (size_t q = p + 1; q < inside.size(); ++q) {
        pairs.push_back({inside[p], inside[q]});
        if (holds(an.isovalue[inside[p]]) != holds(an.isovalue[inside[q]]))
          preferred.push_back(pairs.back());
      }
    const auto& from = preferred.empty() ? pairs : preferred;
    h = splitmix64(h);
    const auto [k1, k2] = from[size_t(h % from.size())];
    const double alpha = an.isovalue[k1], beta = an.isovalue[k2];
    const auto ts = Clock::now();
    const BlockCheck b = check_block(v, alpha, beta);
    res.ctd_block_stats.seconds += since(ts);
    if (!b.applicable) {
      ++res.ctd_random_blocks_skipped;
      continue;
    }
    ++res.ctd_block_stats.cells;
    ++res.ctd_block_stats.intervals;
    res.ctd_random_block_fixes += b.pyramid_fixes;
    if (b.problem.empty()) continue;
    ++res.ctd_block_stats.failed_cells;
    ProveFailure* f =
        log.add("ctd", "ctd block", first_g + i, "random block #" + std::to_string(i), a, false);
    if (!f) continue;
    f->isovalues = {alpha, beta};
    f->block_values.assign(v.begin(), v.end());
    f->detail = b.problem;
  }
}

}  // namespace

ProveResult prove(const ProveOptions& o) {
  ProveResult res;
  res.options = o;
  res.schemes.resize(prove_schemes().size());
  FailureLog log(o, res);
  const auto t0 = Clock::now();
  std::vector<std::pair<std::string, Cell>> fixed;
  if (o.catalogue)
    for (const auto& e : catalogue_cells()) fixed.push_back({e.id, e.cell});
  if (o.known_gaps)
    for (const auto& e : known_gap_cells()) fixed.push_back({e.id, e.cell});
  const long total = long(fixed.size()) + o.random;
  for (long g = 0; g < total; ++g) {
    if (g % o.shards != o.shard) continue;
    ++res.items;
    Item item;
    item.g = g;
    item.catalogue = g < long(fixed.size());
    if (item.catalogue) {
      item.source = fixed[g].first;
      item.cell = fixed[g].second;
    } else {
      const long i = g - long(fixed.size());
      item.source = "random #" + std::to_string(i);
      item.cell = random_cell(o.seed, std::uint64_t(i));
    }
    const TptdIntervals tptd = certify_schemes(item, res, log);
    if (o.ctd && tptd.size() >= 2) check_ctd_pairs(item, tptd, o, res, log);
    if (o.std_single && tptd.size() >= 1) check_std_isovalues(item, tptd, o, res, log);
  }
  // The CTD catalogue entries after every other item, then the random blocks.
  if (o.catalogue && o.ctd) check_ctd_catalogue(total, o, res, log);
  if (o.ctd && o.random_blocks > 0)
    check_random_blocks(total + long(ctd_entries().size()), o, res, log);
  res.seconds = since(t0);
  return res;
}

bool same_campaign(const ProveOptions& a, const ProveOptions& b) {
  return a.random == b.random && a.seed == b.seed && a.shards == b.shards &&
         a.catalogue == b.catalogue && a.known_gaps == b.known_gaps && a.shrink == b.shrink &&
         a.max_shrunk == b.max_shrunk && a.must_pass == b.must_pass &&
         a.std_single == b.std_single && a.random_blocks == b.random_blocks && a.ctd == b.ctd;
}

namespace {

void add_stats(SchemeStats& t, const SchemeStats& p) {
  t.cells += p.cells;
  t.intervals += p.intervals;
  t.failed_cells += p.failed_cells;
  t.failing_intervals += p.failing_intervals;
  t.undecided_cells += p.undecided_cells;
  t.undecided_intervals += p.undecided_intervals;
  t.invalid_cells += p.invalid_cells;
  t.degenerate_cells += p.degenerate_cells;
  t.seconds += p.seconds;
}

// `a` and `b` each in item order (one shard's items are disjoint from another's): one list in
// item order, a record of a shard before any later item's.
template <class T>
std::vector<T> merge_by_item(const std::vector<T>& a, const std::vector<T>& b) {
  std::vector<T> out;
  out.reserve(a.size() + b.size());
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out),
             [](const T& x, const T& y) { return x.item < y.item; });
  return out;
}

}  // namespace

void add(ProveResult& total, const ProveResult& part) {
  total.items += part.items;
  if (total.schemes.size() < part.schemes.size()) total.schemes.resize(part.schemes.size());
  for (size_t s = 0; s < part.schemes.size(); ++s) add_stats(total.schemes[s], part.schemes[s]);
  for (const auto& [name, cs] : part.configurations) {
    ConfigStats& t = total.configurations[name];
    t.intervals += cs.intervals;
    if (t.failing.size() < cs.failing.size()) t.failing.resize(cs.failing.size());
    for (size_t s = 0; s < cs.failing.size(); ++s) t.failing[s] += cs.failing[s];
  }
  total.failures = merge_by_item(total.failures, part.failures);
  // One run shrinks the first max_shrunk shrinkable failures it meets; a shard the first ones
  // of its own, a superset of its share of the campaign's first ones.
  int shrunk = 0;
  for (auto& f : total.failures) {
    if (!f.shrinkable) continue;
    if (total.options.shrink && shrunk < total.options.max_shrunk)
      ++shrunk;
    else
      f.shrunk = f.cell;
  }
  add_stats(total.std_stats, part.std_stats);
  total.std_face_checks += part.std_face_checks;
  total.std_faces_ambiguous += part.std_faces_ambiguous;
  for (const auto& [name, v] : part.std_configurations) {
    auto& t = total.std_configurations[name];
    t[0] += v[0];
    t[1] += v[1];
  }
  add_stats(total.ctd_stats, part.ctd_stats);
  add_stats(total.ctd_block_stats, part.ctd_block_stats);
  total.ctd_random_block_fixes += part.ctd_random_block_fixes;
  total.ctd_random_blocks_skipped += part.ctd_random_blocks_skipped;
  total.mc_disagreements += part.mc_disagreements;
  total.mc_disagreement_cells =
      merge_by_item(total.mc_disagreement_cells, part.mc_disagreement_cells);
  if (total.mc_disagreement_cells.size() > 20) total.mc_disagreement_cells.resize(20);
  total.seconds = std::max(total.seconds, part.seconds);
}

ProveResult merge_shards(const std::vector<ProveResult>& shards) {
  ProveResult total;
  if (shards.empty()) return total;
  total.options = shards.front().options;
  total.options.shard = 0;
  total.options.shards = 1;
  total.schemes.resize(prove_schemes().size());
  for (const auto& s : shards) add(total, s);
  return total;
}

}  // namespace tptd::cases
