#pragma once
// Internal to verify/: the only header that includes CGAL. Two "kernels" with one interface so that
// every exact computation is written once (a template) and run first with interval arithmetic
// (CGAL::Interval_nt, rounding protected; any undecided sign throws) and, only if that fails, with
// exact numbers: CGAL::Gmpq for Q and RootNumber a + b*sqrt(D) for Q(sqrt(D)).
//
// RootNumber keeps its own tiny arithmetic instead of CGAL::Sqrt_extension so that the one-root
// invariant is explicit: every RootNumber of a cell shares the cell's D (a thread_local set by the
// analysis), so no comparison can mix different roots.
#if defined(__GNUC__)
#pragma GCC system_header
#endif
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>

#include <cfenv>
#if defined(__x86_64__) && defined(__SSE2__)
#include <xmmintrin.h>
#endif
#include <sstream>
#include <stdexcept>
#include <string>

namespace tptd::verify::detail {

using Q = CGAL::Gmpq;
using IA = CGAL::Interval_nt<false>;

inline int sign_of(const Q& x) {
  return int(CGAL::sign(x));
}
// Throws CGAL::Uncertain_conversion_exception when the interval contains 0 but is not [0,0]...
// and also when it is exactly 0 unless both bounds are 0 (then 0 is certain).
inline int sign_of(const IA& x) {
  return int(CGAL::sign(x).make_certain());
}

// Restores the whole floating-point environment on scope exit. Interval_nt<false> operations (sqrt
// in particular) leave the rounding mode upward when used outside a Protect_FPU_rounding block;
// this guard makes sure nothing of the oracle's ever leaks into the caller (core's decisions
// changed after an exact certificate before this guard existed).
struct FenvGuard {
#if defined(__x86_64__) && defined(__SSE2__)
  unsigned csr;
  unsigned short cw;
  FenvGuard() {
    csr = _mm_getcsr();
    asm volatile("fnstcw %0" : "=m"(cw));
  }
  ~FenvGuard() {
    _mm_setcsr(csr);
    asm volatile("fldcw %0" : : "m"(cw));
  }
#else
  std::fenv_t saved;
  FenvGuard() {
    std::fegetenv(&saved);
  }
  ~FenvGuard() {
    std::fesetenv(&saved);
  }
#endif
  FenvGuard(const FenvGuard&) = delete;
  FenvGuard& operator=(const FenvGuard&) = delete;
};

// "p/q", or "p" when q = 1.
inline std::string qtext(const Q& q) {
  std::ostringstream os;
  os << q.numerator();
  if (q.denominator() != 1) os << '/' << q.denominator();
  return os.str();
}

// The square root's radicand, shared by every RootNumber alive in one analysis.
struct RootContext {
  Q D = 0;
  bool has_root = false;
};
inline thread_local RootContext root_context;

struct RootNumber {
  Q a = 0, b = 0;  // a + b*sqrt(D)
  RootNumber() = default;
  RootNumber(const Q& a_) : a(a_), b(0) {}
  RootNumber(const Q& a_, const Q& b_) : a(a_), b(b_) {}
};

inline RootNumber operator+(const RootNumber& x, const RootNumber& y) {
  return {x.a + y.a, x.b + y.b};
}
inline RootNumber operator-(const RootNumber& x, const RootNumber& y) {
  return {x.a - y.a, x.b - y.b};
}
inline RootNumber operator-(const RootNumber& x) {
  return {-x.a, -x.b};
}
inline RootNumber operator*(const RootNumber& x, const RootNumber& y) {
  if (CGAL::is_zero(x.b) && CGAL::is_zero(y.b)) return {x.a * y.a, Q(0)};
  return {x.a * y.a + x.b * y.b * root_context.D, x.a * y.b + x.b * y.a};
}
inline RootNumber operator*(const RootNumber& x, const Q& y) {
  return {x.a * y, x.b * y};
}

inline int sign_of(const RootNumber& x) {
  const int sa = sign_of(x.a), sb = sign_of(x.b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  // opposite signs: compare a^2 with b^2 D
  const int c = int(CGAL::compare(x.a * x.a, x.b * x.b * root_context.D));
  return c > 0 ? sa : (c < 0 ? sb : 0);
}

// The two kernels.
struct IntervalKernel {
  using FT = IA;
  using RT = IA;
  static constexpr bool exact = false;
  IA sqrtD = 0;
  void set_root(const FT& D) { sqrtD = CGAL::sqrt(D); }
  RT root(const FT& a, const FT& b) const { return a + b * sqrtD; }
  static RT rt(const FT& a) { return a; }
  static FT ft(double v) { return IA(v); }
};

struct ExactKernel {
  using FT = Q;
  using RT = RootNumber;
  static constexpr bool exact = true;
  void set_root(const FT& D) {
    root_context.D = D;
    root_context.has_root = true;
  }
  RT root(const FT& a, const FT& b) const { return RootNumber(a, b); }
  static RT rt(const FT& a) { return RootNumber(a); }
  static FT ft(double v) { return Q(v); }
};

}  // namespace tptd::verify::detail
