// tptd cell v0 ... v7 [--scheme 5fold|6fold|tptd] [--parity 0|1] [--json]
#include <cstdio>
#include <string>

#include "args.h"
#include "command.h"
#include "tptd/five_fold.h"
#include "tptd/saddles.h"
#include "tptd/six_fold.h"
#include "tptd/text/json_writer.h"
#include "tptd/tiling_check.h"
#include "tptd/tptd.h"

namespace tptd::cli {
namespace {

using text::JsonWriter;

constexpr const char* kHelp =
    "usage: tptd cell v0 v1 v2 v3 v4 v5 v6 v7 [--scheme 5fold|6fold|tptd] [--parity 0|1] [--json]\n"
    "\n"
    "Decomposes one trilinear cell. Corner k is at (k&1, (k>>1)&1, (k>>2)&1), k = x + 2y + 4z.\n"
    "Prints the face saddles (faces 0:x=0 1:x=1 2:y=0 3:y=1 4:z=0 5:z=1), the body saddles, the\n"
    "TPTD case, the decisions taken, the vertices and the tetrahedra.\n"
    "\n"
    "  --scheme S   5fold, 6fold or tptd (default tptd)\n"
    "  --parity P   5-fold parity: 0 (central tet {1,2,4,7}, default) or 1 ({0,3,5,6})\n"
    "  --json       one JSON object: values, scheme, case, s_f, s_b, face_saddles, body_saddles,\n"
    "               decisions, vertices ({kind, index, position, value}), tets, check\n"
    "Numbers are printed in shortest round-trip form. Exit status 2 on bad arguments.\n";

std::string point(const Point3& p) {
  return "(" + format_double(p[0]) + ", " + format_double(p[1]) + ", " + format_double(p[2]) + ")";
}

void write_point(JsonWriter& j, const Point3& p) {
  j.begin_array().value(p[0]).value(p[1]).value(p[2]).end_array();
}

int run_cell(const std::vector<std::string>& args) {
  Scheme scheme = Scheme::tptd;
  int parity = 0;
  bool json = false;
  std::vector<double> values;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--scheme" || a == "--parity") {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      const std::string& v = args[++i];
      if (a == "--scheme") {
        if (!parse_scheme(v, scheme) || scheme == Scheme::std_single || scheme == Scheme::ctd)
          throw UsageError("--scheme must be 5fold, 6fold or tptd, got '" + v + "'");
      } else {
        if (v != "0" && v != "1") throw UsageError("--parity must be 0 or 1, got '" + v + "'");
        parity = v == "1";
      }
    } else if (a.size() > 1 && a[0] == '-' && a[1] == '-') {
      throw UsageError("unknown option '" + a + "' (tptd cell --help)");
    } else {
      values.push_back(parse_finite_double(a, "corner value " + std::to_string(values.size())));
    }
  }
  if (values.size() != 8) {
    throw UsageError("expected 8 corner values, got " + std::to_string(values.size()) +
                     " (tptd cell --help)");
  }
  Cell cell;
  for (int k = 0; k < 8; ++k) cell.values[k] = values[k];
  const CellSaddles s = cell_saddles(cell);
  const TptdCase tcase = classify_tptd(s.face_count, s.body.count);
  Decomposition d;
  switch (scheme) {
    case Scheme::five_fold:
      decompose_five_fold(cell, parity, d);
      break;
    case Scheme::six_fold:
      decompose_six_fold(cell, d);
      break;
    default:
      decompose_tptd(cell, s, d);
      break;
  }
  const TilingReport check = check_tiling(d, face_split_of(scheme, parity), &s);

