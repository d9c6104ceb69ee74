#pragma once
// Output meshes of whole volumes, in world coordinates. Algorithms fill these; file writers read
// them; neither knows the other.
// Start here: TetMesh (volume/'s interval_volume and decompose_volume fill it) and TriMesh
// (volume/'s isosurface); io/'s write_mesh.h writes both.
#include <array>
#include <cstdint>
#include <vector>

#include "tptd/geometry.h"

namespace tptd {

// points: n x 3; point_values: n (the scalar at each vertex); tets: m x 4 indices into points, each
// positively oriented; tet_case: m (the source cell's case code, see TptdCase / the volume docs).
struct TetMesh {
  std::vector<Point3> points;
  std::vector<double> point_values;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<std::uint8_t> tet_case;
};

// points: n x 3; point_values: n; triangles: m x 3, consistently oriented (normal towards larger
// F).
struct TriMesh {
  std::vector<Point3> points;
  std::vector<double> point_values;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace tptd
