// Cell-by-cell comparison of a mesh with the trilinear topology (cell_pieces.h).
#include "tptd/verify/cell_pieces.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "global_exact.h"
#include "tptd/verify/exact_analysis.h"

namespace tptd::verify {
namespace {

// Rank over Z/2 of a set of rows (bit sets over `columns` columns).
class Z2Rank {
 public:
  explicit Z2Rank(std::size_t columns) : words_((columns + 63) / 64), pivot_(columns, -1) {}
  // Adds a row given by its set columns; returns true when it raised the rank.
  bool add(const std::vector<std::size_t>& columns) {
    std::vector<std::uint64_t> row(words_, 0);
    for (std::size_t c : columns) row[c / 64] ^= std::uint64_t(1) << (c % 64);
    for (;;) {
      std::size_t w = 0;
      while (w < words_ && row[w] == 0) ++w;
      if (w == words_) return false;
      const std::size_t col = w * 64 + std::size_t(__builtin_ctzll(row[w]));
      if (pivot_[col] < 0) {
        pivot_[col] = int(rows_.size());
        rows_.push_back(std::move(row));
        return true;
      }
      const auto& p = rows_[std::size_t(pivot_[col])];
      for (std::size_t k = w; k < words_; ++k) row[k] ^= p[k];
    }
  }
  std::size_t rank() const { return rows_.size(); }

 private:
  std::size_t words_;
  std::vector<int> pivot_;
  std::vector<std::vector<std::uint64_t>> rows_;
};

using Simplex = std::vector<std::size_t>;  // sorted distinct vertex ids

// Index of a simplex in a sorted unique list.
std::size_t index_of(const std::vector<Simplex>& list, const Simplex& s) {
  return std::size_t(std::lower_bound(list.begin(), list.end(), s) - list.begin());
}

Topology trivial_topology(bool all_above) {
  Topology t;
  SetTopology full;
  full.betti = {1, 0, 0};
  full.corners.fill(0);
  SetTopology empty;
  (all_above ? t.plus : t.minus) = full;
  (all_above ? t.minus : t.plus) = empty;
  t.surface = {};
  return t;
}

// The trilinear topology of one cell at one threshold: from the signs when the corners are all on
// one side, else by the exact analysis.
struct CellAt {
  bool ok = true;
  Topology topology;
  std::string configuration;
};

CellAt cell_at(const detail::IsoValue& w, const Cell& cell, const std::array<int, 8>& sign,
               const std::optional<ExactAnalysis>& analysis) {
  CellAt out;
  int pos = 0, neg = 0;
  for (int s : sign) pos += s > 0, neg += s < 0;
  if (pos == 8 || neg == 8) {
    out.topology = trivial_topology(pos == 8);
    return out;
  }
  if (pos + neg < 8 || !analysis) {
    out.ok = false;
    return out;
  }
  const detail::CellLocation loc = detail::locate_in_cell(w, cell, *analysis, false);
  if (loc.kind != detail::CellLocation::located) {
    out.ok = false;
    return out;
  }
  Topology t = morse_topology(*analysis)[std::size_t(loc.interval)];
  if (!t.decided()) t = mc33_topology(*analysis)[std::size_t(loc.interval)];
  if (!t.decided()) {
    out.ok = false;
    return out;
  }
  out.topology = t;
  out.configuration = mc33_configuration(*analysis, loc.interval);
  return out;
}

// Element -> cell assignment in grid index coordinates.
struct Frame {
  const Grid& grid;
  MeshFrame frame;
  double tol;
  std::array<double, 3> to_grid(const Point3& p) const {
    if (frame == MeshFrame::index) return p;
    std::array<double, 3> g;
    for (int a = 0; a < 3; ++a) g[a] = (p[a] - grid.origin[a]) / grid.spacing[a];
    return g;
  }
};

constexpr std::uint64_t kStraddles = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint64_t kOutside = kStraddles - 1;

template <std::size_t N>
std::uint64_t cell_of(const Frame& f, const std::vector<Point3>& points,
                      const std::array<std::uint32_t, N>& e, std::vector<std::uint8_t>& skipped) {
  const auto& dims = f.grid.dims;
  std::array<std::array<double, 3>, N> g;
  std::array<double, 3> lo, hi, centre{0, 0, 0};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t v = 0; v < N; ++v) {
    g[v] = f.to_grid(points[e[v]]);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], g[v][a]);
      hi[a] = std::max(hi[a], g[v][a]);
      centre[a] += g[v][a] / double(N);
    }
  }
  std::array<std::size_t, 3> c{};
  bool fits = true;
  for (int a = 0; a < 3; ++a) {
    const double top = double(dims[a] - 2);
    const double cf = std::clamp(std::floor(centre[a]), 0.0, top);
    c[a] = std::size_t(cf);
    if (!(lo[a] >= cf - f.tol && hi[a] <= cf + 1 + f.tol)) fits = false;
  }
  if (fits) return c[0] + dims[0] * (c[1] + dims[1] * std::uint64_t(c[2]));
  // Skip every cell the bounding box meets.
  std::array<std::size_t, 3> from{}, to{};
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    const double top = double(dims[a] - 2);
    const double l = std::floor(lo[a] - f.tol), h = std::floor(hi[a] + f.tol);
    if (!(h >= 0 && l <= top)) inside = false;
    from[a] = std::size_t(std::clamp(l, 0.0, top));
    to[a] = std::size_t(std::clamp(h, 0.0, top));
  }
  if (!inside) return kOutside;
  for (std::size_t k = from[2]; k <= to[2]; ++k)
    for (std::size_t j = from[1]; j <= to[1]; ++j)
      for (std::size_t i = from[0]; i <= to[0]; ++i) skipped[i + dims[0] * (j + dims[1] * k)] = 1;
  return kStraddles;
}

