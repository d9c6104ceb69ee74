// The exact global topology of a grid (docs/verification.md, "Whole grids: exact global topology").
//
//   b0(U+)  union-find over the grid vertices above w: the vertices of one grid edge above w, and
//           the corners one cell's exact corner partition puts in one component of U+ n C.
//   chi(U+) additive over the open strata: chi = sum_C chi(U+ n C) + sum_s (1 - n_s) chi_c(U+ n s)
//           over the vertices, open edges and open faces s, n_s the number of cells containing s.
//   b2(U+)  the components of the complement {F < w} that contain no vertex on the box boundary;
//           they are the union-find classes of the vertices below w (same construction for U-).
//   b1      b0 + b2 - chi.
//   S       Mayer-Vietoris on B = U+ u U-, U+ n U- = S.
// Cells whose corners are all on one side of w are decided by signs (F > w on the whole cell, by
// the maximum principle); a crossing cell along one of whose axes F is monotone by one face of it
// (monotone_cell.h, docs fact 8) unless w is one of its critical-value candidates; every other cell
// gets verify's exact analysis, w is located among its levels exactly, and its topology is method
// M's (method C's where M is undecided). The cell pass and the lower strata run in z slabs, one per
// thread (GlobalOptions::threads), merged in slab order.
#include "tptd/verify/global_topology.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "global_exact.h"
#include "monotone_cell.h"
#include "tptd/verify/exact_analysis.h"
#include "union_find.h"

namespace tptd::verify {
namespace {

using detail::UnionFind;

std::string check_grid(const Grid& g) {
  for (std::size_t d : g.dims)
    if (d < 2) return "every grid dimension must be at least 2";
  const double n = double(g.dims[0]) * double(g.dims[1]) * double(g.dims[2]);
  if (n > double(std::numeric_limits<std::uint32_t>::max() - 1))
    return "grid too large (more than 2^32 samples)";
  if (g.values.size() != g.dims[0] * g.dims[1] * g.dims[2])
    return "sample count does not match the dimensions";
  for (double v : g.values)
    if (!std::isfinite(v)) return "samples must be finite";
  return "";
}

struct Run {
  GlobalStatus status = GlobalStatus::certified;
  std::string message;
  CriticalWitness witness;
  Betti plus, minus, surface;
  std::size_t cells = 0, crossing = 0, exact = 0, method_c = 0, alternating = 0, monotone = 0;
  std::string regular_below, regular_above;
};

// The cell pass over the cell layers k0 <= k < k1: one thread's share, merged in layer order.
struct Slab {
  std::size_t k0 = 0, k1 = 0;
  long long chi_plus = 0, chi_minus = 0;
  std::size_t crossing = 0, exact = 0, method_c = 0, monotone = 0, alternating = 0;
  bool face_at_w = false;  // an alternating face whose saddle value is w (a contradiction unless
                           // some cell is critical)
  bool critical = false, undecided = false;  // critical: a cell here (or a sample) is critical
  CriticalWitness witness;                   // the first critical cell here
  std::string message;                       // the first undecided cell here
  std::unique_ptr<UnionFind> uf;  // the vertices of planes k0 .. k1, numbered from plane k0
  std::exception_ptr error;
};

struct CellPass {
  const Grid& g;
  const detail::IsoValue& iso;
  const GlobalOptions& opt;
  const std::vector<std::int8_t>& side;
  bool sample_critical;

  void run(Slab& s) const {
    try {
      cells(s);
      if (!s.critical && !s.undecided && !sample_critical) strata(s);
    } catch (...) {
      s.error = std::current_exception();
    }
  }

