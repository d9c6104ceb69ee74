#pragma once
// Where the streaming sweep (volume/'s stream_mesh.h) puts its output: the mesh piece by piece,
// one piece per slab of z layers, in slab order, so that no more than a slab's mesh is held.
// io/ writes pieces to files as they come (write_mesh_stream.h); a test can collect them.
// Start here: TetSink::add and TriSink::add.
#include <cstdint>

#include "tptd/mesh.h"

namespace tptd {

// A piece is a TetMesh (TriMesh) whose points are the vertices first used in this piece, with
// global ids first_vertex, first_vertex + 1, ...; its tets (triangles) index global ids, which may
// be < first_vertex (a vertex of an earlier piece: on the plane between two slabs, so always of the
// piece just before). When the sweep makes independent pieces (each slab its own mesh, as the
// pieces of a .pvtu), first_vertex is 0 and every id indexes the piece's own points.
// Concatenating the pieces' points, values, tets and cases in order gives the mesh the in-memory
// sweep makes (shared pieces), byte for byte.
class TetSink {
 public:
  virtual ~TetSink() = default;
  // @param[in] piece         the slab's points, values, tets and tet_case (ids as above)
  // @param[in] first_vertex  the global id of piece.points[0]
  virtual void add(const TetMesh& piece, std::uint64_t first_vertex) = 0;
};

class TriSink {
 public:
  virtual ~TriSink() = default;
  virtual void add(const TriMesh& piece, std::uint64_t first_vertex) = 0;
};

}  // namespace tptd
