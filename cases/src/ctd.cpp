// CTD catalogue entries: per-cell choices and TPTD/STD blocks (see ctd.h), their checks, search and
// generated tables.
//
// The trilinear topology of a block's interval volume X = {alpha <= F <= beta} (alpha < beta
// regular for both cells), derived exactly from the cells' own method-M topology:
//  - U+ = {F > alpha} and U- = {F < beta} of the block cover the (contractible) block and meet in
//    X's interior, so H~(X) = H~(U+) + H~(U-) (Mayer-Vietoris), and X is empty if either is;
//  - the block's U+ is U+_A and U+_B glued over the shared face's {f > alpha}, whose components are
//    contractible and each hold a face corner (f bilinear: no interior extremum; linear on edges);
//    every component of U+_A holds a corner too, so the cells' corner partitions say which
//    component of U+_A and of U+_B each face component lies in; Mayer-Vietoris over the face gives
//    b0 = components of the graph (nodes: components of U+_A and U+_B; edges: face components),
//    b1 = b1(U+_A) + b1(U+_B) + its cycle rank, b2 = b2(U+_A) + b2(U+_B); U- the same way.
// Cross-checks: per cell, H~(V) = H~(U+(alpha)) + H~(U-(beta)) must equal interval_volume_from;
// for the block, chi(X) = chi(V_A) + chi(V_B) - chi(F) and b2(X) = b2(V_A) + b2(V_B)
// (Mayer-Vietoris over F = V on the face, whose components are contractible), with chi(F) = chi({f
// >= alpha}) - chi({f >= beta}) + #arcs of {f = beta} counted from the corner signs and the exact
// face saddle.
#include "tptd/cases/ctd.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_checks.h"
#include "tptd/cases/cell_stream.h"
#include "tptd/cases/mc33.h"
#include "tptd/cases/text.h"
#include "tptd/cube.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"
#include "tptd/text/csv.h"
#include "tptd/text/number.h"
#include "tptd/tptd.h"
#include "tptd/verify/certificate.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::cases {
namespace {

const std::vector<CtdEntry>& all_entries() {
  static const std::vector<CtdEntry> e = {
#include "generated/ctd_cells.inc"
  };
  return e;
}

const verify::AnalysisOptions kCellOnly{false, false, false};

// Interval of w: exact when w is the oracle's own isovalue of an interval; otherwise w must be
// further than 1e-9 (relative) from every level's approximation.
int interval_of(const verify::ExactAnalysis& a, double w) {
  for (int j = 0; j <= a.level_count; ++j)
    if (a.isovalue_text[j].empty() && a.isovalue[j] == w) return j;
  return interval_containing(a, w, 1e-9);
}

bool contains(const Cell& c, double w) {
  bool lo = false, hi = false;
  for (double v : c.values) (v < w ? lo : hi) = true;
  return lo && hi;
}

const char* std_case_name(StdCase c) {
  static const char* n[] = {"", "i", "ii", "iii", "iv"};
  return n[int(c)];
}

Volume volume_of(const std::array<double, 12>& v, bool block) {
  Volume vol;
  if (block) {
    vol.dims = {3, 2, 2};
    vol.values.assign(v.begin(), v.end());
  } else {
    vol.dims = {2, 2, 2};
    vol.values.assign(v.begin(), v.begin() + 8);
  }
  return vol;
}

// chi of {f >= w} on a face (corners in cyclic order) and the number of arcs of {f = w}; w regular.
// saddle_above: the face saddle (if the corners alternate) is above w.
void face_counts(const std::array<double, 4>& q, double w, bool saddle_above, int& chi_plus,
                 int& arcs) {
  bool s[4];
  int plus = 0, changes = 0;
  for (int i = 0; i < 4; ++i) plus += s[i] = q[i] >= w;
  for (int i = 0; i < 4; ++i) changes += s[i] != s[(i + 1) % 4];
  arcs = changes / 2;
  if (plus == 0)
    chi_plus = 0;
  else if (plus == 4)
    chi_plus = 1;
  else if (changes == 4)
    chi_plus = saddle_above ? 1 : 2;  // alternating
  else
    chi_plus = 1;  // one run of + corners
}

// The trilinear U+ (plus) or U- of the block at w, from the cells' own (method M) topology by
// Mayer-Vietoris over the shared face, where the face's {f > w} (or {f < w}) has contractible
// components, each holding a corner of the face (bilinear f: no interior extremum; along an edge f
// is linear). Which component of U_A and of U_B a face component lies in is read off the cells'
// corner partitions (every component of U_A holds a corner for the same reason). Graph G: one node
// per component of U_A and of U_B, one edge per face component; b0 = components of G, b1 = b1(U_A)
// + b1(U_B) + (edges - nodes + b0), b2 = b2(U_A) + b2(U_B). "" or what is inconsistent.
std::string glued_set(const verify::SetTopology& sa, const verify::SetTopology& sb, const Cell& ca,
                      double w, bool saddle_above, bool plus, verify::Betti& out) {
  const auto q =
      face_corners_cyclic(1);  // A's corners on x = 1; B's corner k - 1 is the same sample
  bool in[4];
  for (int i = 0; i < 4; ++i) in[i] = plus ? ca.values[q[i]] > w : ca.values[q[i]] < w;
  int fp[4] = {0, 1, 2, 3};
  auto root = [&](int x) {
    while (fp[x] != x) x = fp[x];
    return x;
  };
  auto join = [&](int x, int y) { fp[root(x)] = root(y); };
  for (int i = 0; i < 4; ++i)
    if (in[i] && in[(i + 1) % 4]) join(i, (i + 1) % 4);
  const bool alternating = in[0] == in[2] && in[1] == in[3] && in[0] != in[1];
  if (alternating && (plus ? saddle_above : !saddle_above)) {  // the set passes the face saddle
    if (in[0])
      join(0, 2);
    else
      join(1, 3);
  }
  // Nodes: A's components by smallest corner (0..7), B's as 8 + smallest corner.
  int np[16];
  for (int i = 0; i < 16; ++i) np[i] = i;
  auto nroot = [&](int x) {
    while (np[x] != x) x = np[x];
    return x;
  };
  bool node[16] = {};
  for (int k = 0; k < 8; ++k) {
    if (sa.corners[k] >= 0) node[sa.corners[k]] = true;
    if (sb.corners[k] >= 0) node[8 + sb.corners[k]] = true;
  }
  int nodes = 0;
  for (bool n : node) nodes += n;
  if (nodes != sa.betti.b0 + sb.betti.b0) return "a component of a cell's set holds no corner";
  int edges = 0;
  for (int i = 0; i < 4; ++i) {
    if (!in[i] || root(i) != i) continue;
    ++edges;
    int na = -1, nb = -1;
    for (int j = 0; j < 4; ++j) {
      if (!in[j] || root(j) != i) continue;
      const int la = sa.corners[q[j]], lb = sb.corners[q[j] - 1];
      if (la < 0 || lb < 0) return "a face corner in the set is not in a cell's set";
      if ((na >= 0 && na != la) || (nb >= 0 && nb != 8 + lb))
        return "a face component meets two components of a cell";
      na = la;
      nb = 8 + lb;
    }
    np[nroot(na)] = nroot(nb);
  }
  int b0 = 0;
  for (int i = 0; i < 16; ++i) b0 += node[i] && nroot(i) == i;
  out.b0 = b0;
  out.b1 = sa.betti.b1 + sb.betti.b1 + (edges - nodes + b0);
  out.b2 = sa.betti.b2 + sb.betti.b2;
  return "";
}

// V(a, b) from U+(a) and U-(b) (open, a < b regular): their union is the whole (contractible)
// domain and their intersection is V's interior, so reduced homology adds up.
verify::Betti interval_from(const verify::Betti& plus_a, const verify::Betti& minus_b) {
  if (plus_a.b0 == 0 || minus_b.b0 == 0) return {};
  return {plus_a.b0 + minus_b.b0 - 1, plus_a.b1 + minus_b.b1, plus_a.b2 + minus_b.b2};
}

}  // namespace