  void cells(Slab& s) const {
    const std::size_t nx = g.dims[0], ny = g.dims[1];
    auto id = [&](std::size_t i, std::size_t j, std::size_t k) { return i + nx * (j + ny * k); };
    const std::size_t base = id(0, 0, s.k0);
    s.uf = std::make_unique<UnionFind>(nx * ny * (s.k1 + 1 - s.k0));
    UnionFind& uf = *s.uf;
    bool critical = sample_critical;
    auto cell_name = [](std::size_t i, std::size_t j, std::size_t k) {
      return "cell (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) +
             "): ";
    };
    for (std::size_t k = s.k0; k < s.k1; ++k)
      for (std::size_t j = 0; j + 1 < ny; ++j)
        for (std::size_t i = 0; i + 1 < nx; ++i) {
          std::array<std::size_t, 8> corner;
          int pos = 0, neg = 0;
          for (int c = 0; c < 8; ++c) {
            corner[c] = id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
            pos += side[corner[c]] > 0;
            neg += side[corner[c]] < 0;
          }
          if (pos == 8) {
            s.chi_plus += 1;  // U+ n C = C, U- n C empty
            continue;
          }
          if (neg == 8) {
            s.chi_minus += 1;
            continue;
          }
          if (pos + neg < 8) continue;  // a corner equals w: critical (reported by the caller)
          ++s.crossing;
          Cell cell;
          for (int c = 0; c < 8; ++c) cell.values[c] = g.values[corner[c]];
          auto add = [&](const Topology& t) {
            s.chi_plus += t.plus.betti.b0 - t.plus.betti.b1 + t.plus.betti.b2;
            s.chi_minus += t.minus.betti.b0 - t.minus.betti.b1 + t.minus.betti.b2;
            for (int c = 0; c < 8; ++c) {
              if (t.plus.corners[c] >= 0)
                uf.unite(corner[c] - base, corner[t.plus.corners[c]] - base);
              if (t.minus.corners[c] >= 0)
                uf.unite(corner[c] - base, corner[t.minus.corners[c]] - base);
            }
          };
          // The fast path (fact 8): F monotone along an axis of the cell and w none of the
          // cell's critical-value candidates (else the exact analysis below reports it).
          if (opt.fast_cells) {
            const detail::MonotoneAxis m = detail::monotone_axis(cell.values);
            if (m.axis >= 0) {
              const detail::CellCandidates cc = detail::cell_candidates(iso, cell, opt.force_exact);
              if (!cc.at_w) {
                ++s.monotone;
                if (cc.exact) ++s.exact;
                if (critical) continue;
                std::array<int, 8> sides;
                for (int c = 0; c < 8; ++c) sides[c] = side[corner[c]];
                add(detail::monotone_cell_topology(m, sides, cc.face_saddle));
                continue;
              }
            }
          }
          AnalysisOptions ao;
          ao.force_exact = opt.force_exact;
          ao.validity = false;
          const ExactAnalysis a = analyze_exact(cell, nullptr, ao);
          const detail::CellLocation loc = detail::locate_in_cell(iso, cell, a, opt.force_exact);
          if (loc.exact || !a.filtered) ++s.exact;
          if (loc.kind == detail::CellLocation::critical) {
            if (!critical) {
              critical = s.critical = true;
              s.witness.kind = loc.what;
              s.witness.where = {i, j, k};
              s.witness.face = loc.face;
            }
            continue;
          }
          if (loc.kind == detail::CellLocation::unlocated) {
            if (!s.undecided) s.message = cell_name(i, j, k) + loc.what;
            s.undecided = true;
            continue;
          }
          if (critical) continue;
          Topology t = morse_topology(a)[loc.interval];
          if (!t.decided()) {
            t = mc33_topology(a)[loc.interval];
            ++s.method_c;
            if (!t.decided()) {
              if (!s.undecided)
                s.message =
                    cell_name(i, j, k) + "neither method M nor method C decides: " + t.reason;
              s.undecided = true;
              continue;
            }
          }
          add(t);
        }
  }
  // The lower strata of this slab's share (docs, fact 3), into its Euler sums: the vertex planes
  // k0 <= k < k1 (and the last plane for the last slab) with their x- and y-edges and z-normal
  // faces, and the z-edges and x-, y-normal faces of the cell layers k0 <= k < k1. Each edge
  // whose ends are on one side unites them. Multiplicity of a stratum: 2 per axis along which it
  // is interior (for the axes it does not span); boundary faces contribute nothing.
  void strata(Slab& s) const {
    const std::size_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2], plane = nx * ny;
    const std::size_t base = plane * s.k0;
    const std::size_t kend = s.k1 + 1 == nz ? nz : s.k1;
    UnionFind& uf = *s.uf;
    auto mult = [](std::size_t x, std::size_t n) { return x > 0 && x + 1 < n ? 2 : 1; };
    auto chi = [&](int sd) -> long long& { return sd > 0 ? s.chi_plus : s.chi_minus; };
    // An open face with corners a, b, c, d (cyclic): +1 in the set of its corners' sign (times
    // 1 - 2) when all agree; when they alternate, -1 in the set whose diagonal the saddle joins.
    auto face = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t d) {
      const int sa = side[a], sb = side[b], sc = side[c], sd = side[d];
      if (sa == sb && sb == sc && sc == sd) {
        chi(sa) += -1;  // (1 - 2) * (+1)
        return;
      }
      if (!(sa == sc && sb == sd && sa != sb)) return;
      ++s.alternating;
      bool exact = false;
      const int t = detail::face_saddle_vs(iso, g.values[a], g.values[b], g.values[c], g.values[d],
                                           opt.force_exact, &exact);
      if (t == 0) {
        s.face_at_w = true;
        return;
      }
      chi(t) += 1;  // (1 - 2) * (-1)
    };
    for (std::size_t k = s.k0; k < kend; ++k) {
      const int mk = mult(k, nz);
      const bool layer = k < s.k1;  // the cell layer k .. k+1 is this slab's
      for (std::size_t j = 0; j < ny; ++j) {
        const int mj = mult(j, ny);
        for (std::size_t i = 0; i < nx; ++i) {
          const int mi = mult(i, nx);
          const std::size_t v = i + nx * (j + ny * k);
          const int sd = side[v];
          chi(sd) += 1 - mi * mj * mk;  // the vertex
          auto edge = [&](std::size_t u, int m) {
            if (side[u] != sd) return;
            uf.unite(u - base, v - base);  // the later vertex joins: shallow trees
            chi(sd) += -(1 - m);
          };
          if (i + 1 < nx) edge(v + 1, mj * mk);
          if (j + 1 < ny) edge(v + nx, mi * mk);
          if (layer) edge(v + plane, mi * mj);
          if (mk == 2 && i + 1 < nx && j + 1 < ny) face(v, v + 1, v + 1 + nx, v + nx);
          if (layer && mi == 2 && j + 1 < ny) face(v, v + nx, v + nx + plane, v + plane);
          if (layer && mj == 2 && i + 1 < nx) face(v, v + 1, v + 1 + plane, v + plane);
        }
      }
    }
  }
};

