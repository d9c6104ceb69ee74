// The exact analysis of one cell: every sign the oracle needs, computed once as a template over
// the interval kernel (fast, throws when a sign is undecided) and the exact kernel (Gmpq and
// Q(sqrt(D))). CGAL comes in through exact_number.h: only the units that include it see CGAL.
#include "tptd/verify/exact_analysis.h"

#include <gmp.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "cube_faces.h"
#include "exact_number.h"
#include "trilinear_form.h"

namespace tptd::verify {
namespace detail {
namespace {

constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

template <class K>
struct Analyzer {
  using FT = typename K::FT;
  using RT = typename K::RT;
  K k;
  const Cell& cell;
  const Decomposition* dec;
  const AnalysisOptions& opt;
  ExactAnalysis& out;

  std::array<FT, 8> v;
  TrilinearForm<FT> tf;

  struct FaceData {
    bool has_cp = false;  // d != 0
    std::array<FT, 3> pos;
    FT value;
  };
  std::array<FaceData, 6> fd;
  struct BodyData {
    std::array<RT, 3> pos;
    RT value;
  };
  std::array<BodyData, 2> bd;

  std::vector<RT> numbers;  // every number that gets a level
  std::vector<int> corner_num, face_num, body_num, vertex_num;

  Analyzer(const Cell& c, const Decomposition* d, const AnalysisOptions& o, ExactAnalysis& r)
      : cell(c), dec(d), opt(o), out(r) {}

  static int sgn(const FT& x) { return sign_of(x); }
  static int sgnr(const RT& x) { return sign_of(x); }

  // F at a rational point, from the coefficients.
  FT F(const std::array<FT, 3>& p) const { return tf.value(p); }
  // dF/d(axis) at a rational point.
  FT dF(int axis, const std::array<FT, 3>& p) const { return tf.derivative(axis, p); }

  int add_number(const RT& x) {
    numbers.push_back(x);
    return int(numbers.size()) - 1;
  }
  void degenerate(int number, std::string reason) {
    out.degeneracies.push_back({number, std::move(reason)});  // number index, mapped to level later
  }

  void run() {
    out.corner_values = cell.values;
    for (int i = 0; i < 8; ++i) v[i] = K::ft(cell.values[i]);
    tf = TrilinearForm<FT>::from_corners(v);

    for (int i = 0; i < 8; ++i) corner_num.push_back(add_number(K::rt(v[i])));
    for (const auto& e : kEdges) {
      if (cell.values[e[0]] == cell.values[e[1]]) {
        degenerate(corner_num[e[0]], "corners " + std::to_string(e[0]) + " and " +
                                         std::to_string(e[1]) +
                                         " are equal: a constant edge (degenerate critical set)");
      }
    }
    faces();
    body();
    if (dec) map_vertices();
    levels();
    if (dec && opt.validity) validity();
  }

  // The convention the decomposition's vertices follow (core's face_saddle.h, "Placement"): a
  // counted face saddle's vertex is its critical point clamped into [1/1024, 1 - 1/1024]^2.
  // Validity is checked there; the saddle's value and the face's analysis use the critical point.
  template <class Axes>
  static void clamp_face_vertex(FaceData& data, const Axes& fa) {
    const FT inset = FT(1) / FT(1024);
    for (int axis : {fa[0], fa[1]}) {
      if (data.pos[axis] < inset) data.pos[axis] = inset;
      if (data.pos[axis] > FT(1) - inset) data.pos[axis] = FT(1) - inset;
    }
  }

