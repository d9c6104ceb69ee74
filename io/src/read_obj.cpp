// Wavefront OBJ: `v x y z [w | r g b]` and `f` with `v`, `v/vt`, `v/vt/vn`, `v//vn` references,
// 1-based or negative (relative) indices, polygons fanned by the builder, `\` line continuation.
// Every other statement (vt, vn, g, o, s, usemtl, mtllib, l, p, ...) is ignored.
#include <cmath>

#include "io_internal.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

bool is_int_or_empty(std::string_view s) {
  long long v;
  return s.empty() || parse_long(s, v);
}

// The vertex part of a face reference; false if the reference is malformed.
bool vertex_of(std::string_view ref, long long& out) {
  const auto slash = ref.find('/');
  if (!parse_long(ref.substr(0, slash), out) || out == 0) return false;
  if (slash == std::string_view::npos) return true;
  const std::string_view rest = ref.substr(slash + 1);
  const auto slash2 = rest.find('/');
  if (slash2 == std::string_view::npos) return is_int_or_empty(rest) && !rest.empty();
  return is_int_or_empty(rest.substr(0, slash2)) && !rest.substr(slash2 + 1).empty() &&
         is_int_or_empty(rest.substr(slash2 + 1));
}

}  // namespace

void read_obj(MeshBuilder& b) {
  const std::string file = read_file(b.path());
  const std::string& path = b.path();
  b.set_cell_word("face");
  std::size_t pos = 0, line_number = 0, face = 0;
  std::string joined;  // a statement continued over lines with '\'
  std::vector<std::uint64_t> ids;
  while (pos < file.size()) {
    std::size_t nl = file.find('\n', pos);
    if (nl == std::string::npos) nl = file.size();
    std::string_view line = trim(std::string_view(file).substr(pos, nl - pos));
    pos = nl + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\\') {
      joined.append(line.substr(0, line.size() - 1)).push_back(' ');
      continue;
    }
    if (!joined.empty()) {
      joined.append(line);
      line = joined;
    }
    const auto w = split_ws(line);
    const std::string where = " on line " + std::to_string(line_number);
    if (!w.empty() && w[0] == "v") {
      if (w.size() != 4 && w.size() != 5 && w.size() != 7)
        fail(path, "OBJ vertex" + where + " has " + std::to_string(w.size() - 1) +
                       " numbers (x y z, x y z w or x y z r g b)");
      double p[3];
      for (int a = 0; a < 3; ++a)
        if (!parse_double(w[a + 1], p[a])) fail(path, "malformed OBJ vertex" + where);
      for (std::size_t a = 4; a < w.size(); ++a) {
        double extra;
        if (!parse_double(w[a], extra)) fail(path, "malformed OBJ vertex" + where);
      }
      b.add_point(p[0], p[1], p[2]);
    } else if (!w.empty() && w[0] == "f") {
      ids.clear();
      for (std::size_t q = 1; q < w.size(); ++q) {
        long long id;
        if (!vertex_of(w[q], id)) fail(path, "malformed OBJ face reference " + quote(w[q]) + where);
        // negative: relative to the vertices defined so far (-1 is the last one)
        if (id < 0) id += static_cast<long long>(b.point_count()) + 1;
        if (id < 1) fail(path, "OBJ face" + where + " refers to a vertex before the first one");
        ids.push_back(static_cast<std::uint64_t>(id - 1));
      }
      if (ids.size() < 3)
        fail(path,
             "OBJ face" + where + " has " + std::to_string(ids.size()) + " vertices (at least 3)");
      b.add_polygon(ids.data(), ids.size(), face++);
    }
    joined.clear();
  }
}

}  // namespace tptd::io::detail
