#include "exact_sides.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "tptd/cube.h"
#include "tptd/exact_vertex_signs.h"

namespace tptd::volume {
namespace {

enum class Rule { march, clip };

// The 8 corners come first, vertex k being corner k (decomposition.h): every other vertex is a
// saddle or a Steiner point, and only those are snapped.
constexpr std::size_t kCorners = 8;
bool has_saddles(const Decomposition& d) {
  return d.vertices.size() > kCorners;
}

// The corners of each face in cyclic order (face_corners_cyclic), at compile time.
constexpr std::array<std::array<int, 4>, 6> kFaceCycles = {
    face_corners_cyclic(0), face_corners_cyclic(1), face_corners_cyclic(2),
    face_corners_cyclic(3), face_corners_cyclic(4), face_corners_cyclic(5)};

// [lo, hi] of face f's edges: the largest of the edges' smaller ends, the smallest of their bigger
// ends.
void face_edge_range(const Cell& cell, int f, double& lo, double& hi) {
  const auto& q = kFaceCycles[std::size_t(f)];
  const double a = cell.values[q[0]], b = cell.values[q[1]];
  const double c = cell.values[q[2]], d = cell.values[q[3]];
  lo = std::max(std::max(std::min(a, b), std::min(b, c)), std::max(std::min(c, d), std::min(d, a)));
  hi = std::min(std::min(std::max(a, b), std::max(b, c)), std::min(std::max(c, d), std::max(d, a)));
}

// sign(exact value - w) of saddle vertex t when w lies outside a range its exact value is in, else
// 0 (not known this way). A face saddle's value s is that of the face's bilinear function at its
// critical point (u*, v*) in the closed face, where the lines u = u* and v = v* are level lines:
// s = f(u*, 0) lies between the corners of the edge v = 0, and so for each edge. A body saddle is
// a critical point p of F, and F is linear along the x line through p with zero derivative at p,
// so constant: s = F(0, p_y, p_z) = F(1, p_y, p_z), in the range of faces x = 0 and x = 1, and so
// for y and z. The centre (STD's Steiner point) is a mean of the corners.
int sign_from_range(const Cell& cell, const CellDecomposition& dec, int t, double w) {
  const Vertex& v = dec.d.vertices[std::size_t(t)];
  double lo, hi;
  if (v.kind == VertexKind::face_saddle) {
    if (!dec.saddles.face[v.index].inside()) return 0;
    face_edge_range(cell, v.index, lo, hi);
  } else if (t != dec.centre_vertex && v.index >= 0 && v.index < dec.saddles.body.count) {
    lo = -INFINITY;
    hi = INFINITY;
    for (const auto& q : kFaceCycles) {
      double flo = cell.values[q[0]], fhi = flo;
      for (int e = 1; e < 4; ++e) {
        flo = std::min(flo, cell.values[q[e]]);
        fhi = std::max(fhi, cell.values[q[e]]);
      }
      lo = std::max(lo, flo);
      hi = std::min(hi, fhi);
    }
  } else {
    lo = hi = cell.values[0];
    for (double x : cell.values) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  return w < lo ? 1 : w > hi ? -1 : 0;
}

// sign(n / d - w) of face f's saddle value n / d (n = g00 g11 - g10 g01, d = g00 + g11 - g10 - g01,
// d != 0, else 0) when the face's four values are integers with |g| <= 2^26, else 0 (not known this
// way). Then n (|n| <= 2^53) and d are exact in double, and fma(-w, d, n) is n - w d rounded once:
// as w d is a multiple of 2^-1074, so is n - w d, and rounding keeps its sign, zero included (an
// overflow to infinity too). w finite.
int integer_face_saddle_sign(const Cell& cell, int f, double w) {
  const auto& q = kFaceCycles[std::size_t(f)];  // (0,0), (1,0), (1,1), (0,1)
  const double g00 = cell.values[q[0]], g10 = cell.values[q[1]];
  const double g11 = cell.values[q[2]], g01 = cell.values[q[3]];
  for (double g : {g00, g10, g11, g01})
    if (!(std::abs(g) <= 0x1p26) || double(std::int32_t(g)) != g) return 0;
  const double n = g00 * g11 - g10 * g01, d = (g00 - g10) + (g11 - g01);
  if (d == 0) return 0;
  const double r = std::fma(-w, d, n);
  const int sr = r > 0 ? 1 : r < 0 ? -1 : 0;
  return d > 0 ? sr : -sr;
}

// sign(exact value - w) of every vertex but the corners into sign[t] (corners' entries untouched):
// from the ranges and the integer face formula where they decide, else from the exact path.
void saddle_signs(const Cell& cell, const CellDecomposition& dec, double w, signed char* sign) {
  const Decomposition& d = dec.d;
  const std::size_t n = d.vertices.size();
  bool all_known = true;
  for (std::size_t t = kCorners; t < n; ++t) {
    const Vertex& v = d.vertices[t];
    int sg = sign_from_range(cell, dec, int(t), w);
    if (sg == 0 && v.kind == VertexKind::face_saddle && !std::isinf(w))
      sg = integer_face_saddle_sign(cell, v.index, w);
    sign[t] = static_cast<signed char>(sg);
    // A zero from integer_face_saddle_sign may be an exact tie: the exact path confirms it.
    all_known = all_known && sg != 0;
  }
  if (all_known) return;
  const std::vector<signed char> exact =
      detail::vertex_value_signs(cell, dec.saddles, d, w, dec.centre_vertex);
  for (std::size_t t = kCorners; t < n; ++t) sign[t] = exact[t];
}

void snap(const Cell& cell, const CellDecomposition& dec, double w, Rule rule,
          CellVertices& vertices) {
  const Decomposition& d = dec.d;
  const std::size_t n = d.vertices.size();
  std::array<signed char, 32> small;
  std::vector<signed char> large(n > small.size() ? n : 0);
  signed char* sign = n > small.size() ? large.data() : small.data();
  saddle_signs(cell, dec, w, sign);
  for (std::size_t t = kCorners; t < n; ++t) {
    const double x = vertices.value(int(t));
    const int sg = sign[t];
    double y = x;
    if (sg == 0) {
      y = w;  // exactly at the level: then lifted off it (level_lift.h)
    } else if (rule == Rule::march) {
      if (sg > 0 && !(x >= w))
        y = std::nextafter(w, INFINITY);
      else if (sg < 0 && x >= w)
        y = std::nextafter(w, -INFINITY);
    } else if (sg < 0 && !(x < w)) {
      y = std::nextafter(w, -INFINITY);
    } else if (sg > 0 && !(x > w)) {
      y = std::nextafter(w, INFINITY);
    }
    vertices.set_value(int(t), y);
  }
}

}  // namespace

void exact_value_signs(const Cell& cell, const CellDecomposition& dec, double w,
                       signed char* sign) {
  for (std::size_t t = 0; t < kCorners; ++t) {
    const double f = cell.values[t];  // doubles: the comparison is exact
    sign[t] = static_cast<signed char>(f > w ? 1 : f < w ? -1 : 0);
  }
  saddle_signs(cell, dec, w, sign);
}

void snap_to_exact_sides_for_march(const Cell& cell, const CellDecomposition& dec, double w,
                                   CellVertices& vertices) {
  if (has_saddles(dec.d)) snap(cell, dec, w, Rule::march, vertices);
}

void snap_to_exact_sides_for_clip(const Cell& cell, const CellDecomposition& dec, double alpha,
                                  double beta, CellVertices& vertices) {
  if (!has_saddles(dec.d)) return;
  // alpha first, then beta: a value moved up to beta's side stays above alpha (unless alpha and
  // beta are adjacent doubles, where nothing lies strictly between them).
  if (!std::isinf(alpha)) snap(cell, dec, alpha, Rule::clip, vertices);
  if (!std::isinf(beta)) snap(cell, dec, beta, Rule::clip, vertices);
}

}  // namespace tptd::volume
