// VTK XML PolyData (.vtp): one piece; Polys and Strips become triangles (polygons fanned, strips
// split), Verts and Lines are ignored. point_values as for .vtu.
#include "io_internal.h"
#include "mesh_formats.h"
#include "vtk_xml.h"

namespace tptd::io::detail {

void read_vtp(MeshBuilder& b) {
  const std::string& path = b.path();
  const VtkXml x = scan_vtk_xml(path, "PolyData");
  if (x.pieces.size() != 1)
    fail(path, "VTK PolyData with " + std::to_string(x.pieces.size()) +
                   " pieces is not supported (only 1)");
  const Tag& piece = x.pieces[0];
  const std::size_t np = vtk_piece_count(piece, "NumberOfPoints", path);
  read_vtk_xml_points(b, x, np);
  // VTK numbers the cells of a PolyData verts, lines, polys, strips
  std::uint64_t first = 0;
  for (const char* key : {"NumberOfVerts", "NumberOfLines", "NumberOfPolys", "NumberOfStrips"}) {
    std::size_t n = 0;
    if (piece.attr(key)) n = vtk_piece_count(piece, key, path);
    const std::string section = std::string(key).substr(8);  // Verts, Lines, Polys, Strips
    if (section == "Polys") add_vtk_xml_cells(b, x, section, n, false, 7, first);
    if (section == "Strips") add_vtk_xml_cells(b, x, section, n, false, 6, first);
    first += n;
  }
}

}  // namespace tptd::io::detail
