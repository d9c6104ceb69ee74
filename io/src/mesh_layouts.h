#pragma once
// Internal: the single-file mesh formats whose bytes the whole writers (write_mesh.cpp) and the
// streamed writers (write_mesh_stream.cpp) share. Each format is a layout: text 0, section 0,
// text 1, section 1, ..., text n. A section is a run of items (one per point, value, cell or case
// code) whose encoding needs nothing but the item and its global number, so a mesh's section is
// its pieces' sections concatenated; a text depends only on the whole mesh's totals (counts,
// which arrays it has, bounding box), so a stream writes the texts at the end.
//
// Padded layout (a mesh of at least kPaddedItems points + cells): each non-empty `aligned`
// section starts at a multiple of kAlign bytes, by a pad (content every reader skips: a Gmsh
// $Comments section, PLY comment lines, Medit and OBJ `#` lines) at the last pad point of the
// texts before it. A stream then writes those sections in place in one file and closes the gaps
// at commit without moving data (region_file.h). write_in_order is the one writer of this order.
#include <cstdint>
#include <functional>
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
  // In a padded file a non-empty aligned section starts at a multiple of kAlign.
  bool aligned = false;
  // The section's encoded size from the totals alone (needed when it lies between a pad and the
  // aligned section that pad aligns), or null.
  std::uint64_t (*bytes)(const MeshTotals& totals) = nullptr;
};

// A text; a pad may go between head and tail when pad_point.
struct Text {
  std::string head, tail;
  bool pad_point = false;
  std::uint64_t size() const { return head.size() + tail.size(); }
};

template <typename Mesh>
struct Layout {
  std::vector<Section<Mesh>> sections;
  // Text i in 0..sections.size() (before section i; the last one ends the file).
  Text (*text)(std::size_t i, const MeshTotals& totals);
  bool needs_bounds = false;  // text reads MeshTotals::lo / hi
  // A pad of exactly `bytes` bytes (bytes >= min_pad) that the format's readers skip.
  std::string (*pad)(std::uint64_t bytes) = nullptr;
  std::uint64_t min_pad = 0;
};

// The alignment of a padded file's aligned sections: a multiple of the block size of the file
// systems that can insert and collapse ranges (ext4, XFS: 1024 to 4096 bytes). A constant, so
// that the bytes do not depend on where a file is written.
constexpr std::uint64_t kAlign = 4096;
// Meshes with fewer points + cells are written without pads (a stream copies them at commit).
constexpr std::uint64_t kPaddedItems = std::uint64_t{1} << 16;
bool padded(const MeshTotals& totals);

// Whether section i of a file with these totals is in place in a padded file: padded, aligned and
// non-empty.
template <typename Mesh>
bool aligned_in_file(const Layout<Mesh>& layout, const MeshTotals& totals, std::size_t i);

// The file: text 0, section 0, ..., text n with the pads of a padded file, into `out`;
// `section(i, out)` writes section i (all of it, at out.offset()).
class Out;
template <typename Mesh>
void write_in_order(Out& out, const Layout<Mesh>& layout, const MeshTotals& totals,
                    const std::function<void(std::size_t, Out&)>& section);

// The bytes of the texts and sections after the last in-place section before section i (or the
// file's start) up to section i, with the pad that text may hold counted as its largest size;
// `section_bytes(s)` is section s's size. What a gap in the file must have room for.
template <typename Mesh>
std::uint64_t gap_bound(const Layout<Mesh>& layout, const MeshTotals& totals, std::size_t i,
                        const std::function<std::uint64_t(std::size_t)>& section_bytes);

// Layouts of every single-file format but .vtu (whose header holds the arrays' byte offsets).
const Layout<TetMesh>& tet_layout(TetFormat format);  // format != vtu
const Layout<TriMesh>& tri_layout(SurfaceFormat format);

// Number of items of a section in a mesh (or piece).
std::uint64_t item_count(ItemsOf items, const TetMesh& mesh);
std::uint64_t item_count(ItemsOf items, const TriMesh& mesh);
std::uint64_t item_count(ItemsOf items, const MeshTotals& totals);

}  // namespace tptd::io::detail
