// Assembling a certificate: validity (combinatorial part here, exact orientations in
// exact_analysis.cpp), the exact TPTD decisions, and one row per isovalue interval.
#include "tptd/verify/certificate.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <iomanip>
#include <cstdio>

#include "tptd/decompose.h"
#include "tptd/five_fold.h"
#include "tptd/saddles.h"
#include "tptd/std_single.h"

namespace tptd::verify {
namespace {

// Own copy of the cube's face numbering (not core's).
std::array<int, 2> free_axes(int f) {
  const int a = f / 2;
  return a == 0 ? std::array<int, 2>{1, 2} : a == 1 ? std::array<int, 2>{0, 2} : std::array<int, 2>{0, 1};
}
int face_corner_at(int f, int u, int v) {
  const auto fa = free_axes(f);
  return ((f % 2) << (f / 2)) | (u << fa[0]) | (v << fa[1]);
}

using Tri = std::array<int, 3>;
Tri sorted(Tri t) {
  std::sort(t.begin(), t.end());
  return t;
}
// +1 if (a,b,c) is an even permutation of its sorted order.
int parity(const Tri& t) {
  int inv = (t[0] > t[1]) + (t[0] > t[2]) + (t[1] > t[2]);
  return inv % 2 ? -1 : 1;
}

std::uint64_t tri_key(Tri t) {
  t = sorted(t);
  return (std::uint64_t(t[0]) << 42) | (std::uint64_t(t[1]) << 21) | std::uint64_t(t[2]);
}
std::string tri_text(std::uint64_t k) {
  const std::uint64_t mask = (1u << 21) - 1;
  return "(" + std::to_string(k >> 42) + "," + std::to_string((k >> 21) & mask) + "," + std::to_string(k & mask) + ")";
}

// The oracle's own STD face rule: ambiguous at w = exact face saddle strictly inside and corners
// alternating in sign at w (exact double comparisons, F >= w is +).
bool std_face_ambiguous(const ExactAnalysis& a, int f, double w, std::string* problem) {
  if (std::isnan(w)) return false;
  const double q0 = a.corner_values[face_corner_at(f, 0, 0)], q1 = a.corner_values[face_corner_at(f, 1, 0)],
               q2 = a.corner_values[face_corner_at(f, 1, 1)], q3 = a.corner_values[face_corner_at(f, 0, 1)];
  const bool s0 = q0 >= w, s1 = q1 >= w, s2 = q2 >= w, s3 = q3 >= w;
  const bool alternating = s0 == s2 && s1 == s3 && s0 != s1;
  const bool inside = a.face[f].status == FaceStatus::inside;
  // Alternating corners force the bilinear critical point strictly inside: anything else is an
  // inconsistency of the exact analysis itself.
  if (alternating && !inside && problem)
    *problem = "face " + std::to_string(f) + ": corners alternate at the isovalue but the exact face saddle is not inside";
  return alternating && inside;
}

void check_combinatorics(const Decomposition& d, Scheme scheme, const CertifyOptions& opt,
                         const ExactAnalysis& a, Validity& v) {
  const int parity5 = opt.five_fold_parity;
  v.combinatorial = true;
  auto problem = [&](std::string s) {
    v.combinatorial = false;
    v.problems.push_back(std::move(s));
  };
  const int n = int(d.vertices.size());
  // identity -> vertex: corners 0..7, face saddles 0..5, body saddles 0..1; anything else is
  // only checked for duplicates.
  std::array<int, 16> id;
  id.fill(-1);
  std::vector<std::pair<int, int>> others;
  for (int i = 0; i < n; ++i) {
    const Vertex& vx = d.vertices[i];
    const int base = vx.kind == VertexKind::corner ? 0 : vx.kind == VertexKind::face_saddle ? 8 : 14;
    const int count = vx.kind == VertexKind::corner ? 8 : vx.kind == VertexKind::face_saddle ? 6 : 2;
    if (vx.index >= 0 && vx.index < count) {
      if (id[base + vx.index] >= 0) problem("two vertices with the same identity (vertex " + std::to_string(i) + ")");
      id[base + vx.index] = i;
    } else {
      const std::pair<int, int> key{int(vx.kind), vx.index};
      if (std::find(others.begin(), others.end(), key) != others.end())
        problem("two vertices with the same identity (vertex " + std::to_string(i) + ")");
      others.push_back(key);
    }
  }
  for (int k = 0; k < 8; ++k)
    if (id[k] != k) problem("corner " + std::to_string(k) + " is not vertex " + std::to_string(k));
  if (!v.combinatorial) return;
  std::vector<std::pair<std::uint64_t, int>> tris;  // (sorted triangle, orientation parity)
  tris.reserve(4 * d.tets.size());
  for (const auto& t : d.tets) {
    for (int x : t)
      if (x < 0 || x >= n) {
        problem("tet references a missing vertex");
        return;
      }
    const int a0 = t[0], b = t[1], c = t[2], e = t[3];
    for (Tri f : {Tri{b, c, e}, Tri{a0, e, c}, Tri{a0, b, e}, Tri{a0, c, b}}) {
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
        problem("a tet repeats a vertex");
        return;
      }
      tris.push_back({tri_key(f), parity(f)});
    }
  }
  std::sort(tris.begin(), tris.end());
  // Prescribed boundary triangles.
  std::vector<std::pair<std::uint64_t, int>> prescribed;  // (sorted triangle, face)
  for (int f = 0; f < 6; ++f) {
    const int q0 = face_corner_at(f, 0, 0), q1 = face_corner_at(f, 1, 0), q2 = face_corner_at(f, 1, 1),
              q3 = face_corner_at(f, 0, 1);
    bool split = false;
    if (scheme == Scheme::tptd) split = a.face[f].status == FaceStatus::inside || a.face[f].inside_by_ties;  // exact face rule (ties broken by corner number)
    char rule = split ? 's' : 'k';
    if (scheme == Scheme::std_single) {
      std::string inconsistent;
      const bool amb = std_face_ambiguous(a, f, opt.std_isovalue, &inconsistent);
      if (!inconsistent.empty()) problem(inconsistent);
      const bool forced = opt.std_forced[f] && (a.face[f].status == FaceStatus::inside || a.face[f].inside_by_ties);
      split = amb || forced;
      rule = amb ? 'a' : forced ? 'f' : 'k';
    }
    bool kuhn = true;  // diagonal q0-q2 (lowest to highest corner)
    // 5-fold: every face diagonal is an edge of the central tet ({1,2,4,7} for parity 0): on the
    // faces x=0, y=0, z=0 that is the non-Kuhn diagonal, on x=1, y=1, z=1 the Kuhn one (and the
    // other way round for parity 1), so that neighbours of opposite parity agree.
    if (scheme == Scheme::five_fold) kuhn = (f % 2 == 1) == (parity5 == 0);
    if (!split && !kuhn) rule = 'o';
    v.face_rule[f] = rule;
    if (split) {
      const int s = id[8 + f];
      if (s < 0) {
        problem("face " + std::to_string(f) + " has a face saddle (exact) but the decomposition lacks it");
        continue;
      }
      for (Tri t : {Tri{s, q0, q1}, Tri{s, q1, q2}, Tri{s, q2, q3}, Tri{s, q3, q0}}) prescribed.push_back({tri_key(t), f});
    } else if (kuhn) {
      prescribed.push_back({tri_key({q0, q1, q2}), f});
      prescribed.push_back({tri_key({q0, q2, q3}), f});
    } else {
      prescribed.push_back({tri_key({q0, q1, q3}), f});
      prescribed.push_back({tri_key({q1, q2, q3}), f});
    }
  }
  std::sort(prescribed.begin(), prescribed.end());
  auto is_prescribed = [&](std::uint64_t k) {
    const auto it = std::lower_bound(prescribed.begin(), prescribed.end(), std::make_pair(k, -1));
    return it != prescribed.end() && it->first == k;
  };
  for (size_t i = 0; i < tris.size();) {
    size_t j = i;
    while (j < tris.size() && tris[j].first == tris[i].first) ++j;
    const std::uint64_t k = tris[i].first;
    if (j - i == 1) {
      if (!is_prescribed(k)) problem("boundary triangle " + tri_text(k) + " is not prescribed by the face rule" +
                                     (scheme == Scheme::std_single ? " (STD at the isovalue)" : ""));
    } else if (j - i == 2) {
      if (tris[i].second == tris[i + 1].second) problem("an interior triangle is seen twice with the same orientation");
      if (is_prescribed(k)) problem("a prescribed face triangle is interior");
    } else {
      problem("a triangle is shared by " + std::to_string(j - i) + " tets");
    }
    i = j;
  }
  for (const auto& [k, f] : prescribed) {
    const auto it = std::lower_bound(tris.begin(), tris.end(), std::make_pair(k, -2));
    const bool once = it != tris.end() && it->first == k && (it + 1 == tris.end() || (it + 1)->first != k);
    if (!once) problem("prescribed triangle on face " + std::to_string(f) + " is not a boundary triangle");
  }
  // Double positions of boundary vertices: on their face plane, face saddles strictly inside the
  // face (so that the prescribed triangles tile the face and the volume sum is implied).
  for (const Vertex& vx : d.vertices) {
    if (vx.kind == VertexKind::corner) {
      for (int i = 0; i < 3; ++i)
        if (vx.position[i] != double((vx.index >> i) & 1)) problem("a corner's double position is not the corner");
    } else if (vx.kind == VertexKind::face_saddle && vx.index >= 0 && vx.index < 6) {
      const int f = vx.index;
      const auto fa = free_axes(f);
      if (vx.position[f / 2] != double(f % 2) || !(vx.position[fa[0]] > 0 && vx.position[fa[0]] < 1) ||
          !(vx.position[fa[1]] > 0 && vx.position[fa[1]] < 1))
        problem("face saddle " + std::to_string(f) + ": double position not strictly inside its face");
    }
  }
}

std::string exact_case_of(int sf, int sb) {
  if (sb == 0 && sf == 0) return "i";
  if (sb == 0 && sf >= 1 && sf <= 4) return "ii";
  if (sb == 1 && sf <= 4) return "iii";
  if (sb == 0 && sf == 6) return "iv";
  if ((sb == 1 || sb == 2) && sf == 6) return "v";
  return "impossible";
}

void check_decisions(const Decomposition& d, const ExactAnalysis& a, Certificate& c) {
  auto& out = c.disagreements;
  const std::string core_case(to_string(d.decisions.tptd_case));
  // Faces whose critical point is on the boundary but which core's tie-break counts as inside.
  int by_ties = 0;
  for (int f = 0; f < 6; ++f) by_ties += a.face[f].inside_by_ties;
  const std::string expected_case = by_ties ? exact_case_of(a.face_count + by_ties, a.body_count) : c.exact_case;
  if (core_case != expected_case)
    out.push_back("case: double code chose (" + core_case + "), exact is (" + expected_case + ")" +
                  (by_ties ? " with ties broken by corner number" : ""));
  std::array<bool, 6> used{};
  int bodies = 0;
  for (const Vertex& v : d.vertices) {
    if (v.kind == VertexKind::face_saddle && v.index >= 0 && v.index < 6) used[v.index] = true;
    if (v.kind == VertexKind::body_saddle) ++bodies;
  }
  for (int f = 0; f < 6; ++f) {
    const bool inside = a.face[f].status == FaceStatus::inside || a.face[f].inside_by_ties;
    if (used[f] != inside)
      out.push_back("face " + std::to_string(f) + ": double code " + (used[f] ? "uses" : "omits") +
                    " its face saddle, exact says " + (inside ? "inside" : "not inside"));
  }
  if (bodies != a.body_count)
    out.push_back("body saddles: double code uses " + std::to_string(bodies) + ", exact count " +
                  std::to_string(a.body_count));
  for (const auto& issue : a.mapping_issues) out.push_back("vertex mapping: " + issue);
  if (bodies == 2 && a.body_count == 2) {
    // Diagnostic only: is the double "small" body saddle nearer the exact small one?
    const ExactTexts t = exact_texts(c.cell);
    for (const Vertex& v : d.vertices) {
      if (v.kind != VertexKind::body_saddle || v.index < 0 || v.index > 1) continue;
      double dist[2];
      for (int b = 0; b < 2; ++b) {
        dist[b] = 0;
        for (int i = 0; i < 3; ++i) dist[b] += std::abs(v.position[i] - t.body_position_approx[b][i]);
      }
      if (dist[1 - v.index] < dist[v.index])
        out.push_back("body saddle " + std::to_string(v.index) + ": the double position is nearer the exact " +
                      (v.index == 0 ? "big" : "small") + " saddle (small/big swapped?)");
    }
  }
  // Faces with saddles by exact value.
  std::vector<int> faces;
  for (int f = 0; f < 6; ++f)
    if (a.face[f].status == FaceStatus::inside) faces.push_back(f);
  std::stable_sort(faces.begin(), faces.end(),
                   [&](int x, int y) { return a.face[x].level < a.face[y].level; });
  const int n = int(faces.size());
  auto tie = [&](int i, int j) { return a.face[faces[i]].level == a.face[faces[j]].level; };
  if (expected_case == "ii" && core_case == "ii") {
    // The face saddles as core counts them (the face rule's convention, F11): strictly inside, or on
    // the face's boundary and kept by the tie-break by corner number (ExactFace::inside_by_ties).
    // Such a critical point lies on an edge whose two corners are equal, and its value is theirs.
    auto level_ii = [&](int f) {
      if (a.face[f].status == FaceStatus::inside) return a.face[f].level;
      static constexpr int kEdges[4][4] = {{0, 0, 1, 0}, {0, 1, 1, 1}, {0, 0, 0, 1}, {1, 0, 1, 1}};  // (u, v) pairs
      for (const auto& e : kEdges) {
        const int p = face_corner_at(f, e[0], e[1]), q = face_corner_at(f, e[2], e[3]);
        if (a.corner_values[p] == a.corner_values[q]) return a.corner_level[p];
      }
      return -1;  // not met: inside_by_ties implies an edge of two equal corners
    };
    std::vector<int> kept;
    for (int f = 0; f < 6; ++f)
      if (a.face[f].status == FaceStatus::inside || a.face[f].inside_by_ties) kept.push_back(f);
    std::stable_sort(kept.begin(), kept.end(), [&](int x, int y) { return level_ii(x) < level_ii(y); });
    const int m = int(kept.size());
    auto tie_ii = [&](int i, int j) { return level_ii(kept[i]) == level_ii(kept[j]); };
    const int apex = d.decisions.apex_face;
    if (m >= 3) {
      const int want = kept[m - 2];
      if (apex != want && !(tie_ii(m - 2, m - 1) || tie_ii(m - 2, m - 3)))
        out.push_back("case (ii): apex face " + std::to_string(apex) + ", exact second biggest face saddle is on face " +
                      std::to_string(want) + (by_ties ? " (ties broken by corner number)" : ""));
    } else if (apex < 0 || std::find(kept.begin(), kept.end(), apex) == kept.end()) {
      out.push_back("case (ii): apex face has no exact face saddle (nor one kept by the tie-break)");
    }
  }
  if (c.exact_case == "iv" && core_case == "iv" && n == 6 && d.decisions.diamond_axis >= 0) {
    const int ax = d.decisions.diamond_axis;
    auto pair_on_axis = [&](int i, int j) { return faces[i] / 2 == ax && faces[j] / 2 == ax; };
    if ((pair_on_axis(0, 1) && !tie(1, 2)) || (pair_on_axis(4, 5) && !tie(3, 4)))
      out.push_back("case (iv): the diamond diagonal (axis " + std::to_string(ax) +
                    ") joins the two smallest or the two biggest face saddles (exact)");
  }
  if (c.exact_case == "v" && core_case == "v" && n == 6) {
    // The three smallest must be one per axis and meet at the small corner.
    auto corner_of = [&](int i0) {
      int corner = 0, axes = 0;
      for (int i = i0; i < i0 + 3; ++i) {
        const int f = faces[i];
        if (axes >> (f / 2) & 1) return -1;
        axes |= 1 << (f / 2);
        corner |= (f % 2) << (f / 2);
      }
      return corner;
    };
    const int small = corner_of(0), big = corner_of(3);
    if (small < 0 || big < 0) {
      c.analysis.notes.push_back("case (v): the three smallest face saddles are not one per axis");
    } else {
      if (d.decisions.small_corner != small)
        out.push_back("case (v): small corner " + std::to_string(d.decisions.small_corner) + ", exact " +
                      std::to_string(small));
      if (d.decisions.big_corner != big)
        out.push_back("case (v): big corner " + std::to_string(d.decisions.big_corner) + ", exact " +
                      std::to_string(big));
    }
    // The paper: the two pyramid faces are parallel, the small one among the three smallest
    // face saddles and the big one among the three biggest.
    const int spf = d.decisions.small_pyramid_face, bpf = d.decisions.big_pyramid_face;
    if (spf >= 0 && bpf >= 0) {
      auto rank = [&](int f) { return int(std::find(faces.begin(), faces.end(), f) - faces.begin()); };
      if ((spf ^ 1) != bpf) out.push_back("case (v): pyramid faces " + std::to_string(spf) + " and " +
                                          std::to_string(bpf) + " are not parallel");
      else if (rank(spf) > 2 || rank(bpf) < 3)
        out.push_back("case (v) paper rule: small pyramid face " + std::to_string(spf) +
                      " should carry one of the three smallest face saddles and big pyramid face " +
                      std::to_string(bpf) + " one of the three biggest (exact)");
    }
    if (a.body_count == 1 && d.decisions.collapsed_face >= 0) {
      const int cf = d.decisions.collapsed_face;
      if (a.face[cf].level == a.face[faces[0]].level || a.face[cf].level == a.face[faces[5]].level)
        out.push_back("case (v), s_b = 1: collapsed face " + std::to_string(cf) +
                      " carries the smallest or biggest face saddle (exact)");
    }
  }
}

}  // namespace

