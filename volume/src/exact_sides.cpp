#include "exact_sides.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tptd/cube.h"
#include "tptd/exact_vertex_signs.h"

namespace tptd::volume {
namespace {

enum class Rule { march, clip };

bool has_saddles(const Decomposition& d) {
  for (const Vertex& v : d.vertices)
    if (v.kind != VertexKind::corner) return true;
  return false;
}

// sign(exact value - w) of saddle vertex t when w lies outside the range its exact value is in,
// else 0 (not known this way). F on the closed cube is a convex combination of the corner values,
// so a body saddle (or the centre) is in [min, max] of the cell, and a face saddle, whose critical
// point is on the closed face, in [min, max] of the face's corners.
int sign_from_range(const Cell& cell, const CellDecomposition& dec, int t, double w) {
  const Vertex& v = dec.d.vertices[std::size_t(t)];
  double lo, hi;
  if (v.kind == VertexKind::face_saddle) {
    if (!dec.saddles.face[v.index].inside()) return 0;
    const auto q = face_corners_cyclic(v.index);
    lo = hi = cell.values[q[0]];
    for (int e = 1; e < 4; ++e) {
      lo = std::min(lo, cell.values[q[e]]);
      hi = std::max(hi, cell.values[q[e]]);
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

void snap(const Cell& cell, const CellDecomposition& dec, double w, Rule rule,
          CellVertices& vertices) {
  const Decomposition& d = dec.d;
  const std::size_t n = d.vertices.size();
  std::array<signed char, 32> small;
  std::vector<signed char> large(n > small.size() ? n : 0);
  signed char* sign = n > small.size() ? large.data() : small.data();
  exact_value_signs(cell, dec, w, sign);
  for (std::size_t t = 0; t < n; ++t) {
    if (d.vertices[t].kind == VertexKind::corner) continue;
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
  const Decomposition& d = dec.d;
  const std::size_t n = d.vertices.size();
  bool all_known = true;
  for (std::size_t t = 0; t < n; ++t) {
    const Vertex& v = d.vertices[t];
    if (v.kind == VertexKind::corner) {  // doubles: the comparison is exact
      const double f = cell.values[v.index];
      sign[t] = static_cast<signed char>(f > w ? 1 : f < w ? -1 : 0);
    } else {
      sign[t] = static_cast<signed char>(sign_from_range(cell, dec, int(t), w));
      all_known = all_known && sign[t] != 0;
    }
  }
  if (all_known) return;
  const std::vector<signed char> exact =
      detail::vertex_value_signs(cell, dec.saddles, d, w, dec.centre_vertex);
  std::copy(exact.begin(), exact.end(), sign);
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
