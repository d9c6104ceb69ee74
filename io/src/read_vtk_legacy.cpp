// VTK legacy files (.vtk), ASCII or BINARY (big endian), DATASET POLYDATA or UNSTRUCTURED_GRID,
// in both cell layouts: "n size" with a count before each cell's ids (file versions < 5) and
// OFFSETS / CONNECTIVITY arrays (version 5.x, what VTK 9 writes). Point values from POINT_DATA:
// the array named "value" (SCALARS or a FIELD array), else the first SCALARS. Attribute sections
// are read past by their sizes; reading stops at the first one this reader does not know (the
// geometry is complete by then).
#include <cmath>
#include <optional>

#include "io_internal.h"
#include "mesh_cursor.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

struct ValueType {
  std::size_t size = 0;  // bytes in binary files
  bool is_float = false, is_signed = false;
};

std::optional<ValueType> value_type(std::string_view name) {
  const std::string t = lower(name);
  if (t == "unsigned_char") return ValueType{1, false, false};
  if (t == "char") return ValueType{1, false, true};
  if (t == "unsigned_short") return ValueType{2, false, false};
  if (t == "short") return ValueType{2, false, true};
  if (t == "unsigned_int") return ValueType{4, false, false};
  if (t == "int") return ValueType{4, false, true};
  // long is 8 bytes where VTK runs on LP64 systems (Linux, macOS), as its binary writer does there
  if (t == "unsigned_long" || t == "vtktypeuint64") return ValueType{8, false, false};
  if (t == "long" || t == "vtktypeint64" || t == "vtkidtype") return ValueType{8, false, true};
  if (t == "float") return ValueType{4, true, true};
  if (t == "double") return ValueType{8, true, true};
  return std::nullopt;
}

class LegacyReader {
 public:
  LegacyReader(Cursor& c, bool binary) : c_(c), binary_(binary) {}

  ValueType type(std::string_view name) {
    const auto t = value_type(name);
    if (!t) c_.error("data type " + quote(name) + " is not supported");
    return *t;
  }

  // Moves to the first byte of binary data (past the end of the keyword's line).
  void start_data() {
    if (binary_) c_.line();
  }

  // `count` values of type t, each given to sink(double). Integers of 64 bits beyond 2^53 are
  // an error (not exact as doubles).
  template <typename Sink>
  void values(const ValueType& t, std::uint64_t count, const std::string& what, Sink sink) {
    start_data();
    c_.check_room(count, binary_ ? t.size : 2, what, binary_ ? 0 : 1);
    for (std::uint64_t i = 0; i < count; ++i)
      sink(binary_ ? next_binary(t, what) : c_.real(what.c_str()));
  }

  void skip(const ValueType& t, std::uint64_t count, const std::string& what) {
    if (!binary_) {
      values(t, count, what, [](double) {});
      return;
    }
    start_data();
    std::uint64_t bytes;
    if (__builtin_mul_overflow(count, t.size, &bytes) || bytes > c_.remaining()) c_.truncated(what);
    c_.seek(c_.pos() + bytes);
  }

  // Integer array (cell counts, ids, offsets, types), each >= 0.
  std::vector<std::uint64_t> indices(const ValueType& t, std::uint64_t count,
                                     const std::string& what) {
    if (t.is_float) c_.error(what + " have a floating-point type");
    std::vector<std::uint64_t> out;
    start_data();
    c_.check_room(count, binary_ ? t.size : 2, what, binary_ ? 0 : 1);
    out.reserve(count);
    for (std::uint64_t i = 0; i < count; ++i) {
      const double v = binary_ ? next_binary(t, what) : c_.real(what.c_str());
      if (!(v >= 0) || v != std::floor(v) || v > 9007199254740992.0)
        c_.error("has a bad value " + std::to_string(v) + " in " + what);
      out.push_back(static_cast<std::uint64_t>(v));
    }
    return out;
  }

  Cursor& cursor() { return c_; }
  bool binary() const { return binary_; }

