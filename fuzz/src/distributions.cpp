#include "tptd/fuzz/distributions.h"

#include <cmath>
#include <limits>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_stream.h"

namespace tptd::fuzz {
namespace {

using cases::CellStream;
using cases::splitmix64;

constexpr std::uint64_t dist_tag(Dist d) {
  return 0x66757a7a00000000ull + std::uint64_t(d) * 0x10001ull;
}

// The campaign of distribution d for `seed`: the seed itself for uniform (whose cells are then
// those of `tptd prove --random` and `tptd verify --fuzz`), a mix of seed and d for the others.
std::uint64_t campaign(Dist d, std::uint64_t seed) {
  return d == Dist::uniform ? seed : splitmix64(seed ^ dist_tag(d));
}

double max_abs(const Cell& c) {
  double m = 0;
  for (double v : c.values) m = std::max(m, std::fabs(v));
  return m;
}

// Face f (0: x=0, 1: x=1, 2: y=0, 3: y=1, 4: z=0, 5: z=1): corner of local (u, v) in {0,1}^2, u and
// v the two other axes in increasing order.
int face_corner(int f, int u, int v) {
  const int a = f / 2, side = f % 2;
  const int ua = a == 0 ? 1 : 0, va = a == 2 ? 1 : 2;
  return (side << a) | (u << ua) | (v << va);
}

struct FaceSaddle {
  bool inside = false;
  double u = 0, v = 0, value = 0;
};

FaceSaddle face_saddle(const Cell& c, int f) {
  const double g00 = c.values[face_corner(f, 0, 0)], g10 = c.values[face_corner(f, 1, 0)];
  const double g01 = c.values[face_corner(f, 0, 1)], g11 = c.values[face_corner(f, 1, 1)];
  const double d = g00 - g10 - g01 + g11;
  FaceSaddle s;
  if (d == 0) return s;
  s.u = (g00 - g01) / d;
  s.v = (g00 - g10) / d;
  s.value = (g00 * g11 - g10 * g01) / d;
  s.inside = s.u > 0 && s.u < 1 && s.v > 0 && s.v < 1 && std::isfinite(s.value);
  return s;
}

double bilinear_on_face(const Cell& c, int f, double u, double v) {
  return c.values[face_corner(f, 0, 0)] * (1 - u) * (1 - v) +
         c.values[face_corner(f, 1, 0)] * u * (1 - v) +
         c.values[face_corner(f, 0, 1)] * (1 - u) * v + c.values[face_corner(f, 1, 1)] * u * v;
}

// A small offset: 0 (one in eight: the boundary itself, up to rounding) or +-10^-e, e in [4, 17]
// (three in four of the rest) or [1, 3].
double offset(CellStream& r, std::string* label) {
  if (r.next() % 8 == 0) {
    *label += " 0";
    return 0;
  }
  const int e = r.next() % 4 ? int(r.range(4, 17)) : int(r.range(1, 3));
  *label += " 1e-" + std::to_string(e);
  return (r.coin() ? 1 : -1) * std::pow(10.0, -e);
}

Cell base_cell(CellStream& r) {
  Cell c;
  const bool decimal = r.coin();
  for (double& v : c.values) v = decimal ? double(r.range(-9, 9)) / 10 : r.sym();
  return c;
}

FuzzCell boundary_cell(CellStream& r) {
  FuzzCell out;
  const int mode = int(r.next() % 4);
  for (int attempt = 0; attempt < 64; ++attempt) {
    Cell c = base_cell(r);
    const double scale = std::max(max_abs(c), 0.1);
    std::string label;
    if (mode == 0) {
      // A body critical point about to cross face f: the opposite face shifted by a constant (that
      // keeps face f's saddle) until dF/dn at face f's saddle is ~eps.
      const int f = int(r.next() % 6);
      const FaceSaddle s = face_saddle(c, f);
      if (!s.inside) continue;
      const double dn = bilinear_on_face(c, f ^ 1, s.u, s.v) - s.value;
      const double shift = offset(r, &label) * scale - dn;
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v) c.values[face_corner(f ^ 1, u, v)] += shift;
      out.variant = "boundary/body-face" + label;
    } else if (mode == 1) {
      // Two face saddle values about to cross: a corner of face a not on face b solved for
      // s_a = s_b + eps (s_a is a Moebius function of one corner value).
      const int a = int(r.next() % 6);
      int b = int(r.next() % 5);
      if (b >= a) ++b;
      const FaceSaddle sb = face_saddle(c, b);
      if (!sb.inside || !face_saddle(c, a).inside) continue;
      int cu = -1, cv = -1;
      for (int k = 0; k < 4 && cu < 0; ++k) {
        const int u = int((r.next() + k) % 4);
        const int corner = face_corner(a, u & 1, u >> 1);
        bool on_b = false;
        for (int q = 0; q < 4; ++q) on_b |= face_corner(b, q & 1, q >> 1) == corner;
        if (!on_b) cu = u & 1, cv = u >> 1;
      }
      if (cu < 0) continue;
      const double target = sb.value + offset(r, &label) * scale;
      // Local values with the free corner at (cu, cv) renamed g00: the formula is symmetric under
      // the face's symmetries up to which diagonal is which.
      const int k00 = face_corner(a, cu, cv), k11 = face_corner(a, 1 - cu, 1 - cv);
      const int k10 = face_corner(a, 1 - cu, cv), k01 = face_corner(a, cu, 1 - cv);
      const double g11 = c.values[k11], g10 = c.values[k10], g01 = c.values[k01];
      // s = (t g11 - g10 g01) / (t - g10 - g01 + g11) = target
      if (g11 == target) continue;
      const double t = (g10 * g01 - target * (g10 + g01 - g11)) / (g11 - target);
      if (!std::isfinite(t) || std::fabs(t) > 4 * scale) continue;
      c.values[k00] = t;
      if (!face_saddle(c, a).inside) continue;
      out.variant = "boundary/face-cross" + label;
    } else if (mode == 2) {
      // A face saddle about to cross an edge of its face: face f's four values rebuilt from a
      // saddle at (u*, v*) with u* = delta (or 1 - delta, or the same for v*):
      // G = s + d (u - u*)(v - v*) at the four corners.
      const int f = int(r.next() % 6);
      const double sv = 0.5 * r.sym() * scale,
                   dd = (r.coin() ? 1 : -1) * (0.5 + 1.5 * r.unit()) * scale;
      const double delta = offset(r, &label);
      const int e = int(r.next() % 4);
      const double far = 0.05 + 0.9 * r.unit();
      const double near = (e & 1) ? 1 - delta : delta;
      const double us = e < 2 ? near : far, vs = e < 2 ? far : near;
      for (int u = 0; u < 2; ++u)
        for (int v = 0; v < 2; ++v)
          c.values[size_t(face_corner(f, u, v))] = sv + dd * (u - us) * (v - vs);
      out.variant = "boundary/face-edge" + label;
    } else {
      // A tiny xyz coefficient: the two body saddle values about to coincide (h -> 0).
      const auto& v = c.values;
      const double rest = v[3] + v[5] + v[6] - v[1] - v[2] - v[4] + v[0];
      c.values[7] = rest + offset(r, &label) * scale;
      out.variant = "boundary/small-xyz" + label;
    }
    out.cell = c;
    return out;
  }
  // No suitable face in 64 tries: a plain decimal cell (rare).
  for (double& v : out.cell.values) v = double(r.range(-9, 9)) / 10;
  out.variant = "boundary/none";
  return out;
}

FuzzCell extreme_cell(CellStream& r) {
  FuzzCell out;
  Cell& c = out.cell;
  constexpr double kMax = std::numeric_limits<double>::max();
  constexpr double kDenorm = std::numeric_limits<double>::denorm_min();
  switch (r.next() % 5) {
    case 0: {  // huge: uniform times 2^e, e in [990, 1023]
      const int e = int(r.range(990, 1023));
      for (double& v : c.values) v = std::ldexp(r.sym(), e);
      out.variant = "extreme/huge 2^" + std::to_string(e);
      break;
    }
    case 1: {  // tiny, normal: e in [-1000, -960]
      const int e = int(r.range(-1000, -960));
      for (double& v : c.values) v = std::ldexp(r.sym(), e);
      out.variant = "extreme/tiny 2^" + std::to_string(e);
      break;
    }
    case 2: {  // subnormal: small integer multiples of the smallest subnormal, times 2^e, e in [0,
               // 40]
      const int e = int(r.range(0, 40));
      for (double& v : c.values) v = std::ldexp(double(r.range(-9, 9)) * kDenorm, e);
      out.variant = "extreme/subnormal 2^" + std::to_string(e);
      break;
    }
    case 3: {  // mixed magnitudes in one cell
      const double choices[] = {
          kMax, 1e300, 1e150, 1, 1e-150, 1e-300, 2.2250738585072014e-308, 5 * kDenorm, kDenorm};
      for (double& v : c.values)
        v = (r.coin() ? 1 : -1) * choices[r.next() % 9] * (r.coin() ? 1 : 1 + r.unit());
      for (double& v : c.values)
        if (!std::isfinite(v)) v = std::copysign(kMax, v);
      out.variant = "extreme/mixed";
      break;
    }
    default: {  // F10-like: two opposite DBL_MAX on an edge or a diagonal, the rest small integers
      for (double& v : c.values) v = double(r.range(-9, 9));
      const int i = int(r.next() % 8);
      int j = int(r.next() % 7);
      if (j >= i) ++j;
      c.values[i] = kMax;
      c.values[j] = r.coin() ? -kMax : kMax;
      out.variant = "extreme/max-pair";
      break;
    }
  }
  return out;
}

FuzzCell perturbed_cell(CellStream& r) {
  FuzzCell out;
  const auto cat = cases::catalogue_cells();
  const auto& e = cat[r.next() % cat.size()];
  Cell c = e.cell;
  const double scale = std::max(max_abs(c), 1e-300);
  const bool ulp = r.coin();
  std::string how;
  if (ulp) {
    const int steps = int(r.range(1, 4));
    how = " " + std::to_string(steps) + " ulp";
    for (double& v : c.values) {
      if (!r.coin()) continue;
      const double to = r.coin() ? std::numeric_limits<double>::infinity()
                                 : -std::numeric_limits<double>::infinity();
      for (int s = 0; s < steps; ++s) v = std::nextafter(v, to);
    }
  } else {
    const int ex = int(r.range(3, 15));
    how = " 1e-" + std::to_string(ex);
    for (double& v : c.values)
      if (r.coin()) v += r.sym() * std::pow(10.0, -ex) * scale;
  }
  out.cell = c;
  out.variant = std::string("perturbed/") + e.id + how;
  return out;
}

}  // namespace

