#include "certify_report.h"

#include <cmath>
#include <cstdio>

#include "args.h"
#include "tptd/text/json_writer.h"

namespace tptd::cli {
namespace {

std::string betti_text(const verify::Betti& b) {
  return "(" + std::to_string(b.b0) + ", " + std::to_string(b.b1) + ", " + std::to_string(b.b2) +
         ")";
}

void json_betti(text::JsonWriter& j, const verify::Betti& b) {
  j.begin_array().value(b.b0).value(b.b1).value(b.b2).end_array();
}

std::string approx_text(const verify::Rational& r) {
  return format_double(verify::rational_approx(r));
}

// A double for the certified value: the one the mesh was built at when that is it exactly.
double display_double(const Threshold& t) {
  const verify::Rational& v = t.result.isovalue;
  if (std::isfinite(t.built_at) &&
      verify::compare_rationals(verify::rational_from_double(t.built_at), v) == 0)
    return t.built_at;
  return verify::rational_approx(v);
}

}  // namespace

void write_certify_json(const Result& r) {
  text::JsonWriter j;
  j.begin_object();
  j.key("command").value("certify");
  j.key("input").value(r.source);
  j.key("dims").begin_array();
  for (std::size_t d : r.dims) j.value(static_cast<long long>(d));
  j.end_array();
  j.key("kind").value(r.kind);
  j.key("mesh_source").value(r.mesh_source);
  j.key("scheme");
  r.scheme.empty() ? j.null() : j.value(r.scheme);
  j.key("mesh_file");
  r.mesh_file.empty() ? j.null() : j.value(r.mesh_file);
  j.key("status").value(r.status);
  j.key("exit").value(r.exit);
  j.key("message").value(r.message);
  j.key("thresholds").begin_array();
  for (const Threshold& t : r.thresholds) {
    const verify::GlobalTopology& g = t.result;
    j.begin_object();
    j.key("name").value(t.name);
    j.key("requested").value(t.text);
    j.key("infinite").value(t.infinite);
    j.key("not_a_double").value(t.not_a_double);
    j.key("double_critical").value(t.double_critical);
    j.key("value").value(g.isovalue.text);
    j.key("approx").value(display_double(t));
    j.key("nudged").value(g.nudged);
    j.key("status").value(verify::to_string(g.status));
    j.key("critical");
    if (g.status == verify::GlobalStatus::critical || g.nudged || t.side_below) {
      j.begin_object();
      j.key("kind").value(g.witness.kind);
      j.key("where").begin_array();
      for (std::size_t x : g.witness.where) j.value(static_cast<long long>(x));
      j.end_array();
      j.key("face").value(g.witness.face);
      j.key("regular_below").value(g.regular_below);
      j.key("regular_above").value(g.regular_above);
      j.end_object();
    } else {
      j.null();
    }
    j.key("crossing_cells").value(static_cast<long long>(g.crossing_cells));
    j.key("exact_cells").value(static_cast<long long>(g.exact_cells));
    j.key("side");
    t.side_below ? j.value("below") : j.null();
    j.end_object();
  }
  j.end_array();
  j.key("trilinear");
  if (r.status == "match" || r.status == "mismatch") {
    j.begin_object();
    j.key("betti");
    json_betti(j, r.trilinear);
    if (r.kind == "isosurface") {
      j.key("plus");
      json_betti(j, r.plus);
      j.key("minus");
      json_betti(j, r.minus);
    }
    j.end_object();
  } else {
    j.null();
  }
  j.key("mesh");
  if (r.mesh) {
    const verify::MeshTopology& m = *r.mesh;
    j.begin_object();
    j.key("betti_claimed").value(m.betti_claimed);
    j.key("betti");
    if (m.betti_claimed)
      json_betti(j, m.betti);
    else
      j.null();
    j.key("why_not").value(m.why_not);
    j.key("chi").value(m.chi);
    auto count = [&](const char* k, std::size_t v) { j.key(k).value(static_cast<long long>(v)); };
    count("vertices", m.vertices);
    count("duplicate_vertices", m.duplicate_vertices);
    count("unused_vertices", m.unused_vertices);
    count("edges", m.edges);
    count("triangles", m.triangles);
    count("tets", m.tets);
    count("degenerate_elements", m.degenerate_elements);
    count("duplicate_elements", m.duplicate_elements);
    count("boundary_edges", m.boundary_edges);
    count("non_manifold_edges", m.non_manifold_edges);
    count("boundary_triangles", m.boundary_triangles);
    count("non_manifold_triangles", m.non_manifold_triangles);
    count("non_manifold_vertices", m.non_manifold_vertices);
    count("inverted_tets", m.inverted_tets);
    count("non_finite_points", m.non_finite_points);
    count("flat_tets", m.flat_tets);
    count("tptd_fallbacks", r.tptd_fallbacks);
    j.end_object();
  } else {
    j.null();
  }
  j.key("differs").begin_array();
  for (const auto& d : r.differs) j.value(d);
  j.end_array();
  j.key("cells");
  if (r.cells) {
    const verify::CellPieces& c = *r.cells;
    j.begin_object();
    auto count = [&](const char* k, std::size_t v) { j.key(k).value(static_cast<long long>(v)); };
    count("scanned", c.cells_scanned);
    count("compared", c.cells_compared);
    count("wrong", c.cells_wrong);
    count("degenerate", c.cells_degenerate);
    count("undecided", c.cells_undecided);
    count("skipped", c.cells_skipped);
    count("elements", c.elements);
    count("straddling_elements", c.straddling_elements);
    j.key("complete").value(c.complete);
    j.key("first").begin_array();
    for (const verify::CellPiece& p : c.first) {
      j.begin_object();
      j.key("cell").begin_array();
      for (std::size_t x : p.cell) j.value(static_cast<long long>(x));
      j.end_array();
      j.key("configuration").value(p.configuration);
      if (r.kind != "isosurface") j.key("configuration_b").value(p.configuration_b);
      j.key("trilinear");
      json_betti(j, p.trilinear);
      j.key("mesh");
      json_betti(j, p.mesh);
      j.key("elements").value(static_cast<long long>(p.elements));
      j.key("degenerate_elements").value(static_cast<long long>(p.degenerate_elements));
      j.end_object();
    }
    j.end_array();
    j.end_object();
  } else {
    j.null();
  }
  j.key("seconds").begin_object();
  j.key("read").value(r.t_read);
  j.key("trilinear").value(r.t_trilinear);
  j.key("mesh").value(r.t_mesh);
  j.key("mesh_topology").value(r.t_mesh_topology);
  j.key("cells").value(r.t_cells);
  j.end_object();
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

namespace {

void print_threshold(const Threshold& t) {
  const verify::GlobalTopology& g = t.result;
  std::printf("  %s = %s", t.name, t.text.c_str());
  if (t.infinite) {
    std::printf(" (beyond the data range: certified at %s)\n", g.isovalue.text.c_str());
    return;
  }
  if (t.not_a_double)
    std::printf(" (not a double: the mesh is built at the double %s)",
                format_double(t.built_at).c_str());
  if (g.nudged) std::printf(" is critical (%s); nudged to", g.witness.kind.c_str());
  if (t.side_below)
    std::printf(
        " is critical (%s at (%zu, %zu, %zu)); the mesh realizes the side %s- (%s - eps), "
        "certified at the regular value below,",
        g.witness.kind.c_str(), g.witness.where[0], g.witness.where[1], g.witness.where[2], t.name,
        t.name);
  std::printf(" exact %s ~ %s\n", g.isovalue.text.c_str(),
              format_double(display_double(t)).c_str());
}

void print_critical(const Threshold& t) {
  const verify::GlobalTopology& g = t.result;
  const auto& w = g.witness.where;
  const std::string value =
      t.double_critical ? "the double nearest to it, " + g.isovalue.text + "," : t.text;
  std::printf("  %s = %s is a critical value of the trilinear field: %s (%zu, %zu, %zu)", t.name,
              value.c_str(),
              g.witness.kind == "sample" ? "sample" : (g.witness.kind + " at cell").c_str(), w[0],
              w[1], w[2]);
  if (g.witness.face >= 0) std::printf(", face %d", g.witness.face);
  std::printf(".\n  Nothing is certified there. Nearest regular values: ");
  auto side = [](const std::string& r) {
    return r.empty() ? std::string("(none: every value beyond the data is regular)")
                     : r + " (~" + approx_text(verify::Rational{r}) + ")";
  };
  std::printf("below %s, above %s;\n  --nudge down / --nudge up certifies one of them.\n",
              side(g.regular_below).c_str(), side(g.regular_above).c_str());
}

}  // namespace

void print_certify_text(const Result& r) {
  std::printf(
      "tptd certify: %s, %zux%zux%zu samples, %s", r.source.c_str(), r.dims[0], r.dims[1],
      r.dims[2],
      r.kind == "isosurface" ? "isosurface S = {F = w}" : "interval volume I = {A <= F <= B}");
  if (r.mesh_source == "scheme")
    std::printf(", mesh built with %s\n", r.scheme.c_str());
  else
    std::printf(", mesh %s\n", r.mesh_file.c_str());
  for (const Threshold& t : r.thresholds) print_threshold(t);
  if (r.status == "critical") {
    for (const Threshold& t : r.thresholds)
      if (t.result.status == verify::GlobalStatus::critical) print_critical(t);
    return;
  }
  if (r.status == "undecided") {
    std::printf("  undecided: %s\n", r.message.c_str());
    return;
  }
  const char* set = r.kind == "isosurface" ? "S" : "I";
  std::printf("  trilinear (exact): %s %s", set, betti_text(r.trilinear).c_str());
  if (r.kind == "isosurface")
    std::printf("   U+ %s   U- %s", betti_text(r.plus).c_str(), betti_text(r.minus).c_str());
  std::printf("\n");
  const verify::MeshTopology& m = *r.mesh;
  if (m.betti_claimed)
    std::printf("  mesh:              %s %s", set, betti_text(m.betti).c_str());
  else
    std::printf("  mesh:              no Betti numbers: %s", m.why_not.c_str());
  std::printf("   %zu vertices, %zu %s", m.vertices, r.kind == "isosurface" ? m.triangles : m.tets,
              r.kind == "isosurface" ? "triangles" : "tets");
  if (m.duplicate_vertices) std::printf(", %zu duplicate points merged", m.duplicate_vertices);
  if (m.degenerate_elements) std::printf(", %zu degenerate", m.degenerate_elements);
  if (m.duplicate_elements) std::printf(", %zu duplicate elements", m.duplicate_elements);
  if (m.non_manifold_edges) std::printf(", %zu non-manifold edges", m.non_manifold_edges);
  if (m.non_manifold_triangles)
    std::printf(", %zu non-manifold triangles", m.non_manifold_triangles);
  if (m.non_manifold_vertices) std::printf(", %zu non-manifold vertices", m.non_manifold_vertices);
  if (m.inverted_tets) std::printf(", %zu inverted tets", m.inverted_tets);
  if (m.flat_tets) std::printf(", %zu flat tets", m.flat_tets);
  std::printf("\n");
  if (r.tptd_fallbacks)
    std::printf("  WARNING: %llu cells decomposed by the TPTD centre fallback\n",
                static_cast<unsigned long long>(r.tptd_fallbacks));
  std::string sides;
  for (const Threshold& t : r.thresholds)
    if (t.side_below)
      sides += std::string(sides.empty() ? " (certified for " : ", ") + t.name + "-";
  if (!sides.empty()) sides += ")";
  if (r.status == "match") {
    std::printf("  verdict: match: the mesh has the exact trilinear topology%s\n", sides.c_str());
  } else {
    std::string which;
    for (const auto& d : r.differs) which += (which.empty() ? "" : ", ") + d;
    std::printf("  verdict: MISMATCH (%s)%s\n", which.c_str(), sides.c_str());
  }
  if (r.cells) {
    const verify::CellPieces& c = *r.cells;
    std::printf(
        "  cells: %zu compared, %zu wrong, %zu with degenerate elements, %zu undecided, %zu skipped"
        " (%zu straddling elements)%s\n",
        c.cells_compared, c.cells_wrong, c.cells_degenerate, c.cells_undecided, c.cells_skipped,
        c.straddling_elements, c.complete ? "" : " (stopped early)");
    for (const verify::CellPiece& p : c.first) {
      std::printf("    cell (%zu, %zu, %zu): trilinear %s, mesh %s (%zu elements", p.cell[0],
                  p.cell[1], p.cell[2], betti_text(p.trilinear).c_str(), betti_text(p.mesh).c_str(),
                  p.elements);
      if (p.degenerate_elements) std::printf(", %zu degenerate", p.degenerate_elements);
      std::printf(")");
      if (r.kind == "isosurface")
        std::printf(", MC33 %s\n", p.configuration.c_str());
      else
        std::printf(", MC33 at A: %s, at B: %s\n",
                    p.configuration.empty() ? "-" : p.configuration.c_str(),
                    p.configuration_b.empty() ? "-" : p.configuration_b.c_str());
    }
  }
  std::printf(
      "  time: read %.3f s, trilinear %.3f s, mesh %.3f s, mesh topology %.3f s, cells %.3f s\n",
      r.t_read, r.t_trilinear, r.t_mesh, r.t_mesh_topology, r.t_cells);
}

}  // namespace tptd::cli