 private:
  double next_binary(const ValueType& t, const std::string& what) {
    const char* w = what.c_str();
    if (t.is_float) return t.size == 4 ? c_.binary<float>(true, w) : c_.binary<double>(true, w);
    switch (t.size) {
      case 1:
        return t.is_signed ? c_.binary<std::int8_t>(true, w) : c_.binary<std::uint8_t>(true, w);
      case 2:
        return t.is_signed ? c_.binary<std::int16_t>(true, w) : c_.binary<std::uint16_t>(true, w);
      case 4:
        return t.is_signed ? c_.binary<std::int32_t>(true, w) : c_.binary<std::uint32_t>(true, w);
      default:
        break;
    }
    if (t.is_signed) {
      const std::int64_t v = c_.binary<std::int64_t>(true, w);
      if (v > (std::int64_t{1} << 53) || v < -(std::int64_t{1} << 53))
        c_.error(what + " has a 64-bit value beyond 2^53");
      return static_cast<double>(v);
    }
    const std::uint64_t v = c_.binary<std::uint64_t>(true, w);
    if (v > (std::uint64_t{1} << 53)) c_.error(what + " has a 64-bit value beyond 2^53");
    return static_cast<double>(v);
  }

  Cursor& c_;
  bool binary_;
};

// One cell section ("POLYGONS n size" and the like) as (start, count) runs of ids.
struct CellList {
  std::vector<std::uint64_t> offsets;  // ncells + 1, offsets[0] = 0
  std::vector<std::uint64_t> ids;
};

CellList read_cells(LegacyReader& r, bool new_layout, const std::string& section) {
  Cursor& c = r.cursor();
  const std::uint64_t a = c.count("cell count"), b = c.count("cell list size");
  CellList cells;
  if (new_layout) {
    // a = number of offsets (cells + 1, or 0 for no cells), b = connectivity size
    for (const char* name : {"OFFSETS", "CONNECTIVITY"}) {
      const std::string_view key = c.expect_token(name);
      if (lower(key) != lower(name))
        c.error(section + " expects " + name + ", found " + quote(key));
      const ValueType t = r.type(c.expect_token("data type"));
      if (name[0] == 'O')
        cells.offsets = r.indices(t, a, section + " offsets");
      else
        cells.ids = r.indices(t, b, section + " connectivity");
    }
    if (cells.offsets.empty()) cells.offsets.push_back(0);
    if (cells.offsets[0] != 0 || cells.offsets.back() != b)
      c.error(section + " offsets do not span the connectivity");
    for (std::size_t i = 1; i < cells.offsets.size(); ++i)
      if (cells.offsets[i] < cells.offsets[i - 1]) c.error(section + " offsets decrease");
    return cells;
  }
  // a cells, b integers: for each cell its point count then its ids
  if (b < a)
    c.error(section + " list of " + std::to_string(b) + " numbers cannot hold " +
            std::to_string(a) + " cells");
  const std::vector<std::uint64_t> raw = r.indices(ValueType{4, false, true}, b, section);
  cells.offsets.reserve(a + 1);
  cells.offsets.push_back(0);
  cells.ids.reserve(b - a);
  std::size_t at = 0;
  for (std::uint64_t k = 0; k < a; ++k) {
    if (at >= raw.size() || raw[at] > raw.size() - at - 1)
      c.error(section + " cell " + std::to_string(k) + " runs past its list");
    cells.ids.insert(cells.ids.end(), raw.begin() + static_cast<long>(at) + 1,
                     raw.begin() + static_cast<long>(at + 1 + raw[at]));
    at += 1 + raw[at];
    cells.offsets.push_back(cells.ids.size());
  }
  if (at != raw.size())
    c.error(section + " list has " + std::to_string(raw.size() - at) + " numbers left over");
  return cells;
}

// Skips one attribute section whose keyword was just read; false if it is not known.
bool skip_attribute(LegacyReader& r, const std::string& key, std::uint64_t n,
                    std::optional<std::vector<double>>& values, bool point_data);

void read_field(LegacyReader& r, std::uint64_t n, std::optional<std::vector<double>>& values,
                bool point_data) {
  Cursor& c = r.cursor();
  c.expect_token("field name");
  const std::uint64_t arrays = c.count("number of field arrays");
  for (std::uint64_t k = 0; k < arrays; ++k) {
    const std::string name(c.expect_token("field array name"));
    if (name == "NULL_ARRAY") continue;
    const std::uint64_t comps = c.count("components"), tuples = c.count("tuples");
    const ValueType t = r.type(c.expect_token("data type"));
    std::uint64_t total;
    if (__builtin_mul_overflow(comps, tuples, &total))
      c.error("field array " + quote(name) + " is too large");
    if (point_data && name == "value" && comps == 1 && tuples == n) {
      std::vector<double> v;
      c.check_room(total, r.binary() ? t.size : 2, "field array 'value'", r.binary() ? 0 : 1);
      v.reserve(total);
      r.values(t, total, "field array 'value'", [&](double x) { v.push_back(x); });
      values = std::move(v);
    } else {
      r.skip(t, total, "field array " + quote(name));
    }
  }
}

