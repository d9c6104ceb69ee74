#include "mesh_parsers.h"

#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <regex>
#include <sstream>

namespace tptd::io::test {

namespace {

template <typename T>
T get(const std::string& b, std::size_t at) {
  T v{};
  if (at + sizeof(T) > b.size()) {
    ADD_FAILURE() << "read past the end at " << at;
    return v;
  }
  std::memcpy(&v, b.data() + at, sizeof(T));
  return v;
}

// Reads section "$Name" ... "$EndName" as a token stream.
std::istringstream section(const std::string& text, const std::string& name) {
  const auto b = text.find("$" + name + "\n");
  const auto e = text.find("$End" + name + "\n");
  if (b == std::string::npos || e == std::string::npos) {
    ADD_FAILURE() << "no section " << name;
    return std::istringstream();
  }
  const auto start = b + name.size() + 2;
  return std::istringstream(text.substr(start, e - start));
}

void msh_data(const std::string& text, const char* name, std::size_t count,
              const std::function<void(std::size_t, double)>& set) {
  if (text.find(std::string("$") + name + "\n") == std::string::npos) return;
  auto s = section(text, name);
  int nstr, nreal, nint;
  std::string label;
  double time;
  s >> nstr >> label >> nreal >> time >> nint;
  EXPECT_EQ(nstr, 1);
  EXPECT_EQ(nint, 3);
  long step, comps;
  std::size_t n;
  s >> step >> comps >> n;
  EXPECT_EQ(comps, 1);
  EXPECT_EQ(n, count);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t tag;
    double v;
    s >> tag >> v;
    set(tag - 1, v);
  }
  EXPECT_TRUE(s) << name;
}

}  // namespace

TetMesh parse_vtu(const std::string& bytes) {
  TetMesh m;
  const auto app = bytes.find("<AppendedData encoding=\"raw\">");
  if (app == std::string::npos) {
    ADD_FAILURE() << "no raw appended data";
    return m;
  }
  const std::size_t base = bytes.find('_', app) + 1;
  const std::string xml = bytes.substr(0, app);
  EXPECT_NE(xml.find("header_type=\"UInt64\""), std::string::npos);
  std::smatch match;
  std::regex piece("NumberOfPoints=\"(\\d+)\" NumberOfCells=\"(\\d+)\"");
  if (!std::regex_search(xml, match, piece)) {
    ADD_FAILURE() << "no Piece";
    return m;
  }
  const std::size_t np = std::stoull(match[1]), nt = std::stoull(match[2]);
  std::regex array("<DataArray type=\"(\\w+)\" Name=\"(\\w+)\"[^>]*offset=\"(\\d+)\"");
  std::map<std::string, std::pair<std::string, std::size_t>> arrays;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), array); it != std::sregex_iterator();
       ++it)
    arrays[(*it)[2]] = {(*it)[1], base + std::stoull((*it)[3])};
  auto header = [&](const char* name, std::size_t expected) -> std::size_t {
    const auto at = arrays.at(name).second;
    EXPECT_EQ(get<std::uint64_t>(bytes, at), expected) << name;
    return at + 8;
  };
  {
    std::size_t at = header("Points", 24 * np);
    m.points.resize(np);
    for (auto& p : m.points)
      for (double& c : p) c = get<double>(bytes, at), at += 8;
  }
  if (arrays.count("value")) {
    EXPECT_EQ(arrays["value"].first, "Float64");
    std::size_t at = header("value", 8 * np);
    for (std::size_t i = 0; i < np; ++i) m.point_values.push_back(get<double>(bytes, at + 8 * i));
  }
  if (arrays.count("case")) {
    EXPECT_EQ(arrays["case"].first, "UInt8");
    std::size_t at = header("case", nt);
    for (std::size_t i = 0; i < nt; ++i) m.tet_case.push_back(get<std::uint8_t>(bytes, at + i));
  }
  const bool wide = arrays.at("connectivity").first == "Int64";
  const std::size_t isz = wide ? 8 : 4;
  EXPECT_EQ(arrays.at("offsets").first, arrays.at("connectivity").first);
  std::size_t at = header("connectivity", 4 * nt * isz);
  m.tets.resize(nt);
  for (auto& t : m.tets)
    for (auto& v : t) {
      v = wide ? static_cast<std::uint32_t>(get<std::int64_t>(bytes, at))
               : static_cast<std::uint32_t>(get<std::int32_t>(bytes, at));
      at += isz;
    }
  at = header("offsets", nt * isz);
  for (std::size_t c = 0; c < nt; ++c) {
    const long long off =
        wide ? get<std::int64_t>(bytes, at + 8 * c) : get<std::int32_t>(bytes, at + 4 * c);
    EXPECT_EQ(off, static_cast<long long>(4 * (c + 1)));
  }
  EXPECT_EQ(arrays.at("types").first, "UInt8");
  at = header("types", nt);
  for (std::size_t c = 0; c < nt; ++c) EXPECT_EQ(get<std::uint8_t>(bytes, at + c), 10);
  EXPECT_EQ(bytes.substr(at + nt), "\n  </AppendedData>\n</VTKFile>\n");
  return m;
}

