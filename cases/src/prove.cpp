#include "tptd/cases/prove.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/ctd.h"
#include "tptd/cases/mc33.h"
#include "tptd/cases/text.h"
#include "tptd/cases/homology.h"
#include "tptd/std_single.h"
#include "tptd/volume/volume_mesh.h"
#include "tptd/verify/certificate.h"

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
  return std::find(options.must_pass.begin(), options.must_pass.end(), prove_schemes()[s].name) !=
         options.must_pass.end();
}

bool ProveResult::must_pass(const std::string& name) const {
  return std::find(options.must_pass.begin(), options.must_pass.end(), name) != options.must_pass.end();
}

int ProveResult::exit_status() const {
  if (must_pass("ctd") && (ctd_stats.failed_cells || ctd_stats.undecided_cells || ctd_block_stats.failed_cells)) return 1;
  if (must_pass("std") && (std_stats.failed_cells || std_stats.undecided_cells)) return 1;
  const auto& sch = prove_schemes();
  for (size_t i = 0; i < sch.size() && i < schemes.size(); ++i)
    if (must_pass(i) && (schemes[i].failed_cells || schemes[i].undecided_cells)) return 1;
  return mc_disagreements ? 1 : 0;
}

namespace {

bool fails(const verify::Certificate& c) { return !c.validity.ok() || !c.failing_rows().empty(); }

std::string row_text(const verify::IntervalRow& r) {
  auto b = [](const verify::Topology& t) {
    return verify::format_betti(t.plus.betti) + verify::format_betti(t.minus.betti) + verify::format_betti(t.surface);
  };
  return std::to_string(r.index) + ": (" + shortest(r.lower) + ", " + shortest(r.upper) + ") trilinear " +
         b(r.trilinear) + " pl " + b(r.pl) + (r.mc33_configuration.empty() ? "" : " [" + r.mc33_configuration + "]");
}

// The STD certificate's interval that holds w, where w is the exact isovalue of interval j of
// `source` (an exact analysis of the same cell, with or without a decomposition): decided exactly
// from the numbers both analyses rank (corners, face saddles inside, body saddles), not from the
// rows' double approximations (finding FZ3: a level within an ulp of w matched no row). w lies
// above every shared number of source level < j and below every one of level >= j; when the STD
// decomposition adds no number of its own between those two (only its vertex values can), one row
// remains. Otherwise the row whose exact isovalue is w itself, if any; -1 when undecided.
int std_row_of(const verify::ExactAnalysis& source, int j, double w, const verify::Certificate& c) {
  const verify::ExactAnalysis& t = c.analysis;
  int lo = -1, hi = t.level_count;  // w is in one of the target intervals lo + 1 .. hi
  auto shared = [&](int s_level, int t_level) {
    if (s_level < 0 || t_level < 0) return;
    if (s_level < j) lo = std::max(lo, t_level);
    else hi = std::min(hi, t_level);
  };
  for (int k = 0; k < 8; ++k) shared(source.corner_level[k], t.corner_level[k]);
  for (int f = 0; f < 6; ++f)
    if (source.face[f].status == verify::FaceStatus::inside && t.face[f].status == verify::FaceStatus::inside)
      shared(source.face[f].level, t.face[f].level);
  if (source.body_count == t.body_count)
    for (int b = 0; b < t.body_count; ++b) shared(source.body[b].level, t.body[b].level);
  if (lo + 1 == hi) return hi;
  for (int r = lo + 1; r <= hi && r < int(c.rows.size()); ++r)
    if (c.rows[r].isovalue_text.empty() && c.rows[r].isovalue == w) return r;
  return -1;
}

bool std_certified(const Cell& cell, const verify::ExactAnalysis& source, int j, std::string* why,
                   std::array<long, 2>* faces = nullptr) {
  const double w = source.isovalue[j];
  Decomposition d;
  try {
    d = decompose_std(cell, w);
  } catch (const std::exception& e) {
    *why = std::string("invalid: decompose_std threw: ") + e.what();
    return false;
  }
  verify::CertifyOptions opt;
  opt.exact_volume = true;
  opt.std_isovalue = w;
  const auto c = verify::certify(cell, d, Scheme::std_single, opt);
  if (faces) {
    (*faces)[0] += 6;
    for (char r : c.validity.face_rule) (*faces)[1] += r == 'a';
  }
  const auto& ve = c.validity.exact_positions;
  const auto& vd = c.validity.double_positions;
  if (!c.validity.combinatorial) {
    std::string p;
    for (const auto& x : c.validity.problems) p += (p.empty() ? "" : "; ") + x;
    *why = "invalid: face rule / tiling: " + p;
    return false;
  }
  if (!ve.all_positive || !vd.all_positive || !ve.volume_is_one) {
    *why = "invalid: " + std::string(!ve.all_positive ? "non-positive tets at the exact positions; " : "") +
           (!vd.all_positive ? "non-positive tets at the emitted positions; " : "") +
           (!ve.volume_is_one ? "exact volume " + ve.volume_text : "");
    return false;
  }
  const int row = std_row_of(source, j, w, c);
  if (row < 0 || row >= int(c.rows.size())) {
    *why = "undecided: an STD vertex value is next to the isovalue (no interval holds it for certain)";
    return false;
  }
  const auto& r = c.rows[row];
  if (!r.decided) {
    *why = "undecided: " + r.note;
    return false;
  }
  if (!r.match) {
    *why = "wrong topology: " + row_text(r);
    return false;
  }
  return true;
}

// The trilinear topology of interval j as the certificate takes it: method M, or method C where M
// is undecided (degenerate Morse data, e.g. a constant edge). Undecided: reason in *why.
bool trilinear_topology(const verify::ExactAnalysis& a, const std::vector<verify::Topology>& m,
                        std::vector<verify::Topology>& c, int j, verify::Topology& out, std::string* why) {
  out = m[j];
  if (!out.decided()) {
    if (c.empty()) c = verify::mc33_topology(a);
    out = c[j];
  }
  if (out.decided()) return true;
  *why = "undecided: trilinear topology undecided at interval " + std::to_string(j) + ": " + out.reason;
  return false;
}

bool ctd_certified(const Cell& cell, double a, double b, const verify::Topology& ta, const verify::Topology& tb,
                   std::string* why) {
  Volume v;
  v.dims = {2, 2, 2};
  v.values.assign(cell.values.begin(), cell.values.end());  // index i + 2 (j + 2 k) = corner x + 2y + 4z
  volume::VolumeOptions vo;
  vo.scheme = Scheme::ctd;
  TetMesh m;
  try {
    m = volume::interval_volume(v, a, b, vo);
  } catch (const std::exception& e) {
    *why = std::string("interval_volume threw: ") + e.what();
    return false;
  }
  const MeshBetti got = tet_mesh_homology(m.points.size(), m.tets);
  const verify::Betti want = verify::interval_volume_from(ta, tb);
  if (got.b0 == want.b0 && got.b1 == want.b1 && got.b2 == want.b2 && got.b3 == 0) return true;
  *why = "interval-volume tets have Betti (" + std::to_string(got.b0) + "," + std::to_string(got.b1) + "," +
         std::to_string(got.b2) + "), trilinear V " + verify::format_betti(want) + " (" + std::to_string(m.tets.size()) +
         " tets)";
  return false;
}

}  // namespace