bool skip_attribute(LegacyReader& r, const std::string& key, std::uint64_t n,
                    std::optional<std::vector<double>>& values, bool point_data) {
  Cursor& c = r.cursor();
  if (key == "field") {
    read_field(r, n, values, point_data);
    return true;
  }
  if (key == "metadata") {  // text lines up to an empty line
    c.line();
    while (!c.at_end() && !c.line().empty()) {
    }
    return true;
  }
  if (key == "lookup_table") {
    c.expect_token("lookup table name");
    const std::uint64_t size = c.count("lookup table size");
    std::uint64_t total;
    if (__builtin_mul_overflow(size, 4, &total)) c.error("lookup table is too large");
    r.skip(r.binary() ? ValueType{1, false, false} : ValueType{4, true, true}, total,
           "lookup table");
    return true;
  }
  if (key == "color_scalars") {
    c.expect_token("name");
    const std::uint64_t comps = c.count("components");
    std::uint64_t total;
    if (__builtin_mul_overflow(comps, n, &total)) c.error("color scalars are too large");
    r.skip(r.binary() ? ValueType{1, false, false} : ValueType{4, true, true}, total,
           "color scalars");
    return true;
  }
  std::uint64_t per = 0;
  if (key == "scalars") {
    const std::string name(c.expect_token("name"));
    const ValueType t = r.type(c.expect_token("data type"));
    const std::string_view next = c.expect_token("LOOKUP_TABLE");
    std::uint64_t comps = 1;
    if (lower(next) != "lookup_table") {
      std::size_t k;
      if (!parse_size(next, k) || k == 0)
        c.error("SCALARS has a bad component count " + quote(next));
      comps = k;
      if (lower(c.expect_token("LOOKUP_TABLE")) != "lookup_table")
        c.error("SCALARS lacks LOOKUP_TABLE");
    }
    c.expect_token("lookup table name");
    std::uint64_t total;
    if (__builtin_mul_overflow(comps, n, &total)) c.error("scalars are too large");
    if (point_data && comps == 1 && (name == "value" || !values)) {
      std::vector<double> v;
      c.check_room(total, r.binary() ? t.size : 2, "scalars " + quote(name), r.binary() ? 0 : 1);
      v.reserve(total);
      r.values(t, total, "scalars " + quote(name), [&](double x) { v.push_back(x); });
      if (name == "value" || !values) values = std::move(v);
    } else {
      r.skip(t, total, "scalars " + quote(name));
    }
    return true;
  }
  if (key == "vectors" || key == "normals")
    per = 3;
  else if (key == "tensors")
    per = 9;
  else if (key == "tensors6")
    per = 6;
  else if (key == "global_ids" || key == "pedigree_ids")
    per = 1;
  if (key == "texture_coordinates") {
    c.expect_token("name");
    per = c.count("dimension");
    const ValueType t = r.type(c.expect_token("data type"));
    std::uint64_t total;
    if (__builtin_mul_overflow(per, n, &total)) c.error("texture coordinates are too large");
    r.skip(t, total, "texture coordinates");
    return true;
  }
  if (per == 0) return false;
  c.expect_token("name");
  const ValueType t = r.type(c.expect_token("data type"));
  r.skip(t, per * n, key);
  return true;
}

}  // namespace