std::span<const CtdEntry> ctd_entries() {
  return all_entries();
}

Cell ctd_entry_cell(const CtdEntry& e) {
  Cell c;
  for (int k = 0; k < 8; ++k) c.values[k] = e.values[k];
  return c;
}

Cell block_cell(const std::array<double, 12>& v, int which) {
  Cell c;
  for (int k = 0; k < 8; ++k)
    c.values[k] = v[(which + (k & 1)) + 3 * (((k >> 1) & 1) + 2 * ((k >> 2) & 1))];
  return c;
}

std::string ctd_choice(const Cell& cell, double alpha, double beta) {
  const bool a = contains(cell, alpha), b = contains(cell, beta);
  if (a && b) {
    try {
      return "tptd " + std::string(to_string(decompose_tptd(cell).decisions.tptd_case));
    } catch (const std::exception&) {
      return "tptd (throws)";
    }
  }
  if (!a && !b) return "6fold";
  const double w = a ? alpha : beta;
  Decomposition d;
  const StdResult r = decompose_std(cell, cell_saddles(cell), w, d);
  return std::string(a ? "std(alpha) " : "std(beta) ") + std_case_name(r.std_case);
}

CheckResult ctd_cell_check(const Cell& cell, double alpha, double beta) {
  const auto a = verify::analyze_exact(cell, nullptr, kCellOnly);
  if (!a.degeneracies.empty()) return {CheckKind::undecided, "degenerate cell"};
  const int j1 = interval_of(a, alpha), j2 = interval_of(a, beta);
  if (j1 < 0 || j2 < 0) return {CheckKind::undecided, "a threshold is too near a critical value"};
  if (j1 == j2 || a.isovalue[j1] != alpha || a.isovalue[j2] != beta)
    return {CheckKind::error, "thresholds must be the exact isovalues of two different intervals"};
  return ctd_check(cell, j1, j2);
}

