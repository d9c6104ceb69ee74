// The layouts of Gmsh MSH 4.1 and 2.2, Medit .mesh, binary PLY and OBJ (mesh_layouts.h): the
// texts between the sections, each section's item encoder, the pads, and the one writer of a
// layout's order (write_in_order).
#include "mesh_layouts.h"

#include <algorithm>
#include <limits>

#include "mesh_out.h"

namespace tptd::io::detail {

void MeshTotals::add_bounds(const std::vector<Point3>& points) {
  if (points.empty()) return;
  if (!has_bounds) lo = hi = points[0];
  has_bounds = true;
  for (const auto& p : points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
}

MeshTotals totals_of(const TetMesh& mesh, bool bounds) {
  MeshTotals t;
  if (bounds) t.add_bounds(mesh.points);
  t.points = mesh.points.size();
  t.cells = mesh.tets.size();
  t.values = !mesh.point_values.empty();
  t.cases = !mesh.tet_case.empty();
  return t;
}

MeshTotals totals_of(const TriMesh& mesh, bool bounds) {
  MeshTotals t;
  if (bounds) t.add_bounds(mesh.points);
  t.points = mesh.points.size();
  t.cells = mesh.triangles.size();
  t.values = !mesh.point_values.empty();
  return t;
}

std::uint64_t item_count(ItemsOf items, const TetMesh& mesh) {
  switch (items) {
    case ItemsOf::points:
      return mesh.points.size();
    case ItemsOf::values:
      return mesh.point_values.size();
    case ItemsOf::cells:
      return mesh.tets.size();
    case ItemsOf::cases:
      return mesh.tet_case.size();
  }
  return 0;
}

std::uint64_t item_count(ItemsOf items, const TriMesh& mesh) {
  switch (items) {
    case ItemsOf::points:
      return mesh.points.size();
    case ItemsOf::values:
      return mesh.point_values.size();
    case ItemsOf::cells:
      return mesh.triangles.size();
    case ItemsOf::cases:
      return 0;
  }
  return 0;
}

std::uint64_t item_count(ItemsOf items, const MeshTotals& t) {
  switch (items) {
    case ItemsOf::points:
      return t.points;
    case ItemsOf::values:
      return t.values ? t.points : 0;
    case ItemsOf::cells:
      return t.cells;
    case ItemsOf::cases:
      return t.cases ? t.cells : 0;
  }
  return 0;
}

bool padded(const MeshTotals& t) {
  return t.points + t.cells >= kPaddedItems;
}

namespace {

using TetPiece = PieceAt<TetMesh>;

// `bytes` bytes of lines `prefix` + spaces + '\n', at most 64 bytes each; bytes >= prefix + 1.
std::string filler(std::uint64_t bytes, const std::string& prefix) {
  const std::uint64_t lo = prefix.size() + 1, hi = 64;
  std::string s;
  while (bytes > 0) {
    std::uint64_t len = std::min(bytes, hi);
    if (bytes > len && bytes - len < lo) len = bytes - lo;  // the last line needs lo bytes
    s += prefix;
    s.append(len - lo, ' ');
    s += '\n';
    bytes -= len;
  }
  return s;
}

// The bytes of the lines "1\n" ... "n\n".
std::uint64_t decimal_lines_bytes(std::uint64_t n) {
  std::uint64_t total = n, first = 1;
  for (std::uint64_t digits = 1; first <= n; ++digits, first *= 10) {
    const std::uint64_t last = first > n / 10 ? n : std::min(n, first * 10 - 1);
    total += digits * (last - first + 1);
    if (last == n) break;
  }
  return total;
}
using TriPiece = PieceAt<TriMesh>;

// "x y z\n" of a point.
void append_point_line(std::string& s, const Point3& p) {
  append_num(s, p[0]);
  s += ' ';
  append_num(s, p[1]);
  s += ' ';
  append_num(s, p[2]);
  s += '\n';
}

// ---- Gmsh ----

const char* const kMshHead41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n";
const char* const kMshHead22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n3 1 \"volume\"\n$EndPhysicalNames\n";

const std::string kMshPadHead =
    "$Comments\ntptd: padding, so that the next section starts at a multiple of 4096 bytes\n";
const std::string kMshPadTail = "$EndComments\n";
const std::uint64_t kMshMinPad = kMshPadHead.size() + kMshPadTail.size() + 1;

std::string msh_pad(std::uint64_t bytes) {
  return kMshPadHead + filler(bytes - kMshPadHead.size() - kMshPadTail.size(), "") + kMshPadTail;
}

std::string msh_data_head(const char* section, const char* name, std::uint64_t count) {
  return std::string("$") + section + "\n1\n\"" + name + "\"\n1\n0\n3\n0\n1\n" + u(count) + "\n";
}

// The texts after the elements: the NodeData "value" and ElementData "case" wrappers.
// step 0: before the values, 1: between values and cases, 2: after the cases.
Text msh_data_text(int step, const MeshTotals& t) {
  const bool values = t.values && t.points, cases = t.cases && t.cells;
  switch (step) {
    case 0:
      return {"$EndElements\n", values ? msh_data_head("NodeData", "value", t.points) : "", true};
    case 1:
      return {values ? "$EndNodeData\n" : "",
              cases ? msh_data_head("ElementData", "case", t.cells) : "", true};
    default:
      return {cases ? "$EndElementData\n" : "", "", false};
  }
}

void msh_value_lines(const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
  for (std::uint64_t i = f; i < l; ++i) {
    append_num(s, p.first_vertex + i + 1);
    s += ' ';
    append_num(s, p.mesh.point_values[i]);
    s += '\n';
  }
}

void msh_case_lines(const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
  for (std::uint64_t e = f; e < l; ++e) {
    append_num(s, p.first_cell + e + 1);
    s += ' ';
    append_num(s, std::uint64_t{p.mesh.tet_case[e]});
    s += '\n';
  }
}

// " a b c d\n": the tet's nodes (1-based).
void append_tet_nodes(std::string& s, const std::array<std::uint32_t, 4>& tet) {
  for (std::uint32_t v : tet) {
    s += ' ';
    append_num(s, std::uint64_t{v} + 1);
  }
  s += '\n';
}

Text msh41_text(std::size_t i, const MeshTotals& t) {
  switch (i) {
    case 0: {
      // One volume entity (tag 1, physical group 1) holding every node and tet.
      std::string s = std::string(kMshHead41) + "$Entities\n0 0 0 1\n1 ";
      for (int a = 0; a < 3; ++a) append_num(s, t.lo[a]), s += ' ';
      for (int a = 0; a < 3; ++a) append_num(s, t.hi[a]), s += ' ';
      s += "1 1 0\n$EndEntities\n";
      const std::string np = u(t.points);
      return {s,
              "$Nodes\n" + (t.points ? "1 " + np + " 1 " + np + "\n3 1 0 " + np + "\n"
                                     : std::string("0 0 0 0\n")),
              true};
    }
    case 1:
      return {};  // between the node tags and their coordinates: no pad
    case 2: {
      const std::string nt = u(t.cells);
      return {
          "$EndNodes\n",
          "$Elements\n" + (t.cells ? "1 " + nt + " 1 " + nt + "\n3 1 4 " + nt + "\n" : "0 0 0 0\n"),
          true};
    }
    default:
      return msh_data_text(static_cast<int>(i) - 3, t);
  }
}

const Layout<TetMesh> kMsh41{
    {{ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          append_num(s, p.first_vertex + i + 1);
          s += '\n';
        }
      },
      true, false, [](const MeshTotals& t) { return decimal_lines_bytes(t.points); }},
     {ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) append_point_line(s, p.mesh.points[i]);
      },
      false, true},
     {ItemsOf::cells,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t e = f; e < l; ++e) {
          append_num(s, p.first_cell + e + 1);
          append_tet_nodes(s, p.mesh.tets[e]);
        }
      },
      false, true},
     {ItemsOf::values, msh_value_lines, false, true},
     {ItemsOf::cases, msh_case_lines, false, true}},
    msh41_text,
    true,
    msh_pad,
    kMshMinPad};

