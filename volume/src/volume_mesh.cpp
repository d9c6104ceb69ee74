#include "tptd/volume/volume_mesh.h"

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "tptd/cube.h"
#include "tptd/five_fold.h"
#include "tptd/volume/interval_clip.h"
#include "tptd/saddles.h"
#include "tptd/six_fold.h"
#include "tptd/std_single.h"
#include "tptd/tptd.h"
#include "tptd/exact_vertex_signs.h"

namespace tptd::volume {
namespace {

using Clock = std::chrono::steady_clock;

enum class Job { decompose, interval, iso };

// A global vertex id: base vertex (hi = base key, lo = ~0) or a cut point on the segment between
// two base vertices (hi = smaller key, lo = larger key * 2 + level).
struct Key {
  std::uint64_t hi = ~0ull, lo = ~0ull;
  bool operator==(const Key&) const = default;
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::uint64_t x = k.hi * 0x9E3779B97F4A7C15ull ^ (k.lo + 0x632BE59BD9B4E019ull);
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 29;
    return static_cast<std::size_t>(x);
  }
};

// Large output arrays are written once, front to back: ask for transparent huge pages (fewer page
// faults) on the part of the reservation that is still untouched.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  constexpr bool kUseHugePages = true;
  if (n <= v.capacity()) return;
  v.reserve(n);
  const std::size_t page = std::size_t(1) << 21;
  auto begin = reinterpret_cast<std::uintptr_t>(v.data() + v.size());
  auto end = reinterpret_cast<std::uintptr_t>(v.data() + v.capacity());
  begin = (begin + page - 1) & ~(page - 1);
  end &= ~(page - 1);
  if (kUseHugePages && end > begin + (std::uintptr_t(4) << 20)) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

constexpr std::uint64_t kFaceTag = 1ull << 60, kBodyTag = 2ull << 60;
constexpr std::uint8_t kBottom = 1, kTop = 2;

// Open addressing, Key -> (local id, plane flags). Empty slots have hi == ~0.
class Table {
 public:
  Table() { reset(1024); }
  // Returns the slot of `k`; `found` tells whether it was there.
  std::size_t find(const Key& k, bool& found) const {
    std::size_t i = KeyHash{}(k) & mask_;
    while (true) {
      const Entry& e = e_[i];
      if (e.key.hi == ~0ull) {
        found = false;
        return i;
      }
      if (e.key == k) {
        found = true;
        return i;
      }
      i = (i + 1) & mask_;
    }
  }
  std::uint32_t id(std::size_t slot) const { return e_[slot].id; }
  // Inserts at a slot returned by find (not found); may rehash.
  void insert(std::size_t slot, const Key& k, std::uint32_t id, std::uint8_t flags) {
    e_[slot] = Entry{k, id, flags};
    if (++size_ * 2 > e_.size()) grow();
  }
  // Entries with flag `f`, then empties the table.
  void take(std::uint8_t f, std::vector<std::pair<Key, std::uint32_t>>& out) {
    out.clear();
    for (const Entry& e : e_)
      if (e.key.hi != ~0ull && (e.flags & f)) out.push_back({e.key, e.id});
    std::fill(e_.begin(), e_.end(), Entry{});
    size_ = 0;
  }

