// The whole-mesh writers: the checks, then VTU (vtu_writer.cpp) or one of the sectioned formats
// (mesh_layouts.h: Gmsh MSH 4.1 and 2.2, Medit, binary PLY, OBJ), all through AtomicFile. The
// long parts are encoded in fixed blocks of items on WriteOptions::threads threads
// (parallel_blocks.h) and written in order, so the bytes do not depend on the thread count.
#include "tptd/io/write_mesh.h"

#include <string_view>

#include "mesh_checks.h"
#include "mesh_layouts.h"
#include "mesh_out.h"
#include "vtu_writer.h"

namespace tptd::io {

namespace {

bool ends_with_ci(const std::string& s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    char c = s[s.size() - suffix.size() + i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != suffix[i]) return false;
  }
  return true;
}

// The mesh as one piece: each text (and pad), then each section's items.
template <typename Mesh>
void write_layout(const std::string& path, const Mesh& mesh, const detail::Layout<Mesh>& layout,
                  const WriteOptions& o) {
  const detail::MeshTotals totals = detail::totals_of(mesh, layout.needs_bounds);
  const detail::PieceAt<Mesh> whole{mesh, 0, 0};
  detail::Out out(path, o);
  detail::write_in_order(out, layout, totals, [&](std::size_t i, detail::Out& to) {
    const detail::Section<Mesh>& section = layout.sections[i];
    detail::write_blocks(
        to, detail::item_count(section.items, mesh), o,
        [&](std::uint64_t f, std::uint64_t l, std::string& s) { section.encode(whole, f, l, s); });
  });
  out.commit();
}

}  // namespace

TetFormat tet_format_for(const std::string& path, bool msh22) {
  if (ends_with_ci(path, ".vtu")) return TetFormat::vtu;
  if (ends_with_ci(path, ".msh")) return msh22 ? TetFormat::msh22 : TetFormat::msh41;
  if (ends_with_ci(path, ".mesh")) return TetFormat::medit;
  throw OutputError(path + ": unknown tetrahedral mesh format (expected .vtu, .msh or .mesh)");
}

SurfaceFormat surface_format_for(const std::string& path) {
  if (ends_with_ci(path, ".ply")) return SurfaceFormat::ply;
  if (ends_with_ci(path, ".obj")) return SurfaceFormat::obj;
  throw OutputError(path + ": unknown surface format (expected .ply or .obj)");
}

void write_tet_mesh(const std::string& path, const TetMesh& mesh, TetFormat format,
                    const WriteOptions& options) {
  detail::check_values_and_size(path, mesh);
  detail::check_cases(path, mesh);
  detail::check_indices(path, mesh.tets, mesh.points.size());
  if (options.compress && format != TetFormat::vtu)
    throw OutputError(path + ": compression is only available for .vtu output");
  switch (format) {
    case TetFormat::vtu:
      detail::write_vtu(path, detail::vtu_view(mesh), options);
      return;
    case TetFormat::msh41:
    case TetFormat::msh22:
    case TetFormat::medit:
      write_layout(path, mesh, detail::tet_layout(format), options);
      return;
  }
  throw OutputError(path + ": unknown tetrahedral mesh format");
}

void write_tri_mesh(const std::string& path, const TriMesh& mesh, SurfaceFormat format,
                    const WriteOptions& options) {
  detail::check_values_and_size(path, mesh);
  detail::check_indices(path, mesh.triangles, mesh.points.size());
  if (options.compress) throw OutputError(path + ": compression is only available for .vtu output");
  switch (format) {
    case SurfaceFormat::ply:
    case SurfaceFormat::obj:
      write_layout(path, mesh, detail::tri_layout(format), options);
      return;
  }
  throw OutputError(path + ": unknown surface format");
}

}  // namespace tptd::io
