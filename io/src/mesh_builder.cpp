#include "mesh_builder.h"

#include <cmath>
#include <limits>

#include "io_internal.h"

namespace tptd::io::detail {

namespace {

constexpr std::uint64_t kMaxPoints = std::numeric_limits<std::uint32_t>::max();

std::string u(std::uint64_t v) {
  return std::to_string(v);
}

}  // namespace

MeshBuilder::MeshBuilder(MeshKind kind, std::string path, std::string cell_word)
    : kind_(kind), path_(std::move(path)), cell_word_(std::move(cell_word)) {}

void MeshBuilder::reserve_points(std::size_t n) {
  if (n > kMaxPoints - points_.size()) fail(path_, "more than 2^32-1 points");
  try {
    points_.reserve(points_.size() + n);
  } catch (const std::bad_alloc&) {
    fail(path_, "out of memory for " + u(n) + " points");
  }
}

std::size_t MeshBuilder::add_point(double x, double y, double z) {
  if (points_.size() >= kMaxPoints) fail(path_, "more than 2^32-1 points");
  for (double c : {x, y, z})
    if (!std::isfinite(c))
      fail(path_, "point " + u(points_.size()) + " has a coordinate that is " +
                      (std::isnan(c) ? "NaN" : "infinite"));
  points_.push_back({x, y, z});
  return points_.size() - 1;
}

std::uint32_t MeshBuilder::index(std::uint64_t id, std::uint64_t cell) const {
  const std::uint64_t limit = points_complete_ ? points_.size() : kMaxPoints;
  if (id >= limit)
    fail(path_, cell_word_ + " " + u(cell) + " refers to vertex " + u(id) + " of " +
                    (points_complete_ ? u(points_.size()) : std::string("at most 2^32-1")));
  return static_cast<std::uint32_t>(id);
}

void MeshBuilder::add_polygon(const std::uint64_t* ids, std::size_t n, std::uint64_t cell) {
  if (n < 3) fail(path_, cell_word_ + " " + u(cell) + " has " + u(n) + " vertices (at least 3)");
  std::uint32_t v[3];
  v[0] = index(ids[0], cell);
  v[2] = index(ids[1], cell);
  for (std::size_t i = 2; i < n; ++i) {
    v[1] = v[2];
    v[2] = index(ids[i], cell);
    if (kind_ == MeshKind::surface) triangles_.push_back({v[0], v[1], v[2]});
  }
}

void MeshBuilder::add_strip(const std::uint64_t* ids, std::size_t n, std::uint64_t cell) {
  if (n < 3)
    fail(path_, cell_word_ + " " + u(cell) + " is a strip of " + u(n) + " vertices (at least 3)");
  for (std::size_t i = 0; i + 2 < n; ++i) {
    const std::uint32_t a = index(ids[i], cell), b = index(ids[i + 1], cell),
                        c = index(ids[i + 2], cell);
    if (kind_ != MeshKind::surface) continue;
    if (i % 2 == 0)
      triangles_.push_back({a, b, c});
    else
      triangles_.push_back({b, a, c});
  }
}

void MeshBuilder::add_tet(const std::uint64_t* ids, std::uint64_t cell) {
  if (kind_ == MeshKind::surface)
    fail(path_,
         cell_word_ + " " + u(cell) +
             " is a tetrahedron: the file holds a volume mesh, read it as a tetrahedral mesh");
  tets_.push_back(
      {index(ids[0], cell), index(ids[1], cell), index(ids[2], cell), index(ids[3], cell)});
}

void MeshBuilder::unsupported_cell(const std::string& what, std::uint64_t cell) const {
  fail(path_,
       cell_word_ + " " + u(cell) + " is " + what +
           (kind_ == MeshKind::surface ? " (a surface takes triangles and polygons only)"
                                       : ", not a tetrahedron (only linear tetrahedra are read)"));
}

void MeshBuilder::check_indices_and_values(std::size_t cells, const char* what) const {
  if (cells == 0 && !allow_empty_)
    fail(path_, std::string("empty mesh: no ") + what + " (" + u(points_.size()) + " points)");
  if (!point_values_.empty() && point_values_.size() != points_.size())
    fail(path_, u(point_values_.size()) + " point values for " + u(points_.size()) + " points");
}

TriMesh MeshBuilder::finish_surface() {
  check_indices_and_values(triangles_.size(), "triangles");
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    for (std::uint32_t v : triangles_[t])
      if (v >= points_.size())
        fail(path_, "triangle " + u(t) + " refers to vertex " + u(v) + " of " + u(points_.size()));
  TriMesh m;
  m.points = std::move(points_);
  m.point_values = std::move(point_values_);
  m.triangles = std::move(triangles_);
  return m;
}

TetMesh MeshBuilder::finish_tets() {
  check_indices_and_values(tets_.size(), "tetrahedra");
  if (!tet_case_.empty() && tet_case_.size() != tets_.size())
    fail(path_, u(tet_case_.size()) + " case codes for " + u(tets_.size()) + " tetrahedra");
  for (std::size_t t = 0; t < tets_.size(); ++t)
    for (std::uint32_t v : tets_[t])
      if (v >= points_.size())
        fail(path_,
             "tetrahedron " + u(t) + " refers to vertex " + u(v) + " of " + u(points_.size()));
  TetMesh m;
  m.points = std::move(points_);
  m.point_values = std::move(point_values_);
  m.tets = std::move(tets_);
  m.tet_case = std::move(tet_case_);
  return m;
}

}  // namespace tptd::io::detail