TetMesh parse_msh41(const std::string& text) {
  TetMesh m;
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0), 0u);
  {
    auto s = section(text, "Nodes");
    std::size_t blocks, n, lo, hi;
    s >> blocks >> n >> lo >> hi;
    m.points.resize(n);
    for (std::size_t b = 0; b < blocks; ++b) {
      int dim, tag, param;
      std::size_t count;
      s >> dim >> tag >> param >> count;
      EXPECT_EQ(dim, 3);
      EXPECT_EQ(param, 0);
      std::vector<std::size_t> tags(count);
      for (auto& t : tags) s >> t;
      for (std::size_t t : tags)
        s >> m.points[t - 1][0] >> m.points[t - 1][1] >> m.points[t - 1][2];
    }
    EXPECT_TRUE(s);
  }
  {
    auto s = section(text, "Elements");
    std::size_t blocks, n, lo, hi;
    s >> blocks >> n >> lo >> hi;
    m.tets.resize(n);
    for (std::size_t b = 0; b < blocks; ++b) {
      int dim, tag, type;
      std::size_t count;
      s >> dim >> tag >> type >> count;
      EXPECT_EQ(type, 4);
      for (std::size_t e = 0; e < count; ++e) {
        std::size_t t;
        s >> t;
        for (auto& v : m.tets[t - 1]) s >> v, --v;
      }
    }
    EXPECT_TRUE(s);
  }
  msh_data(text, "NodeData", m.points.size(), [&](std::size_t i, double v) {
    m.point_values.resize(m.points.size());
    m.point_values[i] = v;
  });
  msh_data(text, "ElementData", m.tets.size(), [&](std::size_t i, double v) {
    m.tet_case.resize(m.tets.size());
    m.tet_case[i] = static_cast<std::uint8_t>(v);
  });
  return m;
}

TetMesh parse_msh22(const std::string& text) {
  TetMesh m;
  EXPECT_EQ(text.rfind("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", 0), 0u);
  {
    auto s = section(text, "Nodes");
    std::size_t n;
    s >> n;
    m.points.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t t;
      s >> t;
      s >> m.points[t - 1][0] >> m.points[t - 1][1] >> m.points[t - 1][2];
    }
    EXPECT_TRUE(s);
  }
  {
    auto s = section(text, "Elements");
    std::size_t n;
    s >> n;
    m.tets.resize(n);
    for (std::size_t e = 0; e < n; ++e) {
      std::size_t t;
      int type, ntags, phys, elem;
      s >> t >> type >> ntags >> phys >> elem;
      EXPECT_EQ(type, 4);
      EXPECT_EQ(ntags, 2);
      for (auto& v : m.tets[t - 1]) s >> v, --v;
    }
    EXPECT_TRUE(s);
  }
  msh_data(text, "NodeData", m.points.size(), [&](std::size_t i, double v) {
    m.point_values.resize(m.points.size());
    m.point_values[i] = v;
  });
  msh_data(text, "ElementData", m.tets.size(), [&](std::size_t i, double v) {
    m.tet_case.resize(m.tets.size());
    m.tet_case[i] = static_cast<std::uint8_t>(v);
  });
  return m;
}

