#pragma once
// Internal: assembles a Decomposition. Corners come first, then the face saddles strictly inside
// (face order), then the body saddles (small, big); tets are oriented positively on insertion.
#include <memory>
#include <vector>

#include "exact_vertex_positions.h"

#include "pl_threshold_topology.h"
#include "tptd/cell.h"
#include "tptd/decomposition.h"
#include "tptd/saddles.h"

namespace tptd::detail {

class DecompositionBuilder {
 public:
  // Adds the 8 corners; with `saddles`, also every face saddle strictly inside and every body
  // saddle.
  DecompositionBuilder(const Cell& cell, const CellSaddles* saddles, Decomposition& out);

  int corner(int k) const { return k; }
  int face_saddle(int face) const { return face_vertex_[face]; }  // -1 if the face has none
  int body_saddle(int which) const { return body_vertex_[which]; }
  const Point3& position(int vertex) const { return out_.vertices[vertex].position; }
  const Vertex& vertex(int v) const { return out_.vertices[v]; }
  std::size_t vertex_count() const { return out_.vertices.size(); }

  // Adds tet (a,b,c,d), swapping two vertices if needed so that it is positively oriented.
  void add_tet(int a, int b, int c, int d);
  // The same when the sign of (a,b,c,d) at the double positions is known: c and d swapped if < 0.
  void add_tet_with_sign(int a, int b, int c, int d, int sign) {
    if (sign < 0)
      out_.tets.push_back({a, b, d, c});
    else
      out_.tets.push_back({a, b, c, d});
  }

  // Cone from `apex` over face `face`, obeying the face rule: four tets over the four triangles at
  // the face saddle if the face has one, else two tets over the triangles of kuhn_face_diagonal.
  void cone_over_face(int apex, int face);

  // The saddle of `apex_face` coned over the five other faces (TPTD case ii and its uses as a
  // fallback); the apex face ends up split into four triangles at its saddle.
  void cone_from_face_saddle(int apex_face);

  // The six Freudenthal/Kuhn tets around the diagonal 0-7 (the 6-fold decomposition).
  void add_kuhn_tets();

  Decomposition& result() { return out_; }
  const Cell& cell() const { return cell_; }

  // The PL topology of the current tets at every threshold, with the vertices ordered by the EXACT
  // values of the critical points they stand for (exact_value_ranks), not by their double values:
  // which thresholds exist and which vertices are above each is topology-deciding (case iv/v
  // fallbacks). Ranks are computed once per builder.
  ThresholdTopology threshold_topology();
  // threshold_topology() == reference, stopping at the first threshold that differs.
  bool threshold_topology_equals(const ThresholdTopology& reference);

  // The exact critical-point positions of the vertices, for the tiling tests (built on first use;
  // nullptr without saddles).
  const ExactVertexPositions* exact_positions();

 private:
  Cell cell_;
  const CellSaddles* saddles_ = nullptr;
  void compute_exact_ranks();

  std::vector<double> exact_ranks_;
  std::vector<bool> boundary_;
  std::unique_ptr<ExactVertexPositions> exact_positions_;
  Decomposition& out_;
  int face_vertex_[6] = {-1, -1, -1, -1, -1, -1};
  int body_vertex_[2] = {-1, -1};
};

}  // namespace tptd::detail
