#include "pl_threshold_topology.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <numeric>

namespace tptd::detail {
namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a < b) std::swap(a, b);
    parent[a] = b;  // the smaller index is the root
  }
};

// Bits set in x (inline: without -mpopcnt __builtin_popcount is a library call).
inline int bit_count(std::uint32_t x) {
  x = x - ((x >> 1) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  return int((((x + (x >> 4)) & 0x0f0f0f0fu) * 0x01010101u) >> 24);
}

// Components of the graph `adj` restricted to `set` (bit v: vertex v): each member's label is the
// smallest vertex of its component (as UnionFind above gives); returns the number of components and
// in *touching how many contain a vertex of `boundary`.
int components(std::uint32_t set, const std::uint32_t* adj, std::uint32_t boundary, int* label,
               int* touching) {
  int count = 0;
  *touching = 0;
  for (std::uint32_t rest = set; rest != 0;) {
    const int v = __builtin_ctz(rest);
    std::uint32_t comp = 1u << v, frontier = comp;
    while (frontier != 0) {
      std::uint32_t next = 0;
      for (std::uint32_t f = frontier; f != 0; f &= f - 1) next |= adj[__builtin_ctz(f)];
      next &= set & ~comp;
      comp |= next;
      frontier = next;
    }
    for (std::uint32_t m = comp; m != 0; m &= m - 1) label[__builtin_ctz(m)] = v;
    ++count;
    *touching += (comp & boundary) != 0;
    rest &= ~comp;
  }
  return count;
}

// The thresholds between the sorted distinct values (and below/above all of them) and, when each
// lies strictly between its two values, the vertices above each: then {v : values[v] > w_i} is
// {v : level(v) >= i} and {v : values[v] < w_i} its complement, exactly (a difference of distinct
// doubles is never 0).
ThresholdLevels threshold_levels(const std::vector<double>& values) {
  const int n = int(values.size());
  double levels[32];  // insertion sort on the stack: n <= 32
  int level_count = 0;
  for (int v = 0; v < n; ++v) {
    const double x = values[v];
    int j = level_count;
    while (j > 0 && x < levels[j - 1]) --j;
    if (j > 0 && levels[j - 1] == x) continue;
    for (int k = level_count; k > j; --k) levels[k] = levels[k - 1];
    levels[j] = x;
    ++level_count;
  }
  ThresholdLevels out;
  out.w.resize(level_count + 1);
  bool separated = true;
  for (int i = 0; i <= level_count; ++i) {
    out.w[i] = i == 0             ? levels[0] - 1
               : i == level_count ? levels[level_count - 1] + 1
                                  : (levels[i - 1] + levels[i]) / 2;
    separated = separated && (i == 0 || levels[i - 1] < out.w[i]) &&
                (i == level_count || out.w[i] < levels[i]);
  }
  if (!separated) return out;
  out.above.assign(level_count + 1, 0);
  for (int v = 0; v < n; ++v) {
    int l = 0;
    while (levels[l] != values[v]) ++l;
    out.above[l] |= 1u << v;
  }
  for (int i = level_count - 1; i >= 0; --i) out.above[i] |= out.above[i + 1];
  return out;
}

// The Euler characteristics of {F > w_i} (up[i]) and {F < w_i} (down[i]) at every threshold, when
// {F > w_i} = above[i] (nested): a simplex is in {F > w_i} iff its lowest vertex level is >= i,
// in {F < w_i} iff its highest is < i. tri: the distinct triangles; edges from adj.
void euler_by_level(int n, const std::vector<std::uint32_t>& above, const std::uint32_t* adj,
                    const std::uint32_t* tri, int tri_count, const std::uint32_t* tet,
                    int tet_count, long* up, long* down) {
  const int thresholds = int(above.size());
  int level[32];
  for (int v = 0; v < n; ++v) {
    int l = 0;
    while (l + 1 < thresholds && ((above[l + 1] >> v) & 1)) ++l;
    level[v] = l;
  }
  long by_min[33] = {}, by_max[33] = {}, everywhere = 0;
  auto add = [&](std::uint32_t mask, int sign) {
    if (mask == 0) {  // the empty "face" of a tet with four equal vertices: in every row
      everywhere += sign;
      return;
    }
    int lo = 32, hi = 0;
    for (std::uint32_t m = mask; m != 0; m &= m - 1) {
      const int l = level[__builtin_ctz(m)];
      lo = std::min(lo, l), hi = std::max(hi, l);
    }
    by_min[lo] += sign;
    by_max[hi] += sign;
  };
  for (int v = 0; v < n; ++v) add(1u << v, 1);
  for (int v = 0; v < n; ++v)
    for (std::uint32_t m = adj[v] & ~((2u << v) - 1); m != 0; m &= m - 1)
      add(1u << v | 1u << __builtin_ctz(m), -1);
  for (int k = 0; k < tri_count; ++k) add(tri[k], 1);
  for (int k = 0; k < tet_count; ++k) add(tet[k], -1);
  up[thresholds - 1] = everywhere;  // no vertex is above the last threshold
  for (int i = thresholds - 2; i >= 0; --i) up[i] = up[i + 1] + by_min[i];
  down[0] = everywhere;
  for (int i = 1; i < thresholds; ++i) down[i] = down[i - 1] + by_max[i - 1];
}

// The same as threshold_topology_general for at most 32 vertices, with vertex sets as bit masks and
// no allocation but the result's rows: the case (iv)/(v) fallbacks compare many candidates.
// With `reference`: only compares, stopping at the first row that differs, and sets *equal (the
// rows returned are then incomplete). A row is compared in the order of its cost: b0 and the corner
// labels (components of {F > w}), then b2 (components of the rest), then b1 (which needs the
// distinct triangles, found only when a row gets that far); the result is the same. The
// thresholds come from the reference when it was computed for the same values.
ThresholdTopology threshold_topology_small(const std::vector<std::array<int, 4>>& tets,
                                           const std::vector<double>& values,
                                           const std::vector<bool>& boundary,
                                           const ThresholdTopology* reference = nullptr,
                                           bool* equal = nullptr) {
  const int n = int(values.size());
  std::uint32_t adj[32] = {};
  std::uint32_t boundary_mask = 0;
  for (int v = 0; v < n; ++v) boundary_mask |= std::uint32_t(boundary[v]) << v;
  // Tets as vertex masks (a triangle shared by tets is counted once, below).
  std::uint32_t tet[64];
  const int tet_count = int(tets.size());
  for (int t = 0; t < tet_count; ++t) {
    const auto& q = tets[t];
    tet[t] = 1u << q[0] | 1u << q[1] | 1u << q[2] | 1u << q[3];
    for (int i = 0; i < 4; ++i) adj[q[i]] |= tet[t] & ~(1u << q[i]);
  }
  ThresholdTopology out;
  // The thresholds' vertex sets, from the reference when it was computed for the same values.
  const bool cached = reference && reference->values == values;
  ThresholdLevels computed;
  if (!cached) computed = threshold_levels(values);
  const ThresholdLevels& lv = cached ? reference->levels : computed;
  const int thresholds = int(lv.w.size());
  if (!reference) {
    out.rows.reserve(2 * thresholds);
    out.values = values;
    out.levels = lv;
  }
  if (reference && reference->rows.size() != 2 * std::size_t(thresholds)) {
    *equal = false;
    return out;
  }
  const std::uint32_t all = n == 32 ? ~0u : (1u << n) - 1;
  // The distinct triangles (found when a row first needs them): with at most 16 vertices a
  // triangle's mask (< 2^n) indexes a bit table.
  std::uint32_t tri[4 * 64];
  int tri_count = -1;
  auto distinct_triangles = [&] {
    tri_count = 0;
    if (n <= 16) {
      std::uint64_t seen[1024];
      std::memset(seen, 0, sizeof(std::uint64_t) * std::max(1, (1 << n) >> 6));
      for (int t = 0; t < tet_count; ++t) {
        for (std::uint32_t m = tet[t]; m != 0; m &= m - 1) {
          const std::uint32_t x = tet[t] & ~(m & -m);
          std::uint64_t& word = seen[x >> 6];
          const std::uint64_t bit = std::uint64_t(1) << (x & 63);
          if (!(word & bit)) tri[tri_count++] = x;
          word |= bit;
        }
      }
      return;
    }
    for (int t = 0; t < tet_count; ++t)
      for (std::uint32_t m = tet[t]; m != 0; m &= m - 1) tri[tri_count++] = tet[t] & ~(m & -m);
    std::sort(tri, tri + tri_count);
    tri_count = int(std::unique(tri, tri + tri_count) - tri);
  };
  // Every row wanted (no reference) and the vertex sets nested by level: the Euler characteristics
  // of all thresholds from one pass over the simplices.
  const bool all_rows = !reference && !lv.above.empty();
  long chi_up[33], chi_down[33];
  bool euler_done = false;
  // Against a reference, the thresholds from the middle outwards: candidates that differ
  // usually differ there (docs/decomposition.md, "When the paper's construction does not tile"), so
  // the comparison stops early.
  const int mid = thresholds / 2;
  for (int step = 0; step < thresholds; ++step) {
    const int i = !reference ? step : step % 2 == 0 ? mid + step / 2 : mid - (step + 1) / 2;
    for (int sign : {1, -1}) {
      const std::array<int, 3 + 8>* want =
          reference ? &reference->rows[2 * i + (sign == 1 ? 0 : 1)] : nullptr;
      std::uint32_t in = 0;
      if (!lv.above.empty()) {
        in = sign == 1 ? lv.above[i] : all & ~lv.above[i];
      } else {
        for (int v = 0; v < n; ++v) in |= std::uint32_t(sign * (values[v] - lv.w[i]) > 0) << v;
      }
      const std::uint32_t outside = all & ~in;
      int up_label[32], rest_label[32], up_touching, rest_touching_boundary;
      std::array<int, 3 + 8> row;
      row[0] = components(in, adj, 0, up_label, &up_touching);
      for (int k = 0; k < 8; ++k) row[3 + k] = (in >> k) & 1 ? up_label[k] : -1;
      if (want &&
          (row[0] != (*want)[0] || !std::equal(row.begin() + 3, row.end(), want->begin() + 3))) {
        *equal = false;
        return out;
      }
      const int rest_components =
          components(outside, adj, boundary_mask, rest_label, &rest_touching_boundary);
      // A component of the complement that misses the boundary is a void of {F > w}.
      row[2] = rest_components - rest_touching_boundary;
      if (want && row[2] != (*want)[2]) {
        *equal = false;
        return out;
      }
      if (tri_count < 0) distinct_triangles();
      long chi = 0;
      if (all_rows) {
        if (!euler_done) {
          euler_by_level(n, lv.above, adj, tri, tri_count, tet, tet_count, chi_up, chi_down);
          euler_done = true;
        }
        chi = sign == 1 ? chi_up[i] : chi_down[i];
      } else {
        long V = bit_count(in), E = 0, F = 0, T = 0;
        for (std::uint32_t m = in; m != 0; m &= m - 1) E += bit_count(adj[__builtin_ctz(m)] & in);
        E /= 2;
        for (int k = 0; k < tri_count; ++k) F += (tri[k] & in) == tri[k];
        for (int k = 0; k < tet_count; ++k) T += (tet[k] & in) == tet[k];
        chi = V - E + F - T;
      }
      row[1] = int(row[0] + row[2] - chi);
      if (want) {
        if (row[1] != (*want)[1]) {
          *equal = false;
          return out;
        }
        continue;
      }
      out.rows.push_back(row);
    }
  }
  if (equal) *equal = true;
  return out;
}

ThresholdTopology threshold_topology_general(const std::vector<std::array<int, 4>>& tets,
                                             const std::vector<double>& values,
                                             const std::vector<bool>& boundary);

}  // namespace