const std::vector<Dist>& all_distributions() {
  static const std::vector<Dist> d = {Dist::uniform,   Dist::ints,    Dist::decimal,
                                      Dist::perturbed, Dist::extreme, Dist::boundary};
  return d;
}

std::string_view to_string(Dist d) {
  switch (d) {
    case Dist::uniform:
      return "uniform";
    case Dist::ints:
      return "ints";
    case Dist::decimal:
      return "decimal";
    case Dist::perturbed:
      return "perturbed";
    case Dist::extreme:
      return "extreme";
    case Dist::boundary:
      return "boundary";
  }
  return "?";
}

bool parse_distribution(std::string_view name, Dist& out) {
  for (Dist d : all_distributions())
    if (to_string(d) == name) {
      out = d;
      return true;
    }
  return false;
}

std::uint64_t cell_key(Dist d, std::uint64_t seed, std::uint64_t index, std::uint64_t salt) {
  return splitmix64(splitmix64(seed ^ dist_tag(d)) ^ splitmix64(index) ^
                    (salt * 0x9e3779b97f4a7c15ull));
}

FuzzCell fuzz_cell(Dist d, std::uint64_t seed, std::uint64_t index) {
  CellStream r(campaign(d, seed), index);
  FuzzCell out;
  switch (d) {
    case Dist::uniform:
      out.cell = cases::random_cell(seed, index);
      out.variant = "uniform";
      break;
    case Dist::ints: {
      static const long ranges[] = {1, 2, 3, 9};
      const long m = ranges[r.next() % 4];
      for (double& v : out.cell.values) v = double(r.range(-m, m));
      out.variant = "ints/" + std::to_string(m);
      break;
    }
    case Dist::decimal: {
      const bool one = r.next() % 5 < 3;
      const long m = one ? 9 : 99;
      for (double& v : out.cell.values) v = double(r.range(-m, m)) / (one ? 10 : 100);
      out.variant = one ? "decimal/1" : "decimal/2";
      break;
    }
    case Dist::perturbed:
      out = perturbed_cell(r);
      break;
    case Dist::extreme:
      out = extreme_cell(r);
      break;
    case Dist::boundary:
      out = boundary_cell(r);
      break;
  }
  return out;
}

}  // namespace tptd::fuzz