  void faces() {
    face_num.assign(6, -1);
    for (int f = 0; f < 6; ++f) {
      const double g00 = cell.values[face_corner_at(f, 0, 0)],
                   g10 = cell.values[face_corner_at(f, 1, 0)],
                   g11 = cell.values[face_corner_at(f, 1, 1)],
                   g01 = cell.values[face_corner_at(f, 0, 1)];
      ExactFace& ef = out.face[f];
      const FT G00 = K::ft(g00), G10 = K::ft(g10), G11 = K::ft(g11), G01 = K::ft(g01);
      const FT d = G00 + G11 - G10 - G01;
      const int sd = sgn(d);
      if (sd == 0) {
        ef.status = FaceStatus::none;
        continue;
      }
      FaceData& data = fd[f];
      data.has_cp = true;
      const FT u = (G00 - G01) / d, w = (G00 - G10) / d;
      const auto fa = free_axes(f);
      data.pos[f / 2] = FT(double(f % 2));
      data.pos[fa[0]] = u;
      data.pos[fa[1]] = w;
      data.value = (G00 * G11 - G10 * G01) / d;
      // Strictly inside <=> both diagonal corners strictly above both others, or strictly below.
      const bool up_diag = std::min(g00, g11) > std::max(g10, g01);
      const bool down_diag = std::max(g00, g11) < std::min(g10, g01);
      if (up_diag || down_diag) {
        ef.status = FaceStatus::inside;
        ++out.face_count;
        const int a00 = face_corner_at(f, 0, 0), a11 = face_corner_at(f, 1, 1);
        const int a10 = face_corner_at(f, 1, 0), a01 = face_corner_at(f, 0, 1);
        ef.up = up_diag ? std::array<int, 2>{a00, a11} : std::array<int, 2>{a10, a01};
        ef.down = up_diag ? std::array<int, 2>{a10, a01} : std::array<int, 2>{a00, a11};
        face_num[f] = add_number(K::rt(data.value));
        const int s = sgn(dF(f / 2, data.pos));
        ef.inward_sign = f % 2 == 0 ? s : -s;
        if (s == 0)
          degenerate(face_num[f],
                     "face " + std::to_string(f) +
                         ": the face saddle is a critical point of F (zero normal derivative)");
        clamp_face_vertex(data, fa);
      } else {
        // u, w in [0,1] (closed) with one of them at 0 or 1: on the boundary.
        const bool closed = (g00 - g01) * sd >= 0 && (g11 - g10) * sd >= 0 &&
                            (g00 - g10) * sd >= 0 && (g11 - g01) * sd >= 0;
        ef.status = closed ? FaceStatus::on_boundary : FaceStatus::outside;
        if (closed) {
          // Ties broken by corner number: (value, corner) pairs compared lexicographically.
          auto less = [&](int a, int b) {
            return cell.values[a] < cell.values[b] || (cell.values[a] == cell.values[b] && a < b);
          };
          const int a00 = face_corner_at(f, 0, 0), a11 = face_corner_at(f, 1, 1);
          const int a10 = face_corner_at(f, 1, 0), a01 = face_corner_at(f, 0, 1);
          const int lo_m = less(a00, a11) ? a00 : a11, hi_m = less(a00, a11) ? a11 : a00;
          const int lo_a = less(a10, a01) ? a10 : a01, hi_a = less(a10, a01) ? a01 : a10;
          if (less(hi_a, lo_m) || less(hi_m, lo_a)) {
            ef.inside_by_ties = true;
            clamp_face_vertex(data, fa);
          }
        }
      }
    }
  }

  static bool in01(const FT& x) { return sgn(x) >= 0 && sgn(FT(1) - x) >= 0; }

  // Does {p0 + t dir} meet [0,1]^3?
  static bool line_meets_closed_cube(const std::array<FT, 3>& p0, const std::array<FT, 3>& dir) {
    bool have = false;
    FT lo(0), hi(0);
    for (int i = 0; i < 3; ++i) {
      const int sd = sgn(dir[i]);
      if (sd == 0) {
        if (!in01(p0[i])) return false;
        continue;
      }
      FT a = -p0[i] / dir[i], b = (FT(1) - p0[i]) / dir[i];
      if (sd < 0) std::swap(a, b);
      if (!have) {
        lo = a;
        hi = b;
        have = true;
      } else {
        if (sgn(a - lo) > 0) lo = a;
        if (sgn(b - hi) < 0) hi = b;
      }
    }
    return !have || sgn(hi - lo) >= 0;
  }

  // Strict/closed cube membership of a point with RT coordinates: +1 inside, 0 on the boundary, -1
  // outside.
  int cube_membership(const std::array<RT, 3>& p) const {
    int result = 1;
    for (int i = 0; i < 3; ++i) {
      const int lo = sgnr(p[i]), hi = sgnr(K::rt(FT(1)) - p[i]);
      if (lo < 0 || hi < 0) return -1;
      if (lo == 0 || hi == 0) result = 0;
    }
    return result;
  }

