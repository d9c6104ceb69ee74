// Gmsh MSH 2.2 (also 2.0, 2.1) and 4.1, ASCII and binary (either byte order, detected from the
// header's integer 1). Nodes by tag (any tags, in any order), elements by Gmsh type through the
// mesh builder; point values from a $NodeData view named "value" with one component covering
// every node, tet cases from an $ElementData view "case" covering every tet (what tptd writes).
// Every other section ($Entities, $PhysicalNames, $Periodic, ...) is skipped to its $End line.
#include <algorithm>
#include <cmath>
#include <limits>

#include "io_internal.h"
#include "mesh_cursor.h"
#include "mesh_formats.h"

namespace tptd::io::detail {

namespace {

// Nodes per element of each Gmsh element type (0: unknown) and the type's dimension.
struct GmshType {
  int nodes = 0, dim = 0;
};

GmshType gmsh_type(long long type) {
  static const GmshType kTypes[] = {{0, 0},  {2, 1},  {3, 2},  {4, 2},  {4, 3},  {8, 3},  {6, 3},
                                    {5, 3},  {3, 1},  {6, 2},  {9, 2},  {10, 3}, {27, 3}, {18, 3},
                                    {14, 3}, {1, 0},  {8, 2},  {20, 3}, {15, 3}, {13, 3}, {9, 2},
                                    {10, 2}, {12, 2}, {15, 2}, {15, 2}, {21, 2}, {4, 1},  {5, 1},
                                    {6, 1},  {20, 3}, {35, 3}, {56, 3}};
  if (type >= 1 && type < static_cast<long long>(std::size(kTypes))) return kTypes[type];
  if (type == 92) return {64, 3};
  if (type == 93) return {125, 3};
  return {};
}

// Numbers of the ASCII or binary form: sizes (size_t in 4.1 binary), ints, doubles.
class MshValues {
 public:
  explicit MshValues(Cursor& c) : c_(c) {}
  void configure(bool binary, bool big_endian, int size_bytes) {
    binary_ = binary;
    big_ = big_endian;
    size_bytes_ = size_bytes;
  }
  bool binary() const { return binary_; }
  std::uint64_t size(const char* what) {
    if (!binary_) return c_.count(what);
    if (size_bytes_ == 4) return c_.binary<std::uint32_t>(big_, what);
    return c_.binary<std::uint64_t>(big_, what);
  }
  long long int32(const char* what) {
    if (!binary_) return c_.integer(what);
    return c_.binary<std::int32_t>(big_, what);
  }
  double real(const char* what) { return binary_ ? c_.binary<double>(big_, what) : c_.real(what); }
  // Least bytes of one size / int / double.
  std::uint64_t size_bytes() const { return binary_ ? size_bytes_ : 2; }
  std::uint64_t int_bytes() const { return binary_ ? 4 : 2; }
  std::uint64_t real_bytes() const { return binary_ ? 8 : 2; }
  std::uint64_t slack() const { return binary_ ? 0 : 1; }

 private:
  Cursor& c_;
  bool binary_ = false, big_ = false;
  int size_bytes_ = 8;
};

// Tag -> index for nodes or tets: identity when the tags are 1..n in order, else a sorted table.
class TagMap {
 public:
  void add(std::uint64_t tag) {
    dense_ = dense_ && tag == tags_.size() + 1;
    tags_.push_back(tag);
  }
  std::size_t size() const { return tags_.size(); }
  // Sorts; false on a duplicate tag.
  bool seal() {
    if (dense_) return true;
    sorted_.resize(tags_.size());
    for (std::size_t i = 0; i < tags_.size(); ++i) sorted_[i] = {tags_[i], i};
    std::sort(sorted_.begin(), sorted_.end());
    for (std::size_t i = 1; i < sorted_.size(); ++i)
      if (sorted_[i].first == sorted_[i - 1].first) return false;
    return true;
  }
  // The index of `tag`, or SIZE_MAX.
  std::size_t find(std::uint64_t tag) const {
    if (dense_)
      return tag >= 1 && tag <= tags_.size() ? static_cast<std::size_t>(tag - 1) : SIZE_MAX;
    const auto it =
        std::lower_bound(sorted_.begin(), sorted_.end(), std::pair{tag, std::size_t{0}});
    return it != sorted_.end() && it->first == tag ? it->second : SIZE_MAX;
  }