Text msh22_text(std::size_t i, const MeshTotals& t) {
  switch (i) {
    case 0:
      return {kMshHead22, "$Nodes\n" + u(t.points) + "\n", true};
    case 1:
      return {"$EndNodes\n", "$Elements\n" + u(t.cells) + "\n", true};
    default:
      return msh_data_text(static_cast<int>(i) - 2, t);
  }
}

const Layout<TetMesh> kMsh22{
    {{ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          append_num(s, p.first_vertex + i + 1);
          s += ' ';
          append_point_line(s, p.mesh.points[i]);
        }
      },
      false, true},
     {ItemsOf::cells,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t e = f; e < l; ++e) {
          append_num(s, p.first_cell + e + 1);
          s += " 4 2 1 1";
          append_tet_nodes(s, p.mesh.tets[e]);
        }
      },
      false, true},
     {ItemsOf::values, msh_value_lines, false, true},
     {ItemsOf::cases, msh_case_lines, false, true}},
    msh22_text,
    false,
    msh_pad,
    kMshMinPad};

// ---- `#` comments (Medit, OBJ) ----

const std::string kHashPadHead = "# padding: the next section starts at a multiple of 4096 bytes\n";
const std::uint64_t kHashMinPad = kHashPadHead.size() + 2;

std::string hash_pad(std::uint64_t bytes) {
  return kHashPadHead + filler(bytes - kHashPadHead.size(), "#");
}

