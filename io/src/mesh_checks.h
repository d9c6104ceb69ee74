#pragma once
// Internal: the checks every mesh writer makes before it writes (OutputError "<path>: ...").
#include <cstdint>
#include <limits>
#include <string>

#include "mesh_out.h"
#include "tptd/io/errors.h"
#include "tptd/mesh.h"

namespace tptd::io::detail {

// point_values empty or one per point; at most 2^32 - 1 points (`first_vertex` of them before).
template <typename Mesh>
void check_values_and_size(const std::string& path, const Mesh& mesh,
                           std::uint64_t first_vertex = 0) {
  if (!mesh.point_values.empty() && mesh.point_values.size() != mesh.points.size())
    throw OutputError(path + ": mesh has " + u(mesh.point_values.size()) + " point values for " +
                      u(mesh.points.size()) + " points");
  if (mesh.points.size() > std::numeric_limits<std::uint32_t>::max() - first_vertex)
    throw OutputError(path + ": mesh has too many points");
}

// Every index < npoints; cells are numbered from first_cell in the message.
template <typename Cells>
void check_indices(const std::string& path, const Cells& cells, std::uint64_t npoints,
                   std::uint64_t first_cell = 0) {
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (std::uint32_t v : cells[c])
      if (v >= npoints)
        throw OutputError(path + ": cell " + u(first_cell + c) + " refers to point " + u(v) +
                          " of " + u(npoints));
}

// tet_case empty or one per tet.
inline void check_cases(const std::string& path, const TetMesh& mesh) {
  if (!mesh.tet_case.empty() && mesh.tet_case.size() != mesh.tets.size())
    throw OutputError(path + ": mesh has " + u(mesh.tet_case.size()) + " case codes for " +
                      u(mesh.tets.size()) + " tets");
}

}  // namespace tptd::io::detail
