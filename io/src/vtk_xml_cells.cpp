// Cell sections of VTK XML files (.vtu "Cells", .vtp "Polys"/"Strips"/"Verts"/"Lines").
#include <cmath>

#include "io_internal.h"
#include "mesh_formats.h"
#include "vtk_xml.h"

namespace tptd::io::detail {

namespace {

std::uint64_t whole(double v, const std::string& path, const std::string& section,
                    const char* what) {
  if (!(v >= 0) || v != std::floor(v))
    fail(path, "VTK " + section + " " + what + " has a bad value " + std::to_string(v));
  return static_cast<std::uint64_t>(v);
}

}  // namespace

void add_vtk_xml_cells(MeshBuilder& b, const VtkXml& x, const std::string& section,
                       std::size_t ncells, bool with_types, long long type,
                       std::uint64_t first_cell) {
  const std::string& path = b.path();
  if (ncells == 0) return;
  const VtkArray* conn = x.find(section, "connectivity");
  const VtkArray* offsets = x.find(section, "offsets");
  const VtkArray* types = with_types ? x.find(section, "types") : nullptr;
  if (!conn || !offsets || (with_types && !types))
    fail(path, "VTK " + section + " lacks connectivity, offsets" + (with_types ? " or types" : ""));
  std::vector<double> t;
  if (with_types) t = decode_vtk_array(x, *types, ncells, 1, section + " types");
  // VTK file version >= 2 writes ncells+1 offsets starting at 0; older versions ncells end offsets.
  const bool leading_zero =
      x.version.size() >= 2 && x.version[0] >= '2' && x.version[0] <= '9' && x.version[1] == '.';
  const auto o =
      decode_vtk_array(x, *offsets, ncells + (leading_zero ? 1 : 0), 1, section + " offsets");
  if (leading_zero && o[0] != 0) fail(path, "VTK " + section + " offsets do not start at 0");
  std::vector<std::uint64_t> ends(ncells);
  std::uint64_t prev = 0;
  for (std::size_t c = 0; c < ncells; ++c) {
    ends[c] = whole(o[c + (leading_zero ? 1 : 0)], path, section, "offsets");
    if (ends[c] < prev)
      fail(path, "VTK " + section + " offsets decrease at cell " + std::to_string(first_cell + c));
    prev = ends[c];
  }
  const auto v = decode_vtk_array(x, *conn, ends.back(), 1, section + " connectivity");
  std::vector<std::uint64_t> ids;
  std::uint64_t start = 0;
  for (std::size_t c = 0; c < ncells; ++c) {
    ids.clear();
    for (std::uint64_t k = start; k < ends[c]; ++k)
      ids.push_back(whole(v[k], path, section, "connectivity"));
    const long long ct =
        with_types ? static_cast<long long>(whole(t[c], path, section, "types")) : type;
    add_vtk_cell(b, ct, ids.data(), ids.size(), first_cell + c);
    start = ends[c];
  }
}

}  // namespace tptd::io::detail
