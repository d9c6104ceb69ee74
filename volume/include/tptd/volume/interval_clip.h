#pragma once
// Nielson-Sung interval volume of one linear tetrahedron: the part where alpha <= f <= beta, a
// convex polytope, split into tetrahedra by a rule that makes neighbouring tetrahedra conform.
//
// Polytope vertices: the tet's vertices with alpha <= f <= beta, and the points strictly inside an
// edge where f = alpha or f = beta (a vertex with f exactly alpha is itself the vertex; no extra
// point is made for it). Faces: each tet face clipped to the slab (its vertices in cyclic order),
// and the caps f = alpha and f = beta.
// Rule: every polygon on a tet face is fanned from its smallest vertex in the global key order;
// the polytope is coned from its smallest vertex over every face triangle not containing it
// (caps are fanned from their smallest vertex). A face polygon depends only on the 3 values and
// keys of that face, so the tet on the other side makes the same triangles. alpha may be -inf and
// beta +inf; alpha >= beta (or either NaN) gives nothing.
//
// Start here: clip_tet. interval_volume (volume_mesh.h) runs it on every tet of a whole volume.
#include <array>
#include <cstdint>

namespace tptd::volume {

// A vertex of a piece: tet vertex i when i == j, else the point on edge (i, j), i < j, where
// f = alpha (level 0) or f = beta (level 1).
struct ClipRef {
  std::uint8_t i = 0, j = 0, level = 0;
  bool operator==(const ClipRef&) const = default;
};

inline constexpr int kMaxClipTets = 16;

// f: the 4 values; key: a global total order of the 4 vertices (distinct). The input tet must be
// positively oriented; the pieces then are too. Returns the number of pieces written to `out`.
// @param[in]  f            4 values at the tet's vertices 0-3
// @param[in]  key          4 distinct keys, one per vertex (a volume uses global vertex ids)
// @param[in]  alpha, beta  the interval [alpha, beta]
// @param[out] out          room for kMaxClipTets pieces of 4 ClipRefs each
// @return  0..kMaxClipTets; 1 piece (the tet itself, vertices 0-3) when all of f is inside
int clip_tet(const double f[4], const std::uint64_t key[4], double alpha, double beta,
             std::array<ClipRef, 4>* out);

}  // namespace tptd::volume
