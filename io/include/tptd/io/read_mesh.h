#pragma once
// Reading meshes back, for checks and tools (the oracle, tests of the CLI). Throws InputError
// ("<path>: <problem>") on anything it cannot read. See docs/file-formats.md.
#include <string>

#include "tptd/io/errors.h"
#include "tptd/mesh.h"

namespace tptd::io {

// .vtu: a VTK XML UnstructuredGrid of tetrahedra (cell type 10 only), one piece, any data format
// (ascii, binary, appended raw/base64, zlib), either offsets convention. point_values from the
// point-data array "value" (else the Scalars array, else empty); tet_case from the cell-data
// array "case" (else empty).
TetMesh read_tet_mesh(const std::string& path);

// .ply (binary_little_endian or ascii; vertex x y z [value], triangular faces) or .obj (v, f;
// polygons are an error). OBJ gives no point values.
TriMesh read_tri_mesh(const std::string& path);

}  // namespace tptd::io
