// VTK XML UnstructuredGrid (.vtu): one piece, any data layout vtk_xml.h decodes; cells by VTK
// type through the mesh builder (tetrahedra for a tet mesh, triangles/polygons/strips for a
// surface). point_values from the point-data array "value" (else the Scalars array), tet_case
// from the cell-data array "case" (tet meshes whose cells are all tetrahedra).
#include <cmath>
#include <limits>

#include "io_internal.h"
#include "mesh_formats.h"
#include "vtk_xml.h"

namespace tptd::io::detail {

std::size_t vtk_piece_count(const Tag& piece, const char* key, const std::string& path) {
  const std::string* v = piece.attr(key);
  std::size_t n;
  if (!v || !parse_size(*v, n)) fail(path, std::string("VTK Piece has no valid ") + key);
  return n;
}

void read_vtk_xml_points(MeshBuilder& b, const VtkXml& x, std::size_t np) {
  if (np > std::numeric_limits<std::uint32_t>::max()) fail(b.path(), "more than 2^32-1 points");
  const VtkArray* points = nullptr;
  for (const auto& a : x.arrays)
    if (a.section == "Points") {
      points = &a;
      break;
    }
  if (!points) fail(b.path(), "VTK " + x.type + " has no Points array");
  const auto p = decode_vtk_array(x, *points, checked_bytes(np, 3, b.path()), 3, "Points");
  b.reserve_points(np);
  for (std::size_t i = 0; i < np; ++i) b.add_point(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  b.points_complete();
  const VtkArray* values = x.find("PointData", "value");
  if (!values && !x.point_scalars.empty()) values = x.find("PointData", x.point_scalars);
  if (values) b.set_point_values(decode_vtk_array(x, *values, np, 1, "point data"));
}

void read_vtu(MeshBuilder& b) {
  const std::string& path = b.path();
  const VtkXml x = scan_vtk_xml(path, "UnstructuredGrid");
  if (x.pieces.size() != 1)
    fail(path, "VTK UnstructuredGrid with " + std::to_string(x.pieces.size()) +
                   " pieces is not supported (only 1)");
  const std::size_t np = vtk_piece_count(x.pieces[0], "NumberOfPoints", path);
  const std::size_t nc = vtk_piece_count(x.pieces[0], "NumberOfCells", path);
  read_vtk_xml_points(b, x, np);
  add_vtk_xml_cells(b, x, "Cells", nc, true, 0, 0);
  const VtkArray* cases = x.find("CellData", "case");
  if (cases && b.wants_tets() && b.tet_count() == nc) {
    const auto cv = decode_vtk_array(x, *cases, nc, 1, "case");
    std::vector<std::uint8_t> tet_case(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      if (cv[c] < 0 || cv[c] > 255 || cv[c] != std::floor(cv[c]))
        fail(path, "case of cell " + std::to_string(c) + " is not in 0..255");
      tet_case[c] = static_cast<std::uint8_t>(cv[c]);
    }
    b.set_tet_cases(std::move(tet_case));
  }
}

}  // namespace tptd::io::detail