// The Z/2 Betti numbers of the elements of one cell, vertices merged by exact coordinates.
template <std::size_t N>
Betti piece_betti(const std::vector<Point3>& points, const std::vector<std::array<std::uint32_t, N>>& elements,
                  const std::uint64_t* begin, const std::uint64_t* end, std::size_t& degenerate) {
  std::vector<std::pair<Point3, std::uint32_t>> verts;
  for (const std::uint64_t* it = begin; it != end; ++it)
    for (std::uint32_t v : elements[std::size_t(*it & 0xffffffffu)]) {
      const Point3& p = points[v];
      verts.push_back({{p[0] + 0.0, p[1] + 0.0, p[2] + 0.0}, v});
    }
  std::sort(verts.begin(), verts.end());
  std::vector<std::pair<std::uint32_t, std::size_t>> local;  // mesh index -> merged id
  std::size_t next = 0;
  for (std::size_t i = 0; i < verts.size(); ++i) {
    if (i > 0 && verts[i].first != verts[i - 1].first) ++next;
    local.push_back({verts[i].second, next});
  }
  std::sort(local.begin(), local.end());
  std::vector<std::vector<std::size_t>> simplices;
  for (const std::uint64_t* it = begin; it != end; ++it) {
    std::vector<std::size_t> s;
    for (std::uint32_t v : elements[std::size_t(*it & 0xffffffffu)])
      s.push_back(std::lower_bound(local.begin(), local.end(), std::make_pair(v, std::size_t(0)))->second);
    std::vector<std::size_t> sorted = s;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) ++degenerate;
    simplices.push_back(std::move(s));
  }
  return z2_betti(simplices);
}

struct Scan {
  CellPieces out;
  std::vector<std::uint64_t> keys;  // (cell << 32) | element, sorted
  std::vector<std::uint8_t> skipped;
};

template <std::size_t N>
Scan assign(const Grid& grid, const std::vector<Point3>& points,
            const std::vector<std::array<std::uint32_t, N>>& elements, const CellPiecesOptions& opt) {
  Scan s;
  const Frame f{grid, opt.frame, opt.tolerance};
  s.skipped.assign((grid.dims[0] - 1) * (grid.dims[1] - 1) * (grid.dims[2] - 1) == 0 ? 0 : grid.values.size(), 0);
  s.out.elements = elements.size();
  s.keys.reserve(elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const std::uint64_t c = cell_of(f, points, elements[e], s.skipped);
    if (c == kStraddles) ++s.out.straddling_elements;
    else if (c == kOutside) ++s.out.straddling_elements, ++s.out.elements_outside;
    else s.keys.push_back((c << 32) | std::uint64_t(e));
  }
  std::sort(s.keys.begin(), s.keys.end());
  return s;
}

