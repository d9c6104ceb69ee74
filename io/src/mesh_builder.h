#pragma once
// What every mesh reader fills (not installed): points, then cells as the file gives them. The
// builder keeps what the requested kind of mesh needs and applies the shared rules of
// docs/file-formats.md ("Reading meshes"): polygons and strips become triangles, tetrahedra are
// kept for tet meshes and refused for surfaces, other 3-D cells are refused, lower-dimensional
// cells of a tet mesh (triangles, quads, lines, points) and points/lines of a surface are
// ignored; coordinates must be finite, indices in range, the mesh not empty.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/mesh.h"

namespace tptd::io::detail {

enum class MeshKind { surface, tetrahedral };

class MeshBuilder {
 public:
  // `cell_word` names a cell in messages ("face", "element", "cell", "facet").
  MeshBuilder(MeshKind kind, std::string path, std::string cell_word = "cell");

  MeshKind kind() const { return kind_; }
  const std::string& path() const { return path_; }
  bool wants_tets() const { return kind_ == MeshKind::tetrahedral; }
  void set_cell_word(std::string word) { cell_word_ = std::move(word); }
  // finish_*() accept a mesh without cells (a piece of a .pvtu may be empty).
  void allow_empty() { allow_empty_ = true; }

  // Reserves room for n more points; the caller has checked n against the bytes left.
  void reserve_points(std::size_t n);
  // InputError unless x, y, z are finite. Returns the new point's index.
  std::size_t add_point(double x, double y, double z);
  std::size_t point_count() const { return points_.size(); }
  // From now on every index is checked when a cell is added (else only in finish_*()).
  void points_complete() { points_complete_ = true; }
  // One value per point (or empty); checked in finish_*().
  void set_point_values(std::vector<double> values) { point_values_ = std::move(values); }

  // A polygon of n >= 3 vertices (0-based indices, as stored): for surfaces the fan
  // (v0, v_i, v_i+1), i = 1..n-2, keeping its orientation; ignored for tet meshes.
  void add_polygon(const std::uint64_t* ids, std::size_t n, std::uint64_t cell);
  // A triangle strip of n >= 3 vertices: triangle i is (v_i, v_i+1, v_i+2) for even i and
  // (v_i+1, v_i, v_i+2) for odd i (VTK's convention); ignored for tet meshes.
  void add_strip(const std::uint64_t* ids, std::size_t n, std::uint64_t cell);
  // A tetrahedron; InputError for a surface ("read it as a tetrahedral mesh").
  void add_tet(const std::uint64_t* ids, std::uint64_t cell);
  // A 3-D cell that is not a linear tetrahedron (hexahedron, prism, quadratic tet, ...): always
  // an InputError naming it.
  [[noreturn]] void unsupported_cell(const std::string& what, std::uint64_t cell) const;
  // One case code per tet (or empty); checked in finish_tets().
  void set_tet_cases(std::vector<std::uint8_t> cases) { tet_case_ = std::move(cases); }
  std::size_t tet_count() const { return tets_.size(); }
  std::size_t triangle_count() const { return triangles_.size(); }

  // The mesh; InputError if it has no triangles / tets, an index is out of range, or the value
  // arrays do not match.
  TriMesh finish_surface();
  TetMesh finish_tets();

 private:
  std::uint32_t index(std::uint64_t id, std::uint64_t cell) const;
  void check_indices_and_values(std::size_t cells, const char* what) const;

  MeshKind kind_;
  std::string path_, cell_word_;
  bool points_complete_ = false, allow_empty_ = false;
  std::vector<Point3> points_;
  std::vector<double> point_values_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::array<std::uint32_t, 4>> tets_;
  std::vector<std::uint8_t> tet_case_;
};

}  // namespace tptd::io::detail
