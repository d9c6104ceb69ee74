#include "exact_arithmetic.h"

#include <algorithm>
#include <cmath>

namespace tptd::detail {
namespace {

using Limbs = std::vector<std::uint32_t>;

void trim(Limbs& m) {
  while (!m.empty() && m.back() == 0) m.pop_back();
}

int compare_magnitudes(const Limbs& a, const Limbs& b) {
  if (a.size() != b.size()) return a.size() < b.size() ? -1 : 1;
  for (std::size_t i = a.size(); i-- > 0;)
    if (a[i] != b[i]) return a[i] < b[i] ? -1 : 1;
  return 0;
}

Limbs shifted_left(const Limbs& a, int bits) {
  if (a.empty()) return a;
  const int words = bits / 32, rest = bits % 32;
  Limbs out(a.size() + std::size_t(words) + 1, 0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::uint64_t x = std::uint64_t(a[i]) << rest;
    out[i + std::size_t(words)] |= std::uint32_t(x);
    out[i + std::size_t(words) + 1] |= std::uint32_t(x >> 32);
  }
  trim(out);
  return out;
}

Limbs add_magnitudes(const Limbs& a, const Limbs& b) {
  Limbs out(std::max(a.size(), b.size()) + 1, 0);
  std::uint64_t carry = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::uint64_t s = carry + (i < a.size() ? a[i] : 0) + (i < b.size() ? b[i] : 0);
    out[i] = std::uint32_t(s);
    carry = s >> 32;
  }
  trim(out);
  return out;
}

// a - b for a >= b.
Limbs subtract_magnitudes(const Limbs& a, const Limbs& b) {
  Limbs out(a.size(), 0);
  std::int64_t borrow = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    std::int64_t d = std::int64_t(a[i]) - (i < b.size() ? b[i] : 0) - borrow;
    borrow = d < 0;
    if (d < 0) d += std::int64_t(1) << 32;
    out[i] = std::uint32_t(d);
  }
  trim(out);
  return out;
}

}  // namespace

Dyadic::Dyadic(double x) {
  if (x == 0 || !std::isfinite(x)) return;  // callers pass finite values only
  negative_ = x < 0;
  int e = 0;
  const double m = std::frexp(std::abs(x), &e);  // |x| = m 2^e, m in [0.5, 1)
  const auto mantissa = static_cast<std::uint64_t>(std::ldexp(m, 53));  // exact: 53 bits
  exponent_ = e - 53;
  mag_ = {std::uint32_t(mantissa), std::uint32_t(mantissa >> 32)};
  trim(mag_);
}

double Dyadic::to_double() const {
  if (mag_.empty()) return 0;
  // The top three limbs (at least 65 bits), accumulated with two roundings; the rest is below them.
  double acc = 0;
  std::size_t i = mag_.size(), used = 0;
  while (i-- > 0 && used < 3) {
    acc = acc * 0x1p32 + double(mag_[i]);
    ++used;
  }
  const long below = 32L * long(mag_.size() - used);
  const double r = std::ldexp(acc, int(below) + exponent_);
  return negative_ ? -r : r;
}

Dyadic Dyadic::add(const Dyadic& a, const Dyadic& b, bool negate_b) {
  const bool b_negative = negate_b ? !b.negative_ : b.negative_;
  if (b.mag_.empty()) return a;
  if (a.mag_.empty()) {
    Dyadic r = b;
    r.negative_ = b_negative;
    return r;
  }
  const int e = std::min(a.exponent_, b.exponent_);
  const Limbs ma = shifted_left(a.mag_, a.exponent_ - e),
              mb = shifted_left(b.mag_, b.exponent_ - e);
  Dyadic r;
  r.exponent_ = e;
  if (a.negative_ == b_negative) {
    r.mag_ = add_magnitudes(ma, mb);
    r.negative_ = a.negative_;
  } else {
    const int c = compare_magnitudes(ma, mb);
    if (c == 0) return Dyadic();
    r.mag_ = c > 0 ? subtract_magnitudes(ma, mb) : subtract_magnitudes(mb, ma);
    r.negative_ = c > 0 ? a.negative_ : b_negative;
  }
  return r;
}

Dyadic operator+(const Dyadic& a, const Dyadic& b) {
  return Dyadic::add(a, b, false);
}
Dyadic operator-(const Dyadic& a, const Dyadic& b) {
  return Dyadic::add(a, b, true);
}
Dyadic operator-(const Dyadic& a) {
  Dyadic r = a;
  if (!r.mag_.empty()) r.negative_ = !r.negative_;
  return r;
}

Dyadic operator*(const Dyadic& a, const Dyadic& b) {
  Dyadic r;
  if (a.mag_.empty() || b.mag_.empty()) return r;
  r.mag_.assign(a.mag_.size() + b.mag_.size(), 0);
  for (std::size_t i = 0; i < a.mag_.size(); ++i) {
    std::uint64_t carry = 0;
    for (std::size_t j = 0; j < b.mag_.size(); ++j) {
      const std::uint64_t t = std::uint64_t(a.mag_[i]) * b.mag_[j] + r.mag_[i + j] + carry;
      r.mag_[i + j] = std::uint32_t(t);
      carry = t >> 32;
    }
    r.mag_[i + b.mag_.size()] = std::uint32_t(carry);
  }
  trim(r.mag_);
  r.exponent_ = a.exponent_ + b.exponent_;
  r.negative_ = a.negative_ != b.negative_;
  return r;
}

}  // namespace tptd::detail