// The cells whose corner range contains w (some corner on each side, or at w), in cell order.
std::vector<Cell> touching_cells(const Grid& g, const std::vector<std::int8_t>& side) {
  const std::size_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  std::vector<Cell> out;
  for (std::size_t k = 0; k + 1 < nz; ++k)
    for (std::size_t j = 0; j + 1 < ny; ++j)
      for (std::size_t i = 0; i + 1 < nx; ++i) {
        Cell cell;
        int pos = 0, neg = 0;
        for (int c = 0; c < 8; ++c) {
          const std::size_t v = (i + (c & 1)) + nx * ((j + ((c >> 1) & 1)) + ny * (k + (c >> 2)));
          cell.values[c] = g.values[v];
          pos += side[v] > 0;
          neg += side[v] < 0;
        }
        if (pos < 8 && neg < 8) out.push_back(cell);
      }
  return out;
}

unsigned thread_count(unsigned requested, std::size_t layers) {
  unsigned t = requested ? requested : std::max(1u, std::thread::hardware_concurrency());
  return unsigned(std::min<std::size_t>(t, layers));
}

Run compute(const Grid& g, const Rational& w, const GlobalOptions& opt) {
  Run run;
  const detail::IsoValue iso(w);
  const std::size_t nx = g.dims[0], ny = g.dims[1], nz = g.dims[2];
  const std::size_t n = g.values.size();
  auto id = [&](std::size_t i, std::size_t j, std::size_t k) { return i + nx * (j + ny * k); };
  std::vector<std::int8_t> side(n);
  bool sample_critical = false;
  for (std::size_t v = 0; v < n; ++v) {
    side[v] = std::int8_t(iso.compare_sample(g.values[v]));
    if (side[v] == 0 && !sample_critical) {
      sample_critical = true;
      run.witness.kind = "sample";
      run.witness.where = {v % nx, (v / nx) % ny, v / (nx * ny)};
    }
  }
  run.cells = (nx - 1) * (ny - 1) * (nz - 1);
  // The cell layers split into contiguous slabs, one per thread; every slab result is merged in
  // layer order, so the result does not depend on the thread count.
  const unsigned threads = thread_count(opt.threads, nz - 1);
  std::vector<Slab> slabs(threads);
  for (unsigned t = 0; t < threads; ++t) {
    slabs[t].k0 = (nz - 1) * t / threads;
    slabs[t].k1 = (nz - 1) * (t + 1) / threads;
  }
  const CellPass pass{g, iso, opt, side, sample_critical};
  if (threads == 1) {
    pass.run(slabs[0]);
  } else {
    std::vector<std::thread> workers;
    for (unsigned t = 0; t < threads; ++t)
      workers.emplace_back([&pass, &slabs, t]() { pass.run(slabs[t]); });
    for (std::thread& th : workers) th.join();
  }
  for (const Slab& s : slabs)
    if (s.error) std::rethrow_exception(s.error);
  long long chi_plus = 0, chi_minus = 0;
  bool critical = sample_critical, undecided = false, face_at_w = false;
  for (Slab& s : slabs) {
    chi_plus += s.chi_plus;
    chi_minus += s.chi_minus;
    run.crossing += s.crossing;
    run.exact += s.exact;
    run.monotone += s.monotone;
    // The serial pass skips method M and C after the first critical cell: so do the counts.
    if (!critical) run.method_c += s.method_c;
    if (s.critical && !critical) {
      critical = true;
      run.witness = s.witness;
    }
    if (s.undecided && !undecided) run.message = s.message;
    undecided = undecided || s.undecided;
    run.alternating += s.alternating;
    face_at_w = face_at_w || s.face_at_w;
  }
  if (critical) {
    run.status = GlobalStatus::critical;
    run.alternating = 0;  // the serial pass stopped before the faces
    run.message = "the isovalue is a critical value (" + run.witness.kind + ")";
    double above = std::numeric_limits<double>::infinity(), below = -above;
    for (std::size_t v = 0; v < n; ++v) {
      if (side[v] > 0) above = std::min(above, g.values[v]);
      if (side[v] < 0) below = std::max(below, g.values[v]);
    }
    const std::vector<Cell> touching = touching_cells(g, side);
    run.regular_above =
        detail::regular_neighbour(iso, +1, touching, std::isfinite(above) ? &above : nullptr);
    run.regular_below =
        detail::regular_neighbour(iso, -1, touching, std::isfinite(below) ? &below : nullptr);
    return run;
  }
  if (undecided) {
    run.status = GlobalStatus::undecided;
    run.alternating = 0;  // the serial pass stopped before the faces
    return run;
  }
  if (face_at_w) throw std::logic_error("face saddle at w in a cell located as regular");
  // The vertex classes: the slabs' unions (one slab: its union-find is the grid's).
  std::unique_ptr<UnionFind> grid_uf;
  if (threads == 1) {
    grid_uf = std::move(slabs[0].uf);
  } else {
    grid_uf = std::make_unique<UnionFind>(n);
    for (Slab& s : slabs) {
      const std::size_t base = id(0, 0, s.k0), count = s.uf->size();
      for (std::size_t v = 0; v < count; ++v) {
        const std::size_t r = s.uf->find(v);
        if (r != v) grid_uf->unite(v + base, r + base);
      }
      s.uf.reset();
    }
  }
  UnionFind& uf = *grid_uf;
  // components: 1 marks a root of a class, 2 a class that reaches the boundary
  std::vector<std::uint8_t> root_flags(n, 0);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        const std::size_t v = id(i, j, k), r = uf.find(v);
        root_flags[r] |= 1;
        if (i == 0 || j == 0 || k == 0 || i + 1 == nx || j + 1 == ny || k + 1 == nz)
          root_flags[r] |= 2;
      }
  long long b0p = 0, b0m = 0, inner_p = 0, inner_m = 0;
  for (std::size_t v = 0; v < n; ++v) {
    if (!(root_flags[v] & 1)) continue;
    const bool inner = !(root_flags[v] & 2);
    if (side[v] > 0) {
      ++b0p;
      inner_p += inner;
    } else {
      ++b0m;
      inner_m += inner;
    }
  }
  run.plus = {int(b0p), int(b0p + inner_m - chi_plus), int(inner_m)};
  run.minus = {int(b0m), int(b0m + inner_p - chi_minus), int(inner_p)};
  if (run.plus.b1 < 0 || run.minus.b1 < 0) throw std::logic_error("global_topology: negative b1");
  if (b0p == 0 || b0m == 0) {
    run.surface = {};
  } else {
    run.surface = {run.plus.b0 + run.minus.b0 - 1, run.plus.b1 + run.minus.b1,
                   run.plus.b2 + run.minus.b2};
  }
  return run;
}

