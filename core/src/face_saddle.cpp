#include "tptd/face_saddle.h"

#include <algorithm>
#include <cmath>

#include "all_face_saddles.h"
#include "tptd/cube.h"

namespace tptd {
namespace {

// Corners of each face at local (u, v) = (0,0), (1,0), (0,1), (1,1) (as face_corner), and the
// face's normal axis and free axes, at compile time: this runs for every face of every cell.
struct FaceLayout {
  int c00, c10, c01, c11, axis, side, u_axis, v_axis;
};
constexpr FaceLayout layout(int face) {
  const int axis = face / 2, side = face % 2;
  const int ua = axis == 0 ? 1 : 0, va = axis == 2 ? 1 : 2;
  const int base = side << axis;
  return {base, base | 1 << ua, base | 1 << va, base | 1 << ua | 1 << va, axis, side, ua, va};
}
constexpr FaceLayout kFaceLayouts[6] = {layout(0), layout(1), layout(2),
                                        layout(3), layout(4), layout(5)};

// Face F's saddle into s (as face_saddle), F a constant: the corners' loads have fixed offsets.
template <int F>
void face_saddle_into(const Cell& original, FaceSaddle& s) {
  constexpr FaceLayout L = kFaceLayouts[F];
  s = FaceSaddle{};
  // Every decision below compares the original values (exact). The arithmetic runs on the face's
  // four values scaled by a power of two so that the largest is in [0.5, 1): the face's own scale,
  // not the cell's, so that a face of values ~1e-308 in a cell with a 1e150 corner does not
  // underflow to zeros and ties (finding F10); both cells sharing the face compute it alike.
  double g00 = original.values[L.c00];
  double g10 = original.values[L.c10];
  double g01 = original.values[L.c01];
  double g11 = original.values[L.c11];
  // Strictly inside exactly when the two diagonals are separated: then the four differences below
  // share one sign, which is decided without rounding (comparisons of the inputs), and d is a sum
  // of two same-signed terms, so u* and v* come out accurately in (0, 1).
  const double lo_main = std::min(g00, g11), hi_main = std::max(g00, g11);
  const double lo_anti = std::min(g10, g01), hi_anti = std::max(g10, g01);
  const bool separated = lo_main > hi_anti || hi_main < lo_anti;
  const bool touching = !separated && (lo_main >= hi_anti || hi_main <= lo_anti);
  bool separated_by_ties = false;
  if (touching) {
    // Touching diagonals (the critical point on the face's boundary, on an edge of two equal
    // values): ties are broken by corner number, i.e. by global sample order, which every cell
    // sharing the face sees alike (simulation of simplicity). Diagonals that neither touch nor
    // are separated overlap strictly, which no tie-break changes.
    struct Key {
      double value;
      int corner;
      bool operator<(const Key& o) const {
        return value < o.value || (value == o.value && corner < o.corner);
      }
    };
    const Key k00{g00, L.c00}, k11{g11, L.c11}, k10{g10, L.c10}, k01{g01, L.c01};
    const Key lo_m = std::min(k00, k11), hi_m = std::max(k00, k11);
    const Key lo_a = std::min(k10, k01), hi_a = std::max(k10, k01);
    separated_by_ties = hi_a < lo_m || hi_m < lo_a;
  }
  int exponent = 0;
  {
    // frexp's exponent e (largest = m 2^e, m in [0.5, 1)) is in [-8, 8] exactly when largest is in
    // [2^-9, 2^8): ordinary magnitudes, nothing to scale (and frexp is not called).
    const double largest = std::max({std::abs(g00), std::abs(g10), std::abs(g01), std::abs(g11)});
    if (!(largest >= 0x1p-9 && largest < 0x1p8) && largest > 0 && std::isfinite(largest)) {
      std::frexp(largest, &exponent);
      if (exponent >= -8 && exponent <= 8) exponent = 0;
    }
    if (exponent != 0) {
      g00 = std::ldexp(g00, -exponent), g10 = std::ldexp(g10, -exponent);
      g01 = std::ldexp(g01, -exponent), g11 = std::ldexp(g11, -exponent);
    }
  }
  const double d = (g00 - g10) + (g11 - g01);
  if (d == 0) {
    s.status = FaceSaddleStatus::no_critical_point;
    return;
  }
  s.u = (g00 - g01) / d;
  s.v = (g00 - g10) / d;
  if (separated || separated_by_ties) {
    // The vertex goes at least kFaceSaddleInset inside the face (face_saddle.h says why). For a
    // critical point on the boundary (separated by ties) only the coordinate at the boundary moves,
    // which keeps the vertex on the level line through it (u = u* and v = v* are level lines).
    s.u = std::clamp(s.u, kFaceSaddleInset, 1 - kFaceSaddleInset);
    s.v = std::clamp(s.v, kFaceSaddleInset, 1 - kFaceSaddleInset);
  }
  const double value = (g00 * g11 - g10 * g01) / d;
  s.value = exponent == 0 ? value : std::ldexp(value, exponent);
  s.position[L.axis] = L.side;
  s.position[L.u_axis] = s.u;
  s.position[L.v_axis] = s.v;
  s.status = separated || separated_by_ties ? FaceSaddleStatus::inside
             : touching                     ? FaceSaddleStatus::on_boundary
                                            : FaceSaddleStatus::outside;
  s.on_boundary_by_ties = separated_by_ties;
}

}  // namespace

FaceSaddle face_saddle(const Cell& cell, int face) {
  FaceSaddle s;
  switch (face) {
    case 0:
      face_saddle_into<0>(cell, s);
      break;
    case 1:
      face_saddle_into<1>(cell, s);
      break;
    case 2:
      face_saddle_into<2>(cell, s);
      break;
    case 3:
      face_saddle_into<3>(cell, s);
      break;
    case 4:
      face_saddle_into<4>(cell, s);
      break;
    default:
      face_saddle_into<5>(cell, s);
      break;
  }
  return s;
}

namespace detail {

int all_face_saddles(const Cell& cell, std::array<FaceSaddle, 6>& faces) {
  face_saddle_into<0>(cell, faces[0]);
  face_saddle_into<1>(cell, faces[1]);
  face_saddle_into<2>(cell, faces[2]);
  face_saddle_into<3>(cell, faces[3]);
  face_saddle_into<4>(cell, faces[4]);
  face_saddle_into<5>(cell, faces[5]);
  int inside = 0;
  for (const FaceSaddle& f : faces) inside += f.inside();
  return inside;
}

}  // namespace detail

const char* to_string(FaceSaddleStatus s) {
  switch (s) {
    case FaceSaddleStatus::inside:
      return "inside";
    case FaceSaddleStatus::outside:
      return "outside";
    case FaceSaddleStatus::on_boundary:
      return "on_boundary";
    case FaceSaddleStatus::no_critical_point:
      return "no_critical_point";
  }
  return "?";
}

}  // namespace tptd