BlockCheck check_block(const std::array<double, 12>& values, double alpha, double beta) {
  BlockCheck r;
  std::ostringstream why;
  const Volume vol = volume_of(values, true);
  volume::VolumeOptions vo;
  vo.scheme = Scheme::ctd;
  volume::VolumeStats st;
  TetMesh m;
  try {
    m = volume::interval_volume(vol, alpha, beta, vo, &st);
  } catch (const std::exception& e) {
    r.problem = std::string("interval_volume threw: ") + e.what();
    return r;
  }
  r.pyramid_fixes = long(st.pyramid_fixes);
  r.tets = long(m.tets.size());
  // Per cell: the tets (a tet of cell B has every point at x >= 1 and a positive volume, so its
  // centroid is at x > 1), their case codes and homology.
  std::vector<std::array<std::uint32_t, 4>> part[2];
  int code[2] = {-1, -1};
  for (size_t t = 0; t < m.tets.size(); ++t) {
    double x = 0;
    for (auto v : m.tets[t]) x += m.points[v][0];
    const int c = x > 4.0 ? 1 : 0;
    part[c].push_back(m.tets[t]);
    code[c] = m.tet_case[t];
  }
  for (int c = 0; c < 2; ++c)
    r.labels[c] = code[c] < 0 ? "(empty)" : volume::case_code_name(code[c]);
  // Conformity of the glued mesh.
  std::map<std::array<std::uint32_t, 3>, int> tris;
  for (const auto& t : m.tets)
    for (int i = 0; i < 4; ++i) {
      std::array<std::uint32_t, 3> k{t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4]};
      std::sort(k.begin(), k.end());
      ++tris[k];
    }
  r.conforming = true;
  for (const auto& [k, n] : tris) {
    if (n > 2) {
      r.conforming = false;
      why << "a triangle in " << n << " tets; ";
      continue;
    }
    if (n == 2) continue;
    bool on_plane = false;
    for (int ax = 0; ax < 3 && !on_plane; ++ax)
      for (double p : {0.0, ax == 0 ? 2.0 : 1.0}) {
        bool all = true;
        for (auto v : k) all &= m.points[v][ax] == p;
        on_plane |= all;
      }
    bool cap = true, cap_b = true;
    for (auto v : k) cap &= m.point_values[v] == alpha, cap_b &= m.point_values[v] == beta;
    if (!on_plane && !cap && !cap_b) {
      r.conforming = false;
      bool shared = true;
      for (auto v : k) shared &= m.points[v][0] == 1.0;
      why << (shared ? "the shared face is triangulated differently from its two sides; "
                     : "a boundary triangle inside the block; ");
    }
  }
  // Trilinear per cell, and the oracle's certificates of the two decompositions.
  verify::Betti vt[2];
  verify::SetTopology plus_a[2], minus_b[2];
  verify::ExactAnalysis an[2];
  int ja[2], jb[2];
  for (int c = 0; c < 2; ++c) {
    const Cell cell = block_cell(values, c);
    an[c] = verify::analyze_exact(cell, nullptr, kCellOnly);
    ja[c] = interval_of(an[c], alpha);
    jb[c] = interval_of(an[c], beta);
    if (!an[c].degeneracies.empty() || ja[c] < 0 || jb[c] < 0) {
      r.problem = "cell " + std::to_string(c) + ": degenerate or a threshold near a critical value";
      r.applicable = false;
      return r;
    }
    const auto mt = verify::morse_topology(an[c]);
    if (!mt[ja[c]].decided() || !mt[jb[c]].decided()) {
      r.problem = "cell " + std::to_string(c) + ": trilinear topology undecided";
      return r;
    }
    vt[c] = verify::interval_volume_from(mt[ja[c]], mt[jb[c]]);
    plus_a[c] = mt[ja[c]].plus;
    minus_b[c] = mt[jb[c]].minus;
    // Cross-check of the two trilinear derivations on the cell alone.
    if (!(interval_from(plus_a[c].betti, minus_b[c].betti) == vt[c])) {
      r.problem = "cell " + std::to_string(c) + ": the two trilinear derivations of V disagree";
      return r;
    }
    const MeshBetti got = tet_mesh_homology(m.points.size(), part[c]);
    if (!(got.b0 == vt[c].b0 && got.b1 == vt[c].b1 && got.b2 == vt[c].b2 && got.b3 == 0))
      r.per_cell[c] = "Betti (" + std::to_string(got.b0) + "," + std::to_string(got.b1) + "," +
                      std::to_string(got.b2) + "), trilinear " + verify::format_betti(vt[c]);
    const bool has_a = contains(cell, alpha), has_b = contains(cell, beta);
    if (has_a && has_b) {
      const auto cert = verify::certify(cell, Scheme::tptd);
      if (!cert.certified()) r.oracle[c] = "TPTD not certified";
    } else {
      // STD at the isovalue it holds; a cell holding neither is the 6-fold (NaN: nothing
      // ambiguous), made of pyramids from a forced face's saddle when a neighbour forces one.
      const double w = has_a ? alpha : has_b ? beta : std::numeric_limits<double>::quiet_NaN();
      // The neighbour's rule on the shared face (the volume code's pyramid fix): the other cell
      // splits it when that cell is TPTD (saddle inside) or STD at a w' where it is ambiguous.
      verify::CertifyOptions o;
      o.std_isovalue = w;
      const Cell other = block_cell(values, 1 - c);
      const int f = c == 0 ? 1 : 0, g = 1 - f;
      const CellSaddles so = cell_saddles(other);
      const bool o_a = contains(other, alpha), o_b = contains(other, beta);
      o.std_forced[f] = (o_a && o_b)   ? so.face[g].inside()
                        : (o_a || o_b) ? face_ambiguous(other, so, g, o_a ? alpha : beta)
                                       : false;
      const auto cert = verify::certify(cell, Scheme::std_single, o);
      const verify::IntervalRow* row = nullptr;
      for (const auto& rr : cert.rows)
        if (rr.lower < w && w < rr.upper) row = &rr;
      if (!cert.validity.ok()) {
        r.oracle[c] = "STD decomposition invalid (face rule or tiling)";
        for (const auto& p : cert.validity.problems) r.oracle[c] += "; " + p;
      } else if (!std::isnan(w) && (!row || !row->decided || !row->match)) {
        r.oracle[c] = "STD topology at the isovalue differs or is undecided";
      }
    }
  }
  // The glued block.
  r.pl = tet_mesh_homology(m.points.size(), m.tets);
  r.b2_trilinear = vt[0].b2 + vt[1].b2;
  {
    // F on face 1 of A (corners 1, 3, 7, 5 in cyclic order); its saddle's exact level in A's
    // analysis.
    const Cell a = block_cell(values, 0);
    const auto q = face_corners_cyclic(1);
    const std::array<double, 4> fv{a.values[q[0]], a.values[q[1]], a.values[q[2]], a.values[q[3]]};
    const auto& fs = an[0].face[1];
    const bool in = fs.status == verify::FaceStatus::inside;
    int chi_a, arcs_a, chi_b, arcs_b;
    face_counts(fv, alpha, in && fs.level >= ja[0], chi_a, arcs_a);
    face_counts(fv, beta, in && fs.level >= jb[0], chi_b, arcs_b);
    const int chi_f = chi_a - chi_b + arcs_b;
    auto chi = [](const verify::Betti& b) { return b.b0 - b.b1 + b.b2; };
    r.chi_trilinear = chi(vt[0]) + chi(vt[1]) - chi_f;
    // The full Betti numbers of the trilinear block: U+(alpha) and U-(beta) glued over the face.
    verify::Betti gp, gm;
    std::string e = glued_set(plus_a[0], plus_a[1], a, alpha, in && fs.level >= ja[0], true, gp);
    if (e.empty())
      e = glued_set(minus_b[0], minus_b[1], a, beta, in && fs.level >= jb[0], false, gm);
    if (!e.empty()) {
      r.problem = "block: " + e;
      return r;
    }
    r.trilinear = interval_from(gp, gm);
    r.trilinear_derived = true;
    if (chi(r.trilinear) != r.chi_trilinear || r.trilinear.b2 != r.b2_trilinear) {
      r.problem = "block: the Euler characteristic / b2 derivations disagree with the glued sets";
      return r;
    }
  }
  const int chi_pl = r.pl.b0 - r.pl.b1 + r.pl.b2 - r.pl.b3;
  if (!r.conforming) why << "not conforming; ";
  for (int c = 0; c < 2; ++c) {
    if (!r.per_cell[c].empty()) why << "cell " << c << ": " << r.per_cell[c] << "; ";
    if (!r.oracle[c].empty()) why << "cell " << c << ": " << r.oracle[c] << "; ";
  }
  if (r.pl.b3 != 0 || r.pl.b0 != r.trilinear.b0 || r.pl.b1 != r.trilinear.b1 ||
      r.pl.b2 != r.trilinear.b2 || chi_pl != r.chi_trilinear)
    why << "block: PL Betti (" << r.pl.b0 << "," << r.pl.b1 << "," << r.pl.b2 << "," << r.pl.b3
        << "), trilinear " << verify::format_betti(r.trilinear) << " (chi " << r.chi_trilinear
        << "); ";
  r.problem = why.str();
  return r;
}