ProveResult prove(const ProveOptions& o) {
  ProveResult res;
  res.options = o;
  const auto& sch = prove_schemes();
  res.schemes.resize(sch.size());
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<std::string, Cell>> fixed;
  if (o.catalogue)
    for (const auto& e : catalogue_cells()) fixed.push_back({e.id, e.cell});
  if (o.known_gaps)
    for (const auto& e : known_gap_cells()) fixed.push_back({e.id, e.cell});
  const long total = long(fixed.size()) + o.random;
  verify::CertifyOptions copt;
  int shrunk_count = 0;
  for (long g = 0; g < total; ++g) {
    if (g % o.shards != o.shard) continue;
    ++res.items;
    std::string source;
    Cell cell;
    if (g < long(fixed.size())) {
      source = fixed[g].first;
      cell = fixed[g].second;
    } else {
      const long i = g - long(fixed.size());
      source = "random #" + std::to_string(i);
      cell = random_cell(o.seed, std::uint64_t(i));
    }
    std::vector<std::pair<double, std::string>> tptd_rows;  // exact isovalue, configuration
    std::vector<verify::Topology> tptd_topo;                // the certificate's trilinear topology there
    std::vector<int> tptd_index;                            // the rows' interval indices
    verify::ExactAnalysis tptd_analysis;                    // the TPTD certificate's analysis
    for (size_t s = 0; s < sch.size(); ++s) {
      copt.five_fold_parity = sch[s].parity;
      const auto ts = std::chrono::steady_clock::now();
      const auto c = verify::certify(cell, sch[s].scheme, copt);
      res.schemes[s].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      SchemeStats& st = res.schemes[s];
      ++st.cells;
      st.intervals += long(c.rows.size());
      if (!c.analysis.degeneracies.empty()) ++st.degenerate_cells;
      if (!c.validity.ok()) ++st.invalid_cells;
      bool any_undecided = false;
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
            if (res.mc_disagreement_cells.size() < 20) res.mc_disagreement_cells.push_back(source + ": " + values_text(cell));
          }
          continue;
        }
        const std::string name = verify::mc33_configuration(c.analysis, r.index, r.trilinear).name;
        if (s == 0 && r.isovalue_text.empty()) {
          tptd_rows.push_back({r.isovalue, name});
          tptd_topo.push_back(r.trilinear);
          tptd_index.push_back(r.index);
        }
        ConfigStats& cs = res.configurations[name];
        if (cs.failing.empty()) cs.failing.assign(sch.size(), 0);
        if (s == 0) ++cs.intervals;
        if (!r.match) ++cs.failing[s];
      }
      if (s == 0) tptd_analysis = c.analysis;
      const bool failed = fails(c);
      if (failed) ++st.failed_cells;
      else if (any_undecided) ++st.undecided_cells;
      if (res.must_pass(s) && (failed || any_undecided)) {
        ProveFailure f;
        f.source = source;
        f.scheme = sch[s].name;
        f.cell = cell;
        f.shrunk = cell;
        f.variant = tptd_variant(cell);
        f.known_gap = c.decomposition.decisions.fallback && !c.decomposition.decisions.fallback_matches_reference;
        for (const auto& r : c.rows)
          if (!r.decided || !r.match) f.intervals.push_back(row_text(r) + (r.decided ? "" : " undecided: " + r.note));
        if (!c.validity.ok()) f.intervals.push_back("invalid decomposition");
        if (o.shrink && failed && shrunk_count < o.max_shrunk) {
          ++shrunk_count;
          const Scheme scheme = sch[s].scheme;
          const verify::CertifyOptions sopt = copt;
          f.shrunk = shrink(cell, [&](const Cell& t) {
            const auto ct = verify::certify(t, scheme, sopt);
            return ct.analysis.degeneracies.empty() && fails(ct);
          });
        }
        res.failures.push_back(f);
      }
    }
    if (o.ctd && tptd_rows.size() >= 2) {
      std::vector<std::pair<size_t, size_t>> pick;
      if (g < long(fixed.size())) {
        for (size_t j1 = 0; j1 < tptd_rows.size(); ++j1)
          for (size_t j2 = j1 + 1; j2 < tptd_rows.size(); ++j2) pick.push_back({j1, j2});
      } else {
        const std::uint64_t h = splitmix64(o.seed ^ 0x637464ull ^ std::uint64_t(g));
        size_t j1 = size_t(h % tptd_rows.size()), j2 = size_t((h >> 32) % tptd_rows.size());
        if (j1 == j2) j2 = (j1 + 1) % tptd_rows.size();
        pick.push_back({std::min(j1, j2), std::max(j1, j2)});
      }
      for (const auto& [j1, j2] : pick) {
        const auto ts = std::chrono::steady_clock::now();
        std::string why;
        const bool ok = ctd_certified(cell, tptd_rows[j1].first, tptd_rows[j2].first, tptd_topo[j1], tptd_topo[j2], &why);
        res.ctd_stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
        ++res.ctd_stats.cells;
        ++res.ctd_stats.intervals;
        if (ok) continue;
        ++res.ctd_stats.failed_cells;
        if (!res.must_pass("ctd")) continue;
        ProveFailure f;
        f.source = source;
        f.scheme = "ctd";
        f.cell = cell;
        f.shrunk = cell;
        f.variant = tptd_variant(cell);
        f.intervals.push_back("V(" + shortest(tptd_rows[j1].first) + ", " + shortest(tptd_rows[j2].first) + "): " + why);
        if (o.shrink && shrunk_count < o.max_shrunk) {
          ++shrunk_count;
          const size_t k1 = j1, k2 = j2;
          f.shrunk = shrink(cell, [&](const Cell& t) {
            const auto a = verify::analyze_exact(t, nullptr, {false, false, false});
            if (!a.degeneracies.empty() || k2 > size_t(a.level_count) || !a.isovalue_text[k1].empty() ||
                !a.isovalue_text[k2].empty())
              return false;
            const auto m = verify::morse_topology(a);
            if (!m[k1].decided() || !m[k2].decided()) return false;
            std::string w2;
            return !ctd_certified(t, a.isovalue[k1], a.isovalue[k2], m[k1], m[k2], &w2);
          });
        }
        res.failures.push_back(f);
      }
    }
    if (o.std_single && !tptd_rows.empty()) {
      std::vector<size_t> pick;
      if (g < long(fixed.size())) {
        for (size_t j = 0; j < tptd_rows.size(); ++j) pick.push_back(j);
      } else {
        pick.push_back(size_t(splitmix64(o.seed ^ 0x737464ull ^ std::uint64_t(g)) % tptd_rows.size()));
      }
      for (size_t j : pick) {
        const double w = tptd_rows[j].first;
        const auto ts = std::chrono::steady_clock::now();
        std::string why;
        std::array<long, 2> faces{};
        const bool ok = std_certified(cell, tptd_analysis, tptd_index[j], &why, &faces);
        res.std_face_checks += faces[0];
        res.std_faces_ambiguous += faces[1];
        res.std_stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
        ++res.std_stats.cells;
        ++res.std_stats.intervals;
        auto& cs = res.std_configurations[tptd_rows[j].second];
        ++cs[0];
        if (ok) continue;
        ++cs[1];
        const bool undecided = why.rfind("undecided", 0) == 0;
        if (undecided) ++res.std_stats.undecided_cells;
        else ++res.std_stats.failed_cells;
        if (why.find("invalid") != std::string::npos) ++res.std_stats.invalid_cells;
        if (!res.must_pass("std")) continue;
        ProveFailure f;
        f.source = source;
        f.scheme = "std";
        f.cell = cell;
        f.shrunk = cell;
        f.variant = tptd_variant(cell);
        f.intervals.push_back("at isovalue " + shortest(w) + ": " + why);
        if (o.shrink && shrunk_count < o.max_shrunk) {
          ++shrunk_count;
          // Keeps the failure at the same interval index (the levels move with the values).
          const size_t jj = j;
          f.shrunk = shrink(cell, [&](const Cell& t) {
            const auto a = verify::analyze_exact(t, nullptr, {false, false, false});
            if (!a.degeneracies.empty() || jj > size_t(a.level_count) || !a.isovalue_text[jj].empty()) return false;
            std::string w2;
            return !std_certified(t, a, int(jj), &w2);
          });
        }
        res.failures.push_back(f);
      }
    }
  }
  // The CTD catalogue entries (cases/src/generated/ctd_cells.inc), after every other item.
  if (o.catalogue && o.ctd) {
    const auto entries = ctd_entries();
    for (size_t e = 0; e < entries.size(); ++e) {
      const long g = total + long(e);
      if (g % o.shards != o.shard) continue;
      ++res.items;
      const CtdEntry& en = entries[e];
      const bool block = std::string(en.kind) == "ctd_block";
      const auto ts = std::chrono::steady_clock::now();
      std::string why;
      if (block) {
        const BlockCheck b = check_block(en.values, en.alpha, en.beta);
        why = b.problem;
        res.std_face_checks += 6;  // cell B's STD face rule (forced face) is checked by the oracle
      } else {
        why = ctd_cell_check(ctd_entry_cell(en), en.alpha, en.beta);
      }
      SchemeStats& st = block ? res.ctd_block_stats : res.ctd_stats;
      st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      ++st.cells;
      ++st.intervals;
      if (why.empty()) continue;
      ++st.failed_cells;
      if (!res.must_pass("ctd")) continue;
      ProveFailure f;
      f.source = en.id;
      f.scheme = block ? "ctd block" : "ctd";
      f.cell = block ? block_cell(en.values, 0) : ctd_entry_cell(en);
      f.shrunk = f.cell;
      f.intervals.push_back("V(" + shortest(en.alpha) + ", " + shortest(en.beta) + "): " + why);
      res.failures.push_back(f);
    }
  }
  if (o.ctd && o.random_blocks > 0) {
    const long base = total + long(ctd_entries().size());
    for (long i = 0; i < o.random_blocks; ++i) {
      const long g = base + i;
      if (g % o.shards != o.shard) continue;
      ++res.items;
      std::uint64_t h = splitmix64(o.seed ^ 0x626c6f636bull ^ std::uint64_t(i));
      std::array<double, 12> v;
      for (auto& x : v) {  // even i: uniform in [-1, 1) (52-bit dyadics); odd i: integers in [-9, 9]
        h = splitmix64(h);
        x = i % 2 ? double(std::int64_t(h % 19) - 9) : double(h >> 11) * 0x1p-52 - 1.0;
      }
      const Cell a = block_cell(v, 0);
      const auto an = verify::analyze_exact(a, nullptr, {false, false, false});
      std::vector<int> inside;  // intervals strictly between A's smallest and largest corner values
      double lo = a.values[0], hi = a.values[0];
      for (double x : a.values) lo = std::min(lo, x), hi = std::max(hi, x);
      for (int j = 0; j <= an.level_count; ++j)
        if (an.isovalue_text[j].empty() && an.isovalue[j] > lo && an.isovalue[j] < hi) inside.push_back(j);
      if (!an.degeneracies.empty() || inside.size() < 2) {
        ++res.ctd_random_blocks_skipped;
        continue;
      }
      // Threshold pairs, preferring those where cell B holds exactly one (an STD cell next to A's
      // TPTD: where the pyramid fix can happen).
      const Cell bcell = block_cell(v, 1);
      auto holds = [&](double w) {
        bool lo2 = false, hi2 = false;
        for (double x : bcell.values) (x < w ? lo2 : hi2) = true;
        return lo2 && hi2;
      };
      std::vector<std::pair<int, int>> pairs, preferred;
      for (size_t p = 0; p < inside.size(); ++p)
        for (size_t q = p + 1; q < inside.size(); ++q) {
          pairs.push_back({inside[p], inside[q]});
          if (holds(an.isovalue[inside[p]]) != holds(an.isovalue[inside[q]])) preferred.push_back(pairs.back());
        }
      const auto& from = preferred.empty() ? pairs : preferred;
      h = splitmix64(h);
      const auto [k1, k2] = from[size_t(h % from.size())];
      const double al = an.isovalue[k1], be = an.isovalue[k2];
      const auto ts = std::chrono::steady_clock::now();
      const BlockCheck b = check_block(v, al, be);
      res.ctd_block_stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      if (!b.applicable) {
        ++res.ctd_random_blocks_skipped;
        continue;
      }
      ++res.ctd_block_stats.cells;
      ++res.ctd_block_stats.intervals;
      res.ctd_random_block_fixes += b.pyramid_fixes;
      if (b.problem.empty()) continue;
      ++res.ctd_block_stats.failed_cells;
      if (!res.must_pass("ctd")) continue;
      ProveFailure f;
      f.source = "random block #" + std::to_string(i);
      f.scheme = "ctd block";
      f.cell = a;
      f.shrunk = a;
      std::string vals;
      for (double x : v) vals += (vals.empty() ? "" : " ") + shortest(x);
      f.intervals.push_back("block " + vals + " V(" + shortest(al) + ", " + shortest(be) + "): " + b.problem);
      res.failures.push_back(f);
    }
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

std::string std_check(const Cell& cell, int j) {
  const auto a = verify::analyze_exact(cell, nullptr, {false, false, false});
  if (j < 0 || j > a.level_count || !a.isovalue_text[j].empty()) return "no such interval";
  std::string why;
  return std_certified(cell, a, j, &why) ? "" : why;
}

std::string ctd_check(const Cell& cell, int j1, int j2) {
  const auto a = verify::analyze_exact(cell, nullptr, {false, false, false});
  if (j1 < 0 || j2 <= j1 || j2 > a.level_count || !a.isovalue_text[j1].empty() || !a.isovalue_text[j2].empty())
    return "no such intervals";
  // As `tptd prove` (the certificate's rows): method M, method C where M is undecided (FZ-H).
  const auto m = verify::morse_topology(a);
  std::vector<verify::Topology> c;
  verify::Topology t1, t2;
  std::string why;
  if (!trilinear_topology(a, m, c, j1, t1, &why) || !trilinear_topology(a, m, c, j2, t2, &why)) return why;
  return ctd_certified(cell, a.isovalue[j1], a.isovalue[j2], t1, t2, &why) ? "" : why;
}

std::string prove_text(const ProveResult& r) {
  std::ostringstream os;
  const auto& sch = prove_schemes();
  const auto& o = r.options;
  os << "tptd prove: " << r.items << " cells (" << (o.catalogue ? "catalogue + " : "")
     << (o.known_gaps ? "known gaps + " : "") << o.random << " random, seed " << o.seed << ", shard " << o.shard << "/"
     << o.shards << "), " << shortest(std::round(r.seconds * 100) / 100) << " s\n\n";
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-8s %9s %10s %9s %10s %10s %9s %11s %10s\n", "scheme", "cells", "intervals",
                "failures", "fail-int", "undecided", "invalid", "degenerate", "cells/s");
  os << buf;
  for (size_t s = 0; s < sch.size(); ++s) {
    const auto& st = r.schemes[s];
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10ld %9ld %11ld %10.0f\n", sch[s].name, st.cells,
                  st.intervals, st.failed_cells, st.failing_intervals, st.undecided_cells, st.invalid_cells,
                  st.degenerate_cells, st.seconds > 0 ? st.cells / st.seconds : 0.0);
    os << buf;
  }
  if (o.std_single) {
    const auto& st = r.std_stats;
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10ld %9ld %11s %10.0f\n", "std", st.cells, st.intervals,
                  st.failed_cells, st.failed_cells, st.undecided_cells, st.invalid_cells, "-",
                  st.seconds > 0 ? st.cells / st.seconds : 0.0);
    os << buf << "  (std: one (cell, isovalue) pair per row: every interval of a catalogue entry, one seeded interval\n"
              "   per random cell; exact positivity, exact volume 1, topology at the isovalue and the oracle's\n"
              "   STD face rule: "
       << r.std_face_checks << " faces checked, " << r.std_faces_ambiguous << " of them ambiguous at w and split)\n";
  }
  if (o.ctd) {
    const auto& st = r.ctd_stats;
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10ld %9s %11s %10.0f\n", "ctd", st.cells, st.intervals,
                  st.failed_cells, st.failed_cells, st.undecided_cells, "-", "-", st.seconds > 0 ? st.cells / st.seconds : 0.0);
    os << buf << "  (ctd: one (cell, a, b) triple per row: every pair of intervals of a catalogue entry, one seeded\n"
              "   pair per random cell; the interval-volume tets CTD + Nielson-Sung produce, by their own Z/2\n"
              "   homology, against the trilinear V(a, b))\n";
    const auto& bs = r.ctd_block_stats;
    std::snprintf(buf, sizeof buf, "%-8s %9ld %10ld %9ld %10ld %10s %9s %11s %10.0f\n", "ctdblock", bs.cells, bs.intervals,
                  bs.failed_cells, bs.failed_cells, "-", "-", "-", bs.seconds > 0 ? bs.cells / bs.seconds : 0.0);
    os << buf << "  (ctdblock: the catalogue's 2-cell TPTD/STD blocks";
    if (o.random_blocks) os << " and " << o.random_blocks - r.ctd_random_blocks_skipped << " of " << o.random_blocks
                            << " random blocks (the others: degenerate or a threshold at a critical value of B; "
                            << r.ctd_random_block_fixes << " pyramid fixes)";
    os << ":\n   conformity, per-cell homology, oracle certificates of both cells, the block's Betti\n"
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
  std::string names;
  for (const auto& n : o.must_pass) names += (names.empty() ? "" : ", ") + n;
  os << "\nfailures of " << names << ": " << r.failures.size() << " (" << gaps << " known gap, "
     << r.failures.size() - gaps << " new)\n";
  for (const auto& f : r.failures) {
    os << "  " << (f.known_gap ? "KNOWN GAP " : "NEW FAILURE ") << f.scheme << " " << f.source << " [" << f.variant << "]: "
       << values_text(f.cell) << "\n";
    if (!(f.shrunk.values == f.cell.values)) os << "    shrunk to: " << values_text(f.shrunk) << "\n";
    for (const auto& i : f.intervals) os << "    interval " << i << "\n";
  }
  if (r.mc_disagreements) {
    os << "method M / method C disagreements: " << r.mc_disagreements << "\n";
    for (const auto& c : r.mc_disagreement_cells) os << "  " << c << "\n";
  }
  if (!o.known_gaps && !known_gap_cells().empty())
    os << "kept failures not run: " << known_gap_cells().size()
       << " catalogue cells on which TPTD is known to fail (tptd prove --known-gaps)\n";
  os << (r.exit_status() ? "NOT PROVEN" : "PROVEN: " + names + " certified on every cell") << "\n";
  return os.str();
}

