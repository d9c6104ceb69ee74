// The two entry points: the reader by extension, then the builder's checks (mesh_builder.h).
#include "tptd/io/read_mesh.h"

#include "io_internal.h"
#include "mesh_formats.h"

namespace tptd::io {

using detail::ends_with_ci;
using detail::MeshBuilder;
using detail::MeshKind;

TetMesh read_tet_mesh(const std::string& path) {
  if (ends_with_ci(path, ".pvtu")) return detail::read_pvtu_tets(path);
  MeshBuilder b(MeshKind::tetrahedral, path);
  if (ends_with_ci(path, ".vtu"))
    detail::read_vtu(b);
  else if (ends_with_ci(path, ".vtk"))
    detail::read_vtk_legacy(b);
  else if (ends_with_ci(path, ".msh"))
    detail::read_msh(b);
  else if (ends_with_ci(path, ".mesh"))
    detail::read_medit(b);
  else
    detail::fail(path,
                 "unknown tetrahedral mesh format for reading (expected .vtu, .pvtu, .vtk, .msh or "
                 ".mesh)");
  return b.finish_tets();
}

TriMesh read_tri_mesh(const std::string& path) {
  if (ends_with_ci(path, ".pvtu")) return detail::read_pvtu_surface(path);
  MeshBuilder b(MeshKind::surface, path);
  if (ends_with_ci(path, ".ply"))
    detail::read_ply(b);
  else if (ends_with_ci(path, ".obj"))
    detail::read_obj(b);
  else if (ends_with_ci(path, ".stl"))
    detail::read_stl(b);
  else if (ends_with_ci(path, ".vtk"))
    detail::read_vtk_legacy(b);
  else if (ends_with_ci(path, ".vtu"))
    detail::read_vtu(b);
  else if (ends_with_ci(path, ".vtp"))
    detail::read_vtp(b);
  else if (ends_with_ci(path, ".msh"))
    detail::read_msh(b);
  else if (ends_with_ci(path, ".mesh"))
    detail::read_medit(b);
  else
    detail::fail(path,
                 "unknown surface format for reading (expected .ply, .obj, .stl, .vtk, .vtu, "
                 ".pvtu, .vtp, .msh or .mesh)");
  return b.finish_surface();
}

}  // namespace tptd::io