template <std::size_t N>
std::string check_input(const Grid& grid, const std::vector<Point3>& points,
                        const std::vector<std::array<std::uint32_t, N>>& elements) {
  for (std::size_t d : grid.dims)
    if (d < 2) return "every grid dimension must be at least 2";
  if (grid.values.size() != grid.dims[0] * grid.dims[1] * grid.dims[2])
    return "sample count does not match the dimensions";
  if (double(grid.values.size()) >= 4294967296.0) return "grid too large (more than 2^32 samples)";
  if (elements.size() >= (std::size_t(1) << 32)) return "more than 2^32 elements";
  for (const Point3& p : points)
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return "non-finite coordinates";
  for (const auto& e : elements)
    for (std::uint32_t v : e)
      if (v >= points.size()) return "element index out of range";
  return "";
}

// The shared scan: for every cell in order, `trilinear(i, j, k, piece)` fills the trilinear side
// (returns false when undecided, true with piece.trilinear set; an empty trilinear piece with no
// elements is skipped by the caller's `nonempty`).
template <std::size_t N, class Nonempty, class Trilinear>
CellPieces scan_cells(const Grid& grid, const std::vector<Point3>& points,
                      const std::vector<std::array<std::uint32_t, N>>& elements, const CellPiecesOptions& opt,
                      Nonempty nonempty, Trilinear trilinear) {
  if (std::string why = check_input(grid, points, elements); !why.empty()) {
    CellPieces bad;
    bad.message = why;
    return bad;
  }
  Scan s = assign(grid, points, elements, opt);
  CellPieces& out = s.out;
  const std::size_t nx = grid.dims[0], ny = grid.dims[1], nz = grid.dims[2];
  const std::size_t total = (nx - 1) * (ny - 1) * (nz - 1);
  std::size_t next = 0;
  for (std::size_t k = 0; k + 1 < nz; ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        if (opt.progress && (out.cells_scanned & 0xffff) == 0) opt.progress(double(out.cells_scanned) / double(total));
        ++out.cells_scanned;
        const std::uint64_t id = i + nx * (j + ny * std::uint64_t(k));
        const std::size_t first = next;
        while (next < s.keys.size() && (s.keys[next] >> 32) == id) ++next;
        const std::size_t count = next - first;
        if (s.skipped[id]) {
          ++out.cells_skipped;
          continue;
        }
        if (count == 0 && !nonempty(i, j, k)) continue;
        CellPiece piece;
        piece.cell = {i, j, k};
        piece.elements = count;
        if (!trilinear(i, j, k, piece)) {
          ++out.cells_undecided;
          continue;
        }
        ++out.cells_compared;
        if (count)
          piece.mesh = piece_betti(points, elements, s.keys.data() + first, s.keys.data() + next,
                                   piece.degenerate_elements);
        const bool wrong = !(piece.mesh == piece.trilinear);
        if (!wrong && piece.degenerate_elements == 0) continue;
        out.cells_wrong += wrong;
        out.cells_degenerate += piece.degenerate_elements > 0;
        if (out.first.size() < opt.max_report) out.first.push_back(piece);
        if (!opt.compare_all && out.first.size() >= opt.max_report) {
          out.complete = false;
          return out;
        }
      }
  if (opt.progress) opt.progress(1.0);
  return out;
}

Cell cell_values(const Grid& g, std::size_t i, std::size_t j, std::size_t k) {
  Cell c;
  for (int q = 0; q < 8; ++q) c.values[q] = g.at(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
  return c;
}

ExactAnalysis analysis_of(const Cell& c) {
  AnalysisOptions ao;
  ao.validity = false;
  return analyze_exact(c, nullptr, ao);
}

}  // namespace