// ---- Medit ----

Text medit_text(std::size_t i, const MeshTotals& t) {
  switch (i) {
    case 0:
      return {"MeshVersionFormatted 2\n\nDimension 3\n\n", "Vertices\n" + u(t.points) + "\n", true};
    case 1:
      return {"\n", "Tetrahedra\n" + u(t.cells) + "\n", true};
    default:
      return {"\nEnd\n", "", false};
  }
}

const Layout<TetMesh> kMedit{
    {{ItemsOf::points,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          const auto& x = p.mesh.points[i];
          append_num(s, x[0]);
          s += ' ';
          append_num(s, x[1]);
          s += ' ';
          append_num(s, x[2]);
          s += " 0\n";
        }
      },
      false, true},
     {ItemsOf::cells,
      [](const TetPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        // Medit's element reference is the case code (0 without codes).
        for (std::uint64_t e = f; e < l; ++e) {
          for (std::uint32_t v : p.mesh.tets[e]) {
            append_num(s, std::uint64_t{v} + 1);
            s += ' ';
          }
          append_num(s, std::uint64_t{p.mesh.tet_case.empty() ? 0u : p.mesh.tet_case[e]});
          s += '\n';
        }
      },
      false, true}},
    medit_text,
    false,
    hash_pad,
    kHashMinPad};

// ---- surfaces ----

const std::string kPlyPadHead =
    "comment padding: the vertex data starts at a multiple of 4096 bytes\n";
const std::uint64_t kPlyMinPad = kPlyPadHead.size() + 9;

std::string ply_pad(std::uint64_t bytes) {
  return kPlyPadHead + filler(bytes - kPlyPadHead.size(), "comment ");
}

// The vertices are aligned, not the faces (no pad point between them): the larger of the two
// with values (32 bytes a vertex, 13 a face, about two faces a vertex).
Text ply_text(std::size_t i, const MeshTotals& t) {
  if (i != 0) return {};
  // uint indices past 2^31-1 points; the bytes of an index are the same either way.
  const bool wide = t.points > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max());
  return {"ply\nformat binary_little_endian 1.0\ncomment written by tptd\nelement vertex " +
              u(t.points) + "\nproperty double x\nproperty double y\nproperty double z\n" +
              (t.values ? "property double value\n" : "") + "element face " + u(t.cells) +
              "\nproperty list uchar " + (wide ? "uint" : "int") + " vertex_indices\n",
          "end_header\n", true};
}

const Layout<TriMesh> kPly{
    {{ItemsOf::points,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        const bool values = !p.mesh.point_values.empty();
        for (std::uint64_t i = f; i < l; ++i) {
          for (double c : p.mesh.points[i]) append_le(s, c);
          if (values) append_le(s, p.mesh.point_values[i]);
        }
      },
      false, true},
     {ItemsOf::cells,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          append_le<std::uint8_t>(s, 3);
          for (std::uint32_t v : p.mesh.triangles[i]) append_le<std::uint32_t>(s, v);
        }
      }}},
    ply_text,
    false,
    ply_pad,
    kPlyMinPad};

Text obj_text(std::size_t i, const MeshTotals& t) {
  if (i == 0)
    return {"# written by tptd: " + u(t.points) + " vertices, " + u(t.cells) + " triangles\n", "",
            true};
  return {"", "", i == 1};
}

const Layout<TriMesh> kObj{
    {{ItemsOf::points,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          s += "v ";
          append_point_line(s, p.mesh.points[i]);
        }
      },
      false, true},
     {ItemsOf::cells,
      [](const TriPiece& p, std::uint64_t f, std::uint64_t l, std::string& s) {
        for (std::uint64_t i = f; i < l; ++i) {
          s += 'f';
          for (std::uint32_t v : p.mesh.triangles[i]) {
            s += ' ';
            append_num(s, std::uint64_t{v} + 1);
          }
          s += '\n';
        }
      },
      false, true}},
    obj_text,
    false,
    hash_pad,
    kHashMinPad};

}  // namespace

const Layout<TetMesh>& tet_layout(TetFormat format) {
  switch (format) {
    case TetFormat::msh41:
      return kMsh41;
    case TetFormat::msh22:
      return kMsh22;
    case TetFormat::medit:
      return kMedit;
    case TetFormat::vtu:
      break;
  }
  throw OutputError("internal: .vtu has no section layout");
}