std::string prove_json(const ProveResult& r) {
  std::ostringstream os;
  const auto& sch = prove_schemes();
  const auto& o = r.options;
  os << "{\"random\":" << o.random << ",\"seed\":" << o.seed << ",\"shard\":" << o.shard << ",\"shards\":" << o.shards
     << ",\"catalogue\":" << (o.catalogue ? "true" : "false") << ",\"known_gaps\":" << (o.known_gaps ? "true" : "false")
     << ",\"cells\":" << r.items << ",\"seconds\":" << shortest(r.seconds) << ",\"schemes\":[";
  for (size_t s = 0; s < sch.size(); ++s) {
    const auto& st = r.schemes[s];
    os << (s ? "," : "") << "{\"scheme\":" << json_escape(sch[s].name) << ",\"cells\":" << st.cells
       << ",\"intervals\":" << st.intervals << ",\"failures\":" << st.failed_cells
       << ",\"failing_intervals\":" << st.failing_intervals << ",\"undecided\":" << st.undecided_cells
       << ",\"undecided_intervals\":" << st.undecided_intervals << ",\"invalid\":" << st.invalid_cells
       << ",\"degenerate\":" << st.degenerate_cells << ",\"seconds\":" << shortest(st.seconds) << "}";
  }
  {
    const auto& st = r.std_stats;
    os << ",{\"scheme\":\"std\",\"cells\":" << st.cells << ",\"intervals\":" << st.intervals
       << ",\"failures\":" << st.failed_cells << ",\"failing_intervals\":" << st.failed_cells
       << ",\"undecided\":" << st.undecided_cells << ",\"undecided_intervals\":" << st.undecided_cells
       << ",\"invalid\":" << st.invalid_cells << ",\"degenerate\":0,\"face_checks\":" << r.std_face_checks
       << ",\"faces_ambiguous\":" << r.std_faces_ambiguous << ",\"seconds\":" << shortest(st.seconds) << "}";
  }
  {
    const auto& st = r.ctd_stats;
    os << ",{\"scheme\":\"ctd\",\"cells\":" << st.cells << ",\"intervals\":" << st.intervals
       << ",\"failures\":" << st.failed_cells << ",\"failing_intervals\":" << st.failed_cells
       << ",\"undecided\":0,\"undecided_intervals\":0,\"invalid\":0,\"degenerate\":0,\"seconds\":"
       << shortest(st.seconds) << "}";
    const auto& bs = r.ctd_block_stats;
    os << ",{\"scheme\":\"ctd_block\",\"cells\":" << bs.cells << ",\"intervals\":" << bs.intervals
       << ",\"failures\":" << bs.failed_cells << ",\"failing_intervals\":" << bs.failed_cells
       << ",\"undecided\":0,\"undecided_intervals\":0,\"invalid\":0,\"degenerate\":0,\"seconds\":"
       << shortest(bs.seconds) << "}";
  }
  os << "],\"std_configurations\":{";
  {
    bool f1 = true;
    for (const auto& [name, v] : r.std_configurations) {
      os << (f1 ? "" : ",") << json_escape(name) << ":{\"sampled\":" << v[0] << ",\"failing\":" << v[1] << "}";
      f1 = false;
    }
  }
  os << "},\"configurations\":{";
  bool first = true;
  for (const auto& [name, cs] : r.configurations) {
    os << (first ? "" : ",") << json_escape(name) << ":{\"intervals\":" << cs.intervals << ",\"failing\":{";
    first = false;
    for (size_t s = 0; s < sch.size(); ++s) os << (s ? "," : "") << json_escape(sch[s].name) << ":" << cs.failing[s];
    os << "}}";
  }
  os << "},\"failures\":[";
  for (size_t i = 0; i < r.failures.size(); ++i) {
    const auto& f = r.failures[i];
    os << (i ? "," : "") << "{\"source\":" << json_escape(f.source) << ",\"scheme\":" << json_escape(f.scheme)
       << ",\"variant\":" << json_escape(f.variant)
       << ",\"known_gap\":" << (f.known_gap ? "true" : "false") << ",\"values\":[";
    for (int k = 0; k < 8; ++k) os << (k ? "," : "") << shortest(f.cell.values[k]);
    os << "],\"shrunk\":[";
    for (int k = 0; k < 8; ++k) os << (k ? "," : "") << shortest(f.shrunk.values[k]);
    os << "],\"intervals\":[";
    for (size_t j = 0; j < f.intervals.size(); ++j) os << (j ? "," : "") << json_escape(f.intervals[j]);
    os << "]}";
  }
  os << "],\"mc_disagreements\":" << r.mc_disagreements << ",\"exit_status\":" << r.exit_status() << "}\n";
  return os.str();
}

