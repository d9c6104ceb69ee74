#pragma once
// Exact topology of a mesh given as the plain core types (docs/verification.md, "Meshes").
// Vertices are merged by exact coordinates (doubles compared as values); everything else is
// combinatorial, and tet orientation is an exact sign (interval filter, then GMP).
//
// Betti numbers (over Z/2) are claimed only for manifold complexes:
//   triangles: every edge in one or two triangles and every vertex link one path or one cycle;
//     b0 = components, chi = V - E + F, b2 = components without boundary edges, b1 = b0 + b2 - chi.
//   tets: every triangle in one or two tets and every vertex link (the triangles opposite the
//     vertex) connected; b0, chi = V - E + F - T, b2 = (boundary surface components) - b0 (a
//     compact 3-manifold in R^3 has b2 = boundary components - 1 per component), b1 = b0 + b2 -
//     chi.
// Otherwise `betti_claimed` is false and the counts of what is non-manifold are reported.
//
// Start here: mesh_topology(mesh), for a TetMesh or a TriMesh (core's mesh.h).
#include <cstddef>
#include <string>

#include "tptd/mesh.h"
#include "tptd/verify/topology.h"

namespace tptd::verify {

struct MeshTopology {
  bool betti_claimed = false;
  std::string why_not;  // when not claimed
  Betti betti;
  long long chi = 0;
  std::size_t vertices = 0;            // after merging
  std::size_t duplicate_vertices = 0;  // input points merged into an earlier one
  std::size_t unused_vertices = 0;     // merged points in no element
  std::size_t edges = 0, triangles = 0, tets = 0;
  std::size_t degenerate_elements = 0;     // an element with a repeated (merged) vertex
  std::size_t duplicate_elements = 0;      // the same vertex set twice
  std::size_t boundary_edges = 0;          // triangle meshes: edges in one triangle
  std::size_t non_manifold_edges = 0;      // triangle meshes: edges in three or more triangles
  std::size_t boundary_triangles = 0;      // tet meshes: triangles in one tet
  std::size_t non_manifold_triangles = 0;  // tet meshes: triangles in three or more tets
  std::size_t non_manifold_vertices =
      0;  // vertex link not a single path/cycle (surface) or not connected (tets)
  std::size_t inverted_tets = 0, flat_tets = 0;  // exact orientation of the merged points
  std::size_t bad_indices = 0;  // indices out of range (then nothing else is computed)
  std::size_t non_finite_points = 0;
};

// Degenerate and duplicate elements are counted and left out; bad input is reported in the
// result, not thrown. Memory beyond the mesh: about 17 bytes per tet or 13 per triangle and 17
// per point, and 16 per tet or 12 per triangle more when some points are equal (merged).
// @param[in] mesh     points (any values; a non-finite one stops the analysis) and elements
//                     indexing them (an index out of range stops it too); point_values and
//                     tet_case unused
// @param[in] threads  worker threads (0: std::thread::hardware_concurrency()); the result does not
//                     depend on it
// @return  the counts, and the Betti numbers when betti_claimed
MeshTopology mesh_topology(const TriMesh& mesh, unsigned threads = 1);
// The same for tets; also counts inverted and flat tets by exact orientation.
MeshTopology mesh_topology(const TetMesh& mesh, unsigned threads = 1);

}  // namespace tptd::verify