 private:
  bool dense_ = true;
  std::vector<std::uint64_t> tags_;
  std::vector<std::pair<std::uint64_t, std::size_t>> sorted_;
};

class MshReader {
 public:
  MshReader(MeshBuilder& b, Cursor& c) : b_(b), c_(c) {}

  void read() {
    b_.set_cell_word("element");
    read_format();
    for (std::string_view t = c_.token(); !t.empty(); t = c_.token()) {
      if (t.size() < 2 || t[0] != '$') c_.error("expected a section ($Name), found " + quote(t));
      const std::string name(t.substr(1));
      const bool view = name == "NodeData" || name == "ElementData";
      if (name == "MeshFormat") c_.error("has two $MeshFormat sections");
      // a view before the mesh is not one of ours: skipped like any other section
      if ((name != "Nodes" && name != "Elements" && !view) || (view && !have_elements_)) {
        skip_section(name);
        continue;
      }
      if (name == "Nodes")
        v4_ ? nodes4() : nodes2();
      else if (name == "Elements")
        v4_ ? elements4() : elements2();
      else
        data(name == "NodeData");
      end(name);
    }
    if (!have_nodes_) c_.error("has no $Nodes section");
    if (!have_elements_) c_.error("has no $Elements section");
  }

 private:
  void read_format() {
    if (c_.token() != "$MeshFormat")
      c_.error("magic missing: not a Gmsh MSH file (no $MeshFormat)");
    const std::string_view version = c_.expect_token("version");
    const long long file_type = c_.integer("file type");
    const long long data_size = c_.integer("data size");
    if (version == "4.1")
      v4_ = true;
    else if (version == "2.2" || version == "2.1" || version == "2" || version == "2.0")
      v4_ = false;
    else
      c_.error("version " + quote(version) + " is not supported (only 2.2 and 4.1)");
    if (file_type != 0 && file_type != 1)
      c_.error("file type " + std::to_string(file_type) + " is neither 0 (ASCII) nor 1 (binary)");
    const bool binary = file_type == 1;
    if (v4_ ? (data_size != 8 && data_size != 4) : data_size != 8)
      c_.error("data size " + std::to_string(data_size) + " is not supported");
    bool big = false;
    if (binary) {
      c_.line();
      const std::uint32_t one = c_.binary<std::uint32_t>(false, "the byte-order integer");
      if (one == 0x01000000u)
        big = true;
      else if (one != 1)
        c_.error("binary byte-order integer is " + std::to_string(one) + ", not 1");
    }
    values_.configure(binary, big, static_cast<int>(data_size));
    end("MeshFormat");
  }

  void end(const std::string& name) {
    const std::string_view t = c_.token();
    if (t.empty()) c_.truncated("no $End" + name);
    if (t != "$End" + name) c_.error("$" + name + " ends with " + quote(t) + ", not $End" + name);
  }

  void skip_section(const std::string& name) {
    const std::string closing = "$End" + name;
    std::size_t at = c_.pos();
    for (;;) {
      at = c_.data().find(closing, at);
      if (at == std::string_view::npos) c_.truncated("section $" + name + " has no " + closing);
      const std::size_t after = at + closing.size();
      if ((at == 0 || c_.data()[at - 1] == '\n') &&
          (after == c_.data().size() || c_.data()[after] == '\n' || c_.data()[after] == '\r'))
        break;
      at = after;
    }
    c_.seek(at + closing.size());
  }

  void add_node(std::uint64_t tag, double x, double y, double z) {
    nodes_.add(tag);
    b_.add_point(x, y, z);
  }

