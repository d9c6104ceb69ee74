// Exactly where F's critical points are: inside the cube, on its boundary, or outside.
//
// With h != 0, A = cx h - cxy cxz, B = cy h - cxy cyz, C = cz h - cxz cyz and E = -A B C, the
// closed form of body_saddle.h gives x = -cyz/h - sigma sqrt(E) / (|h| A) (sigma = +1 for root 0,
// -1 for root 1), and likewise y with (cxz, B), z with (cxy, C). Multiplying x - t (t = 0 or 1) by
// |h| A^2 > 0:
//   sign(x - t) = sign(A) sign(a - sigma sqrt(E)),  a = (-cyz - t h) sign(h) A   (degree 3),
// whose sign follows from the signs of a and a^2 - E (degree 6). With h == 0 the critical point
// solves the linear system; x = x_num / det with det = 2 cxy cyz cxz and
// x_num = cyz^2 cx - cxz cyz cy - cxy cyz cz (and cyclically): sign(x - t) = sign(x_num - t det)
// sign(det). Oracle finding F8 (a body saddle 1e-17 inside a face, dropped by a 1e-13 tolerance)
// and integer cells with critical points exactly on a face (-3 -3 3 -7 3 -7 -5 4: (0.6, 0, 0)) are
// both decided right by this, without any tolerance.
#include "exact_cell_polynomials.h"
#include "exact_predicates.h"
#include "small_integer_cell.h"

namespace tptd::detail {
namespace {

// From the six signs of coordinate - 0 and coordinate - 1: 16 + RootPlace, or kUndecided.
template <class SignOf>
int place_code(SignOf&& sign_of_coordinate_minus) {
  bool on = false;
  for (int axis = 0; axis < 3; ++axis) {
    for (int t = 0; t < 2; ++t) {
      const int s = sign_of_coordinate_minus(axis, t);
      if (s == kUndecided) return kUndecided;
      if (s == 0)
        on = true;
      else if ((t == 0 && s < 0) || (t == 1 && s > 0))
        return 16 + int(RootPlace::outside);
    }
  }
  return 16 + int(on ? RootPlace::on_boundary : RootPlace::inside);
}

// Encodes the result as h_sign, e_sign, root0, root1 in one int (kUndecided if undecided).
template <class T>
int roots_code(const CellPolynomials<T>& p) {
  auto pack = [](int h_sign, int e_sign, int r0, int r1) {
    return 256 + ((h_sign + 1) | (e_sign + 1) << 2 | r0 << 4 | r1 << 6);
  };
  const int hs = p.h.sign();
  if (hs == kUndecided) return kUndecided;
  if (hs == 0) {
    const T det = T(2.0) * p.cxy * p.cyz * p.cxz;
    const int ds = det.sign();
    if (ds == kUndecided) return kUndecided;
    if (ds == 0) return pack(0, 0, int(RootPlace::none), int(RootPlace::none));
    const T num[3] = {p.cyz * p.cyz * p.cx - p.cxz * p.cyz * p.cy - p.cxy * p.cyz * p.cz,
                      p.cxz * p.cxz * p.cy - p.cxz * p.cyz * p.cx - p.cxy * p.cxz * p.cz,
                      p.cxy * p.cxy * p.cz - p.cxy * p.cyz * p.cx - p.cxy * p.cxz * p.cy};
    const int r0 = place_code([&](int axis, int t) {
      return sign_product(t == 0 ? num[axis].sign() : (num[axis] - det).sign(), ds);
    });
    if (r0 == kUndecided) return kUndecided;
    return pack(0, 0, r0 - 16, int(RootPlace::none));
  }
  const T A = p.A(), B = p.B(), C = p.C();
  const T E = -(A * B * C);
  const int es = E.sign();
  if (es == kUndecided) return kUndecided;
  if (es <= 0) return pack(hs, es, int(RootPlace::none), int(RootPlace::none));
  const T* shift[3] = {&p.cyz, &p.cxz, &p.cxy};
  const T* coef[3] = {&A, &B, &C};
  const T sh = T(double(hs));
  int r[2];
  for (int i = 0; i < 2; ++i) {
    const T minus_sigma = T(i == 0 ? -1.0 : 1.0);
    r[i] = place_code([&](int axis, int t) {
      const T base = t == 0 ? -*shift[axis] : -*shift[axis] - p.h;
      const T a = base * sh * *coef[axis];
      return sign_product(coef[axis]->sign(), sign_of_root_sum(a, minus_sigma, E));
    });
    if (r[i] == kUndecided) return kUndecided;
  }
  return pack(hs, es, r[0] - 16, r[1] - 16);
}

BodySaddleRoots unpack(int code) {
  code -= 256;
  BodySaddleRoots out;
  out.h_sign = (code & 3) - 1;
  out.e_sign = ((code >> 2) & 3) - 1;
  out.root[0] = RootPlace((code >> 4) & 3);
  out.root[1] = RootPlace((code >> 6) & 3);
  return out;
}

}  // namespace

// Small integer cells (small_integer_cell.h) in __int128, on the unscaled values (the signs are
// those of any positive scaling). With |f| <= M = 2^16: |cx| <= 2^17, |cxy| <= 2^18, |h| <= 2^19;
// h == 0: |det| <= 2^55, |num| <= 3 2^53, |num - det| < 2^56; else |A| <= 2^36 + 2^36 = 2^37, |E|
// <= 2^111, a coordinate's |a| <= (2^18 + 2^19) 2^37 < 2^57, a^2 - E < 2^115: far below 2^127.
BodySaddleRoots body_saddle_roots(const Cell& cell) {
  if (is_small_integer_cell(cell)) return unpack(roots_code(CellPolynomials<Int128>(cell)));
  const Cell normalized = exactly_scaled_cell(cell);
  return unpack(filtered(normalized, [](const auto& p) { return roots_code(p); }));
}

std::array<double, 3> body_saddle_abc(const Cell& normalized) {
  const CellPolynomials<Bounded> p(normalized);
  const Bounded abc[3] = {p.A(), p.B(), p.C()};
  std::array<double, 3> out{};
  bool exact_needed = false;
  for (int i = 0; i < 3; ++i) {
    out[i] = abc[i].v;
    // A relative error bound of 2^-40 keeps positions far more accurate than any decision needs
    // (decisions are exact anyway); beyond it (cancellation) A, B, C are evaluated exactly.
    exact_needed = exact_needed || !(abc[i].e <= 0x1p-40 * std::abs(abc[i].v));
  }
  if (exact_needed) {
    const CellPolynomials<Dyadic> q(normalized);
    out = {q.A().to_double(), q.B().to_double(), q.C().to_double()};
  }
  return out;
}

BodySaddleRoots body_saddle_roots_exact_only(const Cell& cell) {
  const Cell normalized = exactly_scaled_cell(cell);
  return unpack(exact_only(normalized, [](const auto& p) { return roots_code(p); }));
}

}  // namespace tptd::detail
