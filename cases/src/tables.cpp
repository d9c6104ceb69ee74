#include "tptd/cases/tables.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tptd/cases/catalogue.h"
#include "tptd/cases/cell_checks.h"
#include "tptd/cases/cell_stream.h"
#include "tptd/cases/ctd.h"
#include "tptd/cases/mc33.h"
#include "tptd/cases/pictures.h"
#include "tptd/cases/symmetry.h"
#include "tptd/cases/text.h"
#include "tptd/saddles.h"
#include "tptd/text/csv.h"
#include "tptd/text/json_writer.h"
#include "tptd/text/number.h"
#include "tptd/verify/certificate.h"

namespace tptd::cases {

bool write_file(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path(), ec);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return false;
    out << content;
    if (!out) return false;
  }
  fs::rename(tmp, p, ec);
  return !ec;
}

bool impossible_counts(int s_f, int s_b) {
  return s_f == 5 || (s_b == 2 && s_f < 6);
}

Census census(std::uint64_t seed, long n) {
  Census c;
  c.seed = seed;
  c.cells = n;
  const verify::AnalysisOptions ao{false, false, false};
  for (int fam = 0; fam < 2; ++fam)
    for (long i = 0; i < n; ++i) {
      Cell cell;
      if (fam == 0) {
        cell = random_cell(seed, std::uint64_t(i));
      } else {
        std::uint64_t s = splitmix64(seed ^ 0x696e7400000000ull ^ std::uint64_t(i));
        for (double& v : cell.values) {
          s = splitmix64(s);
          v = double(std::int64_t(s % 19) - 9);
        }
      }
      const auto a = verify::analyze_exact(cell, nullptr, ao);
      const auto s = cell_saddles(cell);
      if (!a.degeneracies.empty())
        ++c.degenerate[fam];
      else
        ++c.exact_nondegenerate[fam][a.face_count][a.body_count];
      ++c.exact[fam][a.face_count][a.body_count];
      ++c.dbl[fam][s.face_count][s.body.count];
      c.impossible_exact += impossible_counts(a.face_count, a.body_count);
      c.impossible_double += impossible_counts(s.face_count, s.body.count);
    }
  return c;
}

namespace {
const char* kFamily[2] = {"uniform [-1,1]", "integers [-9,9]"};
}

std::string census_csv(const Census& c) {
  std::ostringstream os;
  os << "family,s_f,s_b,paper_says,cells_exact,cells_exact_nondegenerate,cells_double\n";
  for (int fam = 0; fam < 2; ++fam)
    for (int f = 0; f <= 6; ++f)
      for (int b = 0; b <= 2; ++b) {
        if (!c.exact[fam][f][b] && !c.dbl[fam][f][b] && !impossible_counts(f, b)) continue;
        os << text::csv_field(kFamily[fam]) << "," << f << "," << b << ","
           << (impossible_counts(f, b) ? "impossible" : "possible") << "," << c.exact[fam][f][b]
           << "," << c.exact_nondegenerate[fam][f][b] << "," << c.dbl[fam][f][b] << "\n";
      }
  return os.str();
}

std::string census_text(const Census& c) {
  std::ostringstream os;
  os << "census: seed " << c.seed << ", " << c.cells << " cells per family\n";
  for (int fam = 0; fam < 2; ++fam) {
    os << "  " << kFamily[fam] << " (" << c.degenerate[fam] << " degenerate cells)\n"
       << "    s_f  s_b  paper       exact  (non-degenerate)   double\n";
    for (int f = 0; f <= 6; ++f)
      for (int b = 0; b <= 2; ++b) {
        if (!c.exact[fam][f][b] && !c.dbl[fam][f][b] && !impossible_counts(f, b)) continue;
        char buf[160];
        std::snprintf(buf, sizeof buf, "    %3d  %3d  %-10s %8ld  (%8ld)        %8ld\n", f, b,
                      impossible_counts(f, b) ? "impossible" : "", c.exact[fam][f][b],
                      c.exact_nondegenerate[fam][f][b], c.dbl[fam][f][b]);
        os << buf;
      }
  }
  os << "impossible combinations met: " << c.impossible_exact << " (exact), " << c.impossible_double
     << " (double)\n";
  return os.str();
}