std::string search_ctd(std::uint64_t seed, long budget,
                       const std::function<void(const std::string&)>& progress) {
  auto say = [&](const std::string& s) {
    if (progress) progress(s);
  };
  struct Best {
    std::array<double, 12> v{};
    double a = 0, b = 0;
    Simplicity s;
    int dec = 0;
    bool set = false;
  };
  auto better = [](const Best& old, const Simplicity& s, int dec) {
    if (!old.set) return true;
    if (s < old.s) return true;
    if (old.s < s) return false;
    return dec < old.dec;
  };
  // One cell per CTD choice.
  std::map<std::string, Best> cells;
  for (long t = 0; t < budget; ++t) {
    std::uint64_t s = splitmix64(seed ^ 0x6374640000000000ull ^ std::uint64_t(t));
    Cell cell;
    for (int k = 0; k < 8; ++k) {
      s = splitmix64(s);
      cell.values[k] = double(std::int64_t(s % 19) - 9);
    }
    const auto an = verify::analyze_exact(cell, nullptr, kCellOnly);
    if (!an.degeneracies.empty()) continue;
    const CellSaddles sad = cell_saddles(cell);
    if (sad.face_count != an.face_count || sad.body.count != an.body_count) continue;
    const Simplicity sc = simplicity(cell);
    for (int j1 = 0; j1 <= an.level_count; ++j1)
      for (int j2 = j1 + 1; j2 <= an.level_count; ++j2) {
        if (!an.isovalue_text[j1].empty() || !an.isovalue_text[j2].empty()) continue;
        const double a = an.isovalue[j1], b = an.isovalue[j2];
        const std::string label = ctd_choice(cell, a, b);
        const int dec = decimals_of(a) + decimals_of(b);
        Best& best = cells[label];
        if (!better(best, sc, dec)) continue;
        if (!ctd_cell_check(cell, a, b).certified()) continue;  // a representative must certify
        best.set = true;
        best.s = sc;
        best.dec = dec;
        best.a = a;
        best.b = b;
        best.v = {};
        for (int k = 0; k < 8; ++k) best.v[k] = cell.values[k];
      }
  }
  say("ctd cells: " + std::to_string(cells.size()) + " choices");
  // Blocks: A holds both boundary surfaces (TPTD), B one (STD), the shared face forced in B.
  std::map<std::string, Best> blocks;
  long checked = 0, failed = 0;
  for (long t = 0; t < 4 * budget; ++t) {
    std::uint64_t s = splitmix64(seed ^ 0x626c6b0000000000ull ^ std::uint64_t(t));
    std::array<double, 12> v;
    for (auto& x : v) {
      s = splitmix64(s);
      x = double(std::int64_t(s % 19) - 9);
    }
    const Cell ca = block_cell(v, 0), cb = block_cell(v, 1);
    const CellSaddles sa = cell_saddles(ca);
    if (!sa.face[1].inside()) continue;  // A (TPTD) must split the shared face
    const auto an = verify::analyze_exact(ca, nullptr, kCellOnly);
    if (!an.degeneracies.empty()) continue;
    Simplicity sc;
    {
      std::map<double, int> d;
      for (double x : v) sc.magnitude += std::fabs(x), d[x] = 1;
      sc.distinct = int(d.size());
    }
    for (int j1 = 0; j1 <= an.level_count; ++j1)
      for (int j2 = j1 + 1; j2 <= an.level_count; ++j2) {
        if (!an.isovalue_text[j1].empty() || !an.isovalue_text[j2].empty()) continue;
        const double a = an.isovalue[j1], b = an.isovalue[j2];
        if (!contains(ca, a) || !contains(ca, b) || contains(cb, a) == contains(cb, b)) continue;
        const double w = contains(cb, a) ? a : b;
        const CellSaddles sb = cell_saddles(cb);
        if (face_ambiguous(cb, sb, 0, w)) continue;  // not a fix: B splits the face itself
        const int dec = decimals_of(a) + decimals_of(b);
        // The label carries the case B takes with the forced face (as the volume code builds it).
        std::array<bool, 6> force{};
        force[0] = true;
        Decomposition d;
        const StdResult fr = decompose_std(cb, sb, w, d, &force);
        const std::string label = ctd_choice(ca, a, b) + " | " + ctd_choice(cb, a, b) +
                                  " (forced: std " + std_case_name(fr.std_case) + ")";
        Best& best = blocks[label];
        if (!better(best, sc, dec)) continue;
        const BlockCheck bc = check_block(v, a, b);
        if (!bc.applicable) continue;  // B degenerate, or a threshold at one of B's critical values
        ++checked;
        if (!bc.problem.empty()) {
          if (++failed <= 5)
            say("block check failed: " + label + " alpha " + text::format_double_fixed(a) +
                " beta " + text::format_double_fixed(b) + ": " + bc.problem);
          continue;
        }
        if (bc.pyramid_fixes < 1) continue;
        best.set = true;
        best.s = sc;
        best.dec = dec;
        best.a = a;
        best.b = b;
        best.v = v;
      }
  }
  say("ctd blocks: " + std::to_string(blocks.size()) + " kinds; " + std::to_string(checked) +
      " blocks checked, " + std::to_string(failed) + " failed");
  std::ostringstream os;
  os << "// Generated by `tptd cases search-ctd --seed " << seed << " --budget " << budget
     << " --write` (cases/src/ctd.cpp). Do not edit.\n// {id, kind, label, values, alpha, beta}\n";
  auto id_of = [](const std::string& prefix, const std::string& label) {
    std::string s = prefix + "-";
    for (char ch : label) {
      if (std::isalnum(static_cast<unsigned char>(ch)))
        s += ch;
      else if (s.back() != '-')
        s += '-';
    }
    while (s.back() == '-') s.pop_back();
    return s;
  };
  auto values = [](const std::array<double, 12>& v, int n) {
    std::string s = "{";
    for (int i = 0; i < n; ++i) s += (i ? ", " : "") + text::format_double_fixed(v[i]);
    return s + "}";
  };
  for (const auto& [label, b] : cells)
    if (b.set)
      os << "{\"" << id_of("ctd", label) << "\", \"ctd\", \"" << label << "\", " << values(b.v, 8)
         << ", " << text::format_double_fixed(b.a) << ", " << text::format_double_fixed(b.b)
         << "},\n";
  for (const auto& [label, b] : blocks) {
    if (!b.set) continue;
    os << "{\"" << id_of("block", label) << "\", \"ctd_block\", \"" << label << "\", "
       << values(b.v, 12) << ", " << text::format_double_fixed(b.a) << ", "
       << text::format_double_fixed(b.b) << "},\n";
  }
  return os.str();
}