std::vector<int> Certificate::failing_rows() const {
  std::vector<int> r;
  for (const auto& row : rows)
    if (row.decided && !row.match) r.push_back(row.index);
  return r;
}

Certificate certify(const Cell& cell, Scheme scheme, const CertifyOptions& options) {
  Decomposition d;
  try {
    if (scheme == Scheme::five_fold) d = decompose_five_fold(cell, options.five_fold_parity);
    else if (scheme == Scheme::std_single)
      decompose_std(cell, cell_saddles(cell), options.std_isovalue, d, &options.std_forced);
    else d = decompose(cell, scheme);
  } catch (const std::exception& e) {
    Certificate c;
    c.cell = cell;
    c.scheme = scheme;
    c.disagreements.push_back(std::string("decomposer failed: ") + e.what());
    c.analysis = analyze_exact(cell, nullptr, {options.force_exact, false, false});
    c.exact_case = exact_case_of(c.analysis.face_count, c.analysis.body_count);
    c.validity.problems.push_back("no decomposition");
    c.all_match = false;
    return c;
  }
  return certify(cell, d, scheme, options);
}

Certificate certify(const Cell& cell, const Decomposition& d, Scheme scheme, const CertifyOptions& options) {
  Certificate c;
  c.cell = cell;
  c.scheme = scheme;
  c.decomposition = d;
  // Non-finite coordinates cannot be read exactly (GMP raises SIGFPE on NaN): the decomposition
  // is invalid; report the trilinear side alone.
  for (size_t i = 0; i < d.vertices.size(); ++i) {
    const auto& p = d.vertices[i].position;
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    c.validity.problems.push_back("vertex " + std::to_string(i) + " has a non-finite position");
  }
  if (!c.validity.problems.empty()) {
    c.analysis = analyze_exact(cell, nullptr, {options.force_exact, false, false});
    c.exact_case = exact_case_of(c.analysis.face_count, c.analysis.body_count);
    c.disagreements.push_back("the decomposition has non-finite vertex positions");
    const auto tri = morse_topology(c.analysis);
    const auto mc = mc33_topology(c.analysis);
    for (int j = 0; j <= c.analysis.level_count; ++j) {
      IntervalRow r;
      r.index = j;
      r.lower = j > 0 ? c.analysis.level_approx[j - 1] : -INFINITY;
      r.upper = j < c.analysis.level_count ? c.analysis.level_approx[j] : INFINITY;
      r.isovalue = c.analysis.isovalue[j];
      r.isovalue_text = c.analysis.isovalue_text[j];
      r.trilinear = tri[j].decided() ? tri[j] : mc[j];
      r.trilinear_by_c = !tri[j].decided();
      r.pl.plus.decided = r.pl.minus.decided = false;
      r.decided = r.trilinear.decided();
      r.match = false;
      r.note = "no PL topology: invalid decomposition";
      c.rows.push_back(r);
    }
    c.all_match = false;
    return c;
  }
  AnalysisOptions ao;
  ao.force_exact = options.force_exact;
  ao.exact_volume = options.exact_volume;
  c.analysis = analyze_exact(cell, &d, ao);
  const ExactAnalysis& a = c.analysis;
  c.exact_case = exact_case_of(a.face_count, a.body_count);
  c.validity.exact_positions = a.valid_exact;
  c.validity.double_positions = a.valid_double;
  check_combinatorics(d, scheme, options, a, c.validity);
  for (ExactValidity* ev : {&c.validity.exact_positions, &c.validity.double_positions}) {
    if (ev->volume_text.empty() && c.validity.problems.empty()) {
      // Implied: positive tets glued in pairs along interior triangles with the cube's faces tiled
      // on the boundary have degree 1 everywhere, so their volumes sum to exactly 1.
      ev->volume_is_one = c.validity.combinatorial && ev->all_positive;
      ev->volume_text = ev->volume_is_one ? "1 (implied by the exact tiling checks)" : "not implied";
    }
  }
  if (scheme == Scheme::tptd) check_decisions(d, a, c);

  const PlMesh mesh = build_pl_mesh(d);
  for (int v = 0; v < mesh.vertex_count; ++v)
    if (!(mesh.used_vertices >> v & 1))
      c.analysis.notes.push_back("vertex " + std::to_string(v) + " (" + std::string(to_string(d.vertices[v].kind)) +
                                 " " + std::to_string(d.vertices[v].index) + ") is in no tet");
  const std::vector<Topology> tri = morse_topology(a);
  bool m_complete = true;
  for (const auto& t : tri) m_complete &= t.decided();
  // Method C also decides where M cannot (degenerate Morse data): every degenerate critical set's
  // value is a level, so each interval's isovalue is regular and C's answer is exact there.
  std::vector<Topology> mc;
  if (options.method_c || !m_complete) mc = mc33_topology(a);
  const int L = a.level_count;
  c.rows.resize(L + 1);
  for (int j = 0; j <= L; ++j) {
    IntervalRow& r = c.rows[j];
    r.index = j;
    r.lower = j > 0 ? a.level_approx[j - 1] : -INFINITY;
    r.upper = j < L ? a.level_approx[j] : INFINITY;
    r.isovalue = a.isovalue[j];
    r.isovalue_text = a.isovalue_text[j];
    std::uint32_t up = 0;
    for (int v = 0; v < int(a.vertex_level.size()); ++v)
      if (a.vertex_level[v] >= j) up |= 1u << v;
    r.pl = pl_topology(mesh, up);
    r.trilinear = tri[j];
    if (!r.trilinear.decided() && j < int(mc.size()) && mc[j].decided()) {
      // cross-check the half M did decide, then take C's answer
      const Topology& m = tri[j];
      if ((m.plus.decided && !(m.plus == mc[j].plus)) || (m.minus.decided && !(m.minus == mc[j].minus))) {
        r.mc33_agrees = false;
        c.mc33_agrees = false;
      }
      r.trilinear = mc[j];
      r.trilinear_by_c = true;
      r.note = "trilinear by method C (method M undecided: " + tri[j].reason + "); ";
    }
    r.decided = r.trilinear.decided();
    if (!r.decided) {
      r.note = "undecided: " + r.trilinear.reason;
      c.all_decided = false;
    } else {
      r.match = r.pl.same_as(r.trilinear);
      if (!r.match) {
        c.all_match = false;
        std::ostringstream os;
        if (!(r.pl.plus.betti == r.trilinear.plus.betti)) os << "U+ Betti differ; ";
        else if (r.pl.plus.corners != r.trilinear.plus.corners) os << "U+ corner partition differs; ";
        if (!(r.pl.minus.betti == r.trilinear.minus.betti)) os << "U- Betti differ; ";
        else if (r.pl.minus.corners != r.trilinear.minus.corners) os << "U- corner partition differs; ";
        if (!(r.pl.surface == r.trilinear.surface)) os << "S Betti differ; ";
        r.note += os.str();
      }
    }
    if (options.method_c && j < int(mc.size())) {
      r.mc33_checked = true;
      if (mc[j].decided() && r.trilinear.decided() && !r.trilinear_by_c) {
        r.mc33_agrees = mc[j].same_as(r.trilinear);
        if (!r.mc33_agrees) c.mc33_agrees = false;
      }
      r.mc33_configuration = mc33_configuration(a, j);
    }
  }
  return c;
}

