#pragma once
// The result of decomposing one cell: vertices that carry their identity, and tetrahedra.
// Start here: Decomposition, what every scheme fills (decompose.h is the library's entry point).
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "tptd/geometry.h"
#include "tptd/tptd_case.h"

namespace tptd {

enum class VertexKind : unsigned char { corner, face_saddle, body_saddle };
std::string_view to_string(VertexKind k);  // "corner", "face_saddle", "body_saddle"

// A vertex of a decomposition. `index` is the corner k (0-7), the face j (0-5) of a face saddle, or
// the body saddle 0 (small) / 1 (big). `value` is F at `position`.
struct Vertex {
  VertexKind kind = VertexKind::corner;
  int index = 0;
  Point3 position{};
  double value = 0;
};

// The decisions a scheme took, so that an independent oracle can check each one.
struct TptdDecisions {
  TptdCase tptd_case = TptdCase::i;
  int apex_face = -1;  // case (ii): the face whose saddle is the apex of the five pyramids
  int small_pyramid_face =
      -1;  // case (v): face joined to the small apex (body saddle 0, or collapsed)
  int big_pyramid_face = -1;  // case (v): face joined to the big apex
  int collapsed_face = -1;  // case (v), s_b = 1: the face whose saddle stands in for a body saddle
  int small_corner = -1;    // case (v): corner adjacent to the three small face saddles
  int big_corner = -1;      // case (v): corner adjacent to the three big face saddles
  int diamond_axis = -1;    // case (iv): the axis of the octahedron diagonal used
  // Case (iv) or (v) whose paper construction does not tile this cell in double precision (see
  // docs/decomposition.md, "When the paper's construction does not tile"): the fallback used.
  bool fallback = false;
  // With a fallback: whether the construction used has the same PL topology at every threshold as
  // the paper's construction (computed combinatorially). False means no tested alternative matched.
  bool fallback_matches_reference = false;
};

// Vertices: the 8 corners always come first (vertex k is corner k), then face saddles in increasing
// face order, then body saddles (small before big). Tetrahedra index into `vertices`; each is
// positively oriented (signed_volume6 > 0) and together they tile the unit cube.
struct Decomposition {
  std::vector<Vertex> vertices;
  std::vector<std::array<int, 4>> tets;
  TptdDecisions decisions;
};

enum class Scheme : unsigned char { five_fold, six_fold, tptd, std_single, ctd };
std::string_view to_string(Scheme s);  // "5fold", "6fold", "tptd", "std", "ctd"
// Parses "5fold", "6fold", "tptd", "std", "ctd"; returns false on anything else.
// @param[in]  text  the name (exact, case-sensitive)
// @param[out] out   the scheme; left unchanged when false is returned
bool parse_scheme(std::string_view text, Scheme& out);

}  // namespace tptd