 private:
  struct Entry {
    Key key;
    std::uint32_t id = 0;
    std::uint8_t flags = 0;
  };
  void reset(std::size_t cap) {
    e_.assign(cap, Entry{});
    mask_ = cap - 1;
    size_ = 0;
  }
  void grow() {
    std::vector<Entry> old = std::move(e_);
    reset(old.size() * 2);
    for (const Entry& e : old) {
      if (e.key.hi == ~0ull) continue;
      bool found;
      e_[find(e.key, found)] = e;
      ++size_;
    }
  }
  std::vector<Entry> e_;
  std::size_t mask_ = 0, size_ = 0;
};

struct ChunkOut {
  std::vector<Point3> points;
  std::vector<double> values;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<std::uint8_t> cases;
  std::vector<std::array<std::uint32_t, 3>> tris;
  std::vector<std::pair<Key, std::uint32_t>> bottom, top;
  VolumeStats stats;
};

struct Params {
  Job job = Job::decompose;
  Scheme scheme = Scheme::tptd;
  double alpha = -INFINITY, beta = INFINITY;  // interval
  double iso = NAN;                           // STD isovalue (decompose) or the isosurface level
};

// Per-cell mode for STD/CTD: 't' TPTD, 's' STD at w, 'n' neither (6-fold).
struct Mode {
  char kind = 'n';
  double w = NAN;
};

bool contains(double mn, double mx, double w) { return mn < w && w <= mx; }

Mode cell_mode(const Params& p, double mn, double mx) {
  Mode m;
  if (p.scheme != Scheme::std_single && p.scheme != Scheme::ctd) return m;
  if (p.job != Job::interval) {
    if (!std::isnan(p.iso) && contains(mn, mx, p.iso)) m = {'s', p.iso};
    return m;
  }
  const bool a = contains(mn, mx, p.alpha), b = contains(mn, mx, p.beta);
  if (p.scheme == Scheme::ctd && a && b) m.kind = 't';
  else if (a) m = {'s', p.alpha};
  else if (b) m = {'s', p.beta};
  return m;
}

class Worker {
 public:
  Worker(const Volume& v, const Params& p) : vol_(v), p_(p) {
    nx_ = v.dims[0];
    ny_ = v.dims[1];
    nz_ = v.dims[2];
    ns_ = nx_ * ny_ * nz_;
  }

  void run(std::size_t k0, std::size_t k1, ChunkOut& out, std::atomic<std::uint64_t>& done) {
    out_ = &out;
    std::vector<std::pair<Key, std::uint32_t>> carry;
    plane_[0].assign(nx_ * ny_, ~0u);
    plane_[1].assign(nx_ * ny_, ~0u);
    for (std::size_t k = k0; k < k1; ++k) {
      first_layer_ = k == k0;
      layer_ = k;
      for (const auto& e : carry) {
        bool found;
        const std::size_t s = table_.find(e.first, found);
        table_.insert(s, e.first, e.second, kBottom);
      }
      for (std::size_t j = 0; j + 1 < ny_; ++j) {
        for (std::size_t i = 0; i + 1 < nx_; ++i) cell(i, j, k);
      }
      table_.take(kTop, carry);
      if (k + 1 == k1) {  // corners on the chunk's top plane
        for (std::size_t q = 0; q < nx_ * ny_; ++q)
          if (plane_[1][q] != ~0u) carry.push_back({Key{nx_ * ny_ * (k + 1) + q, ~0ull}, plane_[1][q]});
      }
      std::swap(plane_[0], plane_[1]);
      std::fill(plane_[1].begin(), plane_[1].end(), ~0u);
      done.fetch_add((nx_ - 1) * (ny_ - 1), std::memory_order_relaxed);
      // Extrapolate the chunk's final sizes from the layers so far (reserving is cheap: pages
      // that are never written are never resident).
      const double scale = double(k1 - k0) / double(k + 1 - k0);
      auto grow = [&](auto& vec) {
        const double estimate = double(vec.size()) * scale;
        if (estimate > double(vec.capacity()))
          reserve_huge(vec, std::max(std::size_t(estimate * 1.25) + 1024, 2 * vec.capacity()));
      };
      grow(out.points);
      grow(out.values);
      grow(out.tets);
      grow(out.cases);
      grow(out.tris);
    }
    out.top = std::move(carry);
  }

 private:
  struct Base {
    std::uint64_t key;
    Point3 pos;
    double value;
    std::uint8_t flags;
    std::int64_t id;  // local output id, -1 until used
  };

  double sample(std::size_t i, std::size_t j, std::size_t k) const {
    return vol_.values[i + nx_ * (j + ny_ * k)];
  }

