// VTK cell types (vtkCellType.h) as the mesh builder takes them; shared by .vtk, .vtu and .vtp.
#include "io_internal.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

// Dimension of a VTK cell type: 0..3, or -1 for a type VTK does not define.
int vtk_cell_dimension(long long type) {
  switch (type) {
    case 0: case 1: case 2: return 0;                        // empty, vertex, poly-vertex
    case 3: case 4: case 21: case 35: case 68: case 75: return 1;  // lines and curves
    case 5: case 6: case 7: case 8: case 9: case 22: case 23: case 28: case 30: case 34:
    case 36: case 69: case 70: case 76: case 77: return 2;
    case 10: case 11: case 12: case 13: case 14: case 15: case 16: case 24: case 25: case 26:
    case 27: case 29: case 31: case 32: case 33: case 37: case 41: case 42: case 71: case 72:
    case 73: case 74: case 78: case 79: case 80: case 81: return 3;
    default: return -1;
  }
}

const char* vtk_cell_name(long long type) {
  switch (type) {
    case 11: return "a voxel (VTK type 11)";
    case 12: return "a hexahedron (VTK type 12)";
    case 13: return "a wedge (VTK type 13)";
    case 14: return "a pyramid (VTK type 14)";
    case 24: return "a quadratic tetrahedron (VTK type 24)";
    case 42: return "a polyhedron (VTK type 42)";
    default: return nullptr;
  }
}

}  // namespace

void add_vtk_cell(MeshBuilder& b, long long type, const std::uint64_t* ids, std::size_t n,
                  std::uint64_t cell) {
  const int dim = vtk_cell_dimension(type);
  const std::string type_text = "VTK type " + std::to_string(type);
  if (dim < 0) fail(b.path(), "cell " + std::to_string(cell) + " has unknown " + type_text);
  if (dim < 2 || (dim == 2 && b.wants_tets())) return;  // ignored
  auto need = [&](std::size_t k) {
    if (n != k)
      fail(b.path(), "cell " + std::to_string(cell) + " of " + type_text + " has " +
                         std::to_string(n) + " points, not " + std::to_string(k));
  };
  switch (type) {
    case 5: need(3); b.add_polygon(ids, 3, cell); return;
    case 6: b.add_strip(ids, n, cell); return;
    case 7: b.add_polygon(ids, n, cell); return;
    case 8: {  // pixel: corners in x-fastest order, as a polygon 0 1 3 2
      need(4);
      const std::uint64_t q[4] = {ids[0], ids[1], ids[3], ids[2]};
      b.add_polygon(q, 4, cell);
      return;
    }
    case 9: need(4); b.add_polygon(ids, 4, cell); return;
    case 10: need(4); b.add_tet(ids, cell); return;
    default: break;
  }
  const char* name = vtk_cell_name(type);
  b.unsupported_cell(name ? name : "a nonlinear or 3-D cell of " + type_text, cell);
}

}  // namespace tptd::io::detail
