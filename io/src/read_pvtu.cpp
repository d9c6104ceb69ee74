// Partitioned VTK (.pvtu): the index's <Piece Source="..."/> in order (relative to the index's
// directory unless absolute), each piece read as a .vtu (read_vtu.cpp; a piece may be empty),
// concatenated: a piece's ids are shifted by the points before it, vertices are not merged.
// point_values / tet_case are kept when every piece with points / cells has them.
#include <limits>
#include <type_traits>

#include "io_internal.h"
#include "mesh_formats.h"
#include "xml_scan.h"

namespace tptd::io::detail {

namespace {

std::vector<std::string> pvtu_sources(const std::string& path) {
  const std::string text = read_file(path);
  std::vector<std::string> sources;
  bool grid = false;
  for (auto tag = next_tag(text, 0, path); tag; tag = next_tag(text, tag->end, path)) {
    if (tag->closing) continue;
    if (tag->name == "VTKFile") {
      const std::string* type = tag->attr("type");
      if (!type || *type != "PUnstructuredGrid")
        fail(path, "VTKFile type is '" + (type ? *type : std::string()) +
                       "', expected PUnstructuredGrid");
      grid = true;
    } else if (tag->name == "Piece") {
      const std::string* source = tag->attr("Source");
      if (!source || source->empty()) fail(path, "a .pvtu Piece has no Source");
      sources.push_back(*source);
    }
  }
  if (!grid) fail(path, "no VTKFile element");
  if (sources.empty()) fail(path, "a .pvtu without pieces");
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  for (std::string& s : sources)
    if (s[0] != '/') s = dir + s;
  return sources;
}

auto& cells_of(TetMesh& m) {
  return m.tets;
}
auto& cells_of(TriMesh& m) {
  return m.triangles;
}
bool cases_of(const TetMesh& m) {
  return !m.tet_case.empty();
}
bool cases_of(const TriMesh&) {
  return false;
}

template <typename Mesh>
Mesh read_pieces(const std::string& path, MeshKind kind) {
  Mesh whole;
  bool values = true, cases = true;
  for (const std::string& source : pvtu_sources(path)) {
    MeshBuilder b(kind, source);
    b.allow_empty();
    read_vtu(b);
    Mesh piece;
    if constexpr (std::is_same_v<Mesh, TetMesh>)
      piece = b.finish_tets();
    else
      piece = b.finish_surface();
    const std::uint64_t offset = whole.points.size();
    if (piece.points.size() > std::numeric_limits<std::uint32_t>::max() - offset)
      fail(path, "more than 2^32-1 points");
    if (!piece.points.empty()) values = values && !piece.point_values.empty();
    if (!cells_of(piece).empty()) cases = cases && cases_of(piece);
    whole.points.insert(whole.points.end(), piece.points.begin(), piece.points.end());
    whole.point_values.insert(whole.point_values.end(), piece.point_values.begin(),
                              piece.point_values.end());
    for (auto& cell : cells_of(piece)) {
      for (auto& v : cell) v += static_cast<std::uint32_t>(offset);
      cells_of(whole).push_back(cell);
    }
    if constexpr (std::is_same_v<Mesh, TetMesh>)
      whole.tet_case.insert(whole.tet_case.end(), piece.tet_case.begin(), piece.tet_case.end());
  }
  if (cells_of(whole).empty())
    fail(path, std::string("empty mesh: no ") +
                   (kind == MeshKind::tetrahedral ? "tetrahedra" : "triangles") + " in any piece");
  if (!values) whole.point_values.clear();
  if constexpr (std::is_same_v<Mesh, TetMesh>)
    if (!cases) whole.tet_case.clear();
  return whole;
}

}  // namespace

TetMesh read_pvtu_tets(const std::string& path) {
  return read_pieces<TetMesh>(path, MeshKind::tetrahedral);
}

TriMesh read_pvtu_surface(const std::string& path) {
  return read_pieces<TriMesh>(path, MeshKind::surface);
}

}  // namespace tptd::io::detail