void fill(GlobalTopology& out, const Run& run) {
  out.status = run.status;
  out.message = run.message;
  out.witness = run.witness;
  out.plus = run.plus;
  out.minus = run.minus;
  out.surface = run.surface;
  out.cells = run.cells;
  out.crossing_cells = run.crossing;
  out.exact_cells = run.exact;
  out.method_c_cells = run.method_c;
  out.alternating_faces = run.alternating;
  out.monotone_cells = run.monotone;
  out.regular_below = run.regular_below;
  out.regular_above = run.regular_above;
}

}  // namespace

const char* to_string(GlobalStatus s) {
  switch (s) {
    case GlobalStatus::certified:
      return "certified";
    case GlobalStatus::critical:
      return "critical";
    case GlobalStatus::undecided:
      return "undecided";
    case GlobalStatus::bad_input:
      return "bad_input";
  }
  return "?";
}

GlobalTopology global_topology(const Grid& grid, const Rational& w, const GlobalOptions& options) {
  GlobalTopology out;
  try {
    out.requested = parse_rational(w.text);
  } catch (const std::invalid_argument& e) {
    out.status = GlobalStatus::bad_input;
    out.message = e.what();
    return out;
  }
  out.isovalue = out.requested;
  if (const std::string why = check_grid(grid); !why.empty()) {
    out.status = GlobalStatus::bad_input;
    out.message = why;
    return out;
  }
  try {
    Run run = compute(grid, out.requested, options);
    if (run.status == GlobalStatus::critical && options.nudge != Nudge::none) {
      const bool up = options.nudge == Nudge::up;
      std::string target = up ? run.regular_above : run.regular_below;
      // Beyond the data range every value is regular: one unit past w.
      if (target.empty()) target = detail::rational_plus(out.requested, up ? 1 : -1);
      const Rational nudged{target};
      Run second = compute(grid, nudged, options);
      if (second.status == GlobalStatus::critical)
        throw std::logic_error("the nudged isovalue is critical");
      second.witness = run.witness;
      second.regular_below = run.regular_below;
      second.regular_above = run.regular_above;
      fill(out, second);
      out.isovalue = nudged;
      out.nudged = true;
      return out;
    }
    fill(out, run);
  } catch (const std::invalid_argument& e) {
    out.status = GlobalStatus::bad_input;
    out.message = e.what();
  }
  return out;
}

