// VTK cell types (vtkCellType.h) as the mesh builder takes them; shared by .vtk, .vtu and .vtp.
#include "io_internal.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

// Dimension of a VTK cell type: 0..3, or -1 for a type VTK does not define.
int vtk_cell_dimension(long long type) {
  static constexpr int kByDimension[4][26] = {
      {0, 1, 2},                                                // empty, vertices
      {3, 4, 21, 35, 68, 75},                                   // lines and curves
      {5, 6, 7, 8, 9, 22, 23, 28, 30, 34, 36, 69, 70, 76, 77},  // faces
      {10, 11, 12, 13, 14, 15, 16, 24, 25, 26, 27, 29, 31,
       32, 33, 37, 41, 42, 71, 72, 73, 74, 78, 79, 80, 81}};  // solids
  static constexpr int kCount[4] = {3, 6, 15, 26};
  for (int d = 0; d < 4; ++d)
    for (int k = 0; k < kCount[d]; ++k)
      if (kByDimension[d][k] == type) return d;
  return -1;
}

const char* vtk_cell_name(long long type) {
  switch (type) {
    case 11:
      return "a voxel (VTK type 11)";
    case 12:
      return "a hexahedron (VTK type 12)";
    case 13:
      return "a wedge (VTK type 13)";
    case 14:
      return "a pyramid (VTK type 14)";
    case 24:
      return "a quadratic tetrahedron (VTK type 24)";
    case 42:
      return "a polyhedron (VTK type 42)";
    default:
      return nullptr;
  }
}

}  // namespace

void add_vtk_cell(MeshBuilder& b, long long type, const std::uint64_t* ids, std::size_t n,
                  std::uint64_t cell) {
  const int dim = vtk_cell_dimension(type);
  auto type_text = [type] { return "VTK type " + std::to_string(type); };  // for messages only
  if (dim < 0) fail(b.path(), "cell " + std::to_string(cell) + " has unknown " + type_text());
  if (dim < 2 || (dim == 2 && b.wants_tets())) return;  // ignored
  auto need = [&](std::size_t k) {
    if (n != k)
      fail(b.path(), "cell " + std::to_string(cell) + " of " + type_text() + " has " +
                         std::to_string(n) + " points, not " + std::to_string(k));
  };
  switch (type) {
    case 5:
      need(3);
      b.add_polygon(ids, 3, cell);
      return;
    case 6:
      b.add_strip(ids, n, cell);
      return;
    case 7:
      b.add_polygon(ids, n, cell);
      return;
    case 8: {  // pixel: corners in x-fastest order, as a polygon 0 1 3 2
      need(4);
      const std::uint64_t q[4] = {ids[0], ids[1], ids[3], ids[2]};
      b.add_polygon(q, 4, cell);
      return;
    }
    case 9:
      need(4);
      b.add_polygon(ids, 4, cell);
      return;
    case 10:
      need(4);
      b.add_tet(ids, cell);
      return;
    default:
      break;
  }
  const char* name = vtk_cell_name(type);
  b.unsupported_cell(name ? name : "a nonlinear or 3-D cell of " + type_text(), cell);
}

}  // namespace tptd::io::detail
