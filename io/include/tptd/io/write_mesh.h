#pragma once
// Writing tetrahedral meshes and triangle surfaces. Every write is atomic (temporary file in the
// destination's directory, then rename) and deterministic (byte-identical for identical meshes).
// Failures throw OutputError("<path>: <problem>") and leave nothing behind.
// Start here: write_tet_mesh(path, mesh, tet_format_for(path)).
#include <string>

#include "tptd/io/errors.h"
#include "tptd/mesh.h"

namespace tptd::io {

enum class TetFormat { vtu, msh41, msh22, medit };
enum class SurfaceFormat { ply, obj };

// .vtu -> vtu, .msh -> msh41 (msh22 when `msh22`), .mesh -> medit; anything else throws
// OutputError. Case-insensitive.
// @param[in] path   the output path (only its extension is looked at)
// @param[in] msh22  .msh as Gmsh 2.2 instead of 4.1
TetFormat tet_format_for(const std::string& path, bool msh22 = false);
// .ply -> ply, .obj -> obj; anything else throws OutputError.
// @param[in] path  the output path (only its extension is looked at)
SurfaceFormat surface_format_for(const std::string& path);

struct WriteOptions {
  // Threads encoding the mesh in blocks (0: all cores). The file is byte-identical for any count.
  unsigned threads = 1;
  // .vtu only: the appended arrays zlib-compressed in blocks (compressor="vtkZLibDataCompressor",
  // VTK's block header; docs/file-formats.md). Any other format with compress throws OutputError.
  bool compress = false;
  // Streamed single files (write_mesh_stream.h): a large mesh's file assembled in place where
  // the file system can (each byte written once); false: always copied behind its header at
  // commit, as on other file systems. The bytes are the same either way.
  bool in_place = true;
  // false: the file is renamed into place without an fsync first. Faster where the disk is slow
  // (the process does not wait for the bytes to reach it); the file still appears complete or
  // not at all when the program fails, but a power loss soon after may leave it incomplete.
  bool fsync = true;
};

// point_values and tet_case may be empty (then the "value" / "case" arrays are omitted); otherwise
// they must have one entry per point / tet. Tet indices must be < points.size().
// @param[in] path     the destination (written atomically)
// @param[in] mesh     the mesh; every rule above is checked first (OutputError), as is
//                     at most 2^32 - 1 points
// @param[in] format   usually tet_format_for(path) / surface_format_for(path)
// @param[in] options  threads; compress only with vtu (OutputError otherwise)
// @throws OutputError  for a bad mesh or option, or when the file cannot be written
void write_tet_mesh(const std::string& path, const TetMesh& mesh, TetFormat format,
                    const WriteOptions& options = {});
void write_tri_mesh(const std::string& path, const TriMesh& mesh, SurfaceFormat format,
                    const WriteOptions& options = {});

}  // namespace tptd::io
