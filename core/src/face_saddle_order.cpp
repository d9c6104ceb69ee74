// Exact order of face saddle values: s = n / d with n = g00 g11 - g10 g01 and d = g00 + g11 - g10
// - g01, so s_a < s_b iff sign(n_a d_b - n_b d_a) sign(d_a d_b) < 0 (degree 3 in the values).
// Oracle findings F5, F7, F9: short-decimal cells whose face saddle values tie in double (0.425 and
// 0.425) but differ exactly, and the double order took the wrong one.
#include "exact_cell_polynomials.h"
#include "exact_predicates.h"
#include "small_integer_cell.h"

namespace tptd::detail {

int compare_face_saddle_values(const Cell& cell, int face_a, int face_b, bool exact) {
  const Cell normalized = exactly_scaled_cell(cell);
  auto predicate = [&](const auto& p) {
    using T = typename std::decay_t<decltype(p.h)>;
    return compare_root_values(face_saddle_root_value(p, face_a), face_saddle_root_value(p, face_b),
                               T(0.0));
  };
  return exact ? exact_only(normalized, predicate) : filtered(normalized, predicate);
}

// A small integer cell (small_integer_cell.h) in plain double: |n| <= 2^33, |d| <= 2^18, so
// n_a d_b - n_b d_a is an integer below 2^52 in magnitude and every operation on it is exact.
FaceSaddleOrder::FaceSaddleOrder(const Cell& cell) {
  if (is_small_integer_cell(cell)) {
    small_integer_ = true;
    for (int f = 0; f < 6; ++f) {
      const RootValue<double> r = face_saddle_root_value_of<double>(cell.values, f);
      n_[f] = r.a, d_[f] = r.q;
    }
    return;
  }
  normalized_ = exactly_scaled_cell(cell);
  for (int f = 0; f < 6; ++f) {
    const RootValue<Bounded> r = face_saddle_root_value_of<Bounded>(normalized_.values, f);
    n_[f] = r.a.v, n_err_[f] = r.a.e, d_[f] = r.q.v, d_err_[f] = r.q.e;
  }
}

int FaceSaddleOrder::compare(int face_a, int face_b) const {
  if (small_integer_) {
    auto sign = [](double x) { return x > 0 ? 1 : x < 0 ? -1 : 0; };
    return sign(n_[face_a] * d_[face_b] - n_[face_b] * d_[face_a]) * sign(d_[face_a]) *
           sign(d_[face_b]);
  }
  const RootValue<Bounded> x{
      {n_[face_a], n_err_[face_a]}, Bounded(0.0), {d_[face_a], d_err_[face_a]}};
  const RootValue<Bounded> y{
      {n_[face_b], n_err_[face_b]}, Bounded(0.0), {d_[face_b], d_err_[face_b]}};
  const int r = compare_root_values(x, y, Bounded(0.0));
  return r != kUndecided
             ? r
             : compare_face_saddle_values(normalized_, face_a, face_b, /*exact_only=*/true);
}

bool face_saddle_value_less(const Cell& cell, int face_a, int face_b) {
  if (face_a == face_b) return false;
  const int c = compare_face_saddle_values(cell, face_a, face_b);
  return c < 0 || (c == 0 && face_a < face_b);
}

}  // namespace tptd::detail
