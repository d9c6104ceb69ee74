// STL, binary (80-byte header, uint32 count, 50 bytes per facet: normal, 3 float32 corners,
// uint16 attribute) or ascii (`solid` ... `facet normal` / `outer loop` / `vertex x y z` ...
// `endloop` / `endfacet` ... `endsolid`, several solids allowed). Each facet brings its own three
// points (STL shares none; the points are not merged here). Normals and attributes are ignored.
#include "io_internal.h"
#include "mesh_cursor.h"
#include "mesh_formats.h"
#include "xml_scan.h"

namespace tptd::io::detail {

namespace {

void read_binary_stl(Cursor& c, MeshBuilder& b) {
  c.bytes(80, "the binary STL header");
  const std::uint64_t n = c.binary<std::uint32_t>(false, "the facet count");
  c.check_room(n, 50, "facets");
  if (c.remaining() != n * 50)
    c.error("binary file has " + std::to_string(c.remaining() - n * 50) + " bytes after its " +
            std::to_string(n) + " facets");
  b.reserve_points(3 * n);
  for (std::uint64_t f = 0; f < n; ++f) {
    c.bytes(12, "facet normal");
    std::uint64_t ids[3];
    for (auto& id : ids) {
      const double x = c.binary<float>(false, "vertex"), y = c.binary<float>(false, "vertex"),
                   z = c.binary<float>(false, "vertex");
      id = b.add_point(x, y, z);
    }
    c.bytes(2, "facet attribute");
    b.add_polygon(ids, 3, f);
  }
}

void expect(Cursor& c, std::string_view word) {
  const std::string_view t = c.token();
  if (t.empty()) c.truncated("expected '" + std::string(word) + "'");
  if (lower(t) != word) c.error("expected '" + std::string(word) + "', found " + quote(t));
}

void read_ascii_stl(Cursor& c, MeshBuilder& b) {
  std::uint64_t facet = 0;
  std::vector<std::uint64_t> ids;
  std::string_view t = c.token();
  while (!t.empty()) {
    if (lower(t) != "solid") c.error("expected 'solid', found " + quote(t));
    c.line();  // the solid's name
    for (;;) {
      t = c.token();
      if (t.empty()) c.truncated("solid has no 'endsolid'");
      const std::string word = lower(t);
      if (word == "endsolid") {
        c.line();
        break;
      }
      if (word != "facet") c.error("expected 'facet' or 'endsolid', found " + quote(t));
      expect(c, "normal");
      for (int a = 0; a < 3; ++a) c.real("facet normal");
      expect(c, "outer");
      expect(c, "loop");
      ids.clear();
      for (;;) {
        const std::string_view v = c.token();
        if (v.empty()) c.truncated("facet " + std::to_string(facet) + " has no 'endloop'");
        if (lower(v) == "endloop") break;
        if (lower(v) != "vertex") c.error("expected 'vertex' or 'endloop', found " + quote(v));
        const double x = c.real("vertex"), y = c.real("vertex"), z = c.real("vertex");
        ids.push_back(b.add_point(x, y, z));
      }
      expect(c, "endfacet");
      b.add_polygon(ids.data(), ids.size(), facet++);
    }
    t = c.token();
  }
}

}  // namespace

void read_stl(MeshBuilder& b) {
  const std::string file = read_file(b.path());
  Cursor c(file, b.path(), "STL");
  b.set_cell_word("facet");
  b.points_complete();  // every facet refers to its own, already added points
  // A binary file may also start with "solid": a size of exactly 84 + 50 * count decides.
  bool binary = false;
  if (file.size() >= 84) {
    std::uint32_t n = 0;
    for (int i = 0; i < 4; ++i)
      n |= std::uint32_t{static_cast<unsigned char>(file[80 + i])} << (8 * i);
    binary = file.size() == 84 + 50 * std::uint64_t{n};
  }
  if (!binary) {
    std::size_t i = 0;
    while (i < file.size() && is_space(file[i])) ++i;
    binary = lower(std::string_view(file).substr(i, 5)) != "solid";
  }
  if (binary)
    read_binary_stl(c, b);
  else
    read_ascii_stl(c, b);
}

}  // namespace tptd::io::detail