  void seal_nodes() {
    if (!nodes_.seal()) c_.error("has two nodes with the same tag");
    b_.points_complete();
    have_nodes_ = true;
  }

  void nodes2() {
    if (have_nodes_) c_.error("has two $Nodes sections");
    const std::uint64_t n = c_.count("node count");
    MshValues& v = values_;
    if (v.binary()) c_.line();
    c_.check_room(n, v.binary() ? 4 + 24 : 8, "nodes", v.slack());
    b_.reserve_points(n);
    for (std::uint64_t i = 0; i < n; ++i) {
      const long long tag = v.int32("node tag");
      if (tag < 1) c_.error("node tag " + std::to_string(tag) + " is not positive");
      const double x = v.real("node x"), y = v.real("node y"), z = v.real("node z");
      add_node(static_cast<std::uint64_t>(tag), x, y, z);
    }
    seal_nodes();
  }

  void nodes4() {
    if (have_nodes_) c_.error("has two $Nodes sections");
    MshValues& v = values_;
    if (v.binary()) c_.line();
    const std::uint64_t blocks = v.size("entity block count"), n = v.size("node count");
    v.size("min node tag");
    v.size("max node tag");
    c_.check_room(n, v.size_bytes() + 3 * v.real_bytes(), "nodes", v.slack());
    c_.check_room(blocks, 3 * v.int_bytes() + v.size_bytes(), "node blocks", v.slack());
    b_.reserve_points(n);
    std::vector<std::uint64_t> tags;
    for (std::uint64_t k = 0; k < blocks; ++k) {
      const long long dim = v.int32("entity dimension");
      v.int32("entity tag");
      const long long parametric = v.int32("parametric flag");
      const std::uint64_t m = v.size("nodes in block");
      if (dim < 0 || dim > 3) c_.error("node block has entity dimension " + std::to_string(dim));
      if (m > n - nodes_.size())
        c_.error("node blocks hold more than the " + std::to_string(n) + " nodes announced");
      tags.resize(m);
      for (auto& t : tags) t = v.size("node tag");
      for (const std::uint64_t t : tags) {
        if (t < 1) c_.error("node tag 0 is not positive");
        const double x = v.real("node x"), y = v.real("node y"), z = v.real("node z");
        for (long long p = 0; parametric && p < dim; ++p) v.real("parametric coordinate");
        add_node(t, x, y, z);
      }
    }
    if (nodes_.size() != n)
      c_.error("node blocks hold " + std::to_string(nodes_.size()) + " nodes, " +
               std::to_string(n) + " announced");
    seal_nodes();
  }

  void add_element(long long type, std::uint64_t tag, const std::vector<std::uint64_t>& node_tags) {
    ids_.resize(node_tags.size());
    for (std::size_t i = 0; i < node_tags.size(); ++i) {
      ids_[i] = nodes_.find(node_tags[i]);
      if (ids_[i] == SIZE_MAX)
        c_.error("element " + std::to_string(tag) + " refers to node " +
                 std::to_string(node_tags[i]) + ", which is not in $Nodes");
    }
    const GmshType g = gmsh_type(type);
    const std::string what = "a Gmsh element of type " + std::to_string(type);
    if (g.dim < 2 || (g.dim == 2 && b_.wants_tets())) return;
    if (type == 2)
      b_.add_polygon(ids_.data(), 3, tag);
    else if (type == 3)
      b_.add_polygon(ids_.data(), 4, tag);
    else if (type == 4) {
      b_.add_tet(ids_.data(), tag);
      tets_.add(tag);
    } else
      b_.unsupported_cell(what + (g.dim == 2 ? " (a higher-order face)" : ""), tag);
  }

  GmshType known_type(long long type) {
    const GmshType g = gmsh_type(type);
    if (g.nodes == 0) c_.error("element type " + std::to_string(type) + " is unknown");
    return g;
  }