Betti z2_betti(const std::vector<std::vector<std::size_t>>& input) {
  // All faces of all simplices, by dimension.
  std::array<std::vector<Simplex>, 4> faces;
  for (const auto& in : input) {
    Simplex s = in;
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    if (s.empty() || s.size() > 4) throw std::invalid_argument("z2_betti: a simplex needs 1..4 vertices");
    const unsigned n = unsigned(s.size());
    for (unsigned mask = 1; mask < (1u << n); ++mask) {
      Simplex f;
      for (unsigned b = 0; b < n; ++b)
        if (mask & (1u << b)) f.push_back(s[b]);
      faces[f.size() - 1].push_back(std::move(f));
    }
  }
  for (auto& list : faces) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  // rank of the boundary map from dimension d to d - 1
  std::array<std::size_t, 4> rank{0, 0, 0, 0};
  for (int d = 1; d <= 3; ++d) {
    Z2Rank r(faces[d - 1].size());
    for (const Simplex& s : faces[d]) {
      std::vector<std::size_t> cols;
      for (std::size_t drop = 0; drop < s.size(); ++drop) {
        Simplex f;
        for (std::size_t q = 0; q < s.size(); ++q)
          if (q != drop) f.push_back(s[q]);
        cols.push_back(index_of(faces[d - 1], f));
      }
      r.add(cols);
    }
    rank[d] = r.rank();
  }
  Betti b;
  b.b0 = int(faces[0].size() - rank[1]);
  b.b1 = int(faces[1].size() - rank[1] - rank[2]);
  b.b2 = int(faces[2].size() - rank[2] - rank[3]);
  return b;
}

CellPieces compare_cell_pieces(const Grid& grid, const Rational& w, const TriMesh& mesh,
                               const CellPiecesOptions& opt) {
  const detail::IsoValue iso(parse_rational(w.text));
  auto signs = [&](const Cell& c) {
    std::array<int, 8> s;
    for (int q = 0; q < 8; ++q) s[q] = iso.compare_sample(c.values[q]);
    return s;
  };
  auto nonempty = [&](std::size_t i, std::size_t j, std::size_t k) {
    int pos = 0, neg = 0;
    for (int s : signs(cell_values(grid, i, j, k))) pos += s > 0, neg += s < 0;
    return pos != 8 && neg != 8;
  };
  auto trilinear = [&](std::size_t i, std::size_t j, std::size_t k, CellPiece& piece) {
    const Cell c = cell_values(grid, i, j, k);
    const std::array<int, 8> s = signs(c);
    int pos = 0, neg = 0;
    for (int q : s) pos += q > 0, neg += q < 0;
    std::optional<ExactAnalysis> a;
    if (pos + neg == 8 && pos != 8 && neg != 8) a = analysis_of(c);
    const CellAt at = cell_at(iso, c, s, a);
    if (!at.ok) return false;
    piece.trilinear = at.topology.surface;
    piece.configuration = at.configuration;
    return true;
  };
  return scan_cells(grid, mesh.points, mesh.triangles, opt, nonempty, trilinear);
}

CellPieces compare_cell_pieces(const Grid& grid, const Rational& a, const Rational& b, const TetMesh& mesh,
                               const CellPiecesOptions& opt) {
  if (compare_rationals(a, b) >= 0) {
    CellPieces bad;
    bad.message = "the interval needs A < B";
    return bad;
  }
  const detail::IsoValue ia(parse_rational(a.text)), ib(parse_rational(b.text));
  struct Signs {
    std::array<int, 8> a, b;
    int inside = 0, below = 0, above = 0;
  };
  auto signs = [&](const Cell& c) {
    Signs s;
    for (int q = 0; q < 8; ++q) {
      s.a[q] = ia.compare_sample(c.values[q]);
      s.b[q] = ib.compare_sample(c.values[q]);
      s.inside += s.a[q] > 0 && s.b[q] < 0;
      s.below += s.a[q] < 0;
      s.above += s.b[q] > 0;
    }
    return s;
  };
  auto nonempty = [&](std::size_t i, std::size_t j, std::size_t k) {
    const Signs s = signs(cell_values(grid, i, j, k));
    return s.below != 8 && s.above != 8;
  };
  auto trilinear = [&](std::size_t i, std::size_t j, std::size_t k, CellPiece& piece) {
    const Cell c = cell_values(grid, i, j, k);
    const Signs s = signs(c);
    if (s.inside == 8) {
      piece.trilinear = {1, 0, 0};
      return true;
    }
    std::optional<ExactAnalysis> an;
    an = analysis_of(c);
    const CellAt at_a = cell_at(ia, c, s.a, an), at_b = cell_at(ib, c, s.b, an);
    if (!at_a.ok || !at_b.ok) return false;
    piece.trilinear = interval_volume_from(at_a.topology, at_b.topology);
    piece.configuration = at_a.configuration;
    piece.configuration_b = at_b.configuration;
    return true;
  };
  return scan_cells(grid, mesh.points, mesh.tets, opt, nonempty, trilinear);
}

}  // namespace tptd::verify