  void minmax(std::size_t i, std::size_t j, std::size_t k, double& mn, double& mx) const {
    mn = INFINITY;
    mx = -INFINITY;
    for (int c = 0; c < 8; ++c) {
      const double v = sample(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      mn = std::min(mn, v);
      mx = std::max(mx, v);
    }
  }

  std::uint32_t new_vertex(const Key& key, std::uint8_t flags, const Point3& pos, double value) {
    bool found;
    const std::size_t slot = table_.find(key, found);
    if (found) return table_.id(slot);
    const auto id = static_cast<std::uint32_t>(out_->points.size());
    out_->points.push_back(pos);
    out_->values.push_back(value);
    table_.insert(slot, key, id, flags);
    if (first_layer_ && (flags & kBottom)) out_->bottom.push_back({key, id});
    return id;
  }

  std::uint32_t base_id(int b) {
    Base& v = base_[b];
    if (v.id >= 0) return static_cast<std::uint32_t>(v.id);
    if (v.key < kFaceTag) {  // a corner: direct index in its plane
      const std::size_t in_plane = v.key % (nx_ * ny_);
      const int dz = v.key / (nx_ * ny_) == layer_ ? 0 : 1;
      std::uint32_t& slot = plane_[dz][in_plane];
      if (slot == ~0u) {
        slot = static_cast<std::uint32_t>(out_->points.size());
        out_->points.push_back(v.pos);
        out_->values.push_back(v.value);
        if (first_layer_ && dz == 0) out_->bottom.push_back({Key{v.key, ~0ull}, slot});
      }
      v.id = slot;
    } else {
      v.id = new_vertex(Key{v.key, ~0ull}, v.flags, v.pos, v.value);
    }
    return static_cast<std::uint32_t>(v.id);
  }

  // The point on segment (a, b) of base vertices where F = level.
  std::uint32_t cut_id(int a, int b, int level, double value) {
    if (base_[b].key < base_[a].key) std::swap(a, b);
    std::uint32_t* cached = nullptr;
    if (a < kCache && b < kCache) {
      cached = &cut_cache_[a][b][level];
      if (cut_stamp_[a][b][level] == stamp_) return *cached;
      cut_stamp_[a][b][level] = stamp_;
    }
    const std::uint32_t id = cut_lookup(a, b, level, value);
    if (cached) *cached = id;
    return id;
  }

  std::uint32_t cut_lookup(int a, int b, int level, double value) {
    const Base& A = base_[a];
    const Base& B = base_[b];
    const Key key{A.key, (B.key << 1) | std::uint64_t(level)};
    bool found;
    const std::size_t slot = table_.find(key, found);
    if (found) return table_.id(slot);
    const double t = (value - A.value) / (B.value - A.value);
    const Point3 pos{A.pos[0] + t * (B.pos[0] - A.pos[0]), A.pos[1] + t * (B.pos[1] - A.pos[1]),
                     A.pos[2] + t * (B.pos[2] - A.pos[2])};
    const auto id = static_cast<std::uint32_t>(out_->points.size());
    out_->points.push_back(pos);
    out_->values.push_back(value);
    const std::uint8_t flags = A.flags & B.flags;
    table_.insert(slot, key, id, flags);
    if (first_layer_ && (flags & kBottom)) out_->bottom.push_back({key, id});
    return id;
  }

  void cell(std::size_t i, std::size_t j, std::size_t k) {
    VolumeStats& st = out_->stats;
    Cell c;
    double mn = INFINITY, mx = -INFINITY;
    for (int q = 0; q < 8; ++q) {
      c.values[q] = sample(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
      mn = std::min(mn, c.values[q]);
      mx = std::max(mx, c.values[q]);
    }
    bool all_inside = true;
    if (p_.job == Job::interval) {
      if (mx < p_.alpha || mn > p_.beta) return;
      all_inside = p_.alpha <= mn && mx <= p_.beta;
    } else if (p_.job == Job::iso) {
      if (!contains(mn, mx, p_.iso)) return;
    }

    // Decompose.
    std::uint8_t code = 0;
    centre_vertex_ = -1;
    switch (p_.scheme) {
      case Scheme::five_fold: decompose_five_fold(c, int((i + j + k) % 2), d_); break;
      case Scheme::six_fold: decompose_six_fold(c, d_); break;
      case Scheme::tptd:
        saddles_ = cell_saddles(c);
        code = tptd_cell(c);
        break;
      case Scheme::std_single:
      case Scheme::ctd: {
        saddles_ = cell_saddles(c);
        const Mode m = cell_mode(p_, mn, mx);
        if (m.kind == 't') {
          code = tptd_cell(c);
          break;
        }
        std::array<bool, 6> force{};
        bool any = false;
        for (int f = 0; f < 6; ++f) {
          if (!saddles_.face[f].inside()) continue;
          const int axis = face_axis(f), side = face_side(f);
          std::size_t n[3] = {i, j, k};
          const std::size_t dim = vol_.dims[axis];
          if (side == 0 && n[axis] == 0) continue;
          if (side == 1 && n[axis] + 2 >= dim) continue;
          n[axis] = side == 0 ? n[axis] - 1 : n[axis] + 1;
          double nmn, nmx;
          minmax(n[0], n[1], n[2], nmn, nmx);
          const Mode nm = cell_mode(p_, nmn, nmx);
          const bool theirs =
              nm.kind == 't' || (nm.kind == 's' && face_ambiguous(c, saddles_, f, nm.w));
          const bool mine = m.kind == 's' && face_ambiguous(c, saddles_, f, m.w);
          if (theirs && !mine) {
            force[f] = true;
            any = true;
          }
        }
        no_surface_ = m.kind != 's';
        const StdResult r = decompose_std(c, saddles_, m.w, d_, any ? &force : nullptr);
        if (r.apex_body == 2) centre_vertex_ = int(d_.vertices.size()) - 1;  // the cell-centre apex
        forced_apex_ = r.apex_face >= 0 && force[r.apex_face];
        code = static_cast<std::uint8_t>(kStdCaseBase + static_cast<int>(r.std_case));
        if (!r.matched) ++st.std_unmatched;
        fixes_ = 0;
        for (int f = 0; f < 6; ++f) fixes_ += force[f];
        break;
      }
    }

    // Base vertices in world coordinates with their global keys.
    if (++stamp_ == 0) {  // wrapped: forget every cached cut point
      for (auto& x : cut_stamp_)
        for (auto& y : x) y[0] = y[1] = 0;
      stamp_ = 1;
    }
    const std::size_t idx[3] = {i, j, k};
    const std::size_t s0 = i + nx_ * (j + ny_ * k);
    base_.resize(d_.vertices.size());
    for (std::size_t t = 0; t < d_.vertices.size(); ++t) {
      const Vertex& v = d_.vertices[t];
      Base& b = base_[t];
      b.id = -1;
      for (int a = 0; a < 3; ++a)
        b.pos[a] = vol_.origin[a] + vol_.spacing[a] * (double(idx[a]) + v.position[a]);
      switch (v.kind) {
        case VertexKind::corner: {
          const int q = v.index;
          b.key = s0 + (q & 1) + nx_ * (((q >> 1) & 1) + ny_ * ((q >> 2) & 1));
          b.value = c.values[q];
          b.flags = (q & 4) ? kTop : kBottom;
          break;
        }
        case VertexKind::face_saddle: {
          const int f = v.index;
          const int q = face_corner(f, 0, 0);
          const std::uint64_t s = s0 + (q & 1) + nx_ * (((q >> 1) & 1) + ny_ * ((q >> 2) & 1));
          b.key = kFaceTag | (std::uint64_t(face_axis(f)) * ns_ + s);
          const auto qc = face_corners_cyclic(f);
          double fmn = c.values[qc[0]], fmx = fmn;
          for (int e = 1; e < 4; ++e) {
            fmn = std::min(fmn, c.values[qc[e]]);
            fmx = std::max(fmx, c.values[qc[e]]);
          }
          b.value = std::clamp(v.value, fmn, fmx);
          b.flags = f == 4 ? kBottom : f == 5 ? kTop : 0;
          break;
        }
        case VertexKind::body_saddle:
          b.key = kBodyTag | (std::uint64_t(s0) * 2 + std::uint64_t(v.index));
          b.value = std::clamp(v.value, mn, mx);
          b.flags = 0;
          break;
      }
    }

    if (p_.job == Job::iso || (p_.job == Job::interval && !all_inside)) exact_sides(c);

    // Emit.
    const std::size_t tets_before = out_->tets.size(), tris_before = out_->tris.size();
    if (p_.job == Job::iso) {
      for (const auto& t : d_.tets) march(t);
    } else if (p_.job == Job::decompose || all_inside) {
      for (const auto& t : d_.tets) {
        out_->tets.push_back({base_id(t[0]), base_id(t[1]), base_id(t[2]), base_id(t[3])});
        out_->cases.push_back(code);
      }
    } else {
      for (const auto& t : d_.tets) {
        double f[4];
        std::uint64_t key[4];
        for (int q = 0; q < 4; ++q) {
          f[q] = base_[t[q]].value;
          key[q] = base_[t[q]].key;
        }
        const int n = clip_tet(f, key, p_.alpha, p_.beta, pieces_);
        for (int e = 0; e < n; ++e) {
          std::array<std::uint32_t, 4> out;
          for (int q = 0; q < 4; ++q) {
            const ClipRef& r = pieces_[e][q];
            out[q] = r.i == r.j ? base_id(t[r.i])
                                : cut_id(t[r.i], t[r.j], r.level,
                                         r.level == 0 ? p_.alpha : p_.beta);
          }
          out_->tets.push_back(out);
          out_->cases.push_back(code);
        }
      }
    }
    if (out_->tets.size() > tets_before || out_->tris.size() > tris_before) {
      ++st.cells_met;
      ++st.cells_per_case[code];
      if (p_.scheme == Scheme::std_single || p_.scheme == Scheme::ctd) {
        st.pyramid_fixes += fixes_;
        st.cells_no_surface += no_surface_;
        st.std_forced_apex += forced_apex_;
      }
    }
    fixes_ = 0;
    no_surface_ = false;
    forced_apex_ = false;
  }

  // The clip (interval volumes) and the marching (isosurfaces) classify the base vertices by their
  // double values against the thresholds; a face or body saddle's double value (F at its rounded
  // position) can be on the wrong side of a threshold within an ulp or so of its exact critical
  // value, which changes the topology (finding FZ2: CTD on V(0, 0.042857142857142864) of
  // -0.7 0.9 0.5 -1 0.6 -0.6 -0.3 1). Each such value is replaced by the nearest double on the
  // exact side (the threshold itself where the exact value equals it). Corners are exact already.
  // The replacement depends only on the vertex's own exact value and double value, so two cells
  // that share a face saddle classify it alike.
  void exact_sides(const Cell& c) {
    bool any = false;
    for (const Vertex& v : d_.vertices) any = any || v.kind != VertexKind::corner;
    if (!any) return;
    auto adjust = [&](double w) {
      const std::vector<signed char> sign = detail::vertex_value_signs(c, saddles_, d_, w, centre_vertex_);
      for (std::size_t t = 0; t < d_.vertices.size(); ++t) {
        if (d_.vertices[t].kind == VertexKind::corner) continue;
        double& x = base_[t].value;
        const int sg = sign[t];
        if (p_.job == Job::iso) {  // march: x >= w is above
          if (sg >= 0 && !(x >= w)) x = sg == 0 ? w : std::nextafter(w, INFINITY);
          else if (sg < 0 && x >= w) x = std::nextafter(w, -INFINITY);
          continue;
        }
        // clip_tet: x < alpha below, x > beta above, x == alpha or beta on a cap.
        if (sg == 0) x = w;
        else if (sg < 0 && !(x < w)) x = std::nextafter(w, -INFINITY);
        else if (sg > 0 && !(x > w)) x = std::nextafter(w, INFINITY);
      }
    };
    if (p_.job == Job::iso) {
      adjust(p_.iso);
      return;
    }
    // alpha first, then beta: a value moved up to beta's side stays above alpha (unless alpha and
    // beta are adjacent doubles, where nothing lies strictly between them).
    if (!std::isinf(p_.alpha)) adjust(p_.alpha);
    if (!std::isinf(p_.beta)) adjust(p_.beta);
  }

  // TPTD; where it throws (a case the core cannot yet build), the centre fallback, counted.
  std::uint8_t tptd_cell(const Cell& c) {
    if (saddles_.face_count == 0 && saddles_.body.count == 0) {  // case (i) is the 6-fold
      decompose_six_fold(c, d_);
      return static_cast<std::uint8_t>(TptdCase::i);
    }
    try {
      decompose_tptd(c, saddles_, d_);
      return static_cast<std::uint8_t>(d_.decisions.tptd_case);
    } catch (const std::exception&) {
      decompose_centre_fallback(c, saddles_, d_);
      centre_vertex_ = int(d_.vertices.size()) - 1;  // the Steiner point is the last vertex
      ++out_->stats.tptd_fallbacks;
      return static_cast<std::uint8_t>(classify_tptd(saddles_.face_count, saddles_.body.count));
    }
  }

  void march(const std::array<int, 4>& t) {
    const double w = p_.iso;
    int mask = 0;
    for (int q = 0; q < 4; ++q) mask |= (base_[t[q]].value >= w ? 1 : 0) << q;
    const int n = __builtin_popcount(unsigned(mask));
    if (n == 0 || n == 4) return;
    auto x = [&](int a, int b) { return cut_id(t[a], t[b], 0, w); };
    if (n == 1 || n == 3) {
      static constexpr int kPerm[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
      int a = 0;
      for (int q = 0; q < 4; ++q)
        if (((mask >> q) & 1) == (n == 1 ? 1 : 0)) a = q;
      const int* p = kPerm[a];
      const std::uint32_t ab = x(p[0], p[1]), ac = x(p[0], p[2]), ad = x(p[0], p[3]);
      if (n == 1) out_->tris.push_back({ab, ad, ac});  // p[0] above: normal towards it
      else out_->tris.push_back({ab, ac, ad});
      return;
    }
    // Two above {a, b}, two below {c, d}, with (a, b, c, d) an even permutation.
    int p[4];
    switch (mask) {
      case 0b0011: p[0] = 0, p[1] = 1, p[2] = 2, p[3] = 3; break;
      case 0b0101: p[0] = 0, p[1] = 2, p[2] = 3, p[3] = 1; break;
      case 0b1001: p[0] = 0, p[1] = 3, p[2] = 1, p[3] = 2; break;
      case 0b0110: p[0] = 1, p[1] = 2, p[2] = 0, p[3] = 3; break;
      case 0b1010: p[0] = 1, p[1] = 3, p[2] = 2, p[3] = 0; break;
      default: p[0] = 2, p[1] = 3, p[2] = 0, p[3] = 1; break;  // 0b1100
    }
    const std::uint32_t ac = x(p[0], p[2]), ad = x(p[0], p[3]), bd = x(p[1], p[3]),
                        bc = x(p[1], p[2]);
    out_->tris.push_back({ac, bd, ad});
    out_->tris.push_back({ac, bc, bd});
  }

  static constexpr int kCache = 16;
  std::uint32_t cut_cache_[kCache][kCache][2];
  std::uint32_t cut_stamp_[kCache][kCache][2] = {};
  std::uint32_t stamp_ = 0;
  std::size_t layer_ = 0;
  std::vector<std::uint32_t> plane_[2];
  const Volume& vol_;
  Params p_;
  std::size_t nx_, ny_, nz_, ns_;
  ChunkOut* out_ = nullptr;
  bool first_layer_ = false;
  Table table_;
  Decomposition d_;
  CellSaddles saddles_;
  std::vector<Base> base_;
  std::array<ClipRef, 4> pieces_[kMaxClipTets];
  int fixes_ = 0;
  bool no_surface_ = false;
  int centre_vertex_ = -1;     // a Steiner point at the cell centre in d_ (STD / fallback), or -1
  bool forced_apex_ = false;  // STD cell built as pyramids from a forced face's saddle  // STD/CTD cell holding no isosurface it keeps (6-fold, STD code i)
};

void add_stats(VolumeStats& into, const VolumeStats& s) {
  into.cells_met += s.cells_met;
  for (int c = 0; c < kCaseCodes; ++c) into.cells_per_case[c] += s.cells_per_case[c];
  into.std_unmatched += s.std_unmatched;
  into.pyramid_fixes += s.pyramid_fixes;
  into.cells_no_surface += s.cells_no_surface;
  into.std_forced_apex += s.std_forced_apex;
  into.tptd_fallbacks += s.tptd_fallbacks;
}

struct Output {
  TetMesh* tets = nullptr;
  TriMesh* tris = nullptr;
};

// Joins chunk outputs in order into the final mesh: a vertex on a chunk's bottom plane may
// already exist in the chunk below (found through that chunk's top-plane list).
class Merger {
 public:
  Merger(Output o, std::size_t chunks) : o_(o), chunks_(chunks) {
    points().clear();
    values().clear();
    if (o_.tets) {
      o_.tets->tets.clear();
      o_.tets->tet_case.clear();
    } else {
      o_.tris->triangles.clear();
    }
  }
  void add(std::size_t c, ChunkOut& ch, VolumeStats& s) {
    remap_.assign(ch.points.size(), ~0u);
    for (const auto& [key, local] : ch.bottom) {
      const auto it = below_.find(key);
      if (it != below_.end()) remap_[local] = it->second;
    }
    std::size_t fresh = 0;
    for (auto& r : remap_) fresh += r == ~0u;
    if (points().size() + fresh >= 0xFFFFFFFFull)
      throw std::length_error("more than 2^32-1 output vertices");
    // Capacity: extrapolate from the chunks so far (untouched reserve costs no memory).
    const double scale = double(chunks_) / double(c + 1) * 1.1;
    auto ensure = [&](auto& v, std::size_t add) {
      const std::size_t need = v.size() + add;
      if (need > v.capacity())
        reserve_huge(v, std::max({need, std::size_t(double(need) * scale), 2 * v.capacity()}));
    };
    ensure(points(), fresh);
    ensure(values(), fresh);
    auto next = static_cast<std::uint32_t>(points().size());
    for (std::size_t l = 0; l < remap_.size(); ++l) {
      if (remap_[l] != ~0u) continue;
      remap_[l] = next++;
      points().push_back(ch.points[l]);
      values().push_back(ch.values[l]);
    }
    below_.clear();
    for (const auto& [key, local] : ch.top) below_.emplace(key, remap_[local]);
    const auto& r = remap_;
    if (o_.tets) {
      ensure(o_.tets->tets, ch.tets.size());
      ensure(o_.tets->tet_case, ch.tets.size());
      for (const auto& t : ch.tets) o_.tets->tets.push_back({r[t[0]], r[t[1]], r[t[2]], r[t[3]]});
      o_.tets->tet_case.insert(o_.tets->tet_case.end(), ch.cases.begin(), ch.cases.end());
    } else {
      ensure(o_.tris->triangles, ch.tris.size());
      for (const auto& t : ch.tris) o_.tris->triangles.push_back({r[t[0]], r[t[1]], r[t[2]]});
    }
    add_stats(s, ch.stats);
    ch = ChunkOut{};
  }
  std::vector<Point3>& points() { return o_.tets ? o_.tets->points : o_.tris->points; }
  std::vector<double>& values() { return o_.tets ? o_.tets->point_values : o_.tris->point_values; }

 private:
  Output o_;
  std::size_t chunks_;
  std::vector<std::uint32_t> remap_;
  std::unordered_map<Key, std::uint32_t, KeyHash> below_;
};

void run(const Volume& vol, const Params& p, const VolumeOptions& opt, Output o,
         VolumeStats* stats) {
  check_volume(vol);
  const auto t0 = Clock::now();
  const std::size_t layers = vol.dims[2] - 1;
  unsigned threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, layers));
  // Chunks of layers, taken in order; the result does not depend on the split. The calling
  // thread joins finished chunks in order while the workers go on.
  const std::size_t chunks = threads == 1 ? 1 : std::min<std::size_t>(layers, threads * 4);
  std::vector<ChunkOut> out(chunks);
  std::vector<char> finished(chunks, 0);
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> done{0};
  std::atomic<std::uint64_t> layers_done{0}, points_done{0}, elements_done{0};
  unsigned running = threads;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable cv;
  auto work = [&] {
    try {
      Worker w(vol, p);
      for (std::size_t c; (c = next.fetch_add(1)) < chunks;) {
        const std::size_t k0 = layers * c / chunks, k1 = layers * (c + 1) / chunks;
        // Reserve from the sizes per layer of the chunks finished so far (capacity only: the
        // output does not depend on it).
        const std::uint64_t lay = layers_done.load(), pts = points_done.load(),
                            els = elements_done.load();
        if (lay > 0) {
          const double f = double(k1 - k0) / double(lay) * 1.2;
          reserve_huge(out[c].points, std::size_t(double(pts) * f));
          reserve_huge(out[c].values, std::size_t(double(pts) * f));
          if (p.job == Job::iso) {
            reserve_huge(out[c].tris, std::size_t(double(els) * f));
          } else {
            reserve_huge(out[c].tets, std::size_t(double(els) * f));
            reserve_huge(out[c].cases, std::size_t(double(els) * f));
          }
        }
        w.run(k0, k1, out[c], done);
        points_done += out[c].points.size();
        elements_done += out[c].tets.size() + out[c].tris.size();
        layers_done += k1 - k0;
        std::lock_guard<std::mutex> lock(mutex);
        finished[c] = 1;
        cv.notify_all();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      next = chunks;
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    cv.notify_all();
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);

  VolumeStats s;
  s.cells = std::uint64_t(vol.dims[0] - 1) * (vol.dims[1] - 1) * layers;
  s.threads = threads;
  Merger merger(o, chunks);
  const double total = double(s.cells);
  auto t1 = t0;
  bool extract_done = false;
  std::size_t merged = 0;
  try {
    std::unique_lock<std::mutex> lock(mutex);
    while (merged < chunks) {
      if (error) break;
      if (!extract_done && running == 0) {
        extract_done = true;
        t1 = Clock::now();
      }
      if (finished[merged] && chunks > 1) {
        lock.unlock();
        merger.add(merged, out[merged], s);
        ++merged;
        lock.lock();
        continue;
      }
      if (running == 0 && chunks == 1) break;
      cv.wait_for(lock, std::chrono::milliseconds(100));
      if (opt.progress && running > 0) {
        lock.unlock();
        opt.progress(double(done.load()) / total);
        lock.lock();
      }
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::current_exception();
    next = chunks;
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (!extract_done) t1 = Clock::now();
  if (chunks == 1) {  // nothing to join
    add_stats(s, out[0].stats);
    merger.points() = std::move(out[0].points);
    merger.values() = std::move(out[0].values);
    if (o.tets) {
      o.tets->tets = std::move(out[0].tets);
      o.tets->tet_case = std::move(out[0].cases);
    } else {
      o.tris->triangles = std::move(out[0].tris);
    }
  }
  s.vertices = merger.points().size();
  s.tets = o.tets ? o.tets->tets.size() : 0;
  s.triangles = o.tris ? o.tris->triangles.size() : 0;
  const auto t2 = Clock::now();
  s.seconds_extract = std::chrono::duration<double>(t1 - t0).count();
  s.seconds_merge = std::chrono::duration<double>(t2 - t1).count();
  if (stats) *stats = s;
}

}  // namespace

void check_volume(const Volume& v) {
  for (int a = 0; a < 3; ++a)
    if (v.dims[a] < 2) throw std::invalid_argument("a volume needs at least 2 samples per axis");
  const std::size_t n = v.dims[0] * v.dims[1] * v.dims[2];
  if (n / v.dims[0] / v.dims[1] != v.dims[2] || n > (std::size_t(1) << 40))
    throw std::invalid_argument("volume too large");
  if (v.values.size() != n) throw std::invalid_argument("volume: values.size() != nx*ny*nz");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(v.spacing[a]) || !(v.spacing[a] > 0) || !std::isfinite(v.origin[a]))
      throw std::invalid_argument("volume: spacing must be finite and > 0, origin finite");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v.values[i]))
      throw std::invalid_argument("volume: sample " + std::to_string(i) + " is NaN or Inf");
}

TetMesh decompose_volume(const Volume& volume, const VolumeOptions& options, double iso,
                         VolumeStats* stats) {
  Params p;
  p.job = Job::decompose;
  p.scheme = options.scheme;
  p.iso = iso;
  TetMesh m;
  run(volume, p, options, Output{&m, nullptr}, stats);
  return m;
}

TetMesh interval_volume(const Volume& volume, double alpha, double beta,
                        const VolumeOptions& options, VolumeStats* stats) {
  if (std::isnan(alpha) || std::isnan(beta)) throw std::invalid_argument("alpha or beta is NaN");
  if (alpha > beta) throw std::invalid_argument("alpha > beta");
  Params p;
  p.job = Job::interval;
  p.scheme = options.scheme;
  p.alpha = alpha;
  p.beta = beta;
  TetMesh m;
  if (!(alpha < beta)) {  // a zero-thickness interval has no volume
    check_volume(volume);
    if (stats) *stats = VolumeStats{};
    return m;
  }
  run(volume, p, options, Output{&m, nullptr}, stats);
  return m;
}

TriMesh isosurface(const Volume& volume, double w, const VolumeOptions& options,
                   VolumeStats* stats) {
  if (!std::isfinite(w)) throw std::invalid_argument("the isovalue must be finite");
  Params p;
  p.job = Job::iso;
  p.scheme = options.scheme;
  p.iso = w;
  TriMesh m;
  run(volume, p, options, Output{nullptr, &m}, stats);
  return m;
}

std::string case_code_name(int code) {
  static const char* tptd[] = {"tptd i", "tptd ii", "tptd iii", "tptd iv", "tptd v"};
  static const char* std_[] = {"std i", "std ii", "std iii", "std iv"};
  if (code == 0) return "5/6fold";
  if (code >= 1 && code <= 5) return tptd[code - 1];
  if (code >= 11 && code <= 14) return std_[code - 11];
  return "";
}

}  // namespace tptd::volume