namespace {

std::string betti(const verify::Betti& b) {
  return "(" + std::to_string(b.b0) + "," + std::to_string(b.b1) + "," + std::to_string(b.b2) + ")";
}

struct SchemeResult {
  std::string scheme;
  int tets = 0;
  std::string result;  // "ok", "fails k/n", "undecided", "invalid"
};

struct EntryFacts {
  const CatalogueCell* entry = nullptr;
  int s_f = 0, s_b = 0;
  std::string exact_case, variant;
  Mc33AtIsovalue mc;
  std::vector<SchemeResult> schemes;
  double picture_isovalue = 0;  // mc33: the isovalue; others: the interval with the richest surface
  std::string std_result;       // std entries: STD's certificate at the isovalue
};

SchemeResult certify_row(const Cell& cell, Scheme scheme) {
  SchemeResult r;
  r.scheme = std::string(to_string(scheme));
  const auto c = verify::certify(cell, scheme);
  r.tets = int(c.decomposition.tets.size());
  if (c.certified())
    r.result = "ok";
  else if (!c.validity.ok())
    r.result = "invalid";
  else if (!c.failing_rows().empty())
    r.result =
        "fails " + std::to_string(c.failing_rows().size()) + "/" + std::to_string(c.rows.size());
  else
    r.result = "undecided";
  return r;
}

EntryFacts facts(const CatalogueCell& e) {
  EntryFacts f;
  f.entry = &e;
  const auto a = verify::analyze_exact(e.cell, nullptr, {false, false, false});
  f.s_f = a.face_count;
  f.s_b = a.body_count;
  f.variant = tptd_variant(e.cell, a);
  const CellSaddles s = cell_saddles(e.cell);
  f.exact_case = std::string(to_string(classify_tptd(a.face_count, a.body_count)));
  (void)s;
  if (std::string(e.kind) == "mc33") {
    f.mc = mc33_at(e.cell, e.isovalue, a);
    f.picture_isovalue = e.isovalue;
  } else if (std::string(e.kind) == "std") {
    f.picture_isovalue = e.isovalue;
    const int j = interval_containing(a, e.isovalue);
    const CheckResult check =
        j < 0 ? CheckResult{CheckKind::undecided, "isovalue at a critical value"}
              : std_check(e.cell, j);
    f.std_result = check.certified() ? "ok" : check.detail;
  } else {
    int best = -1;
    const auto m = verify::morse_topology(a);
    for (int j = 0; j <= a.level_count; ++j) {
      if (!a.isovalue_text[j].empty() || !m[j].decided()) continue;
      const int score = m[j].surface.b0 + 2 * m[j].surface.b1;
      if (best < 0 || score > best) {
        best = score;
        f.picture_isovalue = a.isovalue[j];
      }
    }
  }
  for (Scheme sc : {Scheme::five_fold, Scheme::six_fold, Scheme::tptd})
    f.schemes.push_back(certify_row(e.cell, sc));
  return f;
}

std::string symmetries_csv() {
  std::ostringstream os;
  os << "index,map,determinant,corner_images,face_images,edge_images,inverse\n";
  for (const auto& g : cube_symmetries()) {
    auto list = [](const auto& arr) {
      std::string s;
      for (size_t i = 0; i < arr.size(); ++i) s += (i ? " " : "") + std::to_string(arr[i]);
      return s;
    };
    os << g.index << "," << g.name() << "," << g.determinant << "," << list(g.corner) << ","
       << list(g.face) << "," << list(g.edge) << "," << inverse(g).index << "\n";
  }
  return os.str();
}

std::string sign_classes_csv() {
  std::ostringstream os;
  os << "mask,positive_corners,class48,representative48,symmetry48,class48c,representative48c,"
        "symmetry48c,"
        "complement48c,lorensen_case,representative24c,symmetry24c,complement24c\n";
  const auto& a = sign_classes(SignGroup::full48);
  const auto& b = sign_classes(SignGroup::full48_complement);
  const auto& c = sign_classes(SignGroup::rotations_complement);
  for (int m = 0; m < 256; ++m) {
    os << m << "," << text::csv_field(corner_list(m)) << "," << a[m].class_index << ","
       << a[m].representative << "," << a[m].to_representative.symmetry << "," << b[m].class_index
       << "," << b[m].representative << "," << b[m].to_representative.symmetry << ","
       << int(b[m].to_representative.complement) << "," << lorensen_case(m) << ","
       << c[m].representative << "," << c[m].to_representative.symmetry << ","
       << int(c[m].to_representative.complement) << "\n";
  }
  return os.str();
}

std::string catalogue_csv(const std::vector<EntryFacts>& all) {
  std::ostringstream os;
  os << "id,kind,label,values,isovalue,configuration,betti_plus,betti_minus,betti_surface,s_f,s_b,"
        "tptd_case,"
        "tptd_variant,tets_5fold,tets_6fold,tets_tptd,cert_5fold,cert_6fold,cert_tptd,cert_std_at_"
        "isovalue\n";
  for (const auto& f : all) {
    const bool mc = std::string(f.entry->kind) == "mc33";
    const bool st = std::string(f.entry->kind) == "std";
    os << f.entry->id << "," << f.entry->kind << "," << text::csv_field(f.entry->label) << ","
       << values_text(f.entry->cell) << ","
       << (mc || st ? text::format_double_fixed(f.entry->isovalue) : "") << ","
       << (mc ? f.mc.name : "") << ","
       << (mc ? text::csv_field(betti(f.mc.topology.plus.betti)) : "") << ","
       << (mc ? text::csv_field(betti(f.mc.topology.minus.betti)) : "") << ","
       << (mc ? text::csv_field(betti(f.mc.topology.surface)) : "") << "," << f.s_f << "," << f.s_b
       << "," << f.exact_case << "," << text::csv_field(f.variant);
    for (const auto& s : f.schemes) os << "," << s.tets;
    for (const auto& s : f.schemes) os << "," << s.result;
    os << "," << text::csv_field(f.std_result) << "\n";
  }
  return os.str();
}

std::string catalogue_json(const std::vector<EntryFacts>& all) {
  std::ostringstream os;
  os << "{\"generated_by\":\"tptd cases regenerate\",\"entries\":[";
  bool first = true;
  for (const auto& f : all) {
    const bool mc = std::string(f.entry->kind) == "mc33";
    os << (first ? "\n" : ",\n") << "{\"id\":" << text::json_string(f.entry->id)
       << ",\"kind\":" << text::json_string(f.entry->kind)
       << ",\"label\":" << text::json_string(f.entry->label) << ",\"values\":[";
    first = false;
    for (int k = 0; k < 8; ++k)
      os << (k ? "," : "") << text::format_double_fixed(f.entry->cell.values[k]);
    os << "]";
    if (mc) {
      os << ",\"isovalue\":" << text::format_double_fixed(f.entry->isovalue)
         << ",\"configuration\":" << text::json_string(f.mc.name)
         << ",\"confirmed_by_method_m\":" << (f.mc.confirmed ? "true" : "false")
         << ",\"betti\":{\"plus\":[" << f.mc.topology.plus.betti.b0 << ","
         << f.mc.topology.plus.betti.b1 << "," << f.mc.topology.plus.betti.b2 << "],\"minus\":["
         << f.mc.topology.minus.betti.b0 << "," << f.mc.topology.minus.betti.b1 << ","
         << f.mc.topology.minus.betti.b2 << "],\"surface\":[" << f.mc.topology.surface.b0 << ","
         << f.mc.topology.surface.b1 << "," << f.mc.topology.surface.b2 << "]}";
    }
    if (std::string(f.entry->kind) == "std")
      os << ",\"isovalue\":" << text::format_double_fixed(f.entry->isovalue)
         << ",\"std_certificate\":" << text::json_string(f.std_result);
    os << ",\"s_f\":" << f.s_f << ",\"s_b\":" << f.s_b
       << ",\"tptd_case\":" << text::json_string(f.exact_case)
       << ",\"tptd_variant\":" << text::json_string(f.variant) << ",\"schemes\":{";
    for (size_t i = 0; i < f.schemes.size(); ++i)
      os << (i ? "," : "") << text::json_string(f.schemes[i].scheme)
         << ":{\"tets\":" << f.schemes[i].tets
         << ",\"certificate\":" << text::json_string(f.schemes[i].result) << "}";
    os << "}}";
  }
  os << "\n]}\n";
  return os.str();
}

std::string md_cell(const Cell& c) {
  return "`" + values_text(c) + "`";
}

std::string cases_md(const std::vector<EntryFacts>& all, const Census& cen) {
  std::ostringstream os;
  os << "# The case catalogue\n\n"
        "Generated by `tptd cases regenerate` from `cases/` (never edit by hand; a test "
        "regenerates it\n"
        "and fails on any difference). The representative cells were found by `tptd cases search`\n"
        "(targeted random search over short decimals, then greedy shrinking to fewer digits and "
        "fewer\n"
        "distinct values) and are compiled in from `cases/src/generated/catalogue_cells.inc`; the "
        "CTD\n"
        "entries (one cell per CTD per-cell choice, two-cell TPTD/STD blocks) by `tptd cases "
        "search-ctd`,\n"
        "from `cases/src/generated/ctd_cells.inc`. `tptd prove` certifies every entry.\n"
        "Machine-readable: `cases/tables/catalogue.csv`, `catalogue.json`, `ctd.csv`, "
        "`sign_classes.csv`,\n"
        "`symmetries.csv`, `census.csv`. Corner `k` is at `(k&1, (k>>1)&1, (k>>2)&1)`.\n\n";
  os << "## Symmetries and sign classes\n\n"
        "The cube has 48 symmetries (24 rotations, 24 with a reflection), listed with their "
        "actions on\n"
        "corners, faces and edges in `symmetries.csv`. The 256 corner sign patterns fall into "
     << sign_class_count(SignGroup::full48) << " classes under the 48 symmetries, "
     << sign_class_count(SignGroup::full48_complement) << " with complement too, and "
     << sign_class_count(SignGroup::rotations_complement)
     << " under rotations and complement (Lorensen's cases 0-14; 11 and 14 are mirror images, "
        "which is why\n"
        "Marching Cubes 33 counts up to rotations). `sign_classes.csv` gives, for every pattern, "
        "its class\n"
        "and representative in each group and the transform (symmetry index, then complement) that "
        "maps it\n"
        "to the representative.\n\n"
        "| Lorensen case | representative | positive corners | patterns |\n|---|---|---|---|\n";
  for (int c = 0; c < 15; ++c) {
    int count = 0;
    for (int m = 0; m < 256; ++m) count += lorensen_case(m) == c;
    os << "| " << c << " | " << lorensen_representative(c) << " | "
       << corner_list(lorensen_representative(c)) << " | " << count << " |\n";
  }
  os << "\n## Marching Cubes 33 configurations\n\n"
        "One cell per configuration at isovalue 0, labelled by the oracle's method C (corner "
        "signs, exact\n"
        "face tests, exact interior test) and confirmed by method M (stratified Morse theory): "
        "the\n"
        "Betti numbers and corner partitions of U+, U- and S agree. Conventions: the marked "
        "corners are\n"
        "the minority sign (positive in 4-4 patterns); 12.2 and 12.3 are mirror images (12.2: with "
        "the\n"
        "marked chain a-m-b and the lonely marked corner i joined on a face to x, the other y,\n"
        "det[x-m, y-m, i-m] > 0). Certificates: `ok` = certified on every isovalue interval of the "
        "cell;\n"
        "`fails k/n` = PL topology differs from the trilinear one on k of the n intervals.\n\n"
        "| configuration | corner values (isovalue 0) | U+ | U- | S | TPTD case | 5-fold | 6-fold "
        "| TPTD |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  int found = 0;
  for (const auto& n : verify::mc33_configuration_names()) {
    const EntryFacts* hit = nullptr;
    for (const auto& f : all)
      if (std::string(f.entry->kind) == "mc33" && f.entry->label == n) hit = &f;
    if (!hit) {
      os << "| " << n << " | *not found* | | | | | | | |\n";
      continue;
    }
    ++found;
    os << "| " << n << (hit->mc.name == n ? "" : " (label now " + hit->mc.name + ")") << " | "
       << md_cell(hit->entry->cell) << " | " << betti(hit->mc.topology.plus.betti) << " | "
       << betti(hit->mc.topology.minus.betti) << " | " << betti(hit->mc.topology.surface) << " | "
       << hit->exact_case << " | " << hit->schemes[0].result << " | " << hit->schemes[1].result
       << " | " << hit->schemes[2].result << " |\n";
  }
  os << "\n"
     << found << " of " << verify::mc33_configuration_names().size()
     << " configurations have a representative.\n";
  os << "\n## TPTD cases and sub-choices\n\n"
        "One cell per TPTD case, exact `(s_f, s_b)` combination and sub-choice (case (iv): the "
        "diamond's\n"
        "axis or the fallback; case (v): one or two body saddles, whether the partner critical "
        "point of a\n"
        "lone body saddle is the bigger or the smaller one, the fallback). Tets per scheme: "
        "5-fold,\n"
        "6-fold, TPTD.\n\n"
        "| variant | corner values | s_f | s_b | tets | 5-fold | 6-fold | TPTD "
        "|\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : all) {
    if (std::string(f.entry->kind) == "mc33" || std::string(f.entry->kind) == "std") continue;
    os << "| " << f.entry->label
       << (std::string(f.entry->kind) == "known_gap" ? " **(known gap)**" : "") << " | "
       << md_cell(f.entry->cell) << " | " << f.s_f << " | " << f.s_b << " | " << f.schemes[0].tets
       << "/" << f.schemes[1].tets << "/" << f.schemes[2].tets << " | " << f.schemes[0].result
       << " | " << f.schemes[1].result << " | " << f.schemes[2].result << " |\n";
  }
  {
    const char* expected[] = {"i",
                              "ii s_f=1",
                              "ii s_f=2",
                              "ii s_f=3",
                              "ii s_f=4",
                              "iii s_f=0",
                              "iii s_f=1",
                              "iii s_f=2",
                              "iii s_f=3",
                              "iii s_f=4",
                              "iv diamond axis 0",
                              "iv diamond axis 1",
                              "iv diamond axis 2",
                              "iv fallback (matches)",
                              "iv fallback (no match)",
                              "v s_b=1 partner big",
                              "v s_b=1 partner small",
                              "v s_b=1 no partner",
                              "v s_b=1 partner big fallback (matches)",
                              "v s_b=1 partner small fallback (matches)",
                              "v s_b=2",
                              "v s_b=2 fallback (matches)",
                              "v s_b=2 fallback (no match)"};
    std::string missing;
    for (const char* e : expected) {
      bool hit = false;
      for (const auto& f : all) hit |= f.entry->label == std::string(e);
      if (!hit) missing += std::string(missing.empty() ? "" : ", ") + "`" + e + "`";
    }
    os << "\nVariants the search did not meet in a non-degenerate cell (cells whose exact and "
          "double saddle\n"
          "counts agree and where the oracle reports no degeneracy): "
       << (missing.empty() ? "none" : missing)
       << ". `iii s_f=0` (a body saddle without face saddles) occurs only in degenerate cells (see "
          "the\n"
          "census below); a lone body saddle without a partner critical point needs a zero xyz\n"
          "coefficient.\n";
  }
  os << "\n## STD cases\n\n"
        "One cell and isovalue per STD case (volume branch, core/include/tptd/std_single.h) met by "
        "the search\n"
        "(integer cells, every interval's exact isovalue); STD keeps the topology at that isovalue "
        "only.\n"
        "\"STD at w\": the proof run's STD check at that isovalue (the oracle's STD face rule: "
        "every face\n"
        "split at its saddle exactly when ambiguous at w, else along the Kuhn diagonal; exact "
        "positivity,\n"
        "exact volume 1, topology at w). CTD entries: the next section.\n\n"
        "| STD case | corner values | isovalue | TPTD case | STD at w |\n|---|---|---|---|---|\n";
  for (const auto& f : all) {
    if (std::string(f.entry->kind) != "std") continue;
    os << "| " << f.entry->label << " | " << md_cell(f.entry->cell) << " | "
       << text::format_double_fixed(f.entry->isovalue) << " | " << f.exact_case << " | "
       << f.std_result << " |\n";
  }
  os << ctd_markdown();
  os << "\nKnown gaps are cells of the documented gap (docs/decomposition.md, \"When the paper's\n"
        "construction does not tile\"): the paper's construction cannot be embedded and no tested\n"
        "alternative has its topology, so TPTD is wrong on some interval. `tptd prove "
        "--known-gaps`\n"
        "certifies them (and fails).\n";
  os << "\n## Pictures\n\n"
        "Each picture (generated by `tptd cases regenerate`, SVG in `docs/cases/`) shows, left to "
        "right: the\n"
        "cube with its corners (red above the isovalue, blue below), face saddles (green squares), "
        "body\n"
        "saddles (orange diamonds) and the edges of the TPTD tetrahedra; the PL isosurface of the "
        "TPTD\n"
        "decomposition; the trilinear isosurface (marching tetrahedra on a 5x5x5 Kuhn grid, for\n"
        "comparison only). Entries without an isovalue are drawn at the interval whose trilinear "
        "surface\n"
        "has the most components and tunnels. The CTD entries have no pictures (the picture "
        "generator\n"
        "draws TPTD on one cell).\n\n";
  for (const auto& f : all) {
    const std::string k = f.entry->kind;
    if (k == "known_gap" || k == "counterexample") continue;
    os << "### " << f.entry->label << "\n\n![" << f.entry->id << "](cases/" << f.entry->id
       << ".svg)\n\n";
  }
  os << "\n## Combinations the paper says cannot occur\n\n"
        "Exact counts by the oracle and double counts by core, "
     << cen.cells << " seeded cells per family (`tptd cases census --cells " << cen.cells
     << " --seed " << cen.seed
     << "`; larger runs: see docs/proof.md). \"non-degenerate\": cells with no degeneracy reported "
        "by the\n"
        "oracle (equal corner values on an edge, a saddle exactly on a face boundary, ...):\n\n"
        "| family | s_f | s_b | paper | exact | exact, non-degenerate | double "
        "|\n|---|---|---|---|---|---|---|\n";
  for (int fam = 0; fam < 2; ++fam)
    for (int f = 0; f <= 6; ++f)
      for (int b = 0; b <= 2; ++b) {
        if (!cen.exact[fam][f][b] && !cen.dbl[fam][f][b] && !impossible_counts(f, b)) continue;
        os << "| " << kFamily[fam] << " | " << f << " | " << b << " | "
           << (impossible_counts(f, b) ? "impossible" : "") << " | " << cen.exact[fam][f][b]
           << " | " << cen.exact_nondegenerate[fam][f][b] << " | " << cen.dbl[fam][f][b] << " |\n";
      }
  os << "\nImpossible combinations met: " << cen.impossible_exact << " exact, "
     << cen.impossible_double << " double.\n";
  return os.str();
}

}  // namespace

