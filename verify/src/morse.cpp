// Method M: the topology of U+ = {F > w} and U- = {F < w} of the trilinear F by stratified Morse
// theory on the closed cube (strata: 8 corners, 12 open edges, 6 open faces, the open interior).
// Derivation in docs/verification.md. Sweeping w downwards, U+ changes only at
//   - a corner that is a local maximum of F on the closed cube (all three edge neighbours lower):
//     a 0-handle, a new component;  any other corner joins the component of a higher neighbour;
//   - a face saddle where F decreases into the cube: a 1-handle joining the components of the
//     face's two corners above the saddle value (a saddle where F increases inwards changes
//     nothing);
//   - a body saddle with det Hess > 0 (F_xy F_xz F_yz > 0): a 1-handle joining the components of
//     plus_join (see exact_analysis.cpp); with det < 0: a 2-handle, which fills a loop (U+ has
//     no voids: every component of the complement reaches a corner).
// Edges carry no critical point (F is linear and, non-degenerate, non-constant there) and F has
// no local extremum inside a face or the cube (it is harmonic). chi counts handles with sign
// (-1)^index; b0 comes from union-find on the corners; b2 = 0; b1 = b0 - chi.
// U- is the same sweep upwards for -F.
#include <algorithm>

#include "tptd/verify/topology.h"
#include "union_find.h"

namespace tptd::verify {
namespace {

constexpr int kNeighbours[8][3] = {{1, 2, 4}, {0, 3, 5}, {3, 0, 6}, {2, 1, 7},
                                   {5, 6, 0}, {4, 7, 1}, {7, 4, 2}, {6, 5, 3}};

struct Sweep {
  detail::UnionFind corners{8};
  std::array<bool, 8> present{};
  int components = 0, chi = 0;
  void unite(int a, int b) {
    if (corners.unite(a, b)) --components;
  }
  SetTopology record() {
    SetTopology t;
    t.betti.b0 = components;
    t.betti.b1 = components - chi;
    t.betti.b2 = 0;
    std::array<int, 8> first;
    first.fill(-1);
    for (int k = 0; k < 8; ++k) {
      if (!present[k]) continue;
      const int r = int(corners.find(k));
      if (first[r] < 0) first[r] = k;
      t.corners[k] = std::int8_t(first[r]);
    }
    return t;
  }
};

}  // namespace

std::vector<Topology> morse_topology(const ExactAnalysis& a) {
  const int L = a.level_count;
  std::vector<Topology> rows(L + 1);
  // Degenerate levels: U+ undecided at interval j if some degeneracy has level >= j; U- if <= j-1.
  int top_degenerate = -1, bottom_degenerate = L + 1;  // highest / lowest degenerate level
  bool global = false;
  std::string why;
  for (const auto& d : a.degeneracies) {
    if (why.empty()) why = d.reason;
    if (d.level < 0)
      global = true;
    else {
      top_degenerate = std::max(top_degenerate, d.level);
      bottom_degenerate = std::min(bottom_degenerate, d.level);
    }
  }
  std::vector<std::vector<int>> corners_at(L);
  for (int k = 0; k < 8; ++k) corners_at[a.corner_level[k]].push_back(k);

  auto value_level = [&](int k) { return a.corner_level[k]; };
  // U+ sweep, downwards.
  {
    Sweep s;
    for (int j = L; j >= 0; --j) {
      if (j < L) {
        const int l = j;
        for (int k : corners_at[l]) {
          s.present[k] = true;
          int higher = -1;
          for (int n : kNeighbours[k])
            if (value_level(n) > l) higher = n;
          if (higher < 0) {
            ++s.components;
            ++s.chi;
          } else {
            ++s.components;  // joins the higher neighbour's component
            s.unite(k, higher);
          }
        }
        for (int f = 0; f < 6; ++f) {
          const ExactFace& ef = a.face[f];
          if (ef.status != FaceStatus::inside || ef.level != l || ef.inward_sign >= 0) continue;
          s.unite(ef.up[0], ef.up[1]);
          --s.chi;
        }
        for (int b = 0; b < a.body_count; ++b) {
          const ExactBody& eb = a.body[b];
          if (eb.level != l) continue;
          if (eb.det_sign > 0) {
            s.unite(eb.plus_join[0], eb.plus_join[1]);
            --s.chi;
          } else if (eb.det_sign < 0) {
            ++s.chi;
          }
        }
      }
      rows[j].plus = s.record();
      rows[j].plus.decided = !global && top_degenerate < j;
    }
  }
  // U- sweep, upwards.
  {
    Sweep s;
    for (int j = 0; j <= L; ++j) {
      if (j > 0) {
        const int l = j - 1;
        for (int k : corners_at[l]) {
          s.present[k] = true;
          int lower = -1;
          for (int n : kNeighbours[k])
            if (value_level(n) < l) lower = n;
          ++s.components;
          if (lower < 0)
            ++s.chi;
          else
            s.unite(k, lower);
        }
        for (int f = 0; f < 6; ++f) {
          const ExactFace& ef = a.face[f];
          if (ef.status != FaceStatus::inside || ef.level != l || ef.inward_sign <= 0) continue;
          s.unite(ef.down[0], ef.down[1]);
          --s.chi;
        }
        for (int b = 0; b < a.body_count; ++b) {
          const ExactBody& eb = a.body[b];
          if (eb.level != l) continue;
          if (eb.det_sign < 0) {
            s.unite(eb.minus_join[0], eb.minus_join[1]);
            --s.chi;
          } else if (eb.det_sign > 0) {
            ++s.chi;
          }
        }
      }
      rows[j].minus = s.record();
      rows[j].minus.decided = !global && bottom_degenerate > j - 1;
    }
  }
  for (int j = 0; j <= L; ++j) {
    Topology& t = rows[j];
    t.surface = surface_from(t.plus, t.minus);
    if (!t.decided()) t.reason = why;
  }
  return rows;
}

}  // namespace tptd::verify