ThresholdTopology threshold_topology_by_union_find(const std::vector<std::array<int, 4>>& tets,
                                                   const std::vector<double>& values,
                                                   const std::vector<bool>& boundary) {
  return threshold_topology_general(tets, values, boundary);
}

ThresholdTopology threshold_topology(const std::vector<std::array<int, 4>>& tets,
                                     const std::vector<double>& values,
                                     const std::vector<bool>& boundary) {
  if (values.size() <= 32 && tets.size() <= 64)
    return threshold_topology_small(tets, values, boundary);
  return threshold_topology_general(tets, values, boundary);
}

bool threshold_topology_equals(const std::vector<std::array<int, 4>>& tets,
                               const std::vector<double>& values, const std::vector<bool>& boundary,
                               const ThresholdTopology& reference) {
  if (values.size() <= 32 && tets.size() <= 64) {
    bool equal = false;
    threshold_topology_small(tets, values, boundary, &reference, &equal);
    return equal;
  }
  return threshold_topology_general(tets, values, boundary) == reference;
}

namespace {

ThresholdTopology threshold_topology_general(const std::vector<std::array<int, 4>>& tets,
                                             const std::vector<double>& values,
                                             const std::vector<bool>& boundary) {
  const int n = int(values.size());
  // Simplices as sorted vertex triples/pairs packed into integers; sort + unique is much cheaper
  // than node-based sets for the few dozen tets of one cell.
  std::vector<std::uint32_t> edge_keys, tri_keys;
  edge_keys.reserve(tets.size() * 6);
  tri_keys.reserve(tets.size() * 4);
  for (auto t : tets) {
    std::sort(t.begin(), t.end());
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edge_keys.push_back(std::uint32_t(t[i]) << 10 | std::uint32_t(t[j]));
    for (int skip = 0; skip < 4; ++skip) {
      std::uint32_t key = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) key = key << 10 | std::uint32_t(t[i]);
      tri_keys.push_back(key);
    }
  }
  for (auto* keys : {&edge_keys, &tri_keys}) {
    std::sort(keys->begin(), keys->end());
    keys->erase(std::unique(keys->begin(), keys->end()), keys->end());
  }
  std::vector<std::array<int, 2>> edge_set;
  for (std::uint32_t k : edge_keys) edge_set.push_back({int(k >> 10), int(k & 1023)});
  std::vector<std::array<int, 3>> tri_set;
  for (std::uint32_t k : tri_keys)
    tri_set.push_back({int(k >> 20), int((k >> 10) & 1023), int(k & 1023)});
  std::vector<double> levels(values);
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  std::vector<double> thresholds;
  thresholds.push_back(levels.front() - 1);
  for (std::size_t i = 0; i + 1 < levels.size(); ++i)
    thresholds.push_back((levels[i] + levels[i + 1]) / 2);
  thresholds.push_back(levels.back() + 1);

