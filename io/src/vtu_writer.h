#pragma once
// Internal: the VTK XML UnstructuredGrid writer (vtu_writer.cpp) of tet meshes (write_tet_mesh)
// and of the triangle pieces of a .pvtu (write_mesh_stream.h), one cell type per file.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tptd/io/write_mesh.h"
#include "tptd/mesh.h"

namespace tptd::io::detail {

struct VtuMesh {
  const std::vector<Point3>& points;
  std::span<const double> values;               // one per point, or none
  std::span<const std::uint32_t> connectivity;  // `arity` ids per cell
  unsigned arity = 4;
  std::uint8_t cell_type = 10;          // VTK_TETRA; 5: VTK_TRIANGLE
  std::span<const std::uint8_t> cases;  // one per cell, or none
  // The "value" / "case" arrays are written when these are set, even empty (a .pvtu's pieces all
  // have the arrays its index declares); otherwise when values / cases are not empty.
  bool always_values = false, always_cases = false;
};

VtuMesh vtu_view(const TetMesh& mesh);
VtuMesh vtu_view(const TriMesh& mesh);

// The mesh has been checked (indices, array sizes).
void write_vtu(const std::string& path, const VtuMesh& mesh, const WriteOptions& options);

// The VTKFile element's attributes of every .vtu / .pvtu tptd writes (after `type="..."`).
std::string vtk_file_attributes(const WriteOptions& options);

}  // namespace tptd::io::detail
