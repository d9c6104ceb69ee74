// Mesh readers: .vtu tetrahedral meshes, .ply and .obj triangle surfaces.
#include "tptd/io/read_mesh.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "io_internal.h"
#include "vtk_xml.h"

namespace tptd::io {

using detail::fail;
using detail::quote;

namespace {

std::size_t piece_count(const detail::Tag& piece, const char* key, const std::string& path) {
  const std::string* v = piece.attr(key);
  std::size_t n;
  if (!v || !detail::parse_size(*v, n)) fail(path, std::string("VTK Piece has no valid ") + key);
  return n;
}

TetMesh read_vtu(const std::string& path) {
  const detail::VtkXml x = detail::scan_vtk_xml(path, "UnstructuredGrid");
  if (x.pieces.size() != 1)
    fail(path, "VTK UnstructuredGrid with " + std::to_string(x.pieces.size()) + " pieces is not supported (only 1)");
  const std::size_t np = piece_count(x.pieces[0], "NumberOfPoints", path);
  const std::size_t nc = piece_count(x.pieces[0], "NumberOfCells", path);
  if (np > std::numeric_limits<std::uint32_t>::max()) fail(path, "more than 2^32-1 points");
  const detail::VtkArray* points = nullptr;
  for (const auto& a : x.arrays)
    if (a.section == "Points") {
      points = &a;
      break;
    }
  if (!points) fail(path, "VTK UnstructuredGrid has no Points array");
  const detail::VtkArray* conn = x.find("Cells", "connectivity");
  const detail::VtkArray* offsets = x.find("Cells", "offsets");
  const detail::VtkArray* types = x.find("Cells", "types");
  if (!conn || !offsets || !types) fail(path, "VTK UnstructuredGrid lacks connectivity, offsets or types");

  TetMesh m;
  const std::size_t n3 = detail::checked_bytes(np, 3, path), n4 = detail::checked_bytes(nc, 4, path);
  const auto p = detail::decode_vtk_array(x, *points, n3, 3, "Points");
  m.points.resize(np);
  for (std::size_t i = 0; i < np; ++i) m.points[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
  const auto t = detail::decode_vtk_array(x, *types, nc, 1, "types");
  for (std::size_t c = 0; c < nc; ++c)
    if (t[c] != 10) fail(path, "cell " + std::to_string(c) + " has VTK type " + std::to_string(t[c]) + ", not a tetrahedron (10)");
  // VTK file version >= 2 writes nc+1 offsets starting at 0; older versions nc end offsets.
  const bool leading_zero = !x.version.empty() && x.version[0] >= '2' && x.version[0] <= '9' && x.version[1] == '.';
  const auto o = detail::decode_vtk_array(x, *offsets, nc + (leading_zero ? 1 : 0), 1, "offsets");
  for (std::size_t c = 0; c < nc; ++c)
    if (o[c + (leading_zero ? 1 : 0)] != 4.0 * static_cast<double>(c + 1))
      fail(path, "cell " + std::to_string(c) + " does not have 4 points (offsets)");
  const auto v = detail::decode_vtk_array(x, *conn, n4, 1, "connectivity");
  m.tets.resize(nc);
  for (std::size_t c = 0; c < nc; ++c)
    for (int q = 0; q < 4; ++q) {
      const double id = v[4 * c + q];
      if (id < 0 || id >= static_cast<double>(np) || id != std::floor(id))
        fail(path, "cell " + std::to_string(c) + " refers to point " + std::to_string(id) + " of " + std::to_string(np));
      m.tets[c][q] = static_cast<std::uint32_t>(id);
    }
  const detail::VtkArray* values = x.find("PointData", "value");
  if (!values && !x.point_scalars.empty()) values = x.find("PointData", x.point_scalars);
  if (values) m.point_values = detail::decode_vtk_array(x, *values, np, 1, "point data");
  if (const detail::VtkArray* cases = x.find("CellData", "case")) {
    const auto cv = detail::decode_vtk_array(x, *cases, nc, 1, "case");
    m.tet_case.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      if (cv[c] < 0 || cv[c] > 255 || cv[c] != std::floor(cv[c]))
        fail(path, "case of cell " + std::to_string(c) + " is not in 0..255");
      m.tet_case[c] = static_cast<std::uint8_t>(cv[c]);
    }
  }
  return m;
}

// ---- PLY ----

struct PlyProperty {
  std::string name;
  SampleType type{};
  bool is_list = false;
  SampleType count_type{};
};

bool ply_type(std::string_view t, SampleType& out) {
  static const std::pair<const char*, SampleType> kTypes[] = {
      {"char", SampleType::int8},     {"int8", SampleType::int8},     {"uchar", SampleType::uint8},
      {"uint8", SampleType::uint8},   {"short", SampleType::int16},   {"int16", SampleType::int16},
      {"ushort", SampleType::uint16}, {"uint16", SampleType::uint16}, {"int", SampleType::int32},
      {"int32", SampleType::int32},   {"uint", SampleType::uint32},   {"uint32", SampleType::uint32},
      {"float", SampleType::float32}, {"float32", SampleType::float32}, {"double", SampleType::float64},
      {"float64", SampleType::float64}};
  for (const auto& [name, type] : kTypes)
    if (t == name) {
      out = type;
      return true;
    }
  return false;
}

// Values one at a time from binary little-endian bytes or ascii tokens.
class PlyValues {
 public:
  PlyValues(const std::string& data, std::size_t pos, bool ascii, const std::string& path)
      : data_(data), pos_(pos), ascii_(ascii), path_(path) {}
  double next(SampleType t) {
    if (ascii_) {
      while (pos_ < data_.size() && detail::is_space(data_[pos_])) ++pos_;
      std::size_t end = pos_;
      while (end < data_.size() && !detail::is_space(data_[end])) ++end;
      if (end == pos_) fail(path_, "truncated PLY data");
      double v;
      if (!detail::parse_double(std::string_view(data_).substr(pos_, end - pos_), v))
        fail(path_, "malformed PLY value " + quote(std::string_view(data_).substr(pos_, end - pos_)));
      pos_ = end;
      if (!std::isfinite(v)) fail(path_, "PLY value is not finite");
      return v;
    }
    const std::size_t size = sample_type_size(t);
    if (size > data_.size() - pos_) fail(path_, "truncated PLY data");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, size);
    pos_ += size;
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + size);
    double v = 0;
    switch (t) {
      case SampleType::uint8: v = b[0]; break;
      case SampleType::int8: v = static_cast<std::int8_t>(b[0]); break;
      case SampleType::int16: v = get<std::int16_t>(b); break;
      case SampleType::uint16: v = get<std::uint16_t>(b); break;
      case SampleType::int32: v = get<std::int32_t>(b); break;
      case SampleType::uint32: v = get<std::uint32_t>(b); break;
      case SampleType::float32: v = get<float>(b); break;
      case SampleType::float64: v = get<double>(b); break;
    }
    if (!std::isfinite(v)) fail(path_, "PLY value is not finite");
    return v;
  }
  std::size_t remaining() const { return data_.size() - pos_; }