namespace {

// The texts and sections from the one after the last in-place section before section i (or from
// text 0) to text i: their sizes, whether text t may hold the pad (pad_point) and, for the last
// such text, the bytes after its pad point up to section i.
struct Gap {
  std::size_t first = 0;     // text `first` starts the gap
  std::size_t pad_text = 0;  // the text holding the pad
  std::uint64_t before = 0;  // bytes of the gap before that pad
  std::uint64_t after = 0;   // bytes of the gap after it
};

template <typename Mesh>
Gap gap_before(const Layout<Mesh>& layout, const MeshTotals& t, std::size_t i,
               const std::function<std::uint64_t(std::size_t)>& section_bytes, bool sized_before) {
  Gap g;
  for (std::size_t s = i; s-- > 0;)
    if (aligned_in_file(layout, t, s)) {
      g.first = s + 1;
      break;
    }
  bool found = false;
  std::uint64_t total = 0;  // bytes of the gap before text k
  for (std::size_t k = g.first; k <= i; ++k) {
    const Text text = layout.text(k, t);
    if (text.pad_point) {
      found = true;
      g.pad_text = k;
      g.before = total + text.head.size();
      g.after = text.tail.size();
    } else if (found) {
      g.after += text.size();
    }
    total += text.size();
    if (k == i) break;
    // (the sizes before the pad only when asked: the pad's own size depends only on those after)
    const std::uint64_t bytes = found || sized_before ? section_bytes(k) : 0;
    total += bytes;
    if (found) g.after += bytes;
  }
  if (!found) throw OutputError("internal: no pad point before an aligned section");
  return g;
}

std::uint64_t pad_size(std::uint64_t offset, std::uint64_t after, std::uint64_t min_pad) {
  return min_pad + (kAlign - (offset + min_pad + after) % kAlign) % kAlign;
}

}  // namespace

template <typename Mesh>
bool aligned_in_file(const Layout<Mesh>& layout, const MeshTotals& totals, std::size_t i) {
  return layout.sections[i].aligned && padded(totals) &&
         item_count(layout.sections[i].items, totals) > 0;
}

template <typename Mesh>
std::uint64_t gap_bound(const Layout<Mesh>& layout, const MeshTotals& totals, std::size_t i,
                        const std::function<std::uint64_t(std::size_t)>& section_bytes) {
  const Gap g = gap_before(layout, totals, i, section_bytes, true);
  return g.before + layout.min_pad + kAlign + g.after;
}

template <typename Mesh>
void write_in_order(Out& out, const Layout<Mesh>& layout, const MeshTotals& t,
                    const std::function<void(std::size_t, Out&)>& section) {
  const std::size_t n = layout.sections.size();
  // pad_after[k]: the bytes after text k's pad point up to the section it aligns, if it has one.
  std::vector<std::int64_t> pad_after(n + 1, -1);
  const auto sized = [&](std::size_t s) -> std::uint64_t {
    const Section<Mesh>& sec = layout.sections[s];
    if (item_count(sec.items, t) == 0) return 0;
    if (!sec.bytes) throw OutputError("internal: an unsized section between a pad and its section");
    return sec.bytes(t);
  };
  for (std::size_t i = 0; i < n; ++i)
    if (aligned_in_file(layout, t, i)) {
      const Gap g = gap_before(layout, t, i, sized, false);
      pad_after[g.pad_text] = static_cast<std::int64_t>(g.after);
    }
  for (std::size_t i = 0; i <= n; ++i) {
    const Text text = layout.text(i, t);
    out << text.head;
    if (pad_after[i] >= 0)
      out << layout.pad(
          pad_size(out.offset(), static_cast<std::uint64_t>(pad_after[i]), layout.min_pad));
    out << text.tail;
    if (i < n) section(i, out);
  }
}

template bool aligned_in_file(const Layout<TetMesh>&, const MeshTotals&, std::size_t);
template bool aligned_in_file(const Layout<TriMesh>&, const MeshTotals&, std::size_t);
template std::uint64_t gap_bound(const Layout<TetMesh>&, const MeshTotals&, std::size_t,
                                 const std::function<std::uint64_t(std::size_t)>&);
template std::uint64_t gap_bound(const Layout<TriMesh>&, const MeshTotals&, std::size_t,
                                 const std::function<std::uint64_t(std::size_t)>&);
template void write_in_order(Out&, const Layout<TetMesh>&, const MeshTotals&,
                             const std::function<void(std::size_t, Out&)>&);
template void write_in_order(Out&, const Layout<TriMesh>&, const MeshTotals&,
                             const std::function<void(std::size_t, Out&)>&);

const Layout<TriMesh>& tri_layout(SurfaceFormat format) {
  switch (format) {
    case SurfaceFormat::ply:
      return kPly;
    case SurfaceFormat::obj:
      break;
  }
  return kObj;
}

}  // namespace tptd::io::detail
