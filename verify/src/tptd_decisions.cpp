// The exact version of every TPTD decision, compared with the decisions core took in doubles.
#include <algorithm>
#include <cmath>

#include "certificate_parts.h"
#include "cube_faces.h"

namespace tptd::verify::detail {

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
  const std::string expected_case =
      by_ties ? exact_case_of(a.face_count + by_ties, a.body_count) : c.exact_case;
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
        for (int i = 0; i < 3; ++i)
          dist[b] += std::abs(v.position[i] - t.body_position_approx[b][i]);
      }
      if (dist[1 - v.index] < dist[v.index])
        out.push_back("body saddle " + std::to_string(v.index) +
                      ": the double position is nearer the exact " +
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
    // The face saddles as core counts them (the face rule's convention, F11): strictly inside, or
    // on the face's boundary and kept by the tie-break by corner number
    // (ExactFace::inside_by_ties). Such a critical point lies on an edge whose two corners are
    // equal, and its value is theirs.
    auto level_ii = [&](int f) {
      if (a.face[f].status == FaceStatus::inside) return a.face[f].level;
      static constexpr int kEdges[4][4] = {
          {0, 0, 1, 0}, {0, 1, 1, 1}, {0, 0, 0, 1}, {1, 0, 1, 1}};  // (u, v) pairs
      for (const auto& e : kEdges) {
        const int p = face_corner_at(f, e[0], e[1]), q = face_corner_at(f, e[2], e[3]);
        if (a.corner_values[p] == a.corner_values[q]) return a.corner_level[p];
      }
      return -1;  // not met: inside_by_ties implies an edge of two equal corners
    };
    std::vector<int> kept;
    for (int f = 0; f < 6; ++f)
      if (a.face[f].status == FaceStatus::inside || a.face[f].inside_by_ties) kept.push_back(f);
    std::stable_sort(kept.begin(), kept.end(),
                     [&](int x, int y) { return level_ii(x) < level_ii(y); });
    const int m = int(kept.size());
    auto tie_ii = [&](int i, int j) { return level_ii(kept[i]) == level_ii(kept[j]); };
    const int apex = d.decisions.apex_face;
    if (m >= 3) {
      const int want = kept[m - 2];
      if (apex != want && !(tie_ii(m - 2, m - 1) || tie_ii(m - 2, m - 3)))
        out.push_back("case (ii): apex face " + std::to_string(apex) +
                      ", exact second biggest face saddle is on face " + std::to_string(want) +
                      (by_ties ? " (ties broken by corner number)" : ""));
    } else if (apex < 0 || std::find(kept.begin(), kept.end(), apex) == kept.end()) {
      out.push_back(
          "case (ii): apex face has no exact face saddle (nor one kept by the tie-break)");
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
        out.push_back("case (v): small corner " + std::to_string(d.decisions.small_corner) +
                      ", exact " + std::to_string(small));
      if (d.decisions.big_corner != big)
        out.push_back("case (v): big corner " + std::to_string(d.decisions.big_corner) +
                      ", exact " + std::to_string(big));
    }
    // The paper: the two pyramid faces are parallel, the small one among the three smallest
    // face saddles and the big one among the three biggest.
    const int spf = d.decisions.small_pyramid_face, bpf = d.decisions.big_pyramid_face;
    if (spf >= 0 && bpf >= 0) {
      auto rank = [&](int f) {
        return int(std::find(faces.begin(), faces.end(), f) - faces.begin());
      };
      if ((spf ^ 1) != bpf)
        out.push_back("case (v): pyramid faces " + std::to_string(spf) + " and " +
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

}  // namespace tptd::verify::detail