  void elements2() {
    if (!have_nodes_) c_.error("$Elements comes before $Nodes");
    if (have_elements_) c_.error("has two $Elements sections");
    const std::uint64_t n = c_.count("element count");
    MshValues& v = values_;
    // an element is at least 4 ints (number, type, tag count, one node)
    c_.check_room(n, v.binary() ? 16 : 8, "elements", v.slack());
    std::vector<std::uint64_t> node_tags;
    if (v.binary()) {
      c_.line();
      std::uint64_t done = 0;
      while (done < n) {
        const long long type = v.int32("element type"), count = v.int32("elements in block"),
                        ntags = v.int32("tag count");
        const GmshType g = known_type(type);
        if (count < 1 || static_cast<std::uint64_t>(count) > n - done || ntags < 0 || ntags > 1000)
          c_.error("binary element block header is malformed");
        for (long long e = 0; e < count; ++e) {
          const long long tag = v.int32("element tag");
          for (long long t = 0; t < ntags; ++t) v.int32("element tags");
          node_tags.resize(static_cast<std::size_t>(g.nodes));
          for (auto& nt : node_tags) nt = checked_tag(v.int32("node tag"));
          add_element(type, checked_tag(tag), node_tags);
        }
        done += static_cast<std::uint64_t>(count);
      }
    } else {
      for (std::uint64_t e = 0; e < n; ++e) {
        const std::uint64_t tag = checked_tag(c_.integer("element tag"));
        const long long type = c_.integer("element type");
        const long long ntags = c_.integer("tag count");
        const GmshType g = known_type(type);
        if (ntags < 0 || ntags > 1000)
          c_.error("element " + std::to_string(tag) + " has a bad tag count");
        for (long long t = 0; t < ntags; ++t) c_.integer("element tags");
        node_tags.resize(static_cast<std::size_t>(g.nodes));
        for (auto& nt : node_tags) nt = checked_tag(c_.integer("node tag"));
        add_element(type, tag, node_tags);
      }
    }
    seal_elements();
  }

  void elements4() {
    if (!have_nodes_) c_.error("$Elements comes before $Nodes");
    if (have_elements_) c_.error("has two $Elements sections");
    MshValues& v = values_;
    if (v.binary()) c_.line();
    const std::uint64_t blocks = v.size("entity block count"), n = v.size("element count");
    v.size("min element tag");
    v.size("max element tag");
    c_.check_room(n, 2 * v.size_bytes(), "elements", v.slack());
    c_.check_room(blocks, 3 * v.int_bytes() + v.size_bytes(), "element blocks", v.slack());
    std::uint64_t done = 0;
    std::vector<std::uint64_t> node_tags;
    for (std::uint64_t k = 0; k < blocks; ++k) {
      v.int32("entity dimension");
      v.int32("entity tag");
      const long long type = v.int32("element type");
      const std::uint64_t m = v.size("elements in block");
      const GmshType g = known_type(type);
      if (m > n - done)
        c_.error("element blocks hold more than the " + std::to_string(n) + " elements announced");
      c_.check_room(m, (1 + static_cast<std::uint64_t>(g.nodes)) * v.size_bytes(),
                    "elements of a block", v.slack());
      for (std::uint64_t e = 0; e < m; ++e) {
        const std::uint64_t tag = v.size("element tag");
        node_tags.resize(static_cast<std::size_t>(g.nodes));
        for (auto& nt : node_tags) nt = v.size("node tag");
        add_element(type, tag, node_tags);
      }
      done += m;
    }
    if (done != n)
      c_.error("element blocks hold " + std::to_string(done) + " elements, " + std::to_string(n) +
               " announced");
    seal_elements();
  }

  void seal_elements() {
    if (!tets_.seal()) c_.error("has two tetrahedra with the same tag");
    have_elements_ = true;
  }

  std::uint64_t checked_tag(long long t) {
    if (t < 1) c_.error("tag " + std::to_string(t) + " is not positive");
    return static_cast<std::uint64_t>(t);
  }