  ThresholdTopology out;
  std::vector<char> in(n);
  for (double w : thresholds) {
    for (int sign : {1, -1}) {
      for (int v = 0; v < n; ++v) in[v] = sign * (values[v] - w) > 0;
      UnionFind up(n), rest(n);
      long V = 0, E = 0, F = 0, T = 0;
      for (int v = 0; v < n; ++v) V += in[v];
      for (const auto& e : edge_set) {
        if (in[e[0]] && in[e[1]]) {
          ++E;
          up.unite(e[0], e[1]);
        } else if (!in[e[0]] && !in[e[1]]) {
          rest.unite(e[0], e[1]);
        }
      }
      for (const auto& f : tri_set) F += in[f[0]] && in[f[1]] && in[f[2]];
      for (const auto& t : tets) T += in[t[0]] && in[t[1]] && in[t[2]] && in[t[3]];
      int components = 0, rest_components = 0, rest_touching_boundary = 0;
      std::vector<char> root_on_boundary(n, 0);
      for (int v = 0; v < n; ++v) {
        if (in[v]) {
          components += up.find(v) == v;
        } else {
          const int r = rest.find(v);
          rest_components += r == v;
          if (boundary[v] && !root_on_boundary[r]) {
            root_on_boundary[r] = 1;
            ++rest_touching_boundary;
          }
        }
      }
      // A component of the complement that misses the boundary is a void of {F > w}.
      const int b0 = components;
      const int b2 = rest_components - rest_touching_boundary;
      const int b1 = int(b0 + b2 - (V - E + F - T));
      std::array<int, 3 + 8> row{b0, b1, b2};
      for (int k = 0; k < 8; ++k) row[3 + k] = in[k] ? up.find(k) : -1;
      out.rows.push_back(row);
    }
  }
  return out;
}

}  // namespace

ThresholdTopology threshold_topology(const Decomposition& d) {
  std::vector<double> values;
  std::vector<bool> boundary;
  for (const auto& v : d.vertices) {
    values.push_back(v.value);
    boundary.push_back(v.kind != VertexKind::body_saddle);
  }
  return threshold_topology(d.tets, values, boundary);
}

}  // namespace tptd::detail
