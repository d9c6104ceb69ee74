// PLY (ascii, binary_little_endian, binary_big_endian): vertex x y z [value] of any scalar type,
// faces as lists of any integer type (polygons fanned by the builder); every other property and
// element is read past and ignored.
#include <cmath>
#include <limits>
#include <optional>

#include "io_internal.h"
#include "mesh_cursor.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> ply_type(std::string_view t) {
  static const std::pair<const char*, PlyType> kTypes[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& [name, type] : kTypes)
    if (t == name) return type;
  return std::nullopt;
}

std::size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 8;
}

bool is_integer(PlyType t) {
  return t != PlyType::float32 && t != PlyType::float64;
}

struct Property {
  std::string name;
  PlyType type{};
  bool is_list = false;
  PlyType count_type{};
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> props;
};

enum class Encoding { ascii, little, big };

// One value of `type`, as a double (every PLY type converts exactly).
class PlyReader {
 public:
  PlyReader(Cursor& c, Encoding e) : c_(c), e_(e) {}
  double next(PlyType t) {
    if (e_ == Encoding::ascii) return c_.real("PLY value");
    const bool big = e_ == Encoding::big;
    switch (t) {
      case PlyType::int8:
        return c_.binary<std::int8_t>(big, "PLY value");
      case PlyType::uint8:
        return c_.binary<std::uint8_t>(big, "PLY value");
      case PlyType::int16:
        return c_.binary<std::int16_t>(big, "PLY value");
      case PlyType::uint16:
        return c_.binary<std::uint16_t>(big, "PLY value");
      case PlyType::int32:
        return c_.binary<std::int32_t>(big, "PLY value");
      case PlyType::uint32:
        return c_.binary<std::uint32_t>(big, "PLY value");
      case PlyType::float32:
        return c_.binary<float>(big, "PLY value");
      case PlyType::float64:
        return c_.binary<double>(big, "PLY value");
    }
    return 0;
  }
  // A list length or vertex index: an integer in [0, 2^53].
  std::uint64_t next_index(PlyType t, const char* what) {
    const double v = next(t);
    if (!(v >= 0) || v != std::floor(v) || v > 9007199254740992.0)
      c_.error(std::string("has a bad ") + what + " " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }
  // The least number of bytes one value can take: its size, or 2 characters in ascii (a digit
  // and a separator; the last value of the file may lack the separator, hence the slack below).
  std::uint64_t min_bytes(PlyType t) const { return e_ == Encoding::ascii ? 2 : type_size(t); }
  std::uint64_t slack() const { return e_ == Encoding::ascii ? 1 : 0; }
  Cursor& cursor() { return c_; }

 private:
  Cursor& c_;
  Encoding e_;
};

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  std::size_t data_start = 0;
};

Header parse_header(Cursor& c) {
  const std::string_view magic = c.line();
  if (magic != "ply") c.error("magic missing: not a PLY file");
  Header h;
  bool have_format = false;
  for (;;) {
    if (c.at_end()) c.truncated("the header has no end_header line");
    const std::string_view line = c.line();
    const auto w = split_ws(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3) c.error("format line is malformed: " + quote(line));
      if (w[1] == "ascii")
        h.encoding = Encoding::ascii;
      else if (w[1] == "binary_little_endian")
        h.encoding = Encoding::little;
      else if (w[1] == "binary_big_endian")
        h.encoding = Encoding::big;
      else
        c.error("format " + quote(w[1]) + " is not supported");
      have_format = true;
    } else if (w[0] == "element") {
      Element e;
      std::size_t n;
      if (w.size() != 3 || !parse_size(w[2], n))
        c.error("element line is malformed: " + quote(line));
      e.count = n;
      e.name = std::string(w[1]);
      h.elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (h.elements.empty()) c.error("property comes before any element");
      Property p;
      std::optional<PlyType> t, ct;
      if (w.size() == 5 && w[1] == "list") {
        p.is_list = true;
        ct = ply_type(w[2]);
        t = ply_type(w[3]);
        if (!ct || !t || !is_integer(*ct)) c.error("list types are not supported: " + quote(line));
        p.count_type = *ct;
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        t = ply_type(w[1]);
        if (!t) c.error("property type " + quote(w[1]) + " is not supported");
        p.name = std::string(w[2]);
      } else {
        c.error("property line is malformed: " + quote(line));
      }
      p.type = *t;
      h.elements.back().props.push_back(p);
    } else {
      c.error("header line is malformed: " + quote(line));
    }
  }
  if (!have_format) c.error("header has no format line");
  h.data_start = c.pos();
  return h;
}