 private:
  template <typename T>
  static T get(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  const std::string& data_;
  std::size_t pos_;
  bool ascii_;
  const std::string& path_;
};

TriMesh read_ply(const std::string& path) {
  const std::string file = detail::read_file(path);
  if (file.compare(0, 4, "ply\n") != 0 && file.compare(0, 5, "ply\r\n") != 0) fail(path, "not a PLY file (no 'ply' magic)");
  const auto end = file.find("end_header");
  if (end == std::string::npos) fail(path, "PLY header has no end_header");
  auto data_start = file.find('\n', end);
  if (data_start == std::string::npos) fail(path, "truncated PLY file after end_header");
  ++data_start;
  struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> props;
  };
  std::vector<Element> elements;
  bool ascii = false, have_format = false;
  std::size_t pos = file.find('\n') + 1;
  while (pos < end) {
    std::size_t nl = file.find('\n', pos);
    const auto line = detail::trim(std::string_view(file).substr(pos, nl - pos));
    pos = nl + 1;
    const auto w = detail::split_ws(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() < 2) fail(path, "malformed PLY format line");
      if (w[1] == "ascii") ascii = true;
      else if (w[1] != "binary_little_endian") fail(path, "unsupported PLY format " + quote(w[1]));
      have_format = true;
    } else if (w[0] == "element") {
      Element e;
      if (w.size() != 3 || !detail::parse_size(w[2], e.count)) fail(path, "malformed PLY element line " + quote(line));
      e.name = std::string(w[1]);
      elements.push_back(std::move(e));
    } else if (w[0] == "property") {
      if (elements.empty()) fail(path, "PLY property before any element");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p.is_list = true;
        if (!ply_type(w[2], p.count_type) || !ply_type(w[3], p.type)) fail(path, "unsupported PLY list types in " + quote(line));
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        if (!ply_type(w[1], p.type)) fail(path, "unsupported PLY property type " + quote(w[1]));
        p.name = std::string(w[2]);
      } else {
        fail(path, "malformed PLY property line " + quote(line));
      }
      elements.back().props.push_back(p);
    } else {
      fail(path, "malformed PLY header line " + quote(line));
    }
  }
  if (!have_format) fail(path, "PLY header has no format line");
  TriMesh m;
  PlyValues values(file, data_start, ascii, path);
  for (const Element& e : elements) {
    const bool vertex = e.name == "vertex", face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, iv = -1, ifaces = -1;
    for (std::size_t k = 0; k < e.props.size(); ++k) {
      const auto& n = e.props[k].name;
      if (n == "x") ix = static_cast<int>(k);
      if (n == "y") iy = static_cast<int>(k);
      if (n == "z") iz = static_cast<int>(k);
      if (n == "value") iv = static_cast<int>(k);
      if (e.props[k].is_list && (n == "vertex_indices" || n == "vertex_index")) ifaces = static_cast<int>(k);
    }
    if (vertex && (ix < 0 || iy < 0 || iz < 0)) fail(path, "PLY vertex element lacks x, y or z");
    if (face && ifaces < 0) fail(path, "PLY face element lacks vertex_indices");
    // each item needs at least one byte (binary) or two characters (ascii)
    if (e.count > values.remaining()) fail(path, "truncated PLY data: element " + quote(e.name));
    if (vertex) {
      m.points.resize(e.count);
      if (iv >= 0) m.point_values.resize(e.count);
    }
    if (face) m.triangles.resize(e.count);
    for (std::size_t i = 0; i < e.count; ++i)
      for (std::size_t k = 0; k < e.props.size(); ++k) {
        const PlyProperty& p = e.props[k];
        if (!p.is_list) {
          const double v = values.next(p.type);
          if (vertex) {
            if (static_cast<int>(k) == ix) m.points[i][0] = v;
            if (static_cast<int>(k) == iy) m.points[i][1] = v;
            if (static_cast<int>(k) == iz) m.points[i][2] = v;
            if (static_cast<int>(k) == iv) m.point_values[i] = v;
          }
          continue;
        }
        const double count = values.next(p.count_type);
        if (count < 0 || count > 1e6) fail(path, "bad PLY list length");
        if (face && static_cast<int>(k) == ifaces && count != 3)
          fail(path, "PLY face " + std::to_string(i) + " has " + std::to_string(static_cast<long>(count)) + " vertices (only triangles)");
        for (long q = 0; q < static_cast<long>(count); ++q) {
          const double v = values.next(p.type);
          if (face && static_cast<int>(k) == ifaces) {
            if (v < 0 || v > std::numeric_limits<std::uint32_t>::max()) fail(path, "bad PLY vertex index");
            m.triangles[i][q] = static_cast<std::uint32_t>(v);
          }
        }
      }
  }
  for (std::size_t f = 0; f < m.triangles.size(); ++f)
    for (std::uint32_t v : m.triangles[f])
      if (v >= m.points.size()) fail(path, "PLY face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " + std::to_string(m.points.size()));
  return m;
}