  void body() {
    body_num.assign(2, -1);
    const FT& h = tf.h;
    const int sh = sgn(h);
    if (sh != 0) {
      const BodyCenter<FT> bc = body_center(tf);
      const FT &mx = bc.m[0], &my = bc.m[1], &mz = bc.m[2];
      const FT &P = bc.P, &Qv = bc.Q, &R = bc.R;
      const int sD = sgn(bc.D);
      if (sD < 0) return;
      const std::array<FT, 3>& m = bc.m;
      const FT& Kc = bc.K;
      if (sD == 0) {
        // D = 0. One of P, Q, R zero: no critical point. Two zero (say b_i = b_j = 0): the curve
        // {X_k = 0, X_i X_j = -b_k / h}; three zero: the three axis-parallel lines through m. F
        // is K on all of them. Degenerate only if the set meets the closed cube.
        const std::array<FT, 3> Pv{P, Qv, R};
        const std::array<FT, 3>& bv = bc.b;
        int zeros = 0, nonzero = -1;
        for (int i = 0; i < 3; ++i) {
          if (sgn(Pv[i]) == 0)
            ++zeros;
          else
            nonzero = i;
        }
        bool meets = false;
        if (zeros == 2) {
          const int kx = nonzero, ix = (kx + 1) % 3, jx = (kx + 2) % 3;
          if (in01(m[kx])) {
            const FT target = -bv[kx] / h;
            int below = 0, above = 0;  // corners of the (i,j) square vs the target
            for (int a = 0; a < 2; ++a)
              for (int b = 0; b < 2; ++b) {
                const int sgn_c = sgn((FT(double(a)) - m[ix]) * (FT(double(b)) - m[jx]) - target);
                below += sgn_c <= 0;
                above += sgn_c >= 0;
              }
            meets =
                below > 0 && above > 0;  // bilinear: its range on the square is its corner range
          }
        } else if (zeros == 3) {
          for (int axis = 0; axis < 3; ++axis)
            meets = meets || (in01(m[(axis + 1) % 3]) && in01(m[(axis + 2) % 3]));
        }
        if (meets)
          degenerate(add_number(K::rt(Kc)),
                     "zero discriminant: a curve of critical points meets the cube");
        else
          out.notes.push_back("zero discriminant: no critical point in the cube");
        return;
      }
      k.set_root(bc.D);
      const int sigma_small = sh;
      int n = 0;
      for (int sigma : {sigma_small, -sigma_small}) {
        BodyData b;
        b.pos = {k.root(mx, FT(sigma) / P), k.root(my, FT(sigma) / Qv), k.root(mz, FT(sigma) / R)};
        b.value = k.root(Kc, FT(-2 * sigma) * h);
        const int where = cube_membership(b.pos);
        if (where == 0) {
          degenerate(add_number(b.value),
                     "a body critical point lies exactly on the cube's boundary");
        } else if (where > 0) {
          ExactBody& eb = out.body[n];
          eb.det_sign = sh * sigma;
          eb.fxy_sign = sh * sigma * sgn(R);
          bd[n] = b;
          body_num[n] = add_number(b.value);
          ++n;
        }
      }
      out.body_count = n;
    } else {
      const int se = sgn(tf.cxy), sf = sgn(tf.cyz), sg = sgn(tf.cxz);
      if (se == 0 && sf == 0 && sg == 0)
        return;  // F linear: no critical point (constant F has equal corners)
      if (se == 0 || sf == 0 || sg == 0) {
        // Rank 2: the gradient system has no solution or a line p0 + t n of solutions, on
        // which F is constant. Degenerate only if the line meets the closed cube.
        const CriticalLine<FT> line = rank2_critical_line(tf, se, sf, sg);
        const bool consistent = sgn(line.residual) == 0;
        const std::array<FT, 3>&p0 = line.p0, &dir = line.dir;
        if (consistent && line_meets_closed_cube(p0, dir))
          degenerate(add_number(K::rt(F(p0))),
                     "xyz coefficient zero with a singular Hessian: a line of critical points "
                     "meets the cube");
        return;
      }
      const std::array<FT, 3> p = rank3_critical_point(tf);
      BodyData b;
      b.pos = {K::rt(p[0]), K::rt(p[1]), K::rt(p[2])};
      b.value = K::rt(F(p));
      const int where = cube_membership(b.pos);
      if (where == 0) {
        degenerate(add_number(b.value),
                   "a body critical point lies exactly on the cube's boundary");
      } else if (where > 0) {
        out.body[0].det_sign = se * sf * sg;
        out.body[0].fxy_sign = se;
        bd[0] = b;
        body_num[0] = add_number(b.value);
        out.body_count = 1;
      }
    }
    // Which corners a 1-handle joins (see docs/verification.md): in the plane z = z_p the saddle
    // of the bilinear restriction has its up quadrants towards the vertical edges {0,4},{3,7}
    // when F_xy > 0 (else {1,5},{2,6}); each such quadrant reaches its edge inside {F > F(p)},
    // and the edge's higher corner.
    for (int i = 0; i < out.body_count; ++i) {
      ExactBody& eb = out.body[i];
      auto higher = [&](int a, int b) { return cell.values[a] >= cell.values[b] ? a : b; };
      auto lower = [&](int a, int b) { return cell.values[a] <= cell.values[b] ? a : b; };
      if (eb.fxy_sign > 0) {
        eb.plus_join = {higher(0, 4), higher(3, 7)};
        eb.minus_join = {lower(1, 5), lower(2, 6)};
      } else {
        eb.plus_join = {higher(1, 5), higher(2, 6)};
        eb.minus_join = {lower(0, 4), lower(3, 7)};
      }
    }
  }