std::string ctd_csv() {
  std::ostringstream os;
  os << "id,kind,label,values,alpha,beta,result,pyramid_fixes,pl_betti,trilinear\n";
  for (const auto& e : ctd_entries()) {
    std::string vals;
    const int n = std::strcmp(e.kind, "ctd_block") == 0 ? 12 : 8;
    for (int i = 0; i < n; ++i) vals += (i ? " " : "") + text::format_double_fixed(e.values[i]);
    os << e.id << "," << e.kind << "," << text::csv_field(e.label) << "," << vals << ","
       << text::format_double_fixed(e.alpha) << "," << text::format_double_fixed(e.beta) << ",";
    if (n == 8) {
      const CheckResult check = ctd_cell_check(ctd_entry_cell(e), e.alpha, e.beta);
      os << text::csv_field(check.certified() ? "ok" : check.detail) << ",,,\n";
    } else {
      const BlockCheck b = check_block(e.values, e.alpha, e.beta);
      os << text::csv_field(b.problem.empty() ? "ok" : b.problem) << "," << b.pyramid_fixes << ",("
         << b.pl.b0 << " " << b.pl.b1 << " " << b.pl.b2 << "),(" << b.trilinear.b0 << " "
         << b.trilinear.b1 << " " << b.trilinear.b2 << ")\n";
    }
  }
  return os.str();
}