// ---- OBJ ----

TriMesh read_obj(const std::string& path) {
  const std::string file = detail::read_file(path);
  TriMesh m;
  std::size_t pos = 0, line_number = 0;
  std::vector<long long> faces;
  while (pos < file.size()) {
    std::size_t nl = file.find('\n', pos);
    if (nl == std::string::npos) nl = file.size();
    const auto line = detail::trim(std::string_view(file).substr(pos, nl - pos));
    pos = nl + 1;
    ++line_number;
    const auto w = detail::split_ws(line);
    if (w.empty() || w[0][0] == '#') continue;
    if (w[0] == "v") {
      if (w.size() < 4 || w.size() > 5) fail(path, "malformed OBJ vertex on line " + std::to_string(line_number));
      Point3 p;
      for (int a = 0; a < 3; ++a)
        if (!detail::parse_double(w[a + 1], p[a]) || !std::isfinite(p[a]))
          fail(path, "malformed OBJ vertex on line " + std::to_string(line_number));
      m.points.push_back(p);
    } else if (w[0] == "f") {
      if (w.size() != 4) fail(path, "OBJ face on line " + std::to_string(line_number) + " is not a triangle");
      for (int q = 1; q <= 3; ++q) {
        long long id;
        const auto token = w[q].substr(0, w[q].find('/'));
        if (!detail::parse_long(token, id) || id == 0) fail(path, "malformed OBJ face on line " + std::to_string(line_number));
        if (id < 0) id += static_cast<long long>(m.points.size()) + 1;  // relative index
        faces.push_back(id);
      }
    }  // vn, vt, g, o, s, usemtl, mtllib, l, ...: ignored
  }
  m.triangles.resize(faces.size() / 3);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (faces[i] < 1 || faces[i] > static_cast<long long>(m.points.size()))
      fail(path, "OBJ face refers to vertex " + std::to_string(faces[i]) + " of " + std::to_string(m.points.size()));
    m.triangles[i / 3][i % 3] = static_cast<std::uint32_t>(faces[i] - 1);
  }
  return m;
}

}  // namespace

TetMesh read_tet_mesh(const std::string& path) {
  if (detail::ends_with_ci(path, ".vtu")) return read_vtu(path);
  fail(path, "unknown tetrahedral mesh format for reading (only .vtu)");
}

TriMesh read_tri_mesh(const std::string& path) {
  if (detail::ends_with_ci(path, ".ply")) return read_ply(path);
  if (detail::ends_with_ci(path, ".obj")) return read_obj(path);
  fail(path, "unknown surface format for reading (expected .ply or .obj)");
}

}  // namespace tptd::io