  void map_vertices() {
    vertex_num.clear();
    for (const Vertex& vx : dec->vertices) {
      int num = -1;
      auto fallback = [&](const char* why) {
        std::array<FT, 3> p{K::ft(vx.position[0]), K::ft(vx.position[1]), K::ft(vx.position[2])};
        out.mapping_issues.push_back(std::string(why) + "; using its double position");
        mapped_pos.push_back({K::rt(p[0]), K::rt(p[1]), K::rt(p[2])});
        return add_number(K::rt(F(p)));
      };
      if (vx.kind == VertexKind::corner && vx.index >= 0 && vx.index < 8) {
        num = corner_num[vx.index];
        mapped_pos.push_back({K::rt(FT(double(vx.index & 1))),
                              K::rt(FT(double((vx.index >> 1) & 1))),
                              K::rt(FT(double((vx.index >> 2) & 1)))});
      } else if (vx.kind == VertexKind::face_saddle && vx.index >= 0 && vx.index < 6) {
        const int f = vx.index;
        if (fd[f].has_cp) {
          if (out.face[f].status != FaceStatus::inside && !out.face[f].inside_by_ties)
            out.mapping_issues.push_back("face saddle of face " + std::to_string(f) +
                                         " is used but is not strictly inside its face (exact)");
          num = face_num[f] >= 0 ? face_num[f] : add_number(K::rt(fd[f].value));
          mapped_pos.push_back({K::rt(fd[f].pos[0]), K::rt(fd[f].pos[1]), K::rt(fd[f].pos[2])});
        } else {
          num = fallback("face saddle of a face without an isolated critical point");
        }
      } else if (vx.kind == VertexKind::body_saddle && vx.index >= 0 && vx.index < out.body_count) {
        num = body_num[vx.index];
        mapped_pos.push_back(bd[vx.index].pos);
      } else {
        num = fallback("a vertex identity with no exact counterpart");
      }
      vertex_num.push_back(num);
    }
  }
  std::vector<std::array<RT, 3>> mapped_pos;