int compare_methods(const Cell& cell, std::vector<std::string>* problems, bool force_exact) {
  AnalysisOptions ao;
  ao.force_exact = force_exact;
  ao.validity = false;
  const ExactAnalysis a = analyze_exact(cell, nullptr, ao);
  const auto m = morse_topology(a);
  const auto c = mc33_topology(a);
  int compared = 0;
  for (int j = 0; j <= a.level_count; ++j) {
    if (!c[j].decided()) continue;
    if (!m[j].decided()) {
      // degenerate Morse data: compare the half that M decides
      const bool ok = (!m[j].plus.decided || m[j].plus == c[j].plus) && (!m[j].minus.decided || m[j].minus == c[j].minus);
      if (m[j].plus.decided || m[j].minus.decided) ++compared;
      if (!ok && problems) problems->push_back("M != C on the decided half of interval " + std::to_string(j));
      continue;
    }
    ++compared;
    if (!m[j].same_as(c[j]) && problems) {
      std::ostringstream os;
      os.precision(17);
      os << "M != C at interval " << j << " (isovalue " << a.isovalue[j] << ", config "
         << mc33_configuration(a, j) << "): M U+ " << format_betti(m[j].plus.betti) << " U- "
         << format_betti(m[j].minus.betti) << " S " << format_betti(m[j].surface) << "; C U+ "
         << format_betti(c[j].plus.betti) << " U- " << format_betti(c[j].minus.betti) << " S "
         << format_betti(c[j].surface) << "; cell";
      for (double v : cell.values) os << ' ' << v;
      problems->push_back(os.str());
    }
  }
  return compared;
}