  if (json) {
    JsonWriter j;
    j.begin_object();
    j.key("values").begin_array();
    for (double v : cell.values) j.value(v);
    j.end_array();
    j.key("scheme").value(to_string(scheme));
    if (scheme == Scheme::five_fold) j.key("parity").value(parity);
    j.key("case").value(to_string(tcase));
    j.key("s_f").value(s.face_count);
    j.key("s_b").value(s.body.count);
    j.key("face_saddles").begin_array();
    for (int f = 0; f < 6; ++f) {
      j.begin_object().key("face").value(f).key("status").value(to_string(s.face[f].status));
      if (s.face[f].status != FaceSaddleStatus::no_critical_point) {
        j.key("position");
        write_point(j, s.face[f].position);
        j.key("value").value(s.face[f].value);
      }
      j.end_object();
    }
    j.end_array();
    j.key("body_saddles").begin_array();
    for (int b = 0; b < s.body.count; ++b) {
      j.begin_object().key("index").value(b).key("position");
      write_point(j, s.body.position[b]);
      j.key("value").value(s.body.value[b]).end_object();
    }
    j.end_array();
    j.key("body_saddle_note").value(to_string(s.body.note));
    const auto& dec = d.decisions;
    j.key("decisions").begin_object();
    j.key("apex_face").value(dec.apex_face);
    j.key("small_pyramid_face").value(dec.small_pyramid_face);
    j.key("big_pyramid_face").value(dec.big_pyramid_face);
    j.key("collapsed_face").value(dec.collapsed_face);
    j.key("small_corner").value(dec.small_corner);
    j.key("big_corner").value(dec.big_corner);
    j.key("diamond_axis").value(dec.diamond_axis);
    j.key("fallback").value(dec.fallback);
    j.key("fallback_matches_reference").value(dec.fallback_matches_reference);
    j.end_object();
    j.key("vertices").begin_array();
    for (const auto& v : d.vertices) {
      j.begin_object().key("kind").value(to_string(v.kind)).key("index").value(v.index);
      j.key("position");
      write_point(j, v.position);
      j.key("value").value(v.value).end_object();
    }
    j.end_array();
    j.key("tets").begin_array();
    for (const auto& t : d.tets)
      j.begin_array().value(t[0]).value(t[1]).value(t[2]).value(t[3]).end_array();
    j.end_array();
    j.key("check").begin_object().key("ok").value(check.problem.empty());
    j.key("min_volume").value(check.min_volume).key("problem").value(check.problem).end_object();
    j.end_object();
    std::printf("%s\n", j.str().c_str());
    return 0;
  }

  std::printf("values:");
  for (double v : cell.values) std::printf(" %s", format_double(v).c_str());
  std::printf("\nface saddles (s_f = %d):\n", s.face_count);
  for (int f = 0; f < 6; ++f) {
    std::printf("  face %d: %s", f, to_string(s.face[f].status));
    if (s.face[f].status != FaceSaddleStatus::no_critical_point) {
      std::printf(" at %s value %s", point(s.face[f].position).c_str(),
                  format_double(s.face[f].value).c_str());
    }
    std::printf("\n");
  }
  std::printf("body saddles (s_b = %d, note %s):\n", s.body.count, to_string(s.body.note));
  for (int b = 0; b < s.body.count; ++b) {
    std::printf("  %s: at %s value %s\n", b == 0 ? "small" : "big",
                point(s.body.position[b]).c_str(), format_double(s.body.value[b]).c_str());
  }
  std::printf("TPTD case: %s\n", std::string(to_string(tcase)).c_str());
  std::printf("scheme: %s, %zu vertices, %zu tets\n", std::string(to_string(scheme)).c_str(),
              d.vertices.size(), d.tets.size());
  if (scheme == Scheme::tptd) {
    const auto& dec = d.decisions;
    if (dec.apex_face >= 0) std::printf("  apex face: %d\n", dec.apex_face);
    if (dec.diamond_axis >= 0) std::printf("  diamond diagonal axis: %d\n", dec.diamond_axis);
    if (dec.small_pyramid_face >= 0) {
      std::printf(
          "  pyramid faces: small %d, big %d; collapsed %d; small corner %d, big corner %d\n",
          dec.small_pyramid_face, dec.big_pyramid_face, dec.collapsed_face, dec.small_corner,
          dec.big_corner);
    }
    if (dec.fallback) {
      std::printf(
          "  fallback construction used: the paper's does not tile this cell; same PL topology"
          " as the paper's: %s (docs/decomposition.md)\n",
          dec.fallback_matches_reference ? "yes" : "NO");
    }
  }
  std::printf("vertices:\n");
  for (std::size_t i = 0; i < d.vertices.size(); ++i) {
    const auto& v = d.vertices[i];
    std::printf("  %2zu %-11s %d at %s value %s\n", i, std::string(to_string(v.kind)).c_str(),
                v.index, point(v.position).c_str(), format_double(v.value).c_str());
  }
  std::printf("tets:\n");
  for (const auto& t : d.tets) std::printf("  %d %d %d %d\n", t[0], t[1], t[2], t[3]);
  std::printf("check: %s (smallest tet volume %s)\n",
              check.problem.empty() ? "ok" : check.problem.c_str(),
              format_double(check.min_volume).c_str());
  return 0;
}

}  // namespace

TPTD_COMMAND("cell", "decompose one cell: saddles, TPTD case, vertices, tets", run_cell);

}  // namespace tptd::cli