  std::vector<int> num_level;
  void levels() {
    const int n = int(numbers.size());
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return a != b && sgnr(numbers[a] - numbers[b]) < 0; });
    num_level.assign(n, 0);
    std::vector<int> level_rep;  // a number index per level
    for (int i = 0; i < n; ++i) {
      if (i == 0 || sgnr(numbers[order[i]] - numbers[order[i - 1]]) != 0)
        level_rep.push_back(order[i]);
      num_level[order[i]] = int(level_rep.size()) - 1;
    }
    const int L = int(level_rep.size());
    out.level_count = L;
    out.level_approx.resize(L);
    for (int l = 0; l < L; ++l) out.level_approx[l] = approx(numbers[level_rep[l]]);
    for (int i = 0; i < 8; ++i) out.corner_level[i] = num_level[corner_num[i]];
    for (int f = 0; f < 6; ++f)
      if (face_num[f] >= 0) out.face[f].level = num_level[face_num[f]];
    for (int b = 0; b < out.body_count; ++b) out.body[b].level = num_level[body_num[b]];
    if (out.body_count == 2 && out.body[0].level == out.body[1].level) out.body_equal_values = true;
    for (auto& dg : out.degeneracies)
      if (dg.level >= 0) dg.level = num_level[dg.level];
    out.vertex_level.clear();
    for (int num : vertex_num) out.vertex_level.push_back(num_level[num]);
    // Isovalues: one exact dyadic rational strictly inside each interval.
    out.isovalue.assign(L + 1, 0.0);
    out.isovalue_text.assign(L + 1, std::string());
    for (int j = 0; j <= L; ++j) {
      const RT* lo = j > 0 ? &numbers[level_rep[j - 1]] : nullptr;
      const RT* hi = j < L ? &numbers[level_rep[j]] : nullptr;
      pick_isovalue(lo, hi, out.isovalue[j], out.isovalue_text[j]);
    }
    // Coinciding critical values (harmless for the certificate, noted).
    std::vector<int> crit;
    for (int f = 0; f < 6; ++f)
      if (out.face[f].level >= 0) crit.push_back(out.face[f].level);
    for (int b = 0; b < out.body_count; ++b) crit.push_back(out.body[b].level);
    std::sort(crit.begin(), crit.end());
    if (std::adjacent_find(crit.begin(), crit.end()) != crit.end())
      out.notes.push_back("two saddles have exactly the same value");
  }

  static double approx(const IA& x) { return (x.inf() + x.sup()) / 2; }
  static double approx(const RootNumber& x) {
    const double r = std::sqrt(CGAL::to_double(root_context.D));
    if (CGAL::is_zero(x.b)) return CGAL::to_double(x.a);
    if (sign_of(x.a) * sign_of(x.b) >= 0) return CGAL::to_double(x.a) + CGAL::to_double(x.b) * r;
    // a and b sqrt(D) of opposite signs: avoid the cancellation, a + b r = (a^2 - b^2 D)/(a - b r)
    const Q num = x.a * x.a - x.b * x.b * root_context.D;
    return CGAL::to_double(num) / (CGAL::to_double(x.a) - CGAL::to_double(x.b) * r);
  }
  static IA interval(const IA& x) { return x; }
  static IA interval(const RootNumber& x) {
    CGAL::Protect_FPU_rounding<true> protect;
    IA r = CGAL::to_interval(x.a);
    if (!CGAL::is_zero(x.b))
      r += CGAL::to_interval(x.b) * CGAL::sqrt(IA(CGAL::to_interval(root_context.D)));
    return r;
  }

  // A rational strictly between lo and hi (either may be null: unbounded).
  void pick_isovalue(const RT* lo, const RT* hi, double& out_double, std::string& out_text) {
    if (!lo || !hi) {
      // Below the minimum / above the maximum (both corner values, rational): a simple double
      // beyond it when one exists, else x -+ 1 exactly.
      const RT& x = lo ? *lo : *hi;
      const IA ix = interval(x);
      const double e = lo ? ix.sup() : ix.inf();
      const double dir = lo ? 1.0 : -1.0;
      const double big = std::numeric_limits<double>::max();
      for (double t :
           {lo ? std::ceil(e) + 1 : std::floor(e) - 1, e + dir * std::abs(e), dir * big}) {
        if (!std::isfinite(t)) continue;
        const int s = sgnr(K::rt(K::ft(t)) - x);
        if ((lo && s > 0) || (!lo && s < 0)) {
          out_double = t;
          return;
        }
      }
      if constexpr (!K::exact) {
        throw CGAL::Uncertain_conversion_exception("isovalue beyond the double range");
      } else {
        const Q t = x.a + Q(int(dir));
        out_double = dir * big;
        std::ostringstream os;
        os << t.numerator() << '/' << t.denominator();
        out_text = os.str();
        return;
      }
    }
    const IA a = interval(*lo), b = interval(*hi);
    if (a.sup() < b.inf()) {
      // The dyadic with the fewest fraction bits strictly between the two intervals (0 first;
      // then no grid coarser than the numbers' magnitude can help).
      if (a.sup() < 0 && b.inf() > 0) {
        out_double = 0;
        return;
      }
      const double mag = std::max(std::abs(a.sup()), std::abs(b.inf()));
      const int start = mag > 0 ? -std::ilogb(mag) - 1 : 0;
      for (int bits = start; bits <= 1100; ++bits) {
        const double c = std::floor(std::ldexp(a.sup(), bits)) + 1;
        const double t = std::ldexp(c, -bits);
        if (t > a.sup() && t < b.inf()) {
          out_double = t;
          return;
        }
        if (!std::isfinite(c)) break;
      }
    }
    if constexpr (!K::exact) {
      throw CGAL::Uncertain_conversion_exception("isovalue: intervals overlap");
    } else {
      exact_between(*lo, *hi, out_double, out_text);
    }
  }

