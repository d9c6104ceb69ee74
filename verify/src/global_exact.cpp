// The exact signs of the whole-grid topology (global_topology.cpp): where an exact rational w lies
// among the critical values of one cell, the face test at w, the nearest regular rationals, exact
// rationals as text, and the exact orientation of double points (mesh_topology.cpp). The only
// translation unit of the whole-grid and mesh code that sees CGAL.
//
// Every computation is one template over two number types, run first with CGAL::Interval_nt under
// Protect_FPU_rounding (an undecided sign throws) and then, only if that threw, with CGAL::Gmpq
// (values in Q(sqrt D) as pairs a + b sqrt(D), D the cell's discriminant), as in
// exact_analysis.cpp. The critical values are recomputed here from the corner values with the
// formulas of docs/verification.md ("Numbers"); which of them are levels, and their ranks, come
// from the cell's ExactAnalysis (the two are matched below, and any mismatch leaves the cell
// unlocated).
#include "global_exact.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cube_faces.h"
#include "exact_number.h"
#include "trilinear_form.h"

namespace tptd::verify::detail {

struct IsoValue::Impl {
  Q w;
  IA wi;  // an interval containing w (a point when w is a double)
};

namespace {

// a + b sqrt(D) with a shared D.
template <class FT>
struct RootVal {
  FT a, b;
  bool root = false;  // b may be nonzero
};

int sign_root(const IA& a, const IA& b, const IA& sqrtD, bool root) {
  if (!root) return sign_of(a);
  return sign_of(a + b * sqrtD);
}
int sign_root(const Q& a, const Q& b, const Q& D, bool root) {
  const int sa = sign_of(a);
  if (!root) return sa;
  const int sb = sign_of(b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  const int c = int(CGAL::compare(a * a, b * b * D));
  return c > 0 ? sa : (c < 0 ? sb : 0);
}

struct IntervalNumbers {
  using FT = IA;
  static FT ft(double v) { return IA(v); }
  static FT from_w(const IsoValue::Impl& w) { return w.wi; }
  IA root_arg = 0;  // sqrt(D)
  void set_D(const FT& D) { root_arg = CGAL::sqrt(D); }
  int sign(const RootVal<FT>& x) const { return sign_root(x.a, x.b, root_arg, x.root); }
};
struct ExactNumbers {
  using FT = Q;
  static FT ft(double v) { return Q(v); }
  static FT from_w(const IsoValue::Impl& w) { return w.w; }
  Q root_arg = 0;  // D
  void set_D(const FT& D) { root_arg = D; }
  int sign(const RootVal<FT>& x) const { return sign_root(x.a, x.b, root_arg, x.root); }
};

// The critical-value candidates of a cell: leveled (matched to an analysis level) and extra (the
// values of degenerate critical sets and of body critical points on the boundary, whether or not
// the analysis made them a level).
template <class N>
struct CellNumbers {
  using FT = typename N::FT;
  using RV = RootVal<FT>;
  N num;
  struct Item {
    RV value;
    int level = -1;  // -1: extra
    const char* kind = "";
    int face = -1;
  };
  std::vector<Item> items;
  bool consistent = true;  // the body saddles found here are the analysis's

  static int sg(const FT& x) { return sign_of(x); }

  void compute(const Cell& cell, const ExactAnalysis* a) {
    std::array<FT, 8> v;
    for (int i = 0; i < 8; ++i) v[i] = N::ft(cell.values[i]);
    items.reserve(16);  // 8 corners, at most 6 face saddles and 2 body values
    for (int i = 0; i < 8; ++i)
      items.push_back({{v[i], FT(0), false}, a ? a->corner_level[i] : -1, "sample", -1});
    // Face saddles strictly inside their faces.
    for (int f = 0; f < 6; ++f) {
      const double g00 = cell.values[face_corner_at(f, 0, 0)],
                   g10 = cell.values[face_corner_at(f, 1, 0)],
                   g11 = cell.values[face_corner_at(f, 1, 1)],
                   g01 = cell.values[face_corner_at(f, 0, 1)];
      const bool inside =
          std::min(g00, g11) > std::max(g10, g01) || std::max(g00, g11) < std::min(g10, g01);
      if (!inside) continue;  // (a face critical point on the face boundary has a corner's value)
      const FT G00 = N::ft(g00), G10 = N::ft(g10), G11 = N::ft(g11), G01 = N::ft(g01);
      const FT d = G00 + G11 - G10 - G01;
      const FT value = (G00 * G11 - G10 * G01) / d;
      int level = -1;
      if (a) {
        if (a->face[f].status != FaceStatus::inside) consistent = false;
        level = a->face[f].level;
      }
      items.push_back({{value, FT(0), false}, level, "face saddle", f});
    }
    body(v, a);
  }

  TrilinearForm<FT> tf;

  // +1 strictly inside the cube, 0 on its boundary, -1 outside; coordinates m_i + s_i sqrt(D).
  int membership(const std::array<RV, 3>& p) const {
    int result = 1;
    for (int i = 0; i < 3; ++i) {
      const int lo = num.sign(p[i]);
      const RV one_minus{FT(1) - p[i].a, -p[i].b, p[i].root};
      const int hi = num.sign(one_minus);
      if (lo < 0 || hi < 0) return -1;
      if (lo == 0 || hi == 0) result = 0;
    }
    return result;
  }

  void body(const std::array<FT, 8>& v, const ExactAnalysis* a) {
    tf = TrilinearForm<FT>::from_corners(v);
    int found = 0;
    auto add_body = [&](const RV& value, int where) {
      if (where > 0) {
        int level = -1;
        if (a) {
          if (found < a->body_count)
            level = a->body[found].level;
          else
            consistent = false;
        }
        items.push_back({value, level, "body saddle", -1});
        ++found;
      } else if (where == 0) {
        items.push_back({value, -1, "degenerate critical set", -1});
      }
    };
    const FT& h = tf.h;
    const int sh = sg(h);
    if (sh != 0) {
      const BodyCenter<FT> bc = body_center(tf);
      const int sD = sg(bc.D);
      if (sD == 0) {
        // a possible curve of critical points with the value K
        items.push_back({{bc.K, FT(0), false}, -1, "degenerate critical set", -1});
      } else if (sD > 0) {
        num.set_D(bc.D);
        for (int sigma : {sh, -sh}) {
          const std::array<RV, 3> pos{RV{bc.m[0], FT(double(sigma)) / bc.P, true},
                                      RV{bc.m[1], FT(double(sigma)) / bc.Q, true},
                                      RV{bc.m[2], FT(double(sigma)) / bc.R, true}};
          add_body(RV{bc.K, FT(double(-2 * sigma)) * h, true}, membership(pos));
        }
      }
    } else {
      const int se = sg(tf.cxy), sf = sg(tf.cyz), sgg = sg(tf.cxz);
      if (se == 0 && sf == 0 && sgg == 0) {
        // F linear: no critical point
      } else if (se == 0 || sf == 0 || sgg == 0) {
        // rank 2: a line of critical points (when consistent) on which F is constant; its value
        // is F at any of its points, here at the point p0 exact_analysis.cpp uses.
        const FT value = tf.value(rank2_critical_line(tf, se, sf, sgg).p0);
        items.push_back({{value, FT(0), false}, -1, "degenerate critical set", -1});
      } else {
        const std::array<FT, 3> p = rank3_critical_point(tf);
        const std::array<RV, 3> pos{RV{p[0], FT(0), false}, RV{p[1], FT(0), false},
                                    RV{p[2], FT(0), false}};
        add_body(RV{tf.value(p), FT(0), false}, membership(pos));
      }
    }
    if (a && found != a->body_count) consistent = false;
  }

  int compare(const RV& x, const FT& w) const { return num.sign(RV{x.a - w, x.b, x.root}); }
  int compare(const RV& x, const RV& y) const {
    return num.sign(RV{x.a - y.a, x.b - y.b, x.root || y.root});
  }
};

template <class N>
CellLocation locate_with(const IsoValue::Impl& wv, const Cell& cell, const ExactAnalysis& a) {
  CellNumbers<N> cn;
  cn.compute(cell, &a);
  CellLocation out;
  if (!cn.consistent) {
    out.kind = CellLocation::unlocated;
    out.what = "the cell's critical points found here differ from its exact analysis";
    return out;
  }
  const typename N::FT w = N::from_w(wv);
  int lo = -1, hi = a.level_count;
  int lo_item = -1, hi_item = -1;
  std::vector<int> sign_of_item(cn.items.size(), 0);
  for (std::size_t i = 0; i < cn.items.size(); ++i) {
    const auto& it = cn.items[i];
    const int s = cn.compare(it.value, w);
    sign_of_item[i] = s;
    if (s == 0) {
      out.kind = CellLocation::critical;
      out.what = it.kind;
      out.face = it.face;
      return out;
    }
    if (it.level < 0) continue;
    if (s < 0 && it.level > lo) {
      lo = it.level;
      lo_item = int(i);
    }
    if (s > 0 && it.level < hi) {
      hi = it.level;
      hi_item = int(i);
    }
  }
  if (hi <= lo) {
    out.kind = CellLocation::unlocated;
    out.what = "the exact levels are not ordered as the values";
    return out;
  }
  if (hi == lo + 1) {
    out.kind = CellLocation::located;
    out.interval = hi;
    return out;
  }
  // Levels lo+1 .. hi-1 carry no value found here: they are values of degenerate critical sets,
  // which are among the extras. The extras strictly between the two bracketing values decide if
  // they all lie on one side of w.
  int above = 0, below = 0;
  for (std::size_t i = 0; i < cn.items.size(); ++i) {
    const auto& it = cn.items[i];
    if (it.level >= 0) continue;
    if (lo_item >= 0 && cn.compare(it.value, cn.items[lo_item].value) <= 0) continue;
    if (hi_item >= 0 && cn.compare(it.value, cn.items[hi_item].value) >= 0) continue;
    (sign_of_item[i] > 0 ? above : below)++;
  }
  if (above + below == 0 || (above > 0 && below > 0)) {
    out.kind = CellLocation::unlocated;
    out.what = "w lies next to a degenerate critical value that could not be placed";
    return out;
  }
  out.kind = CellLocation::located;
  out.interval = above > 0 ? lo + 1 : hi;
  return out;
}

template <class N>
CellCandidates candidates_with(const IsoValue::Impl& wv, const Cell& cell) {
  CellNumbers<N> cn;
  cn.compute(cell, nullptr);
  const typename N::FT w = N::from_w(wv);
  CellCandidates out;
  for (const auto& it : cn.items) {
    const int s = cn.compare(it.value, w);
    if (s == 0) {
      out.at_w = it.kind;
      out.face = it.face;
      return out;
    }
    if (it.face >= 0) out.face_saddle[it.face] = s;
  }
  return out;
}

// A dyadic rational with the fewest bits strictly inside (lo, hi) (doubles, lo < hi), or nullopt.
std::optional<double> simplest_dyadic(double lo, double hi) {
  if (!(lo < hi)) return std::nullopt;
  if (lo < 0 && hi > 0) return 0.0;
  for (int bits = -1100; bits <= 1100; ++bits) {
    const double c = std::floor(std::ldexp(lo, bits)) + 1;
    if (!std::isfinite(c)) continue;
    const double t = std::ldexp(c, -bits);
    if (t > lo && t < hi) return t;
  }
  return std::nullopt;
}

std::string q_text(const Q& q) {
  std::ostringstream os;
  os << q.numerator() << '/' << q.denominator();
  return os.str();
}

Q parse_q(const std::string& text);

}  // namespace

IsoValue::IsoValue(const Rational& r) : impl_(std::make_unique<Impl>()) {
  const FenvGuard guard;
  impl_->w = parse_q(r.text);
  const std::pair<double, double> iv = CGAL::to_interval(impl_->w);
  impl_->wi = IA(iv.first, iv.second);
  lo_ = iv.first;
  hi_ = iv.second;
  is_double_ = lo_ == hi_ && Q(lo_) == impl_->w;
  if (!is_double_ && !(lo_ < hi_ && std::nextafter(lo_, hi_) == hi_))
    throw std::invalid_argument("isovalue out of the double range");
}
IsoValue::~IsoValue() = default;

CellLocation locate_in_cell(const IsoValue& w, const Cell& cell, const ExactAnalysis& analysis,
                            bool force_exact) {
  const FenvGuard guard;
  if (!force_exact) {
    try {
      CGAL::Protect_FPU_rounding<true> protect;
      return locate_with<IntervalNumbers>(w.impl(), cell, analysis);
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  CellLocation out = locate_with<ExactNumbers>(w.impl(), cell, analysis);
  out.exact = true;
  return out;
}

CellCandidates cell_candidates(const IsoValue& w, const Cell& cell, bool force_exact) {
  const FenvGuard guard;
  if (!force_exact) {
    try {
      CGAL::Protect_FPU_rounding<true> protect;
      return candidates_with<IntervalNumbers>(w.impl(), cell);
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  CellCandidates out = candidates_with<ExactNumbers>(w.impl(), cell);
  out.exact = true;
  return out;
}

int face_saddle_vs(const IsoValue& w, double g00, double g10, double g11, double g01,
                   bool force_exact, bool* exact) {
  const FenvGuard guard;
  auto test = [&](auto tag) {
    using N = decltype(tag);
    using FT = typename N::FT;
    const FT G00 = N::ft(g00), G10 = N::ft(g10), G11 = N::ft(g11), G01 = N::ft(g01);
    const FT d = G00 + G11 - G10 - G01;
    const FT wv = N::from_w(w.impl());
    return sign_of(G00 * G11 - G10 * G01 - wv * d) * sign_of(d);
  };
  if (!force_exact) {
    try {
      CGAL::Protect_FPU_rounding<true> protect;
      const int s = test(IntervalNumbers{});
      if (exact) *exact = false;
      return s;
    } catch (const CGAL::Uncertain_conversion_exception&) {
    }
  }
  if (exact) *exact = true;
  return test(ExactNumbers{});
}

std::string regular_neighbour(const IsoValue& w, int direction, const std::vector<Cell>& cells,
                              const double* nearest_sample) {
  const FenvGuard guard;
  if (!nearest_sample) return "";
  const Q& wq = w.impl().w;
  // Every candidate strictly on the wanted side of w, exactly, per cell (its own sqrt(D)).
  struct Candidates {
    std::vector<CellNumbers<ExactNumbers>> cells;
  } cand;
  cand.cells.reserve(cells.size());
  double bound =
      *nearest_sample;  // a double that is a candidate (or nearer than all): r must not pass it
  for (const Cell& c : cells) {
    CellNumbers<ExactNumbers> cn;
    cn.compute(c, nullptr);
    for (const auto& it : cn.items) {
      if (cn.compare(it.value, wq) * direction <= 0) continue;
      // a double approximation of the candidate, rounded towards w (so that r between w and it is
      // safe to test; the exact check below is what counts)
      const double x =
          CGAL::to_double(it.value.a) +
          (it.value.root ? CGAL::to_double(it.value.b) * std::sqrt(CGAL::to_double(cn.num.root_arg))
                         : 0.0);
      if (direction > 0)
        bound = std::min(bound, x);
      else
        bound = std::max(bound, x);
    }
    cand.cells.push_back(std::move(cn));
  }
  auto safe = [&](const Q& r) {
    // (w, r] (or [r, w)) free of candidates and of the nearest sample
    if (direction > 0 ? !(r < Q(*nearest_sample)) : !(r > Q(*nearest_sample))) return false;
    if (direction > 0 ? !(r > wq) : !(r < wq)) return false;
    for (const auto& cn : cand.cells)
      for (const auto& it : cn.items) {
        if (cn.compare(it.value, wq) * direction <= 0) continue;
        if (cn.compare(it.value, r) * direction <= 0) return false;
      }
    return true;
  };
  const std::pair<double, double> wi = CGAL::to_interval(wq);
  std::optional<double> t =
      direction > 0 ? simplest_dyadic(wi.second, bound) : simplest_dyadic(bound, wi.first);
  Q r = t ? Q(*t) : (wq + Q(*nearest_sample)) / 2;
  for (int i = 0; i < 4000 && !safe(r); ++i) r = (wq + r) / 2;
  if (!safe(r)) throw std::logic_error("regular_neighbour: no regular value found");
  return q_text(r);
}

std::string rational_plus(const Rational& w, int direction) {
  const FenvGuard guard;
  return q_text(parse_q(w.text) + Q(direction));
}

int orient3d_exact(const std::array<double, 3>& a, const std::array<double, 3>& b,
                   const std::array<double, 3>& c, const std::array<double, 3>& d) {
  const FenvGuard guard;
  auto det = [&](auto tag) {
    using T = decltype(tag);
    const T b0 = T(b[0]) - T(a[0]), b1 = T(b[1]) - T(a[1]), b2 = T(b[2]) - T(a[2]);
    const T c0 = T(c[0]) - T(a[0]), c1 = T(c[1]) - T(a[1]), c2 = T(c[2]) - T(a[2]);
    const T d0 = T(d[0]) - T(a[0]), d1 = T(d[1]) - T(a[1]), d2 = T(d[2]) - T(a[2]);
    return sign_of(b0 * (c1 * d2 - c2 * d1) - b1 * (c0 * d2 - c2 * d0) + b2 * (c0 * d1 - c1 * d0));
  };
  try {
    CGAL::Protect_FPU_rounding<true> protect;
    return det(IA{});
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  return det(Q{});
}

// --- rationals as text --------------------------------------------------------------------------

namespace {

Q parse_q(const std::string& text_in) {
  std::string t;
  for (char ch : text_in)
    if (!std::isspace(static_cast<unsigned char>(ch))) t += ch;
  auto bad = [&]() { return std::invalid_argument("not an exact rational: '" + text_in + "'"); };
  if (t.empty()) throw bad();
  const auto slash = t.find('/');
  auto is_int = [](const std::string& s) {
    std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
    if (i >= s.size()) return false;
    for (; i < s.size(); ++i)
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    return true;
  };
  auto zint = [](std::string s) {
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    return CGAL::Gmpz(s);
  };
  if (slash != std::string::npos) {
    const std::string p = t.substr(0, slash), q = t.substr(slash + 1);
    if (!is_int(p) || !is_int(q)) throw bad();
    const CGAL::Gmpz den = zint(q);
    if (den == 0) throw bad();
    return Q(zint(p), den);
  }
  // decimal: [sign] digits [. digits] [e [sign] digits]
  std::size_t i = 0;
  bool neg = false;
  if (t[i] == '+' || t[i] == '-') neg = t[i++] == '-';
  std::string digits;
  int frac = 0;
  bool any = false, dot = false;
  for (; i < t.size(); ++i) {
    const char ch = t[i];
    if (std::isdigit(static_cast<unsigned char>(ch))) {
      digits += ch;
      any = true;
      if (dot) ++frac;
    } else if (ch == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (!any) throw bad();
  long exp10 = 0;
  if (i < t.size()) {
    if (t[i] != 'e' && t[i] != 'E') throw bad();
    const std::string e = t.substr(i + 1);
    if (!is_int(e) || e.size() > 6) throw bad();
    exp10 = std::stol(e);
  }
  exp10 -= frac;
  if (exp10 > 400 || exp10 < -400) throw bad();
  CGAL::Gmpz n(digits);
  if (neg) n = -n;
  CGAL::Gmpz p10(1);
  for (long k = 0; k < std::labs(exp10); ++k) p10 *= 10;
  return exp10 >= 0 ? Q(n * p10) : Q(n, p10);
}

}  // namespace
}  // namespace tptd::verify::detail

namespace tptd::verify {

Rational parse_rational(const std::string& text) {
  const detail::FenvGuard guard;
  return Rational{detail::q_text(detail::parse_q(text))};
}
Rational rational_from_double(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("rational_from_double: not finite");
  const detail::FenvGuard guard;
  return Rational{detail::q_text(detail::Q(value))};
}
double rational_approx(const Rational& r) {
  const detail::FenvGuard guard;
  return CGAL::to_double(detail::parse_q(r.text));
}
int compare_rationals(const Rational& a, const Rational& b) {
  const detail::FenvGuard guard;
  return int(CGAL::compare(detail::parse_q(a.text), detail::parse_q(b.text)));
}

}  // namespace tptd::verify