  // A quoted string tag ("value"); the quotes may enclose spaces.
  std::string string_tag() {
    c_.skip_space();
    const std::string_view rest = c_.data().substr(c_.pos());
    if (rest.empty() || rest[0] != '"') return std::string(c_.expect_token("string tag"));
    const auto close = rest.find('"', 1);
    if (close == std::string_view::npos) c_.truncated("string tag has no closing quote");
    c_.seek(c_.pos() + close + 1);
    return std::string(rest.substr(1, close - 1));
  }

  void data(bool nodes) {
    const char* section = nodes ? "NodeData" : "ElementData";
    const long long nstrings = c_.integer("string tag count");
    if (nstrings < 0 || nstrings > 100)
      c_.error(std::string(section) + " has a bad string tag count");
    std::string name;
    for (long long i = 0; i < nstrings; ++i) {
      std::string s = string_tag();
      if (i == 0) name = std::move(s);
    }
    const long long nreals = c_.integer("real tag count");
    if (nreals < 0 || nreals > 100) c_.error(std::string(section) + " has a bad real tag count");
    for (long long i = 0; i < nreals; ++i) c_.real("real tag");
    const long long nints = c_.integer("integer tag count");
    if (nints < 3 || nints > 100) c_.error(std::string(section) + " needs at least 3 integer tags");
    long long ints[3] = {0, 0, 0};
    for (long long i = 0; i < nints; ++i) {
      const long long t = c_.integer("integer tag");
      if (i < 3) ints[i] = t;
    }
    const long long comps = ints[1], count = ints[2];
    if (comps < 1 || comps > 9 || count < 0)
      c_.error(std::string(section) + " has bad integer tags");
    MshValues& v = values_;
    if (v.binary()) c_.line();
    c_.check_room(static_cast<std::uint64_t>(count), v.int_bytes() + comps * v.real_bytes(),
                  section, v.slack());
    const TagMap& map = nodes ? nodes_ : tets_;
    const bool wanted = comps == 1 && (nodes ? name == "value" : name == "case");
    std::vector<double> out;
    std::vector<bool> seen;
    if (wanted) {
      out.assign(map.size(), 0);
      seen.assign(map.size(), false);
    }
    std::size_t covered = 0;
    bool valid = wanted;
    for (long long i = 0; i < count; ++i) {
      const long long tag = v.int32("data tag");
      double first = 0;
      for (long long k = 0; k < comps; ++k) {
        const double x = v.real("data value");
        if (k == 0) first = x;
      }
      if (!wanted || tag < 1) continue;
      const std::size_t at = map.find(static_cast<std::uint64_t>(tag));
      if (at == SIZE_MAX) {
        if (nodes) valid = false;  // element data may name the other elements
        continue;
      }
      if (!std::isfinite(first) || seen[at]) valid = false;
      if (!nodes && (first < 0 || first > 255 || first != std::floor(first))) valid = false;
      if (!seen[at]) ++covered;
      seen[at] = true;
      out[at] = first;
    }
    if (!valid || covered != map.size() || map.size() == 0) return;
    if (nodes) {
      b_.set_point_values(std::move(out));
    } else {
      std::vector<std::uint8_t> cases(out.size());
      for (std::size_t i = 0; i < out.size(); ++i) cases[i] = static_cast<std::uint8_t>(out[i]);
      b_.set_tet_cases(std::move(cases));
    }
  }

  MeshBuilder& b_;
  Cursor& c_;
  bool v4_ = false, have_nodes_ = false, have_elements_ = false;
  MshValues values_{c_};
  TagMap nodes_, tets_;
  std::vector<std::uint64_t> ids_;
};

}  // namespace

void read_msh(MeshBuilder& b) {
  const std::string file = read_file(b.path());
  Cursor c(file, b.path(), "MSH");
  MshReader(b, c).read();
}

}  // namespace tptd::io::detail