void read_vtk_legacy(MeshBuilder& b) {
  const std::string file = read_file(b.path());
  Cursor c(file, b.path(), "VTK");
  const std::string_view first = c.line();
  constexpr std::string_view kMagic = "# vtk DataFile Version";
  if (lower(first.substr(0, kMagic.size())) != lower(kMagic))
    c.error("magic missing: not a legacy VTK file");
  const std::string_view version = trim(first.substr(kMagic.size()));
  const bool new_layout = !version.empty() && version[0] >= '5' && version[0] <= '9';
  c.line();  // title
  const std::string format = lower(c.line());
  if (format != "ascii" && format != "binary")
    c.error("format " + quote(format) + " is neither ASCII nor BINARY");
  LegacyReader r(c, format == "binary");
  if (lower(c.expect_token("DATASET")) != "dataset") c.error("expects DATASET");
  const std::string dataset = lower(c.expect_token("dataset type"));
  if (dataset != "polydata" && dataset != "unstructured_grid")
    c.error("DATASET " + quote(dataset) + " is not supported (only POLYDATA, UNSTRUCTURED_GRID)");
  const bool poly = dataset == "polydata";

  std::uint64_t npoints = 0, cell_base = 0;
  bool have_points = false;
  std::optional<CellList> ug_cells;
  std::optional<std::vector<double>> values, cell_values;  // cell values are read past
  std::vector<std::uint64_t> ug_types;
  bool point_data = false;
  for (std::string_view tok = c.token(); !tok.empty(); tok = c.token()) {
    const std::string key = lower(tok);
    if (key == "points") {
      if (have_points) c.error("has two POINTS sections");
      npoints = c.count("point count");
      const ValueType t = r.type(c.expect_token("data type"));
      std::uint64_t coords;
      if (__builtin_mul_overflow(npoints, 3, &coords)) c.error("point count is too large");
      c.check_room(coords, r.binary() ? t.size : 2, "points", r.binary() ? 0 : 1);
      b.reserve_points(npoints);
      double p[3];
      int k = 0;
      r.values(t, coords, "points", [&](double v) {
        p[k++] = v;
        if (k == 3) b.add_point(p[0], p[1], p[2]), k = 0;
      });
      b.points_complete();
      have_points = true;
    } else if (poly && (key == "vertices" || key == "lines" || key == "polygons" ||
                        key == "triangle_strips")) {
      if (!have_points) c.error(key + " before POINTS");
      const CellList cells = read_cells(r, new_layout, std::string(tok));
      const std::size_t ncells = cells.offsets.size() - 1;
      if (key == "polygons" || key == "triangle_strips")
        for (std::size_t k = 0; k < ncells; ++k) {
          const std::uint64_t* ids = cells.ids.data() + cells.offsets[k];
          const std::size_t n = cells.offsets[k + 1] - cells.offsets[k];
          add_vtk_cell(b, key == "polygons" ? 7 : 6, ids, n, cell_base + k);
        }
      cell_base += ncells;
    } else if (!poly && key == "cells") {
      if (!have_points) c.error("CELLS before POINTS");
      ug_cells = read_cells(r, new_layout, "CELLS");
    } else if (!poly && key == "cell_types") {
      const std::uint64_t n = c.count("cell type count");
      ug_types = r.indices(ValueType{4, false, true}, n, "CELL_TYPES");
    } else if (key == "point_data" || key == "cell_data") {
      const std::uint64_t n = c.count("attribute count");
      point_data = key == "point_data";
      if (point_data && n != npoints)
        c.error("POINT_DATA has " + std::to_string(n) + " values for " + std::to_string(npoints) +
                " points");
      // attribute sections until the next POINT_DATA / CELL_DATA
      for (;;) {
        const std::size_t at = c.pos();
        const std::string_view t = c.token();
        if (t.empty()) break;
        const std::string k = lower(t);
        if (k == "point_data" || k == "cell_data") {
          c.seek(at);
          break;
        }
        if (!skip_attribute(r, k, n, point_data ? values : cell_values, point_data)) {
          c.seek(c.data().size());  // unknown attribute: stop reading, the geometry is complete
          break;
        }
      }
    } else if (key == "field") {
      std::optional<std::vector<double>> ignored;
      read_field(r, 0, ignored, false);
    } else if (key == "metadata") {
      std::optional<std::vector<double>> ignored;
      skip_attribute(r, key, 0, ignored, false);
    } else {
      c.error("section " + quote(tok) + " is not supported in " + std::string(dataset));
    }
  }
  if (!have_points) c.error("has no POINTS");
  if (!poly) {
    if (!ug_cells) c.error("UNSTRUCTURED_GRID has no CELLS");
    const std::size_t ncells = ug_cells->offsets.size() - 1;
    if (ug_types.size() != ncells)
      c.error("has " + std::to_string(ug_types.size()) + " CELL_TYPES for " +
              std::to_string(ncells) + " cells");
    for (std::size_t k = 0; k < ncells; ++k)
      add_vtk_cell(b, static_cast<long long>(ug_types[k]),
                   ug_cells->ids.data() + ug_cells->offsets[k],
                   ug_cells->offsets[k + 1] - ug_cells->offsets[k], k);
  }
  if (values) b.set_point_values(std::move(*values));
}

}  // namespace tptd::io::detail