std::string format_betti(const Betti& b) {
  std::ostringstream os;
  os << '(' << b.b0 << ',' << b.b1 << ',' << b.b2 << ')';
  return os.str();
}

namespace {

std::string num(double x) {
  if (std::isinf(x)) return x < 0 ? "\"-inf\"" : "\"inf\"";
  if (std::isnan(x)) return "null";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest round-trip form
  return std::string(buf, res.ptr);
}
std::string quote(const std::string& s) {
  std::string r = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') r += '\\';
    r += ch;
  }
  return r + "\"";
}
std::string betti_json(const Betti& b) {
  std::ostringstream os;
  os << '[' << b.b0 << ',' << b.b1 << ',' << b.b2 << ']';
  return os.str();
}
std::string partition_json(const CornerPartition& p) {
  std::ostringstream os;
  os << '[';
  for (int k = 0; k < 8; ++k) os << (k ? "," : "") << int(p[k]);
  os << ']';
  return os.str();
}
std::string topology_json(const Topology& t) {
  return "{\"decided\":" + std::string(t.decided() ? "true" : "false") +
         ",\"plus\":" + betti_json(t.plus.betti) + ",\"minus\":" + betti_json(t.minus.betti) +
         ",\"surface\":" + betti_json(t.surface) + ",\"plus_corners\":" + partition_json(t.plus.corners) +
         ",\"minus_corners\":" + partition_json(t.minus.corners) + "}";
}
std::string iso_text(const IntervalRow& r) {
  return r.isovalue_text.empty() ? rational_text(r.isovalue) : r.isovalue_text;
}
std::string validity_json(const ExactValidity& v) {
  return "{\"all_positive\":" + std::string(v.all_positive ? "true" : "false") +
         ",\"non_positive_tets\":" + std::to_string(v.non_positive_tets) +
         ",\"volume_is_one\":" + (v.volume_is_one ? "true" : "false") + ",\"volume\":" + quote(v.volume_text) +
         "}";
}

}  // namespace

