#pragma once
// Writing a mesh piece by piece without holding it: the TetSink / TriSink (core's mesh_sink.h)
// that the streaming sweep fills, one piece per z slab.
//
// TetFileStream / TriFileStream make one file (Gmsh MSH 4.1 and 2.2, Medit .mesh; binary PLY,
// OBJ): add() encodes the piece (on WriteOptions::threads threads) and appends its sections to
// unnamed temporary files in the destination's directory (nothing is left behind, whatever
// happens); commit() writes the header from the totals and gives the file its name atomically.
// In place (in_place(): ext4, XFS) the big sections are written once, into the file itself, and
// a large mesh's file is finished without copying them; elsewhere the sections are copied behind
// the header at commit (AtomicFile). The committed file is byte-identical to write_tet_mesh /
// write_tri_mesh (write_mesh.h) of the pieces concatenated either way. .vtu cannot be streamed
// (its header holds the arrays' sizes): use .pvtu.
//
// PvtuStream writes partitioned VTK: each add() (an independent piece, first_vertex 0) is a
// standalone .vtu `<dir>/<stem>/<stem>_<piece, 5 digits>.vtu` (write_tet_mesh's .vtu, so
// WriteOptions::compress applies), under a temporary name until commit() renames them all into
// place; write_pvtu_index then writes `<dir>/<stem>.pvtu`. Under MPI each rank streams its own
// pieces (first_piece = its first slab) and rank 0 writes the index once every rank committed.
//
// Every failure throws OutputError("<path>: <problem>"); a stream destroyed without commit()
// removes everything it wrote.
// Start here: TetFileStream(path, tet_format_for(path), options), add() per piece, commit().
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tptd/io/write_mesh.h"
#include "tptd/mesh_sink.h"

namespace tptd::io {

namespace detail {
template <typename Mesh>
class SectionStream;
}

class TetFileStream final : public TetSink {
 public:
  // @param[in] path     the destination (created at commit())
  // @param[in] format   msh41, msh22 or medit (vtu: OutputError naming .pvtu)
  // @param[in] options  threads; compress is an OutputError (as write_tet_mesh)
  // @throws OutputError  also when the destination's directory is not writable
  TetFileStream(const std::string& path, TetFormat format, const WriteOptions& options = {});
  ~TetFileStream() override;
  TetFileStream(const TetFileStream&) = delete;
  TetFileStream& operator=(const TetFileStream&) = delete;

  // The next piece (mesh_sink.h): first_vertex must be the number of points added so far; every
  // index < that plus piece.points.size(); point_values / tet_case empty or one per point / tet,
  // the same choice for every piece that has points / tets (as the concatenated mesh must be).
  // @throws OutputError  for a bad piece (then nothing of it is written and the stream goes on)
  //                      or a failed write (then only destruction is left)
  void add(const TetMesh& piece, std::uint64_t first_vertex) override;
  // Writes the file; then add() and commit() throw.
  void commit();
  // Whether the sections go into the file being made (WriteOptions::in_place and a file system
  // that inserts and collapses ranges), not into files to be copied at commit.
  bool in_place() const;

 private:
  std::unique_ptr<detail::SectionStream<TetMesh>> impl_;
};

class TriFileStream final : public TriSink {
 public:
  // @param[in] format   ply or obj
  TriFileStream(const std::string& path, SurfaceFormat format, const WriteOptions& options = {});
  ~TriFileStream() override;
  TriFileStream(const TriFileStream&) = delete;
  TriFileStream& operator=(const TriFileStream&) = delete;

  void add(const TriMesh& piece, std::uint64_t first_vertex) override;  // as TetFileStream's
  void commit();
  bool in_place() const;

 private:
  std::unique_ptr<detail::SectionStream<TriMesh>> impl_;
};

// What a .pvtu's pieces hold.
enum class PvtuCells { tets, triangles };

class PvtuStream final : public TetSink, public TriSink {
 public:
  // @param[in] path         the index, ending in .pvtu (written by write_pvtu_index)
  // @param[in] first_piece  the number of this stream's first piece
  // @param[in] options      threads, compress (as write_tet_mesh's .vtu)
  // @throws OutputError  for another extension, or when the piece directory cannot be made
  PvtuStream(const std::string& path, std::uint64_t first_piece, const WriteOptions& options = {});
  ~PvtuStream() override;
  PvtuStream(const PvtuStream&) = delete;
  PvtuStream& operator=(const PvtuStream&) = delete;

  // Piece first_piece + (pieces added before) as its own .vtu: first_vertex must be 0 and the
  // ids the piece's own. Every piece of a stream has the same cells (tets or triangles) and, as
  // the index declares, point values (and case codes for tets) unless it is empty.
  // @throws OutputError  for a bad piece or a failed write
  void add(const TetMesh& piece, std::uint64_t first_vertex) override;
  void add(const TriMesh& piece, std::uint64_t first_vertex) override;
  // Renames this stream's pieces into place.
  void commit();
  std::uint64_t piece_count() const { return pieces_.size(); }

 private:
  void check_piece(bool tets, std::uint64_t first_vertex);
  std::string path_, piece_dir_;
  std::uint64_t first_piece_;
  WriteOptions options_;
  bool made_dir_ = false, committed_ = false, tets_ = false;
  std::vector<std::string> pieces_, temps_;  // final and temporary names
};

// `<dir>/<stem>/<stem>_<piece, 5 digits or more>.vtu` of the index `<dir>/<stem>.pvtu`.
std::string pvtu_piece_path(const std::string& pvtu_path, std::uint64_t piece);

// The .pvtu index (PUnstructuredGrid, GhostLevel 0) of pieces 0..piece_count-1, atomically:
// PPointData "value" (Float64), for tets PCellData "case" (UInt8), PPoints (Float64 x 3), and a
// <Piece Source="stem/stem_NNNNN.vtu"/> per piece (relative to the index's directory).
// @param[in] options  compress marks the VTKFile element as the pieces' is
// Then removes the pieces numbered piece_count, piece_count + 1, ... that exist (left by an
// older run with more pieces under the same name).
// @throws OutputError  as AtomicFile, or for a path not ending in .pvtu
void write_pvtu_index(const std::string& path, std::uint64_t piece_count, PvtuCells cells,
                      const WriteOptions& options = {});

}  // namespace tptd::io
