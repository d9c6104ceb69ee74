#include "exact_sides.h"

#include <cmath>
#include <vector>

#include "tptd/exact_vertex_signs.h"

namespace tptd::volume {
namespace {

enum class Rule { march, clip };

bool has_saddles(const Decomposition& d) {
  for (const Vertex& v : d.vertices)
    if (v.kind != VertexKind::corner) return true;
  return false;
}

void snap(const Cell& cell, const CellDecomposition& dec, double w, Rule rule,
          CellVertices& vertices) {
  const Decomposition& d = dec.d;
  const std::vector<signed char> sign =
      detail::vertex_value_signs(cell, dec.saddles, d, w, dec.centre_vertex);
  for (std::size_t t = 0; t < d.vertices.size(); ++t) {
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
