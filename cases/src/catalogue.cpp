#include "tptd/cases/catalogue.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include "tptd/cases/cell_stream.h"
#include "tptd/cases/mc33.h"
#include "tptd/cases/symmetry.h"
#include "tptd/cases/text.h"
#include "tptd/example_cells.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"
#include "tptd/text/number.h"
#include "tptd/tptd.h"
#include "tptd/verify/certificate.h"

namespace tptd::cases {
namespace {

const std::vector<CatalogueCell>& all_cells() {
  static const std::vector<CatalogueCell> cells = [] {
    const std::vector<CatalogueCell> generated = {
#include "generated/catalogue_cells.inc"
    };
    const std::vector<CatalogueCell> regressions = {
#include "regressions.inc"
    };
    // Order: mc33 and tptd entries, regressions, then the kept failures.
    std::vector<CatalogueCell> all;
    auto proper = [](const CatalogueCell& c) {
      return std::strcmp(c.kind, "mc33") == 0 || std::strcmp(c.kind, "tptd") == 0 ||
             std::strcmp(c.kind, "std") == 0;
    };
    for (const auto& c : generated)
      if (proper(c)) all.push_back(c);
    all.insert(all.end(), regressions.begin(), regressions.end());
    for (const auto& c : generated)
      if (!proper(c)) all.push_back(c);
    return all;
  }();
  return cells;
}

size_t gap_begin() {
  const auto& c = all_cells();
  size_t n = 0;
  while (n < c.size() &&
         (std::strcmp(c[n].kind, "mc33") == 0 || std::strcmp(c[n].kind, "tptd") == 0 ||
          std::strcmp(c[n].kind, "regression") == 0 || std::strcmp(c[n].kind, "std") == 0))
    ++n;
  return n;
}

}  // namespace

std::span<const CatalogueCell> catalogue_cells() {
  return {all_cells().data(), gap_begin()};
}
std::span<const CatalogueCell> known_gap_cells() {
  const size_t b = gap_begin();
  return {all_cells().data() + b, all_cells().size() - b};
}

std::string tptd_variant(const Cell& cell, const verify::ExactAnalysis& a) {
  if (!a.degeneracies.empty()) return "";
  const CellSaddles s = cell_saddles(cell);
  if (s.face_count != a.face_count || s.body.count != a.body_count) return "";
  Decomposition d;
  try {
    decompose_tptd(cell, s, d);
  } catch (const ImpossibleCaseError&) {
    return "impossible s_f=" + std::to_string(s.face_count) +
           " s_b=" + std::to_string(s.body.count);
  }
  const auto& dec = d.decisions;
  const std::string fb = dec.fallback ? (dec.fallback_matches_reference ? " fallback (matches)"
                                                                        : " fallback (no match)")
                                      : "";
  switch (dec.tptd_case) {
    case TptdCase::i:
      return "i";
    case TptdCase::ii:
      return "ii s_f=" + std::to_string(s.face_count);
    case TptdCase::iii:
      return "iii s_f=" + std::to_string(s.face_count);
    case TptdCase::iv:
      return dec.fallback ? "iv" + fb : "iv diamond axis " + std::to_string(dec.diamond_axis);
    case TptdCase::v:
      if (s.body.count == 2) return "v s_b=2" + fb;
      return std::string("v s_b=1 ") +
             (s.body.has_partner ? (s.body.partner_is_big ? "partner big" : "partner small")
                                 : "no partner") +
             fb;
    default:
      return "impossible";
  }
}

std::string tptd_variant(const Cell& cell) {
  return tptd_variant(cell, verify::analyze_exact(cell, nullptr, {false, false, false}));
}

Mc33AtIsovalue mc33_at(const Cell& cell, double w, const verify::ExactAnalysis& a) {
  Mc33AtIsovalue r;
  (void)cell;
  r.interval = interval_containing(a, w);
  if (r.interval < 0) return r;
  const auto c = verify::mc33_topology(a);
  const auto m = verify::morse_topology(a);
  const auto& tc = c[r.interval];
  if (!tc.decided() || !m[r.interval].decided()) return r;
  r.topology = tc;
  r.confirmed = m[r.interval].same_as(tc);
  r.name = verify::mc33_configuration(a, r.interval, tc).name;
  return r;
}

Mc33AtIsovalue mc33_at(const Cell& cell, double w) {
  return mc33_at(cell, w, verify::analyze_exact(cell, nullptr, {false, false, false}));
}

bool Simplicity::operator<(const Simplicity& o) const {
  if (decimals != o.decimals) return decimals < o.decimals;
  if (distinct != o.distinct) return distinct < o.distinct;
  return magnitude < o.magnitude;
}

Simplicity simplicity(const Cell& cell) {
  Simplicity s;
  std::set<double> d;
  for (double v : cell.values) {
    s.decimals += decimals_of(v);
    s.magnitude += std::fabs(v);
    d.insert(v);
  }
  s.distinct = int(d.size());
  return s;
}

Cell shrink(const Cell& start, const std::function<bool(const Cell&)>& keep, int max_rounds) {
  Cell cur = start;
  for (int round = 0; round < max_rounds; ++round) {
    bool improved = false;
    const Simplicity sc = simplicity(cur);
    for (int i = 0; i < 8 && !improved; ++i) {
      std::vector<double> cand;
      for (int j = 0; j < 8; ++j)
        if (j != i) {
          cand.push_back(cur.values[j]);
          cand.push_back(-cur.values[j]);
        }
      for (int n = 1; n <= 9; ++n) {
        cand.push_back(n);
        cand.push_back(-n);
      }
      const double v = cur.values[i];
      for (int d = 0; d < decimals_of(v) && d < 6; ++d) {
        const double p = std::pow(10.0, d);
        for (double x : {std::round(v * p) / p, std::floor(v * p) / p, std::ceil(v * p) / p})
          cand.push_back(x);
      }
      for (double x : cand) {
        if (x == 0 || x == v) continue;
        Cell t = cur;
        t.values[i] = x;
        if (!(simplicity(t) < sc)) continue;
        if (keep(t)) {
          cur = t;
          improved = true;
          break;
        }
      }
    }
    if (!improved) break;
  }
  return cur;
}

namespace {

int case_of_name(const std::string& n) {
  return std::atoi(n.c_str());
}

}  // namespace

std::string tptd_failure(const Cell& cell) {
  const auto c = verify::certify(cell, Scheme::tptd);
  if (c.certified()) return "";
  if (!c.validity.ok()) return "invalid decomposition";
  if (!c.failing_rows().empty()) return "wrong topology";
  return "undecided";
}

SearchReport search_catalogue(std::uint64_t seed, long budget,
                              const std::function<void(const std::string&)>& progress) {
  SearchReport rep;
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  std::map<std::string, Cell> best_mc;
  std::map<std::string, Cell> unlisted;
  std::map<std::string, Cell> failing;  // "variant: failure" -> simplest cell
  const verify::AnalysisOptions ao{false, false, false};
  auto offer_failure = [&](const Cell& cell, const std::string& fk) {
    const std::string key = tptd_variant(cell) + ": " + fk;
    auto it = failing.find(key);
    if (it == failing.end() || simplicity(cell) < simplicity(it->second)) failing[key] = cell;
  };
  // MC33: sign pattern of each Lorensen case at isovalue 0, magnitudes 1..9, then 0.1..9.9. A
  // representative must be one on which TPTD certifies; cells where it does not are kept as
  // counterexamples / known gaps.
  for (int c = 1; c <= 14; ++c) {
    std::vector<std::string> want;
    for (const auto& n : verify::mc33_configuration_names())
      if (case_of_name(n) == c) want.push_back(n);
    const int mask = lorensen_representative(c);
    for (int digits = 0; digits <= 2; ++digits) {
      const int top = 9 * int(std::pow(10, digits));
      for (long t = 0; t < budget; ++t) {
        std::uint64_t s = splitmix64(seed ^ (std::uint64_t(c) << 40) ^
                                     (std::uint64_t(digits) << 56) ^ std::uint64_t(t));
        Cell cell;
        for (int k = 0; k < 8; ++k) {
          s = splitmix64(s);
          const double mag = double(1 + s % std::uint64_t(top)) / std::pow(10.0, digits);
          cell.values[k] = ((mask >> k) & 1) ? mag : -mag;
        }
        ++rep.cells_tried;
        const auto a = verify::analyze_exact(cell, nullptr, ao);
        if (!a.degeneracies.empty()) continue;
        const auto r = mc33_at(cell, 0, a);
        if (r.name.empty() || !r.confirmed) continue;
        if (r.name[0] == '?') {
          if (!unlisted.count(r.name)) unlisted[r.name] = cell;
          continue;
        }
        auto it = best_mc.find(r.name);
        if (it != best_mc.end() && !(simplicity(cell) < simplicity(it->second))) continue;
        const std::string fk = tptd_failure(cell);
        if (!fk.empty()) {
          offer_failure(cell, fk);
          continue;
        }
        best_mc[r.name] = cell;
      }
      bool all = true;
      for (const auto& n : want) all &= best_mc.count(n) > 0;
      say("case " + std::to_string(c) + ", " + std::to_string(digits) +
          " decimals: " + std::to_string(best_mc.size()) + " configurations so far");
      if (all) break;
    }
  }
  for (auto& [name, cell] : best_mc) {
    const std::string nm = name;
    Cell small = shrink(cell, [&](const Cell& t) {
      const auto a = verify::analyze_exact(t, nullptr, ao);
      if (!a.degeneracies.empty()) return false;
      const auto r = mc33_at(t, 0, a);
      return r.confirmed && r.name == nm && tptd_failure(t).empty();
    });
    rep.mc33.push_back({name, small});
  }
  for (auto& [name, cell] : unlisted) rep.unlisted.push_back(name + ": " + values_text(cell));
  say("mc33: " + std::to_string(rep.mc33.size()) + " configurations");
  // TPTD variants: integer cells in [-9, 9], then one and two decimals.
  std::map<std::string, Cell> best_t;
  auto offer = [&](const Cell& cell) {
    const std::string v = tptd_variant(cell);
    if (v.empty()) return;
    auto it = best_t.find(v);
    if (it != best_t.end() && !(simplicity(cell) < simplicity(it->second))) return;
    const std::string fk = tptd_failure(cell);
    const bool gap = v.find("no match") != std::string::npos;
    if (!fk.empty() && !gap) {
      offer_failure(cell, fk);
      return;
    }
    if (fk.empty() && gap) return;  // a "no match" fallback that happens to certify: not a gap cell
    best_t[v] = cell;
  };
  for (const auto& ex : example_cells()) offer(ex.cell);  // core's hand-built cells compete too
  for (int digits = 0; digits <= 2; ++digits) {
    const int top = 9 * int(std::pow(10, digits));
    for (long t = 0; t < 20 * budget; ++t) {
      std::uint64_t s = splitmix64(seed ^ 0x7470746400000000ull ^ (std::uint64_t(digits) << 56) ^
                                   std::uint64_t(t));
      Cell cell;
      for (int k = 0; k < 8; ++k) {
        s = splitmix64(s);
        cell.values[k] =
            (double(std::int64_t(s % std::uint64_t(2 * top + 1)) - top)) / std::pow(10.0, digits);
      }
      ++rep.cells_tried;
      offer(cell);
    }
    say("tptd, " + std::to_string(digits) + " decimals: " + std::to_string(best_t.size()) +
        " variants");
  }
  for (auto& [name, cell] : best_t) {
    const std::string nm = name;
    const bool gap = name.find("no match") != std::string::npos;
    Cell small = shrink(cell, [&](const Cell& t) {
      if (tptd_variant(t) != nm) return false;
      return tptd_failure(t).empty() != gap;
    });
    (gap ? rep.known_gaps : rep.tptd).push_back({name, small});
  }
  // STD cases at single isovalues: integer cells, every interval's exact isovalue (short dyadics).
  std::map<std::string, std::pair<Cell, double>> best_s;
  for (long t = 0; t < budget; ++t) {
    std::uint64_t s = splitmix64(seed ^ 0x7374640000000000ull ^ std::uint64_t(t));
    Cell cell;
    for (int k = 0; k < 8; ++k) {
      s = splitmix64(s);
      cell.values[k] = double(std::int64_t(s % 19) - 9);
    }
    const auto a = verify::analyze_exact(cell, nullptr, ao);
    if (!a.degeneracies.empty()) continue;
    const CellSaddles sad = cell_saddles(cell);
    for (int j = 1; j < a.level_count; ++j) {
      if (!a.isovalue_text[j].empty()) continue;
      const double w = a.isovalue[j];
      Decomposition d;
      StdResult r;
      try {
        r = decompose_std(cell, sad, w, d);
      } catch (const std::exception&) {
        continue;
      }
      static const char* names[] = {"", "i", "ii", "iii", "iv"};
      std::string label = std::string("std ") + names[int(r.std_case)];
      if (r.std_case == StdCase::iii)
        label += r.apex_body == 1   ? " big body saddle"
                 : r.apex_body == 0 ? " small body saddle"
                                    : " centre";
      if (!r.matched) label += " (unmatched)";
      auto it = best_s.find(label);
      const auto key = std::make_pair(simplicity(cell), decimals_of(w));
      if (it != best_s.end()) {
        const auto old =
            std::make_pair(simplicity(it->second.first), decimals_of(it->second.second));
        if (!(key.first < old.first) && !(!(old.first < key.first) && key.second < old.second))
          continue;
      }
      best_s[label] = {cell, w};
    }
  }
  for (auto& [label, cw] : best_s) rep.std_cells.push_back({label, cw.first, cw.second});
  for (auto& [key, cell] : failing) {
    const std::string k = key;
    if (k.find("no match") != std::string::npos) continue;  // the known gap, kept above
    Cell small = shrink(cell, [&](const Cell& t) {
      const auto a = verify::analyze_exact(t, nullptr, ao);
      if (!a.degeneracies.empty()) return false;
      const std::string fk = tptd_failure(t);
      return !fk.empty() && tptd_variant(t, a) + ": " + fk == k;
    });
    rep.counterexamples.push_back({key, small});
  }
  return rep;
}

namespace {

std::string id_of(const std::string& prefix, const std::string& label) {
  std::string s = prefix + "-";
  for (char ch : label) {
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.')
      s += ch;
    else if (s.back() != '-')
      s += '-';
  }
  while (s.back() == '-') s.pop_back();
  return s;
}

std::string cell_init(const Cell& c) {
  std::string s = "{{";
  for (int k = 0; k < 8; ++k) {
    if (k) s += ", ";
    s += text::format_double_fixed(c.values[k]);
  }
  return s + "}}";
}

}  // namespace

std::string catalogue_source(const SearchReport& r, std::uint64_t seed, long budget) {
  std::ostringstream os;
  os << "// Generated by `tptd cases search --seed " << seed << " --budget " << budget
     << " --write` (cases/src/catalogue.cpp). Do not edit.\n"
     << "// {id, kind, label, corner values, isovalue}\n";
  // MC33 in the conventional order.
  for (const auto& n : verify::mc33_configuration_names())
    for (const auto& f : r.mc33)
      if (f.label == n)
        os << "{\"" << id_of("mc33", n) << "\", \"mc33\", \"" << n << "\", " << cell_init(f.cell)
           << ", 0},\n";
  for (const auto& f : r.tptd)
    os << "{\"" << id_of("tptd", f.label) << "\", \"tptd\", \"" << f.label << "\", "
       << cell_init(f.cell) << ", 0},\n";
  for (const auto& f : r.std_cells)
    os << "{\"" << id_of("std", f.label) << "\", \"std\", \"" << f.label << "\", "
       << cell_init(f.cell) << ", " << text::format_double_fixed(f.isovalue) << "},\n";
  for (const auto& f : r.known_gaps)
    os << "{\"" << id_of("gap", f.label) << "\", \"known_gap\", \"" << f.label << "\", "
       << cell_init(f.cell) << ", 0},\n";
  for (const auto& f : r.counterexamples)
    os << "{\"" << id_of("counterexample", f.label) << "\", \"counterexample\", \"" << f.label
       << "\", " << cell_init(f.cell) << ", 0},\n";
  return os.str();
}

}  // namespace tptd::cases