Betti interval_from_thresholds(const GlobalTopology& at_a, const GlobalTopology& at_b) {
  // H~(S(A) + S(B)) = H~(I) + H~({F <= A} + {F >= B}) (disjoint unions; reduced Mayer-Vietoris with
  // the box contractible). Empty S(A) and S(B) with both outer sets empty: I is the box.
  const Betti& sa = at_a.surface;
  const Betti& sb = at_b.surface;
  const Betti& ca = at_a.minus;
  const Betti& cb = at_b.plus;
  const int s0 = sa.b0 + sb.b0, c0 = ca.b0 + cb.b0;
  if (s0 == 0) return c0 == 0 ? Betti{1, 0, 0} : Betti{};
  return Betti{s0 - c0 + 1, sa.b1 + sb.b1 - ca.b1 - cb.b1, sa.b2 + sb.b2 - ca.b2 - cb.b2};
}

GlobalIntervalTopology global_interval_topology(const Grid& grid, const Rational& a,
                                                const Rational& b, const GlobalOptions& options) {
  GlobalIntervalTopology out;
  out.at_a = global_topology(grid, a, options);
  out.at_b = global_topology(grid, b, options);
  auto rank = [](GlobalStatus s) {
    return s == GlobalStatus::bad_input   ? 3
           : s == GlobalStatus::critical  ? 2
           : s == GlobalStatus::undecided ? 1
                                          : 0;
  };
  const bool a_worse = rank(out.at_a.status) >= rank(out.at_b.status);
  const GlobalTopology& worst = a_worse ? out.at_a : out.at_b;
  if (worst.status != GlobalStatus::certified) {
    out.status = worst.status;
    out.message = std::string(a_worse ? "A: " : "B: ") + worst.message;
    return out;
  }
  if (compare_rationals(out.at_a.isovalue, out.at_b.isovalue) >= 0) {
    out.status = GlobalStatus::bad_input;
    out.message = "the interval needs A < B";
    return out;
  }
  out.status = GlobalStatus::certified;
  out.interval = interval_from_thresholds(out.at_a, out.at_b);
  return out;
}

}  // namespace tptd::verify