void read_element(PlyReader& r, const Element& e, MeshBuilder& b) {
  Cursor& c = r.cursor();
  const bool vertex = e.name == "vertex", face = e.name == "face";
  int ix = -1, iy = -1, iz = -1, iv = -1, ifaces = -1;
  std::uint64_t min_item = 0;
  for (std::size_t k = 0; k < e.props.size(); ++k) {
    const Property& p = e.props[k];
    const int kk = static_cast<int>(k);
    if (!p.is_list) {
      if (p.name == "x") ix = kk;
      if (p.name == "y") iy = kk;
      if (p.name == "z") iz = kk;
      if (p.name == "value") iv = kk;
    } else if (p.name == "vertex_indices" || p.name == "vertex_index") {
      ifaces = kk;
    }
    min_item += r.min_bytes(p.is_list ? p.count_type : p.type);
  }
  if (vertex && (ix < 0 || iy < 0 || iz < 0)) c.error("vertex element lacks x, y or z");
  if (face && ifaces < 0) c.error("face element lacks a vertex_indices list");
  if (face && !is_integer(e.props[ifaces].type)) c.error("face vertex_indices are not integers");
  if (e.count > 0 && e.props.empty()) c.error("element " + quote(e.name) + " has no properties");
  c.check_room(e.count, min_item, "element " + quote(e.name), r.slack());
  std::vector<double> values;
  if (vertex) {
    b.reserve_points(e.count);
    if (iv >= 0) values.reserve(e.count);
  }
  std::vector<std::uint64_t> ids;
  for (std::uint64_t i = 0; i < e.count; ++i) {
    double xyz[3] = {0, 0, 0};
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const Property& p = e.props[k];
      const int kk = static_cast<int>(k);
      if (!p.is_list) {
        const double v = r.next(p.type);
        if (kk == ix) xyz[0] = v;
        if (kk == iy) xyz[1] = v;
        if (kk == iz) xyz[2] = v;
        if (kk == iv) {
          if (!std::isfinite(v))
            c.error("vertex " + std::to_string(i) + " has a value that is not finite");
          values.push_back(v);
        }
        continue;
      }
      const std::uint64_t n = r.next_index(p.count_type, "list length");
      if (!c.has_room(n, r.min_bytes(p.type), r.slack()))  // the message only when needed
        c.check_room(n, r.min_bytes(p.type), "list of " + e.name + " " + std::to_string(i),
                     r.slack());
      if (face && kk == ifaces) {
        ids.resize(n);
        for (std::uint64_t q = 0; q < n; ++q) ids[q] = r.next_index(p.type, "vertex index");
        b.add_polygon(ids.data(), n, i);
      } else {
        for (std::uint64_t q = 0; q < n; ++q) r.next(p.type);
      }
    }
    if (vertex) b.add_point(xyz[0], xyz[1], xyz[2]);
  }
  if (vertex) b.set_point_values(std::move(values));
}

}  // namespace

void read_ply(MeshBuilder& b) {
  const std::string file = read_file(b.path());
  Cursor c(file, b.path(), "PLY");
  const Header h = parse_header(c);
  std::size_t vertex_elements = 0;
  for (const Element& e : h.elements) vertex_elements += e.name == "vertex";
  if (vertex_elements != 1)
    c.error("file has " + std::to_string(vertex_elements) + " vertex elements (needs 1)");
  b.set_cell_word("face");
  // Faces may come before the vertices; indices are then checked when the mesh is finished.
  PlyReader r(c, h.encoding);
  for (const Element& e : h.elements) {
    read_element(r, e, b);
    if (e.name == "vertex") b.points_complete();
  }
}

}  // namespace tptd::io::detail
