#include "tptd/volume/interval_clip.h"

namespace tptd::volume {
namespace {

// Edge index of tet vertices (i, j), i != j.
constexpr int kEdge[4][4] = {{-1, 0, 1, 2}, {0, -1, 3, 4}, {1, 3, -1, 5}, {2, 4, 5, -1}};

struct Slot {
  ClipRef ref;
  std::uint64_t lo, hi;  // order: (lo, rank, hi) with rank 0 for a tet vertex, else 1 + level
  int rank;
  bool cap[2];
};

inline bool less(const Slot& a, const Slot& b) {
  if (a.lo != b.lo) return a.lo < b.lo;
  if (a.rank == 0 || b.rank == 0) return a.rank < b.rank;
  if (a.hi != b.hi) return a.hi < b.hi;
  return a.rank < b.rank;
}

}  // namespace

int clip_tet(const double f[4], const std::uint64_t key[4], double alpha, double beta,
             std::array<ClipRef, 4>* out) {
  if (!(alpha < beta)) return 0;
  int below = 0, above = 0;
  bool inside[4];
  for (int v = 0; v < 4; ++v) {
    below += f[v] < alpha;
    above += f[v] > beta;
    inside[v] = !(f[v] < alpha) && !(f[v] > beta);
  }
  if (below == 4 || above == 4) return 0;
  if (below == 0 && above == 0) {
    for (int q = 0; q < 4; ++q) out[0][q] = ClipRef{std::uint8_t(q), std::uint8_t(q), 0};
    return 1;
  }
  Slot slot[16];
  int ns = 0;
  int vslot[4] = {-1, -1, -1, -1};
  int cslot[6][2] = {{-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}, {-1, -1}};
  auto vertex = [&](int a) {
    if (vslot[a] < 0) {
      Slot& s = slot[ns];
      s.ref = ClipRef{std::uint8_t(a), std::uint8_t(a), 0};
      s.lo = key[a];
      s.hi = 0;
      s.rank = 0;
      s.cap[0] = f[a] == alpha;
      s.cap[1] = f[a] == beta;
      vslot[a] = ns++;
    }
    return vslot[a];
  };
  auto crossing = [&](int a, int b, int level) {
    int& c = cslot[kEdge[a][b]][level];
    if (c < 0) {
      Slot& s = slot[ns];
      const int i = a < b ? a : b, j = a < b ? b : a;
      s.ref = ClipRef{std::uint8_t(i), std::uint8_t(j), std::uint8_t(level)};
      s.lo = key[i] < key[j] ? key[i] : key[j];
      s.hi = key[i] < key[j] ? key[j] : key[i];
      s.rank = 1 + level;
      s.cap[0] = level == 0;
      s.cap[1] = level == 1;
      c = ns++;
    }
    return c;
  };
  // The tet's faces, oriented outwards for a positively oriented tet.
  static constexpr int kFace[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  int poly[4][6];
  int len[4];
  for (int t = 0; t < 4; ++t) {
    int n = 0;
    for (int e = 0; e < 3; ++e) {
      const int a = kFace[t][e], b = kFace[t][(e + 1) % 3];
      if (inside[a]) poly[t][n++] = vertex(a);
      const double fa = f[a], fb = f[b];
      if (fa < fb) {
        if (fa < alpha && alpha < fb) poly[t][n++] = crossing(a, b, 0);
        if (fa < beta && beta < fb) poly[t][n++] = crossing(a, b, 1);
      } else if (fb < fa) {
        if (fb < beta && beta < fa) poly[t][n++] = crossing(a, b, 1);
        if (fb < alpha && alpha < fa) poly[t][n++] = crossing(a, b, 0);
      }
    }
    len[t] = n;
  }
  if (ns == 0) return 0;
  // Apex: the smallest polytope vertex.
  int apex = 0;
  for (int s = 1; s < ns; ++s)
    if (less(slot[s], slot[apex])) apex = s;
  int count = 0;
  auto emit = [&](int m, int p, int q) {
    // Outward triangle (m, p, q) coned to the apex inside: (m, q, p, apex) is positive.
    if (count < kMaxClipTets)
      out[count++] = {slot[m].ref, slot[q].ref, slot[p].ref, slot[apex].ref};
  };
  for (int t = 0; t < 4; ++t) {
    const int n = len[t];
    if (n < 3) continue;
    bool has_apex = false;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      has_apex = has_apex || poly[t][i] == apex;
      if (less(slot[poly[t][i]], slot[poly[t][m]])) m = i;
    }
    if (has_apex) continue;
    for (int i = 1; i + 1 < n; ++i)
      emit(poly[t][m], poly[t][(m + i) % n], poly[t][(m + i + 1) % n]);
  }
  // Caps: directed edges are the reverses of the tet-face polygon edges that lie on the cap.
  for (int level = 0; level < 2; ++level) {
    int from[8], to[8];
    int ne = 0;
    bool any_crossing = false, has_apex = false;
    for (int t = 0; t < 4; ++t) {
      const int n = len[t];
      if (n < 3) continue;
      for (int i = 0; i < n; ++i) {
        const int p = poly[t][i], q = poly[t][(i + 1) % n];
        if (slot[p].cap[level] && slot[q].cap[level] && ne < 8) {
          from[ne] = q;
          to[ne] = p;
          ++ne;
          any_crossing = any_crossing || slot[p].rank != 0 || slot[q].rank != 0;
          has_apex = has_apex || p == apex || q == apex;
        }
      }
    }
    // Fewer than 3 edges: no 2D cap. Only tet vertices: the cap is a tet face (already done).
    if (ne < 3 || !any_crossing || has_apex) continue;
    int m = from[0];
    for (int e = 1; e < ne; ++e)
      if (less(slot[from[e]], slot[m])) m = from[e];
    for (int e = 0; e < ne; ++e)
      if (from[e] != m && to[e] != m) emit(m, from[e], to[e]);
  }
  return count;
}

}  // namespace tptd::volume
