#pragma once
// Topology of the sets U+ = {F > w}, U- = {F < w} and S = {F = w} of one cell at a non-critical
// isovalue w, for the trilinear F (method M: stratified Morse theory; method C: Marching Cubes 33
// classification) and for the piecewise-linear F_PL of a decomposition, and the names of the MC33
// configurations. Everything here works on the levels (exact ranks) of an ExactAnalysis; method C's
// cross-section test computes with exact numbers inside mc33.cpp.
//
// Start here: morse_topology(analyze_exact(cell, nullptr)) for the trilinear side, pl_topology
// for a decomposition's; certify (certificate.h) compares the two on every interval.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/decomposition.h"
#include "tptd/verify/exact_analysis.h"

namespace tptd::verify {

struct Betti {
  int b0 = 0, b1 = 0, b2 = 0;
  bool operator==(const Betti&) const = default;
};

// "(b0,b1,b2)", for messages.
inline std::string format_betti(const Betti& b) {
  return "(" + std::to_string(b.b0) + "," + std::to_string(b.b1) + "," + std::to_string(b.b2) + ")";
}

// label[k] = the smallest corner in corner k's component, -1 when corner k is not in the set.
using CornerPartition = std::array<std::int8_t, 8>;

struct SetTopology {
  bool decided = true;
  Betti betti;
  CornerPartition corners{-1, -1, -1, -1, -1, -1, -1, -1};
  bool operator==(const SetTopology& o) const {
    return decided == o.decided && betti == o.betti && corners == o.corners;
  }
};

struct Topology {
  SetTopology plus, minus;  // U+, U-
  Betti surface;            // S (decided when both plus and minus are)
  bool decided() const { return plus.decided && minus.decided; }
  std::string reason;  // why not decided
  bool same_as(const Topology& o) const {
    return plus == o.plus && minus == o.minus && surface == o.surface;
  }
};

// S from U+ and U- by Mayer-Vietoris (the cube is contractible): reduced homology adds up.
// @param[in] plus, minus  decided U+ and U- of one isovalue
// @return  S's Betti numbers; (0,0,0) when U+ or U- is empty
Betti surface_from(const SetTopology& plus, const SetTopology& minus);

// Interval volume V(a, b) = {a <= F <= b}, a < b both non-critical, from U-(a), S(a), S(b), U+(b)
// by Mayer-Vietoris: H~(S(a) + S(b)) = H~(V) + H~(U-(a) + U+(b)) (disjoint unions).
// @param[in] at_a, at_b  decided topologies at a and at b (not checked)
// @return  V's Betti numbers: (1,0,0) when V is the whole cube, (0,0,0) when it is empty
Betti interval_volume_from(const Topology& at_a, const Topology& at_b);

// Method M, one Topology per interval 0..level_count of the analysis.
// @param[in] analysis  analyze_exact's result (the decomposition part is not used)
// @return  level_count + 1 topologies; a side a degenerate critical set affects is undecided
//          (with the reason)
std::vector<Topology> morse_topology(const ExactAnalysis& analysis);

// Method C (MC33 classification), one Topology per interval.
// @param[in] analysis  analyze_exact's result
// @return  level_count + 1 topologies
std::vector<Topology> mc33_topology(const ExactAnalysis& analysis);

// The Marching Cubes 33 configuration (Chernyaev 1995) of one isovalue interval. Configurations are
// counted up to the 24 rotations and complement: 11/14 and 12.2/12.3 are mirror images.
struct Mc33Configuration {
  int lorensen = 0;  // 0..14 (sign pattern class under rotations and complement)
  std::string name;  // "4.1.2", "13.5.1", ...; "0" for no surface; "?..." if unlisted
  int ambiguous_faces = 0;
  int joined_faces = 0;  // ambiguous faces where the marked (minority sign) corners are joined
  Betti surface;         // method C's S
  bool listed() const { return !name.empty() && name[0] != '?'; }
};

// The 32 configurations with a surface (case 0 has none), in the conventional order.
const std::vector<std::string>& mc33_configuration_names();

// The S Betti numbers (b0, b1) each configuration name has.
// @param[in] name  "0" or a name from mc33_configuration_names(); any other name gives (1,0,0)
Betti mc33_expected_surface(const std::string& name);

// From the corner signs (bit k of mask: corner k above the isovalue), the face tests (joined[f]:
// 1 when the two corners above the isovalue on ambiguous face f are joined on the face, 0 when not,
// -1 when face f is not ambiguous) and method C's topology (its S tells 4.1.1 from 4.1.2 and the
// like). A name that disagrees with method C's S, or an undecided method C, gives "?...".
// @param[in] mask      bits 0-7, one per corner
// @param[in] joined    per face 0-5: 1, 0 or -1 as above
// @param[in] method_c  method C's topology of the same interval
Mc33Configuration mc33_configuration(int mask, const std::array<int, 6>& joined,
                                     const Topology& method_c);

// For interval j of an exact analysis: signs and face tests from its levels.
// @param[in] analysis  analyze_exact's result
// @param[in] interval  j, 0..analysis.level_count (not checked)
// @param[in] method_c  mc33_topology(analysis)[interval]
Mc33Configuration mc33_configuration(const ExactAnalysis& analysis, int interval,
                                     const Topology& method_c);

// The piecewise-linear side: a decomposition's simplices as vertex bit masks.
struct PlMesh {
  int vertex_count = 0;
  std::vector<std::uint32_t> edges, triangles, tets;
  std::uint32_t boundary_vertices = 0;
  std::uint32_t used_vertices = 0;  // vertices of some tet (others are not part of the PL mesh)
  std::array<int, 8> corner_vertex{-1, -1, -1, -1, -1, -1, -1, -1};
};
// @param[in] d  a decomposition of at most 32 vertices, corners named by kind and index
// @return  its edges, triangles and tets as bit masks of vertex indices
// @throws std::length_error  for more than 32 vertices
PlMesh build_pl_mesh(const Decomposition& d);
// up: bit i set when vertex i has value > w.
// @param[in] mesh  build_pl_mesh's result
// @param[in] up    the vertices above w (bits of vertices in no tet are ignored)
// @return  U+, U- (Betti numbers and corner partitions) and S of F_PL at w, always decided
Topology pl_topology(const PlMesh& mesh, std::uint32_t up);

}  // namespace tptd::verify
