#pragma once
// Z/2 simplicial homology of a tetrahedral mesh (the tets and all their faces), by ranks of the
// boundary matrices. Used to check the interval-volume tets that CTD + Nielson-Sung produce by
// their own homology, independently of the oracle's PL topology code.
// Start here: tet_mesh_homology(mesh.points.size(), mesh.tets).
#include <array>
#include <cstdint>
#include <vector>

namespace tptd::cases {

struct MeshBetti {
  int b0 = 0, b1 = 0, b2 = 0, b3 = 0;
  bool operator==(const MeshBetti&) const = default;
};

// Points in no tet are left out; orientation and geometry play no part.
// @param[in] point_count  the number of points; every index in tets must be below it (not checked)
// @param[in] tets         #tets x 4 point indices
// @return  b0..b3 over Z/2
MeshBetti tet_mesh_homology(std::size_t point_count,
                            const std::vector<std::array<std::uint32_t, 4>>& tets);

}  // namespace tptd::cases