std::string to_json(const Certificate& c) {
  std::ostringstream os;
  os << "{\"values\":[";
  for (int k = 0; k < 8; ++k) os << (k ? "," : "") << num(c.cell.values[k]);
  os << "],\"scheme\":" << quote(std::string(to_string(c.scheme))) << ",\"exact_case\":" << quote(c.exact_case)
     << ",\"certified\":" << (c.certified() ? "true" : "false") << ",\"valid\":" << (c.validity.ok() ? "true" : "false")
     << ",\"validity\":{\"combinatorial\":" << (c.validity.combinatorial ? "true" : "false")
     << ",\"exact_positions\":" << validity_json(c.validity.exact_positions)
     << ",\"double_positions\":" << validity_json(c.validity.double_positions) << ",\"problems\":[";
  for (size_t i = 0; i < c.validity.problems.size(); ++i) os << (i ? "," : "") << quote(c.validity.problems[i]);
  os << "]},\"disagreements\":[";
  for (size_t i = 0; i < c.disagreements.size(); ++i) os << (i ? "," : "") << quote(c.disagreements[i]);
  os << "],\"degeneracies\":[";
  for (size_t i = 0; i < c.analysis.degeneracies.size(); ++i) os << (i ? "," : "") << quote(c.analysis.degeneracies[i].reason);
  os << "],\"notes\":[";
  for (size_t i = 0; i < c.analysis.notes.size(); ++i) os << (i ? "," : "") << quote(c.analysis.notes[i]);
  {
    // The exact critical values (and positions) of F.
    const ExactTexts t = exact_texts(c.cell);
    os << "],\"face_saddles\":[";
    bool first = true;
    for (int f = 0; f < 6; ++f) {
      if (t.face_value[f].empty()) continue;
      os << (first ? "" : ",") << "{\"face\":" << f << ",\"value\":" << quote(t.face_value[f])
         << ",\"value_approx\":" << num(t.face_value_approx[f]) << ",\"position\":[" << quote(t.face_position[f][0])
         << "," << quote(t.face_position[f][1]) << "," << quote(t.face_position[f][2]) << "]}";
      first = false;
    }
    os << "],\"body_saddles\":[";
    for (int b = 0; b < t.body_count; ++b) {
      os << (b ? "," : "") << "{\"index\":" << b << ",\"value\":" << quote(t.body_value[b])
         << ",\"value_approx\":" << num(t.body_value_approx[b]) << ",\"position\":[" << quote(t.body_position[b][0])
         << "," << quote(t.body_position[b][1]) << "," << quote(t.body_position[b][2]) << "]}";
    }
    os << "],\"sqrt_radicand\":" << quote(t.discriminant);
  }
  os << ",\"filtered\":" << (c.analysis.filtered ? "true" : "false") << ",\"mc33_agrees\":"
     << (c.mc33_agrees ? "true" : "false") << ",\"intervals\":[";
  for (size_t i = 0; i < c.rows.size(); ++i) {
    const IntervalRow& r = c.rows[i];
    os << (i ? "," : "") << "{\"index\":" << r.index << ",\"lower\":" << num(r.lower) << ",\"upper\":" << num(r.upper)
       << ",\"isovalue\":" << quote(iso_text(r)) << ",\"trilinear\":" << topology_json(r.trilinear)
       << ",\"pl\":" << topology_json(r.pl) << ",\"decided\":" << (r.decided ? "true" : "false")
       << ",\"match\":" << (r.match ? "true" : "false") << ",\"mc33\":" << quote(r.mc33_configuration)
       << ",\"mc33_agrees\":" << (r.mc33_agrees ? "true" : "false") << ",\"note\":" << quote(r.note) << "}";
  }
  os << "]}";
  return os.str();
}

