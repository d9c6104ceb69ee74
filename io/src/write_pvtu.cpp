// Partitioned VTK: PvtuStream's pieces (each a .vtu of vtu_writer.cpp under a temporary name
// until commit) and the .pvtu index.
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "mesh_checks.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/write_mesh_stream.h"
#include "vtu_writer.h"

namespace tptd::io {

namespace {

std::atomic<unsigned> g_piece_counter{0};

bool ends_with_pvtu(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  for (char& c : ext)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return ext == ".pvtu";
}

void require_pvtu(const std::string& path) {
  if (!ends_with_pvtu(path)) throw OutputError(path + ": partitioned VTK output must end in .pvtu");
}

// "<dir>/" (or "") and the stem of `<dir>/<stem>.pvtu`.
std::string dir_prefix(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}
// The stem names the piece directory and goes into the index's Source attributes as is.
std::string stem_of(const std::string& path) {
  require_pvtu(path);
  const auto slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string stem = name.substr(0, name.size() - 5);
  if (stem.empty()) throw OutputError(path + ": the .pvtu has no name before .pvtu");
  if (stem.find_first_of("&<>\"'") != std::string::npos)
    throw OutputError(path + ": a .pvtu name may not contain & < > \" or '");
  return stem;
}

std::string piece_name(const std::string& stem, std::uint64_t piece) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%05llu", static_cast<unsigned long long>(piece));
  return stem + "_" + digits + ".vtu";
}

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

std::string pvtu_piece_path(const std::string& pvtu_path, std::uint64_t piece) {
  const std::string stem = stem_of(pvtu_path);
  return dir_prefix(pvtu_path) + stem + "/" + piece_name(stem, piece);
}

PvtuStream::PvtuStream(const std::string& path, std::uint64_t first_piece,
                       const WriteOptions& options)
    : path_(path), first_piece_(first_piece), options_(options) {
  piece_dir_ = dir_prefix(path) + stem_of(path);
  if (::mkdir(piece_dir_.c_str(), 0777) == 0) {
    made_dir_ = true;
  } else {
    struct stat st;
    if (errno != EEXIST || ::stat(piece_dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      throw OutputError(path + ": cannot make the piece directory '" + piece_dir_ +
                        "': " + (errno == EEXIST ? "a file of that name exists" : errno_text()));
  }
}

PvtuStream::~PvtuStream() {
  if (committed_) return;
  for (const std::string& t : temps_) ::unlink(t.c_str());
  if (made_dir_) ::rmdir(piece_dir_.c_str());  // fails, as it should, if others wrote there
}

void PvtuStream::check_piece(bool tets, std::uint64_t first_vertex) {
  if (committed_) throw OutputError(path_ + ": piece added after commit");
  if (!pieces_.empty() && tets != tets_)
    throw OutputError(path_ + ": a piece of " + (tets ? "tetrahedra" : "triangles") +
                      " after pieces of " + (tets_ ? "tetrahedra" : "triangles"));
  tets_ = tets;
  if (first_vertex != 0)
    throw OutputError(path_ + ": the pieces of a .pvtu are independent (first vertex " +
                      std::to_string(first_vertex) + ", not 0)");
}

namespace {

// The piece's .vtu at `final_path`, under a temporary name (returned) next to it.
std::string write_piece(const std::string& final_path, const detail::VtuMesh& view,
                        const WriteOptions& options) {
  const std::string temp =
      final_path + ".tmp-" + std::to_string(::getpid()) + "-p" + std::to_string(g_piece_counter++);
  detail::write_vtu(temp, view, options);
  return temp;
}

template <typename Mesh>
void check_declared_arrays(const std::string& piece_path, const Mesh& piece, bool cases) {
  if (!piece.points.empty() && piece.point_values.empty())
    throw OutputError(piece_path + ": a .pvtu piece needs point values (the index declares them)");
  if (cases)
    throw OutputError(piece_path +
                      ": a .pvtu piece of tetrahedra needs case codes (the index "
                      "declares them)");
}

}  // namespace

void PvtuStream::add(const TetMesh& piece, std::uint64_t first_vertex) {
  check_piece(true, first_vertex);
  const std::string final_path = pvtu_piece_path(path_, first_piece_ + pieces_.size());
  detail::check_values_and_size(final_path, piece);
  detail::check_cases(final_path, piece);
  detail::check_indices(final_path, piece.tets, piece.points.size());
  check_declared_arrays(final_path, piece, !piece.tets.empty() && piece.tet_case.empty());
  detail::VtuMesh view = detail::vtu_view(piece);
  view.always_values = view.always_cases = true;
  temps_.push_back(write_piece(final_path, view, options_));
  pieces_.push_back(final_path);
}

void PvtuStream::add(const TriMesh& piece, std::uint64_t first_vertex) {
  check_piece(false, first_vertex);
  const std::string final_path = pvtu_piece_path(path_, first_piece_ + pieces_.size());
  detail::check_values_and_size(final_path, piece);
  detail::check_indices(final_path, piece.triangles, piece.points.size());
  check_declared_arrays(final_path, piece, false);
  detail::VtuMesh view = detail::vtu_view(piece);
  view.always_values = true;
  temps_.push_back(write_piece(final_path, view, options_));
  pieces_.push_back(final_path);
}

void PvtuStream::commit() {
  if (committed_) throw OutputError(path_ + ": committed twice");
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    if (::rename(temps_[i].c_str(), pieces_[i].c_str()) != 0) {
      const std::string why = errno_text();
      // The pieces renamed so far stay (an index written later would be missing the rest; the
      // caller fails the run): the temporaries left are removed by the destructor.
      temps_.erase(temps_.begin(), temps_.begin() + static_cast<std::ptrdiff_t>(i));
      made_dir_ = false;
      throw OutputError(pieces_[i] + ": cannot rename the temporary piece into place: " + why);
    }
  committed_ = true;
}

void write_pvtu_index(const std::string& path, std::uint64_t piece_count, PvtuCells cells,
                      const WriteOptions& options) {
  const std::string stem = stem_of(path);
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" " +
                  detail::vtk_file_attributes(options) +
                  ">\n"
                  "  <PUnstructuredGrid GhostLevel=\"0\">\n"
                  "    <PPointData Scalars=\"value\">\n"
                  "      <PDataArray type=\"Float64\" Name=\"value\"/>\n"
                  "    </PPointData>\n";
  if (cells == PvtuCells::tets)
    s += "    <PCellData Scalars=\"case\">\n"
         "      <PDataArray type=\"UInt8\" Name=\"case\"/>\n"
         "    </PCellData>\n";
  s += "    <PPoints>\n"
       "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
       "    </PPoints>\n";
  for (std::uint64_t p = 0; p < piece_count; ++p)
    s += "    <Piece Source=\"" + stem + "/" + piece_name(stem, p) + "\"/>\n";
  s += "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(path, s, options.fsync);
  // Pieces numbered from piece_count on are an older, longer run's under the same name: the new
  // index does not name them; remove them so the directory holds this mesh only.
  for (std::uint64_t p = piece_count;; ++p)
    if (std::remove(pvtu_piece_path(path, p).c_str()) != 0) break;
}

}  // namespace tptd::io
