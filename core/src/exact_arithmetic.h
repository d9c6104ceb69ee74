#pragma once
// Internal: the two number types behind core's filtered predicates (docs/decomposition.md,
// "Exact decisions").
//
// Every predicate is ONE template, evaluated first with `Bounded` (a double with a running bound on
// its absolute error) and, only when some sign is not decided by that bound, with `Dyadic` (an
// exact binary fraction: a big integer times a power of two). Doubles are dyadic rationals, and the
// predicates use only +, - and *, so the exact path is exact for every finite input: no underflow,
// no overflow, no rounding. No CGAL, no GMP.
//
// Sign convention: sign() returns -1, 0, +1, or kUndecided (Bounded only).
#include <cmath>
#include <cstdint>
#include <vector>

namespace tptd::detail {

inline constexpr int kUndecided = 2;

// A double `v` and a bound `e` with |exact - v| <= e, where `exact` is what the same expression
// would give in exact arithmetic on the same inputs. Rounding to nearest, unit roundoff u = 2^-53;
// every operation adds u |result| and, for products, an absolute 2^-1070 that covers underflow.
// sign() decides only when |v| exceeds the bound inflated by 1e-6 (the bound itself is computed in
// double, with a relative error of a few dozen u at most).
struct Bounded {
  double v = 0, e = 0;
  Bounded() = default;
  Bounded(double x) : v(x), e(0) {}  // NOLINT: inputs are exact
  Bounded(double x, double err) : v(x), e(err) {}
  static constexpr double kU = 0x1p-53;
  static constexpr double kEta = 0x1p-1070;
  // Exact inputs whose double result has no rounding error (two_sum / fma error term 0) give an
  // exact result: integer data (uint8/int16 volumes) then decides in double, where a bound alone
  // would leave every exact tie (D = 0, a root on a face, equal saddle values) to Dyadic.
  friend Bounded operator+(const Bounded& a, const Bounded& b) {
    const double s = a.v + b.v;
    if (a.e == 0 && b.e == 0 && std::isfinite(s) && exact_sum(a.v, b.v, s)) return {s, 0.0};
    return {s, a.e + b.e + kU * std::abs(s)};
  }
  friend Bounded operator-(const Bounded& a, const Bounded& b) {
    const double s = a.v - b.v;
    if (a.e == 0 && b.e == 0 && std::isfinite(s) && exact_sum(a.v, -b.v, s)) return {s, 0.0};
    return {s, a.e + b.e + kU * std::abs(s)};
  }
  friend Bounded operator-(const Bounded& a) { return {-a.v, a.e}; }
  friend Bounded operator*(const Bounded& a, const Bounded& b) {
    const double p = a.v * b.v;
    // An exact factor 0 gives an exact 0 (e.g. the b = 0 part of a rational critical value).
    if ((a.v == 0 && a.e == 0) || (b.v == 0 && b.e == 0)) return {0.0, 0.0};
    // fma's error term is exact when it cannot underflow (|p| >= 2^-969) and p is finite.
    if (a.e == 0 && b.e == 0 && std::abs(p) >= 0x1p-969 && std::abs(p) <= 0x1p1023 &&
        std::fma(a.v, b.v, -p) == 0)
      return {p, 0.0};
    return {p, std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e + kU * std::abs(p) + kEta};
  }
  // Knuth's two_sum: the rounding error of s = x + y is exactly representable (no overflow).
  static bool exact_sum(double x, double y, double s) {
    const double yv = s - x;
    const double xv = s - yv;
    return (x - xv) + (y - yv) == 0;
  }
  int sign() const {
    if (e == 0) return v > 0 ? 1 : v < 0 ? -1 : 0;
    if (!std::isfinite(v) || !std::isfinite(e)) return kUndecided;
    const double bound = e * (1 + 1e-6);
    return v > bound ? 1 : -v > bound ? -1 : kUndecided;
  }
};

// An exact binary fraction: (-1)^negative * magnitude * 2^exponent, magnitude a little-endian array
// of 32-bit limbs without leading zero limbs (empty for zero).
class Dyadic {
 public:
  Dyadic() = default;
  Dyadic(double x);  // NOLINT: x must be finite
  friend Dyadic operator+(const Dyadic& a, const Dyadic& b);
  friend Dyadic operator-(const Dyadic& a, const Dyadic& b);
  friend Dyadic operator-(const Dyadic& a);
  friend Dyadic operator*(const Dyadic& a, const Dyadic& b);
  int sign() const { return mag_.empty() ? 0 : negative_ ? -1 : 1; }
  // The nearest double within 2 ulps (faithful enough for positions; never used for a decision).
  // Underflows to 0 and overflows to inf like any double expression would.
  double to_double() const;

 private:
  static Dyadic add(const Dyadic& a, const Dyadic& b, bool negate_b);
  bool negative_ = false;
  int exponent_ = 0;
  std::vector<std::uint32_t> mag_;
};

// sign(a + b sqrt(E)) for E > 0 (callers guarantee it), decided from signs of a, b and a^2 - b^2 E.
template <class T>
int sign_of_root_sum(const T& a, const T& b, const T& E) {
  const int sa = a.sign(), sb = b.sign();
  if (sa == kUndecided || sb == kUndecided) return kUndecided;
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sa == 0 ? sb : sa;
  const int d = (a * a - b * b * E).sign();
  if (d == kUndecided) return kUndecided;
  return d * sa;  // |a| > |b| sqrt E: a's sign; smaller: b's (= -sa); equal: 0
}

// Product of two signs in {-1, 0, 1, kUndecided}.
inline int sign_product(int a, int b) {
  if (a == 0 || b == 0) return 0;
  if (a == kUndecided || b == kUndecided) return kUndecided;
  return a * b;
}

}  // namespace tptd::detail
