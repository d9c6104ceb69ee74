#pragma once
// The mesh readers of each format (not installed), one file each: read_<format>.cpp. Each reads
// the whole file at `builder.path()` into the builder (which knows whether a surface or a
// tetrahedral mesh is wanted); read_mesh.cpp picks one by extension and finishes the mesh.
#include <string>

#include "mesh_builder.h"

namespace tptd::io::detail {

void read_ply(MeshBuilder& builder);         // read_ply.cpp
void read_obj(MeshBuilder& builder);         // read_obj.cpp
void read_stl(MeshBuilder& builder);         // read_stl.cpp
void read_vtk_legacy(MeshBuilder& builder);  // read_vtk_legacy.cpp (.vtk)
void read_vtu(MeshBuilder& builder);         // read_vtu.cpp (VTK XML UnstructuredGrid)
void read_vtp(MeshBuilder& builder);         // read_vtp.cpp (VTK XML PolyData)
void read_msh(MeshBuilder& builder);         // read_msh.cpp (Gmsh 2.2 and 4.1)
void read_medit(MeshBuilder& builder);       // read_medit.cpp (.mesh)
// Partitioned VTK (read_pvtu.cpp): the index and each of its .vtu pieces, concatenated.
TetMesh read_pvtu_tets(const std::string& path);
TriMesh read_pvtu_surface(const std::string& path);

// Shared by the VTK readers (read_vtk_cells.cpp): one VTK cell of type `type` with `n` point
// ids, added to the builder (0-D/1-D cells ignored, 2-D cells as polygons/strips, tets as tets,
// other 3-D cells refused).
void add_vtk_cell(MeshBuilder& builder, long long type, const std::uint64_t* ids, std::size_t n,
                  std::uint64_t cell);

struct VtkXml;
struct Tag;
// The Piece attribute `key` as a count (read_vtu.cpp); InputError if absent or malformed.
std::size_t vtk_piece_count(const Tag& piece, const char* key, const std::string& path);
// The Points (np of them) and the point values of a VTK XML file, into the builder.
void read_vtk_xml_points(MeshBuilder& builder, const VtkXml& xml, std::size_t np);
// The cells of one section of a VTK XML file ("Cells" of an UnstructuredGrid, "Polys" or
// "Strips" of a PolyData; vtk_xml_cells.cpp): `ncells` cells from its connectivity and offsets
// arrays (either offsets convention), each with its VTK type (from the section's "types" array
// when `with_types`, else `type`), given to add_vtk_cell with cell numbers from `first_cell`.
void add_vtk_xml_cells(MeshBuilder& builder, const VtkXml& xml, const std::string& section,
                       std::size_t ncells, bool with_types, long long type,
                       std::uint64_t first_cell);

}  // namespace tptd::io::detail