  // Exact: bisect with rational bounds of sqrt(D) of growing precision.
  static void exact_between(const RootNumber& lo, const RootNumber& hi, double& out_double,
                            std::string& out_text) {
    for (int bits = 64; bits < 1 << 16; bits *= 2) {
      Q sl = 0, su = 0;
      if (root_context.has_root) {
        const CGAL::Gmpz dn = root_context.D.numerator(), dd = root_context.D.denominator();
        mpz_t num, s;
        mpz_init(num);
        mpz_init(s);
        mpz_mul(num, dn.mpz(), dd.mpz());
        mpz_mul_2exp(num, num, 2 * bits);
        mpz_sqrt(s, num);
        mpq_t q;
        mpq_init(q);
        mpq_set_z(q, s);
        mpq_div_2exp(q, q, bits);
        Q root_lo(q);  // <= sqrt(n d)
        Q root_hi = root_lo + Q(std::ldexp(1.0, -bits));
        mpq_clear(q);
        mpz_clear(num);
        mpz_clear(s);
        const Q den(dd);
        sl = root_lo / den;
        su = root_hi / den;
      }
      auto bounds = [&](const RootNumber& x, Q& l, Q& u) {
        if (CGAL::is_zero(x.b)) {
          l = u = x.a;
          return;
        }
        if (sign_of(x.b) > 0) {
          l = x.a + x.b * sl;
          u = x.a + x.b * su;
        } else {
          l = x.a + x.b * su;
          u = x.a + x.b * sl;
        }
      };
      Q l1, u1, l2, u2;
      bounds(lo, l1, u1);
      bounds(hi, l2, u2);
      if (u1 < l2) {
        const Q mid = (u1 + l2) / 2;
        out_double = CGAL::to_double(mid);
        if (Q(out_double) > u1 && Q(out_double) < l2) return;  // a double fits
        std::ostringstream os;
        os << mid.numerator() << '/' << mid.denominator();
        out_text = os.str();
        return;
      }
    }
    throw std::logic_error("exact isovalue search did not converge");
  }

  // Orientation sign of 4 points.
  template <class T>
  static int orient(const std::array<T, 3>& a, const std::array<T, 3>& b, const std::array<T, 3>& c,
                    const std::array<T, 3>& d, T* det_out = nullptr) {
    const T b0 = b[0] - a[0], b1 = b[1] - a[1], b2 = b[2] - a[2];
    const T c0_ = c[0] - a[0], c1 = c[1] - a[1], c2 = c[2] - a[2];
    const T d0 = d[0] - a[0], d1 = d[1] - a[1], d2 = d[2] - a[2];
    const T det = b0 * (c1 * d2 - c2 * d1) - b1 * (c0_ * d2 - c2 * d0) + b2 * (c0_ * d1 - c1 * d0);
    if (det_out) *det_out = det;
    return sign_of(det);
  }

