#pragma once
// Internal: the PL topology of a small abstract decomposition at every threshold, computed
// combinatorially in double precision. Used only to choose, among geometrically valid
// constructions, one whose PL topology equals that of a reference construction (the paper's) that
// cannot be embedded for the cell at hand. The exact, independent check is verify/'s.
//
// For a PL function on a simplicial complex, {F > w} deformation retracts onto the subcomplex
// spanned by the vertices with value > w, so its Betti numbers are those of that subcomplex.
#include <array>
#include <cstdint>
#include <vector>

#include "tptd/decomposition.h"

namespace tptd::detail {

// The thresholds of a set of vertex values: w (between consecutive distinct values, and below and
// above all of them) and, if every w lies strictly between its two values, per threshold the mask
// of the vertices above it (else empty). At most 32 vertices.
struct ThresholdLevels {
  std::vector<double> w;
  std::vector<std::uint32_t> above;
};

struct ThresholdTopology {
  // Per threshold between consecutive distinct vertex values (and below/above all of them), for
  // U+ then U-: b0, b1, b2 and, per corner, the smallest corner in its component (-1 if absent).
  std::vector<std::array<int, 3 + 8>> rows;
  // The values it was computed for and their thresholds (at most 32 vertices; else empty), reused
  // by threshold_topology_equals for the same values. Not part of the topology.
  std::vector<double> values;
  ThresholdLevels levels;
  bool operator==(const ThresholdTopology& o) const { return rows == o.rows; }
};

// `boundary[v]`: vertex v lies on the cube's boundary (corners and face saddles). Thresholds are
// taken between the sorted distinct values of `values`.
ThresholdTopology threshold_topology(const std::vector<std::array<int, 4>>& tets,
                                     const std::vector<double>& values,
                                     const std::vector<bool>& boundary);

// threshold_topology(tets, values, boundary) == reference, stopping at the first row that differs.
bool threshold_topology_equals(const std::vector<std::array<int, 4>>& tets,
                               const std::vector<double>& values, const std::vector<bool>& boundary,
                               const ThresholdTopology& reference);

// The same computed with union-find over explicit simplex lists, for any size (threshold_topology
// uses it above 32 vertices or 64 tets; the tests compare the two).
ThresholdTopology threshold_topology_by_union_find(const std::vector<std::array<int, 4>>& tets,
                                                   const std::vector<double>& values,
                                                   const std::vector<bool>& boundary);

// The same for a Decomposition's own vertices and tets.
ThresholdTopology threshold_topology(const Decomposition& d);

}  // namespace tptd::detail