std::string to_text(const Certificate& c, bool with_decomposition) {
  std::ostringstream os;
  if (with_decomposition) {
    os.precision(17);
    for (size_t i = 0; i < c.decomposition.vertices.size(); ++i) {
      const Vertex& v = c.decomposition.vertices[i];
      os << "vertex " << i << ": " << to_string(v.kind) << " " << v.index << " at (" << v.position[0] << ", "
         << v.position[1] << ", " << v.position[2] << ") value " << v.value << "\n";
    }
    for (const auto& t : c.decomposition.tets) os << "tet " << t[0] << " " << t[1] << " " << t[2] << " " << t[3] << "\n";
    const auto& d = c.decomposition.decisions;
    os << "decisions: case " << to_string(d.tptd_case) << " apex_face " << d.apex_face << " small/big pyramid face "
       << d.small_pyramid_face << "/" << d.big_pyramid_face << " collapsed " << d.collapsed_face << " small/big corner "
       << d.small_corner << "/" << d.big_corner << " diamond_axis " << d.diamond_axis << "\n";
    os.precision(6);
  }
  os << "scheme " << to_string(c.scheme) << ", exact case (" << c.exact_case << "), "
     << c.analysis.face_count << " face saddles, " << c.analysis.body_count << " body saddles"
     << (c.analysis.filtered ? "" : " [exact path]") << "\n";
  os << "validity: " << (c.validity.ok() ? "valid" : "INVALID") << " (combinatorial "
     << (c.validity.combinatorial ? "ok" : "FAIL") << "; exact positions: "
     << (c.validity.exact_positions.all_positive ? "all tets positive" : "NON-POSITIVE TETS") << ", volume "
     << (c.validity.exact_positions.volume_text.empty() ? "not computed" : c.validity.exact_positions.volume_text)
     << "; double positions: "
     << (c.validity.double_positions.all_positive ? "all tets positive" : "NON-POSITIVE TETS") << ", volume "
     << (c.validity.double_positions.volume_text.empty() ? "not computed" : c.validity.double_positions.volume_text)
     << ")\n";
  {
    const ExactTexts t = exact_texts(c.cell);
    char buf[256];
    for (int f = 0; f < 6; ++f)
      if (!t.face_value[f].empty()) {
        std::snprintf(buf, sizeof buf, "face saddle %d: value %.17g at (%.17g, %.17g, %.17g)\n", f,
                      t.face_value_approx[f], t.face_position_approx[f][0], t.face_position_approx[f][1],
                      t.face_position_approx[f][2]);
        os << buf;
      }
    for (int b = 0; b < t.body_count; ++b) {
      std::snprintf(buf, sizeof buf, "body saddle %d: value %.17g at (%.17g, %.17g, %.17g)\n", b,
                    t.body_value_approx[b], t.body_position_approx[b][0], t.body_position_approx[b][1],
                    t.body_position_approx[b][2]);
      os << buf;
    }
  }
  for (const auto& p : c.validity.problems) os << "  problem: " << p << "\n";
  for (const auto& d : c.disagreements) os << "disagreement: " << d << "\n";
  for (const auto& d : c.analysis.degeneracies) os << "degenerate: " << d.reason << "\n";
  for (const auto& n : c.analysis.notes) os << "note: " << n << "\n";
  os << "  # interval                                   isovalue               "
        "trilinear U+ U- S            PL U+ U- S                   match  MC33\n";
  for (const IntervalRow& r : c.rows) {
    std::ostringstream iv;
    iv.precision(8);
    iv << "(" << (std::isinf(r.lower) ? std::string("-inf") : (std::ostringstream() << std::setprecision(8) << r.lower).str())
       << ", " << (std::isinf(r.upper) ? std::string("inf") : (std::ostringstream() << std::setprecision(8) << r.upper).str()) << ")";
    auto tb = [](const Topology& t) {
      return format_betti(t.plus.betti) + format_betti(t.minus.betti) + format_betti(t.surface);
    };
    char line[512];
    std::snprintf(line, sizeof line, "%3d %-40s %-22s %-29s %-28s %-6s %s%s", r.index, iv.str().c_str(),
                  iso_text(r).c_str(), tb(r.trilinear).c_str(), tb(r.pl).c_str(),
                  !r.decided ? "?" : (r.match ? "yes" : "NO"), r.mc33_configuration.c_str(),
                  r.mc33_agrees ? "" : " (C != M!)");
    os << line << "\n";
    if (!r.note.empty()) os << "      " << r.note << "\n";
  }
  os << (c.certified() ? "CERTIFIED" : "NOT CERTIFIED") << ": " << c.rows.size() << " intervals, "
     << c.failing_rows().size() << " failing\n";
  return os.str();
}

}  // namespace tptd::verify