  void validity() {
    // (a) exact identity positions
    {
      ExactValidity& ev = out.valid_exact;
      ev.checked = true;
      int bad = 0;
      RT sum = K::rt(FT(0));
      for (const auto& t : dec->tets) {
        RT det;
        const int s =
            orient(mapped_pos[t[0]], mapped_pos[t[1]], mapped_pos[t[2]], mapped_pos[t[3]], &det);
        if (s <= 0) ++bad;
        if constexpr (K::exact)
          if (opt.exact_volume) sum = sum + det;
      }
      ev.non_positive_tets = bad;
      ev.all_positive = bad == 0;
      if constexpr (K::exact) {
        if (opt.exact_volume) {
          ev.volume_is_one = sgnr(sum - K::rt(FT(6))) == 0;
          std::ostringstream os;
          const Q a6 = sum.a / Q(6), b6 = sum.b / Q(6);
          os << qtext(a6);
          if (!CGAL::is_zero(b6)) os << " + (" << qtext(b6) << ")*sqrt(D)";
          ev.volume_text = os.str();
        }
      }
    }
    // (b) double positions
    {
      ExactValidity& ev = out.valid_double;
      ev.checked = true;
      int bad = 0;
      FT sum = FT(0);
      std::vector<std::array<FT, 3>> p;
      for (const Vertex& vx : dec->vertices)
        p.push_back({K::ft(vx.position[0]), K::ft(vx.position[1]), K::ft(vx.position[2])});
      for (const auto& t : dec->tets) {
        FT det;
        const int s = orient(p[t[0]], p[t[1]], p[t[2]], p[t[3]], &det);
        if (s <= 0) ++bad;
        if constexpr (K::exact)
          if (opt.exact_volume) sum = sum + det;
      }
      ev.non_positive_tets = bad;
      ev.all_positive = bad == 0;
      if constexpr (K::exact) {
        if (opt.exact_volume) {
          ev.volume_is_one = sgn(sum - FT(6)) == 0;
          std::ostringstream os;
          os << qtext(sum / FT(6));
          ev.volume_text = os.str();
        }
      }
    }
  }
};

}  // namespace
}  // namespace detail

ExactAnalysis analyze_exact(const Cell& cell, const Decomposition* decomposition,
                            const AnalysisOptions& options) {
  const detail::FenvGuard fenv_guard;
  for (double x : cell.values)
    if (!std::isfinite(x)) throw std::invalid_argument("cell values must be finite");
  if (decomposition)
    for (const Vertex& v : decomposition->vertices)
      for (double x : v.position)
        if (!std::isfinite(x))
          throw std::invalid_argument("decomposition vertex positions must be finite");
  if (!options.force_exact && !options.exact_volume) {
    try {
      CGAL::Protect_FPU_rounding<true> protect;
      ExactAnalysis out;
      detail::Analyzer<detail::IntervalKernel> a(cell, decomposition, options, out);
      a.run();
      out.filtered = true;
      return out;
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  detail::root_context = {};
  ExactAnalysis out;
  detail::Analyzer<detail::ExactKernel> a(cell, decomposition, options, out);
  a.run();
  out.filtered = false;
  detail::root_context = {};
  return out;
}

std::string rational_text(double value) {
  const detail::Q q(value);  // always "p/q" (q = 1 included), as the isovalue format promises
  std::ostringstream os;
  os << q.numerator() << '/' << q.denominator();
  return os.str();
}

ExactTexts exact_texts(const Cell& cell) {
  using namespace detail;
  const FenvGuard fenv_guard;
  ExactTexts t;
  root_context = {};
  ExactAnalysis dummy;
  AnalysisOptions opt;
  Analyzer<ExactKernel> a(cell, nullptr, opt, dummy);
  a.run();
  auto text = [](const RootNumber& x) {
    std::ostringstream os;
    if (CGAL::is_zero(x.b))
      os << qtext(x.a);
    else
      os << qtext(x.a) << " + (" << qtext(x.b) << ")*sqrt(D)";
    return os.str();
  };
  for (int i = 0; i < 8; ++i) t.corner_value[i] = rational_text(cell.values[i]);
  using A = Analyzer<ExactKernel>;
  t.face_count = dummy.face_count;
  t.body_count = dummy.body_count;
  for (int f = 0; f < 6; ++f) {
    if (dummy.face[f].status != FaceStatus::inside) continue;
    t.face_value[f] = text(RootNumber(a.fd[f].value));
    t.face_value_approx[f] = CGAL::to_double(a.fd[f].value);
    for (int i = 0; i < 3; ++i) {
      t.face_position[f][i] = text(RootNumber(a.fd[f].pos[i]));
      t.face_position_approx[f][i] = CGAL::to_double(a.fd[f].pos[i]);
    }
  }
  for (int b = 0; b < dummy.body_count; ++b) {
    t.body_value[b] = text(a.bd[b].value);
    t.body_value_approx[b] = A::approx(a.bd[b].value);
    for (int i = 0; i < 3; ++i) {
      t.body_position[b][i] = text(a.bd[b].pos[i]);
      t.body_position_approx[b][i] = A::approx(a.bd[b].pos[i]);
    }
  }
  if (root_context.has_root) {
    t.discriminant = qtext(root_context.D);
  }
  root_context = {};
  return t;
}

}  // namespace tptd::verify