TetMesh parse_medit(const std::string& text) {
  TetMesh m;
  std::istringstream s(text);
  std::string word;
  int version, dim;
  s >> word >> version;
  EXPECT_EQ(word, "MeshVersionFormatted");
  EXPECT_EQ(version, 2);
  s >> word >> dim;
  EXPECT_EQ(word, "Dimension");
  EXPECT_EQ(dim, 3);
  while (s >> word) {
    if (word == "End") break;
    if (word[0] == '#') {  // a comment to the end of the line (the pads of a padded file)
      std::getline(s, word);
      continue;
    }
    std::size_t n;
    s >> n;
    if (word == "Vertices") {
      m.points.resize(n);
      for (auto& p : m.points) {
        int ref;
        s >> p[0] >> p[1] >> p[2] >> ref;
      }
    } else if (word == "Tetrahedra") {
      m.tets.resize(n);
      m.tet_case.resize(n);
      for (std::size_t e = 0; e < n; ++e) {
        for (auto& v : m.tets[e]) s >> v, --v;
        int ref;
        s >> ref;
        m.tet_case[e] = static_cast<std::uint8_t>(ref);
      }
    } else {
      ADD_FAILURE() << "unexpected keyword " << word;
      break;
    }
  }
  EXPECT_EQ(word, "End");
  return m;
}

TriMesh parse_ply(const std::string& bytes) {
  TriMesh m;
  const auto end = bytes.find("end_header\n");
  if (end == std::string::npos) {
    ADD_FAILURE() << "no end_header";
    return m;
  }
  const std::string header = bytes.substr(0, end);
  EXPECT_EQ(header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  std::smatch match;
  std::regex vertex("element vertex (\\d+)\n"), face("element face (\\d+)\n");
  EXPECT_TRUE(std::regex_search(header, match, vertex));
  const std::size_t np = std::stoull(match[1]);
  EXPECT_TRUE(std::regex_search(header, match, face));
  const std::size_t nf = std::stoull(match[1]);
  const bool values = header.find("property double value\n") != std::string::npos;
  EXPECT_NE(header.find("property list uchar int vertex_indices\n"), std::string::npos);
  std::size_t at = end + 11;
  m.points.resize(np);
  for (auto& p : m.points) {
    for (double& c : p) c = get<double>(bytes, at), at += 8;
    if (values) m.point_values.push_back(get<double>(bytes, at)), at += 8;
  }
  m.triangles.resize(nf);
  for (auto& t : m.triangles) {
    EXPECT_EQ(get<std::uint8_t>(bytes, at), 3);
    ++at;
    for (auto& v : t) v = static_cast<std::uint32_t>(get<std::int32_t>(bytes, at)), at += 4;
  }
  EXPECT_EQ(at, bytes.size());
  return m;
}

TriMesh parse_obj(const std::string& text) {
  TriMesh m;
  std::istringstream s(text);
  std::string line;
  while (std::getline(s, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream l(line);
    std::string kind;
    l >> kind;
    if (kind == "v") {
      Point3 p;
      l >> p[0] >> p[1] >> p[2];
      m.points.push_back(p);
    } else if (kind == "f") {
      std::array<std::uint32_t, 3> t;
      for (auto& v : t) l >> v, --v;
      m.triangles.push_back(t);
    } else {
      ADD_FAILURE() << "unexpected OBJ line " << line;
    }
    EXPECT_TRUE(l || l.eof()) << line;
  }
  return m;
}

}  // namespace tptd::io::test
