#pragma once
// Reading meshes: tptd's own outputs and the files other tools write, for checks and tools (the
// oracle, `tptd certify`, tests of the CLI). The format is chosen by extension (case-insensitive).
// Coordinates come back exactly as stored (float32 converted exactly to double), in file order;
// points are not merged. Throws InputError ("<path>: <problem>", one line) on anything it cannot
// read: unknown extension, malformed or truncated data, a count larger than the file can hold,
// NaN/Inf coordinates, negative or out-of-range indices, unsupported cells, an empty mesh.
// The rules per format: docs/file-formats.md ("Reading meshes").
// Start here: read_tet_mesh(path) or read_tri_mesh(path).
#include <string>

#include "tptd/io/errors.h"
#include "tptd/mesh.h"

namespace tptd::io {

// .vtu (VTK XML UnstructuredGrid), .pvtu (its partitioned form: the pieces concatenated, ids
// shifted, vertices not merged), .vtk (legacy UNSTRUCTURED_GRID), .msh (Gmsh 2.2 / 4.1,
// ASCII or binary), .mesh (Medit). Linear tetrahedra are read; triangles, quads, lines and
// points in the file are ignored; any other 3-D cell (hexahedron, prism, quadratic tet, ...)
// is an error. point_values: a point array "value" where the format has one (else the .vtu /
// .vtk active scalars), else empty; tet_case: the cell array "case" (.vtu, .msh), else empty.
// The tets keep the file's vertex order (their orientation is not checked here).
// @param[in] path  the file; its extension picks the format
// @return  #points x 3 coordinates, #tets x 4 indices, and the optional arrays above
// @throws InputError  as above
TetMesh read_tet_mesh(const std::string& path);

// .ply, .obj, .stl, .vtk (POLYDATA or UNSTRUCTURED_GRID), .vtu, .pvtu, .vtp, .msh, .mesh. Triangles
// are read as stored; polygons and quads become the fan (v0, v_i, v_i+1) of their vertices in
// order, triangle strips their triangles (orientation kept either way); points and lines are
// ignored; a tetrahedron or other 3-D cell is an error (read such a file with read_tet_mesh).
// point_values: the vertex property / point array "value" (else the active scalars of .vtk,
// .vtu, .vtp), else empty.
// @param[in] path  the file; its extension picks the format
// @return  #points x 3 coordinates, #triangles x 3 indices, point_values as above
// @throws InputError  as above
TriMesh read_tri_mesh(const std::string& path);

}  // namespace tptd::io
