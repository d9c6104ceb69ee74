#pragma once
// Internal: the single-file mesh formats whose bytes the whole writers (write_mesh.cpp) and the
// streamed writers (write_mesh_stream.cpp) share. Each format is a layout: text 0, section 0,
// text 1, section 1, ..., text n. A section is a run of items (one per point, value, cell or case
// code) whose encoding needs nothing but the item and its global number, so a mesh's section is
// its pieces' sections concatenated; a text depends only on the whole mesh's totals (counts,
// which arrays it has, bounding box), so a stream writes the texts at the end.
#include <cstdint>
#include <string>
#include <vector>

#include "tptd/io/write_mesh.h"
#include "tptd/mesh.h"

namespace tptd::io::detail {

// What the texts depend on.
struct MeshTotals {
  std::uint64_t points = 0, cells = 0;
  bool values = false, cases = false;  // the mesh has point_values / tet_case
  Point3 lo{0, 0, 0}, hi{0, 0, 0};     // bounding box of the points (0 when there are none)
  bool has_bounds = false;
  // Extends the bounding box by `points` (the first point ever sets it).
  void add_bounds(const std::vector<Point3>& points);
};

// The totals of a whole mesh (the bounding box only when `bounds`).
MeshTotals totals_of(const TetMesh& mesh, bool bounds);
MeshTotals totals_of(const TriMesh& mesh, bool bounds);

// A piece of a mesh: its points are global vertices first_vertex, ...; its cells global cells
// first_cell, ... (the whole mesh: 0, 0).
template <typename Mesh>
struct PieceAt {
  const Mesh& mesh;
  std::uint64_t first_vertex = 0, first_cell = 0;
};

// What a section has one item per.
enum class ItemsOf { points, values, cells, cases };

template <typename Mesh>
struct Section {
  ItemsOf items;
  // Appends items [first, last) of the piece (numbers local to the piece).
  void (*encode)(const PieceAt<Mesh>& piece, std::uint64_t first, std::uint64_t last,
                 std::string& out);
  // The encoding reads only the item's global number (Gmsh 4.1's node tags): a stream makes it
  // from the totals at the end instead of storing it.
  bool numbers_only = false;
};

template <typename Mesh>
struct Layout {
  std::vector<Section<Mesh>> sections;
  // Text i in 0..sections.size() (before section i; the last one ends the file).
  std::string (*text)(std::size_t i, const MeshTotals& totals);
  bool needs_bounds = false;  // text reads MeshTotals::lo / hi
};

// Layouts of every single-file format but .vtu (whose header holds the arrays' byte offsets).
const Layout<TetMesh>& tet_layout(TetFormat format);  // format != vtu
const Layout<TriMesh>& tri_layout(SurfaceFormat format);

// Number of items of a section in a mesh (or piece).
std::uint64_t item_count(ItemsOf items, const TetMesh& mesh);
std::uint64_t item_count(ItemsOf items, const TriMesh& mesh);
std::uint64_t item_count(ItemsOf items, const MeshTotals& totals);

}  // namespace tptd::io::detail
