#include "decompose_cells.h"

namespace tptd::volume {

void DecomposeCells::operator()(std::size_t i, std::size_t j, std::size_t k, ChunkVertices& out) {
  ChunkMesh& mesh = out.mesh();
  cells_.load(i, j, k, cell_);
  policy_.decompose(cell_, dec_, mesh.stats);
  vertices_.build(cell_, dec_.d, out);
  for (const auto& t : dec_.d.tets) {
    mesh.tets.push_back(
        {vertices_.id(t[0]), vertices_.id(t[1]), vertices_.id(t[2]), vertices_.id(t[3])});
    mesh.cases.push_back(dec_.code);
  }
  if (!dec_.d.tets.empty()) policy_.count_met(dec_, mesh.stats);
}

}  // namespace tptd::volume