std::string ctd_markdown() {
  std::ostringstream os;
  os << "\n## CTD: per-cell choices and TPTD/STD blocks\n\n"
        "CTD for V(alpha, beta) (docs/volumes.md): a cell holding both boundary isosurfaces is "
        "TPTD, one\n"
        "holding one is STD at that isovalue, one holding none the 6-fold. One integer cell per "
        "choice\n"
        "(and STD case), found by `tptd cases search-ctd` (integer cells in [-9, 9], thresholds at "
        "the\n"
        "oracle's exact isovalues of two of the cell's intervals) and compiled in from\n"
        "`cases/src/generated/ctd_cells.inc`. \"check\": `tptd prove`'s CTD check on that cell, "
        "the\n"
        "interval-volume tets CTD + Nielson-Sung produce, by their own Z/2 homology, against the\n"
        "trilinear V(alpha, beta); `ok` = equal Betti numbers.\n\n"
        "| CTD choice | corner values | alpha | beta | check |\n|---|---|---|---|---|\n";
  for (const auto& e : ctd_entries()) {
    if (std::strcmp(e.kind, "ctd") != 0) continue;
    const CheckResult check = ctd_cell_check(ctd_entry_cell(e), e.alpha, e.beta);
    os << "| " << e.label << " | `" << values_text(ctd_entry_cell(e)) << "` | "
       << text::format_double_fixed(e.alpha) << " | " << text::format_double_fixed(e.beta) << " | "
       << (check.certified() ? "ok" : check.detail) << " |\n";
  }
  os << "\n**Blocks** (the pyramid fix): two cells sharing a face, as a 3x2x2 sample volume with "
        "values\n"
        "listed in sample order `i + 3 (j + 2 k)`; cell A is x in [0, 1] and holds both boundary\n"
        "surfaces (TPTD), cell B is x in [1, 2] and holds one (STD), and the shared face x = 1 has "
        "a face\n"
        "saddle that TPTD uses but STD at B's isovalue would not (not ambiguous there), so B's "
        "face is\n"
        "forced. The label: A's choice | B's choice on its own (forced: the case the volume code "
        "gave B).\n"
        "Checks, all exact or combinatorial: the glued interval-volume mesh conforms (every "
        "triangle in at\n"
        "most two tets, single ones on the block's boundary or on a cap); each cell's own tets "
        "have the\n"
        "Betti numbers of its trilinear V(alpha, beta); the oracle certifies A's TPTD and B's STD "
        "at its\n"
        "isovalue with the forced face (the oracle's STD face rule); and the glued block's Betti "
        "numbers\n"
        "equal the trilinear block's: U+(alpha) and U-(beta) of the two cells (method M, with "
        "corner\n"
        "partitions) glued over the shared face by Mayer-Vietoris, cross-checked by the Euler\n"
        "characteristic and b2 over the face's interval region (cases/src/ctd.cpp). The thresholds "
        "are\n"
        "two of cell A's exact isovalues; for cell B they\n"
        "are required to lie further than 1e-9 (relative) from the double approximation of each of "
        "B's\n"
        "exact critical values, which places them in B's intervals.\n\n"
        "| block | samples | alpha | beta | pyramid fixes | PL Betti of the block | trilinear "
        "Betti | check |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : ctd_entries()) {
    if (std::strcmp(e.kind, "ctd_block") != 0) continue;
    const BlockCheck b = check_block(e.values, e.alpha, e.beta);
    std::string vals;
    for (int i = 0; i < 12; ++i) vals += (i ? " " : "") + text::format_double_fixed(e.values[i]);
    std::string label;  // "A | B": the bar escaped for the table
    for (const char* ch = e.label; *ch; ++ch)
      label += *ch == '|' ? std::string("\\|") : std::string(1, *ch);
    os << "| " << label << " | `" << vals << "` | " << text::format_double_fixed(e.alpha) << " | "
       << text::format_double_fixed(e.beta) << " | " << b.pyramid_fixes << " | (" << b.pl.b0 << ","
       << b.pl.b1 << "," << b.pl.b2 << ") | " << verify::format_betti(b.trilinear) << " | "
       << (b.problem.empty() ? "ok" : b.problem) << " |\n";
  }
  return os.str();
}

}  // namespace tptd::cases
