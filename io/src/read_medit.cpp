// Medit / INRIA .mesh (ASCII; `MeshVersionFormatted 1|2`, `Dimension 3`): Vertices (x y z ref),
// Triangles, Quadrilaterals, Tetrahedra (1-based indices, then a ref); refs are read past (they
// are region labels, not tptd's case codes). Hexahedra, Prisms and Pyramids are refused; the
// other known sections (Edges, Corners, Ridges, Required*, Normals, Tangents, ...) are read past;
// an unknown keyword is an error. `#` starts a comment to the end of the line.
#include <cmath>

#include "io_internal.h"
#include "mesh_cursor.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

// Numbers per item of the sections read past (not counting the Vertices / cells read).
long long skipped_numbers(const std::string& key) {
  if (key == "edges") return 3;
  if (key == "corners" || key == "ridges" || key == "requiredvertices" || key == "requirededges" ||
      key == "requiredtriangles" || key == "requiredquadrilaterals" || key == "requiredtetrahedra")
    return 1;
  if (key == "normals" || key == "tangents") return 3;
  if (key == "normalatvertices" || key == "tangentatvertices" || key == "tangentatedgevertices")
    return 2;
  if (key == "normalattrianglevertices") return 3;
  if (key == "normalatquadrilateralvertices") return 3;
  return -1;
}

class MeditReader {
 public:
  MeditReader(MeshBuilder& b, Cursor& c) : b_(b), c_(c) {}

  void read() {
    b_.set_cell_word("element");
    for (std::string_view t = token(); !t.empty(); t = token()) {
      const std::string key = lower(t);
      if (key == "end") break;
      if (key == "meshversionformatted") {
        const long long v = c_.integer("MeshVersionFormatted");
        if (v < 1 || v > 4)
          c_.error("MeshVersionFormatted " + std::to_string(v) + " is not supported");
      } else if (key == "dimension") {
        const long long d = c_.integer("Dimension");
        if (d != 3) c_.error("Dimension " + std::to_string(d) + " is not supported (only 3)");
        have_dimension_ = true;
      } else if (key == "vertices") {
        vertices();
      } else if (key == "triangles") {
        cells(3, "triangle");
      } else if (key == "quadrilaterals") {
        cells(4, "quadrilateral");
      } else if (key == "tetrahedra") {
        cells(4, "tetrahedron");
      } else if (key == "hexahedra" || key == "prisms" || key == "pyramids") {
        const std::uint64_t n = c_.count("element count");
        if (n > 0)
          b_.unsupported_cell("one of " + std::to_string(n) + " " + std::string(t), element_);
      } else if (const long long k = skipped_numbers(key); k > 0) {
        const std::uint64_t n = c_.count("item count");
        c_.check_room(n, 2 * static_cast<std::uint64_t>(k), std::string(t), 1);
        for (std::uint64_t i = 0; i < n * static_cast<std::uint64_t>(k); ++i) c_.real("number");
      } else {
        c_.error("keyword " + quote(t) + " is not supported");
      }
    }
    if (!have_dimension_) c_.error("has no Dimension");
    if (!have_vertices_) c_.error("has no Vertices");
  }

 private:
  // The next token, past comments.
  std::string_view token() {
    for (;;) {
      const std::string_view t = c_.token();
      if (t.empty() || t[0] != '#') return t;
      c_.line();
    }
  }

  void vertices() {
    if (have_vertices_) c_.error("has two Vertices sections");
    if (!have_dimension_) c_.error("Vertices come before Dimension");
    const std::uint64_t n = c_.count("vertex count");
    c_.check_room(n, 8, "vertices", 1);
    b_.reserve_points(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const double x = c_.real("vertex x"), y = c_.real("vertex y"), z = c_.real("vertex z");
      c_.integer("vertex ref");
      b_.add_point(x, y, z);
    }
    b_.points_complete();
    have_vertices_ = true;
  }

  void cells(int k, const char* what) {
    const std::uint64_t n = c_.count("element count");
    c_.check_room(n, 2 * (static_cast<std::uint64_t>(k) + 1), std::string(what) + " elements", 1);
    std::uint64_t ids[4];
    for (std::uint64_t i = 0; i < n; ++i, ++element_) {
      for (int q = 0; q < k; ++q) {
        const long long id = c_.integer("vertex index");
        if (id < 1)
          c_.error(std::string(what) + " " + std::to_string(i + 1) + " has vertex index " +
                   std::to_string(id) + " (indices start at 1)");
        ids[q] = static_cast<std::uint64_t>(id - 1);
      }
      c_.integer("element ref");
      if (k == 4 && what[0] == 't') {
        b_.add_tet(ids, element_);  // refused for a surface, with the builder's message
      } else {
        b_.add_polygon(ids, static_cast<std::size_t>(k), element_);
      }
    }
  }

  MeshBuilder& b_;
  Cursor& c_;
  bool have_dimension_ = false, have_vertices_ = false;
  std::uint64_t element_ = 0;  // running element number over all sections, for messages
};

}  // namespace

void read_medit(MeshBuilder& b) {
  const std::string file = read_file(b.path());
  Cursor c(file, b.path(), "Medit");
  MeditReader(b, c).read();
}

}  // namespace tptd::io::detail