std::string prove_markdown(const ProveResult& r) {
  std::ostringstream os;
  const auto& sch = prove_schemes();
  const auto& o = r.options;
  os << "`tptd prove --random " << o.random << " --seed " << o.seed
     << (o.random_blocks ? " --random-blocks " + std::to_string(o.random_blocks) : "")
     << (o.shards > 1 ? " --shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) : "")
     << "`: " << r.items << " cells (" << (o.catalogue ? "the catalogue and " : "") << o.random
     << " random cells), " << shortest(std::round(r.seconds)) << " s.\n\n"
     << "| scheme | cells | intervals | failing cells | failing intervals | undecided | invalid | degenerate | cells/s |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  char buf[64];
  for (size_t s = 0; s < sch.size(); ++s) {
    const auto& st = r.schemes[s];
    std::snprintf(buf, sizeof buf, "%.0f", st.seconds > 0 ? st.cells / st.seconds : 0.0);
    os << "| " << sch[s].name << " | " << st.cells << " | " << st.intervals << " | " << st.failed_cells << " | "
       << st.failing_intervals << " | " << st.undecided_cells << " | " << st.invalid_cells << " | "
       << st.degenerate_cells << " | " << buf << " |\n";
  }
  if (o.std_single) {
    const auto& st = r.std_stats;
    std::snprintf(buf, sizeof buf, "%.0f", st.seconds > 0 ? st.cells / st.seconds : 0.0);
    os << "| std (single isovalues) | " << st.cells << " | " << st.intervals << " | " << st.failed_cells << " | "
       << st.failed_cells << " | " << st.undecided_cells << " | " << st.invalid_cells << " | - | " << buf << " |\n";
    if (o.ctd) {
      const auto& ct = r.ctd_stats;
      std::snprintf(buf, sizeof buf, "%.0f", ct.seconds > 0 ? ct.cells / ct.seconds : 0.0);
      os << "| ctd (interval volumes) | " << ct.cells << " | " << ct.intervals << " | " << ct.failed_cells << " | "
         << ct.failed_cells << " | 0 | - | - | " << buf << " |\n";
      const auto& bs = r.ctd_block_stats;
      std::snprintf(buf, sizeof buf, "%.0f", bs.seconds > 0 ? bs.cells / bs.seconds : 0.0);
      os << "| ctd blocks (2 cells) | " << bs.cells << " | " << bs.intervals << " | " << bs.failed_cells << " | "
         << bs.failed_cells << " | - | - | - | " << buf << " |\n";
    }
    os << "\nCTD: every pair of intervals (a, b) of a catalogue entry, one seeded pair per random cell and the\n"
          "CTD catalogue's one-cell entries at their (alpha, beta); the interval-volume tets of V(a, b) that\n"
          "CTD + Nielson-Sung produce on the cell (a one-cell volume), by their own Z/2 simplicial homology,\n"
          "against the trilinear V(a, b). CTD blocks: the catalogue's 2-cell TPTD/STD blocks (docs/cases.md)";
    if (o.random_blocks)
      os << " and " << o.random_blocks - r.ctd_random_blocks_skipped << " of " << o.random_blocks
         << " random blocks (the others: a degenerate cell or a\nthreshold at a critical value of cell B; "
         << r.ctd_random_block_fixes << " pyramid fixes in the checked ones)";
    os << ".\n";
    os << "\nSTD is certified at single isovalues (every interval of a catalogue entry, one seeded interval\n"
          "per random cell): exact positivity of its tets, exact volume 1, the topology at the isovalue and\n"
          "the oracle's own STD face rule (every face split at its saddle exactly when ambiguous at w, else\n"
          "along the Kuhn diagonal; "
       << r.std_face_checks << " faces checked, " << r.std_faces_ambiguous
       << " ambiguous). Per configuration (failing / sampled):";
    for (const auto& [name, v] : r.std_configurations) os << " " << name << ": " << v[1] << "/" << v[0] << ";";
    os << "\n";
  }
  os << "\nFailing intervals per MC33 configuration of the interval (method C at the interval's exact\n"
        "isovalue), failing / intervals:\n\n"
     << prove_configuration_markdown(r);
  std::string names;
  for (const auto& n : o.must_pass) names += (names.empty() ? "" : ", ") + n;
  os << "\nFailures of the required schemes (" << names << "): " << r.failures.size()
     << (r.failures.size() > 25 ? " (the first 25 listed)" : "") << "\n\n";
  for (size_t i = 0; i < r.failures.size() && i < 25; ++i) {
    const auto& f = r.failures[i];
    os << "- " << f.scheme << (f.known_gap ? ", known gap, " : ", ") << f.source << " [" << f.variant << "]: `"
       << values_text(f.cell) << "`" << (f.shrunk.values == f.cell.values ? "" : " shrunk to `" + values_text(f.shrunk) + "`")
       << (f.intervals.empty() ? "" : "; " + f.intervals[0]) << "\n";
  }
  return os.str();
}

std::string prove_configuration_markdown(const ProveResult& r) {
  std::ostringstream os;
  const auto& sch = prove_schemes();
  os << "| configuration | intervals |";
  for (const auto& s : sch) os << " " << s.name << " |";
  os << "\n|---|---|";
  for (size_t s = 0; s < sch.size(); ++s) os << "---|";
  os << "\n";
  char buf[64];
  for (const auto& name : [&] {
         std::vector<std::string> n{"0"};
         for (const auto& m : verify::mc33_configuration_names()) n.push_back(m);
         for (const auto& [k, v] : r.configurations)
           if (std::find(n.begin(), n.end(), k) == n.end()) n.push_back(k);
         return n;
       }()) {
    auto it = r.configurations.find(name);
    if (it == r.configurations.end()) continue;
    const auto& cs = it->second;
    os << "| " << name << " | " << cs.intervals << " |";
    for (size_t s = 0; s < sch.size(); ++s) {
      std::snprintf(buf, sizeof buf, " %ld (%.2f%%) |", cs.failing[s], cs.intervals ? 100.0 * cs.failing[s] / cs.intervals : 0.0);
      os << buf;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace tptd::cases