std::vector<GeneratedFile> generate_tables() {
  std::vector<EntryFacts> all;
  for (const auto& e : catalogue_cells()) all.push_back(facts(e));
  for (const auto& e : known_gap_cells()) all.push_back(facts(e));
  const Census cen = census(1, 20000);
  std::vector<GeneratedFile> files;
  files.push_back({"cases/tables/symmetries.csv", symmetries_csv()});
  files.push_back({"cases/tables/sign_classes.csv", sign_classes_csv()});
  files.push_back({"cases/tables/catalogue.csv", catalogue_csv(all)});
  files.push_back({"cases/tables/catalogue.json", catalogue_json(all)});
  files.push_back({"cases/tables/census.csv", census_csv(cen)});
  files.push_back({"cases/tables/ctd.csv", ctd_csv()});
  files.push_back({"docs/cases.md", cases_md(all, cen)});
  for (const auto& f : all) {
    if (std::string(f.entry->kind) == "known_gap" || std::string(f.entry->kind) == "counterexample")
      continue;
    files.push_back({"docs/cases/" + std::string(f.entry->id) + ".svg",
                     cell_svg(f.entry->cell, f.picture_isovalue,
                              f.entry->id + std::string(": ") + f.entry->label)});
  }
  return files;
}

}  // namespace tptd::cases
