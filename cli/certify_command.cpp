// tptd certify: the exact trilinear topology of a volume at an isovalue (or of an interval
// volume) against the topology of a mesh, built here with one of our schemes or read from a file
// (docs/certify.md). verify/ computes, volume/ builds, io/ reads; this file joins them,
// certify_report.cpp formats.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.h"
#include "certify_report.h"
#include "command.h"
#include "tptd/io/read_mesh.h"
#include "tptd/verify/cell_pieces.h"
#include "tptd/verify/global_topology.h"
#include "tptd/verify/mesh_topology.h"
#include "tptd/volume/volume_mesh.h"
#include "volume_common.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd certify (INPUT | --synthetic NAME [--size N] [--seed S])\n"
    "                    (--iso W | --alpha A --beta B)\n"
    "                    [--mesh FILES [--mesh-frame world|index] | --scheme LIST]\n"
    "                    [--nudge up|down] [--cells] [--max-cells N] [--json] [--threads N]\n"
    "\n"
    "Certifies the topology of a mesh exactly: the Betti numbers (b0, b1, b2) of the trilinear\n"
    "S = {F = W} (--iso) or I = {A <= F <= B} (--alpha/--beta) on the grid's box, computed in\n"
    "exact arithmetic, against those of the mesh (vertices merged by exact coordinates).\n"
    "W, A, B are exact rationals: \"150.5\" is 301/2, \"1/3\" is one third; A may be -inf, B inf.\n"
    "Without --mesh the mesh is built here with each scheme of --scheme LIST (tptd, ctd, std,\n"
    "6fold, 5fold, comma-separated; default tptd), at the double nearest to each value (that\n"
    "double is what is certified; one report, or one JSON line, per scheme).\n"
    "--mesh FILE reads a triangle mesh (--iso) or a tet mesh (--alpha/--beta), format by\n"
    "extension, points in world coordinates (origin + spacing * index, as tptd writes them) or,\n"
    "with --mesh-frame index, in grid index coordinates. Several meshes (--mesh A,B or --mesh A\n"
    "--mesh B) are certified against one exact computation, one report each, in order.\n"
    "On a mismatch (or always with --cells) every cell is compared: the Z/2 Betti numbers of the\n"
    "mesh's elements inside the cell against the trilinear piece; the first --max-cells (10)\n"
    "wrong cells are listed with their MC33 configuration. Elements that fit no single cell skip\n"
    "the cells they meet.\n"
    "A mesh built here at a critical value (a sample, saddle or other critical value of the\n"
    "trilinear field) realizes the side just below it (the value minus an infinitesimal: a clean\n"
    "mesh); that side is certified, at the nearest regular value below (\"certified for w-\").\n"
    "--nudge up|down: at a critical value certify the nearest regular value above/below instead\n"
    "(a mesh built here is then built there).\n"
    "--json: one JSON object (keys in docs/certify.md). Inputs as for `tptd intervol --help`.\n"
    "exit status: 0 the topology matches, 1 it does not, 2 bad input, 3 a value is critical\n"
    "and the mesh is read from a file, or the value is no double (not regular: nothing\n"
    "certified; the nearest regular rationals are named), 4 the exact\n"
    "oracle could not decide some cell. With several schemes or meshes, the largest.\n";

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct CertifyArgs {
  std::vector<std::string> rest;  // for parse_volume_args
  std::string iso, alpha, beta;
  std::vector<std::string> meshes;  // --mesh, comma-separated and/or repeated
  std::vector<Scheme> schemes;      // --scheme, a comma-separated list (default tptd)
  bool json = false, all_cells = false;
  verify::MeshFrame frame = verify::MeshFrame::world;
  verify::Nudge nudge = verify::Nudge::none;
  std::size_t max_cells = 10;
};

CertifyArgs parse_certify_args(const std::vector<std::string>& args) {
  CertifyArgs c;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    if (s == "--iso")
      c.iso = option_value(args, i, s);
    else if (s == "--alpha")
      c.alpha = option_value(args, i, s);
    else if (s == "--beta")
      c.beta = option_value(args, i, s);
    else if (s == "--mesh")
      for (const std::string& m : split_commas_list(option_value(args, i, s))) {
        if (m.empty()) throw UsageError("--mesh: an empty file name");
        c.meshes.push_back(m);
      }
    else if (s == "--json")
      c.json = true;
    else if (s == "--cells")
      c.all_cells = true;
    else if (s == "--max-cells") {
      const std::string& v = option_value(args, i, s);
      const double n = parse_finite_double(v, s);
      if (n < 0 || n != std::floor(n) || n > 1e9) throw UsageError("--max-cells: expected a count");
      c.max_cells = std::size_t(n);
    } else if (s == "--mesh-frame") {
      const std::string& v = option_value(args, i, s);
      if (v == "world")
        c.frame = verify::MeshFrame::world;
      else if (v == "index")
        c.frame = verify::MeshFrame::index;
      else
        throw UsageError("--mesh-frame: expected world or index, got '" + v + "'");
    } else if (s == "--nudge") {
      const std::string& v = option_value(args, i, s);
      if (v == "up")
        c.nudge = verify::Nudge::up;
      else if (v == "down")
        c.nudge = verify::Nudge::down;
      else
        throw UsageError("--nudge: expected up or down, got '" + v + "'");
    } else if (s == "-o" || s == "--output" || s == "--stats" || s == "--msh22") {
      throw UsageError("unknown option '" + s + "' (tptd certify --help)");
    } else if (s == "--scheme") {
      std::string list = option_value(args, i, s) + ",";
      for (std::size_t at = 0, comma; (comma = list.find(',', at)) != std::string::npos;
           at = comma + 1) {
        Scheme scheme;
        if (!parse_scheme(list.substr(at, comma - at), scheme))
          throw UsageError(
              "--scheme: expected tptd, ctd, std, 6fold or 5fold (or a comma-separated list), "
              "got '" +
              list.substr(at, comma - at) + "'");
        c.schemes.push_back(scheme);
      }
    } else {
      c.rest.push_back(s);
    }
  }
  const bool interval = !c.alpha.empty() || !c.beta.empty();
  if (c.iso.empty() == !interval) throw UsageError("give either --iso W or --alpha A --beta B");
  if (interval && (c.alpha.empty() || c.beta.empty()))
    throw UsageError("an interval volume needs both --alpha A and --beta B (-inf / inf allowed)");
  if (!c.meshes.empty() && !c.schemes.empty())
    throw UsageError("give either --mesh FILE or --scheme, not both");
  if (c.schemes.empty()) c.schemes.push_back(Scheme::tptd);
  return c;
}

verify::Rational parse_value(const std::string& text, const char* what) {
  try {
    return verify::parse_rational(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(what) + ": not an exact number: '" + text + "' (" + e.what() +
                     ")");
  }
}

// The double a mesh is built at: the correctly rounded one for a decimal text (from_chars), else
// verify's approximation (which may be one unit off); either way that double is what is certified.
double nearest_double(const std::string& text, const verify::Rational& exact) {
  double d = 0;
  const char* first = text.data() + (!text.empty() && text[0] == '+');
  const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), d);
  if (ec == std::errc() && ptr == text.data() + text.size()) return d;
  return verify::rational_approx(exact);
}

Threshold make_threshold(const char* name, const std::string& text, double lo, double hi) {
  Threshold t;
  t.name = name;
  t.text = text;
  const std::string opt = std::string("--") + (name[0] == 'w'   ? "iso"
                                               : name[0] == 'A' ? "alpha"
                                                                : "beta");
  if (text == "-inf" || text == "inf" || text == "+inf" || text == "-infinity" ||
      text == "infinity") {
    if (name[0] == 'w') throw UsageError("--iso: must be finite");
    t.infinite = true;
    t.infinite_sign = text[0] == '-' ? -1 : 1;
    if ((t.infinite_sign < 0) != (name[0] == 'A'))
      throw UsageError(opt + ": only --alpha may be -inf and only --beta inf");
    // Every value beyond the data range is regular and gives the same sets.
    const double beyond =
        t.infinite_sign < 0 ? std::nextafter(lo, -INFINITY) : std::nextafter(hi, INFINITY);
    t.exact = verify::rational_from_double(beyond);
    t.built_at = t.infinite_sign * std::numeric_limits<double>::infinity();
    return t;
  }
  t.exact = parse_value(text, opt.c_str());
  t.built_at = nearest_double(text, t.exact);
  if (!std::isfinite(t.built_at))
    throw UsageError(opt + ": out of the double range: '" + text + "'");
  return t;
}

// A progress bar on stderr when it is a terminal and the stage lasts over a second.
class Progress {
 public:
  explicit Progress(const char* label) : label_(label), start_(now()), tty_(isatty(2) != 0) {}
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void operator()(double fraction) {
    if (!tty_ || now() - start_ < 1.0) return;
    const int width = 40, filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_, filled,
                 "########################################", width - filled, "",
                 static_cast<int>(fraction * 100 + 0.5));
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 70, "");
    shown_ = false;
  }

 private:
  const char* label_;
  double start_;
  bool tty_, shown_ = false;
};

// Stage lines on stderr when it is a terminal (long runs); nothing otherwise.
void stage(const char* what) {
  static const bool tty = isatty(2) != 0;
  if (!tty) return;
  std::fprintf(stderr, "\rtptd certify: %-70s", what);
  std::fflush(stderr);
}
void stage_done() {
  static const bool tty = isatty(2) != 0;
  if (tty) std::fprintf(stderr, "\r%90s\r", "");
}

// Bad mesh input: one line, exit 2 (through main's handler).
template <class Mesh, std::size_t N>
void check_mesh(const Mesh& m, const std::vector<std::array<std::uint32_t, N>>& elements,
                const Volume& v, verify::MeshFrame frame, const std::string& path) {
  if (elements.empty()) throw std::runtime_error(path + ": the mesh is empty");
  for (const Point3& p : m.points)
    for (double x : p)
      if (!std::isfinite(x))
        throw std::runtime_error(path + ": a point has a non-finite coordinate");
  for (const auto& e : elements)
    for (std::uint32_t i : e)
      if (i >= m.points.size())
        throw std::runtime_error(path + ": an element index (" + std::to_string(i) +
                                 ") is out of range (" + std::to_string(m.points.size()) +
                                 " points)");
  for (int a = 0; a < 3; ++a) {
    const double lo = frame == verify::MeshFrame::index ? 0 : v.origin[a];
    const double step = frame == verify::MeshFrame::index ? 1 : v.spacing[a];
    const double hi = lo + step * double(v.dims[a] - 1);
    const double tol = 1e-4 * step + 1e-6 * std::max(std::abs(lo), std::abs(hi));
    for (const Point3& p : m.points)
      if (p[a] < lo - tol || p[a] > hi + tol)
        throw std::runtime_error(
            path + ": mesh bounds do not fit the grid: " + "xyz"[a] + " = " + format_double(p[a]) +
            " outside [" + format_double(lo) + ", " + format_double(hi) + "]" +
            (frame == verify::MeshFrame::world ? " (--mesh-frame index for index coordinates)"
                                               : ""));
  }
}

// The mesh's topology against the trilinear one (in r), the cells where they differ, the report.
void certify_mesh(Result& r, const Volume& v, const TriMesh& tris, const TetMesh& tets,
                  const CertifyArgs& c, unsigned threads) {
  // Memory beyond the mesh itself: mesh_topology's incidences (about 13 bytes per triangle, 17 per
  // tet, 17 per point; 12 / 16 more per element when points are merged) and, on a mismatch, the
  // cell pass (8 bytes per element, 1 per sample). Stated up front on a terminal, and in the
  // message if an allocation fails.
  const double elements = double(r.kind == "isosurface" ? tris.triangles.size() : tets.tets.size());
  const double points = double(r.kind == "isosurface" ? tris.points.size() : tets.points.size());
  const double mb = ((r.kind == "isosurface" ? 13 : 17) * elements + 17 * points) / 1e6;
  const std::string what = "mesh topology (" + format_double(elements) +
                           (r.kind == "isosurface" ? " triangles" : " tets") + ", about " +
                           std::to_string(long(mb + 0.5)) + " MB)";
  stage(what.c_str());
  double t0 = now();
  try {
    r.mesh = r.kind == "isosurface" ? verify::mesh_topology(tris, threads)
                                    : verify::mesh_topology(tets, threads);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("out of memory in the " + what);
  }
  r.t_mesh_topology = now() - t0;
  stage_done();
  const bool broken = r.mesh->non_finite_points > 0 || r.mesh->bad_indices > 0;
  if (broken) {
    r.differs.push_back(r.mesh->non_finite_points ? "non_finite_coordinates" : "bad_indices");
  } else if (!r.mesh->betti_claimed) {
    r.differs.push_back("not_manifold");
  } else {
    const verify::Betti &a = r.trilinear, &b = r.mesh->betti;
    if (a.b0 != b.b0) r.differs.push_back("b0");
    if (a.b1 != b.b1) r.differs.push_back("b1");
    if (a.b2 != b.b2) r.differs.push_back("b2");
  }
  r.status = r.differs.empty() ? "match" : "mismatch";
  r.exit = r.differs.empty() ? 0 : 1;

  // A mesh built here with non-finite points cannot be placed in cells (files are refused earlier).
  if (!broken && (!r.differs.empty() || c.all_cells)) {
    verify::CellPiecesOptions co;
    co.frame = c.meshes.empty() ? verify::MeshFrame::world : c.frame;
    co.max_report = c.max_cells;
    Progress bar("certify: comparing cells");
    co.progress = [&](double f) { bar(f); };
    t0 = now();
    const auto& ths = r.thresholds;
    r.cells = r.kind == "isosurface"
                  ? verify::compare_cell_pieces(v, ths[0].result.isovalue, tris, co)
                  : verify::compare_cell_pieces(v, ths[0].result.isovalue, ths[1].result.isovalue,
                                                tets, co);
    bar.finish();
    r.t_cells = now() - t0;
    if (!r.cells->message.empty()) throw std::runtime_error("cell comparison: " + r.cells->message);
  }
  c.json ? write_certify_json(r) : print_certify_text(r);
  std::fflush(stdout);
}

int run_certify(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    }
  const CertifyArgs c = parse_certify_args(args);
  const VolumeArgs va = parse_volume_args(c.rest, "certify", AcceptedOptions{});
  const bool build = c.meshes.empty();
  Result r;
  r.source = va.synthetic.empty() ? va.input : "synthetic:" + va.synthetic;
  r.kind = c.iso.empty() ? "interval_volume" : "isosurface";
  r.mesh_source = build ? "scheme" : "file";
  for (std::size_t i = 0; build && i < c.schemes.size(); ++i)
    r.scheme += (i ? "," : "") + std::string(to_string(c.schemes[i]));

  stage("reading the volume");
  Volume v = load_volume(va, r.t_read);
  v.values = std::move(v.values).to_doubles();  // verify's Grid reads one sample at a time
  r.dims = v.dims;
  const auto [lo_it, hi_it] = std::minmax_element(v.values.begin(), v.values.end());
  const double lo = *lo_it, hi = *hi_it;
  const std::string range = "[" + format_double(lo) + ", " + format_double(hi) + "]";
  if (r.kind == "isosurface") {
    r.thresholds.push_back(make_threshold("w", c.iso, lo, hi));
    const verify::Rational& w = r.thresholds[0].exact;
    if (verify::compare_rationals(w, verify::rational_from_double(lo)) < 0 ||
        verify::compare_rationals(w, verify::rational_from_double(hi)) > 0)
      throw UsageError("--iso " + c.iso + " is outside the data range " + range);
  } else {
    r.thresholds.push_back(make_threshold("A", c.alpha, lo, hi));
    r.thresholds.push_back(make_threshold("B", c.beta, lo, hi));
    const verify::Rational &a = r.thresholds[0].exact, &b = r.thresholds[1].exact;
    if (verify::compare_rationals(a, b) >= 0) throw UsageError("--alpha must be less than --beta");
    if (verify::compare_rationals(a, verify::rational_from_double(hi)) > 0 ||
        verify::compare_rationals(b, verify::rational_from_double(lo)) < 0)
      throw UsageError("the interval [" + c.alpha + ", " + c.beta + "] misses the data range " +
                       range);
  }

  // Every mesh file is read and checked before any exact work (bad input fails fast). One mesh
  // is kept; several are read again in turn (one mesh in memory at a time).
  TriMesh file_tris;
  TetMesh file_tets;
  auto read_mesh = [&](const std::string& path) {
    stage(("reading the mesh " + path).c_str());
    const double t_mesh0 = now();
    if (r.kind == "isosurface") {
      file_tris = io::read_tri_mesh(path);
      check_mesh(file_tris, file_tris.triangles, v, c.frame, path);
    } else {
      file_tets = io::read_tet_mesh(path);
      check_mesh(file_tets, file_tets.tets, v, c.frame, path);
    }
    stage_done();
    return now() - t_mesh0;
  };
  for (const std::string& path : c.meshes) {
    r.t_mesh = read_mesh(path);
    if (c.meshes.size() > 1) {
      file_tris = {};
      file_tets = {};
    }
  }

  // The exact trilinear topology at each threshold (a nudge moves a critical one).
  stage("exact trilinear topology");
  double t0 = now();
  verify::GlobalOptions go;
  go.nudge = c.nudge;
  go.threads = va.threads;
  for (Threshold& t : r.thresholds) {
    // The requested value first (a critical one is reported or, with --nudge, moved) ...
    t.result = verify::global_topology(v, t.exact, go);
    if (!build || t.infinite || t.result.status != verify::GlobalStatus::certified) continue;
    // ... then, for a mesh built here, the double it is built at, which is what is certified
    // (with --nudge a critical double is moved too: at most a few rounds, each to a short dyadic).
    for (int round = 0; round < 4; ++round) {
      const double d = t.result.nudged ? verify::rational_approx(t.result.isovalue) : t.built_at;
      t.built_at = d;
      const verify::Rational dr = verify::rational_from_double(d);
      if (verify::compare_rationals(dr, t.result.isovalue) == 0) break;
      verify::GlobalTopology at_double = verify::global_topology(v, dr, go);
      t.not_a_double = true;
      t.double_critical = t.double_critical || at_double.nudged ||
                          at_double.status == verify::GlobalStatus::critical;
      at_double.requested = t.result.requested;
      if (t.result.nudged && !at_double.nudged) {
        at_double.nudged = true;
        at_double.witness = t.result.witness;
        at_double.regular_below = t.result.regular_below;
        at_double.regular_above = t.result.regular_above;
      }
      t.result = at_double;
      if (t.result.status != verify::GlobalStatus::certified) break;
    }
  }
  // A mesh built here at a critical double realizes the side just below it (every level taken as
  // L - eps, docs/volumes.md "Critical values"): without --nudge, that side is certified, at the
  // regular value below (no critical value lies in [regular_below, w), so every vertex value is
  // >= regular_below exactly when it is >= w).
  for (Threshold& t : r.thresholds) {
    if (!build || t.infinite || c.nudge != verify::Nudge::none ||
        t.result.status != verify::GlobalStatus::critical ||
        verify::compare_rationals(verify::rational_from_double(t.built_at), t.result.isovalue) != 0)
      continue;
    const verify::Rational below = t.result.regular_below.empty()
                                       ? verify::rational_from_double(std::nextafter(lo, -INFINITY))
                                       : verify::Rational{t.result.regular_below};
    verify::GlobalTopology at = verify::global_topology(v, below, go);
    if (at.status != verify::GlobalStatus::certified) continue;
    at.requested = t.result.requested;
    at.witness = t.result.witness;
    at.regular_below = t.result.regular_below;
    at.regular_above = t.result.regular_above;
    t.result = at;
    t.side_below = true;
  }
  r.t_trilinear = now() - t0;
  stage_done();
  for (const Threshold& t : r.thresholds)
    if (t.result.status == verify::GlobalStatus::bad_input)
      throw std::runtime_error(std::string(t.name) + ": " + t.result.message);
  for (const Threshold& t : r.thresholds)
    if (t.result.status == verify::GlobalStatus::critical) {
      r.status = "critical";
      r.exit = 3;
      r.message = std::string(t.name) + " = " + t.text + " is a critical value (" +
                  t.result.witness.kind + ")";
    }
  if (r.status.empty())
    for (const Threshold& t : r.thresholds)
      if (t.result.status == verify::GlobalStatus::undecided) {
        r.status = "undecided";
        r.exit = 4;
        r.message = std::string(t.name) + ": " + t.result.message;
      }
  if (!r.status.empty()) {  // one report (one per mesh file)
    for (std::size_t i = 0; i < std::max<std::size_t>(1, c.meshes.size()); ++i) {
      if (!build) r.mesh_file = c.meshes[i];
      c.json ? write_certify_json(r) : print_certify_text(r);
    }
    return r.exit;
  }
  if (r.kind == "isosurface") {
    r.trilinear = r.thresholds[0].result.surface;
    r.plus = r.thresholds[0].result.plus;
    r.minus = r.thresholds[0].result.minus;
  } else {
    r.trilinear = verify::interval_from_thresholds(r.thresholds[0].result, r.thresholds[1].result);
  }

  if (!build) {
    int exit = 0;
    for (const std::string& path : c.meshes) {
      Result rm = r;
      rm.mesh_file = path;
      if (c.meshes.size() > 1) rm.t_mesh = read_mesh(path);
      certify_mesh(rm, v, file_tris, file_tets, c, va.threads);
      exit = std::max(exit, rm.exit);
      file_tris = {};
      file_tets = {};
    }
    return exit;
  }
  int exit = 0;
  for (Scheme scheme : c.schemes) {
    Result rs = r;
    rs.scheme = std::string(to_string(scheme));
    TriMesh tris;
    TetMesh tets;
    const double t_mesh0 = now();
    volume::VolumeOptions o;
    o.scheme = scheme;
    o.threads = va.threads;
    Progress bar("certify: building the mesh");
    o.progress = [&](double f) { bar(f); };
    volume::VolumeStats s;
    if (r.kind == "isosurface")
      tris = volume::isosurface(v, r.thresholds[0].built_at, o, &s);
    else
      tets = volume::interval_volume(v, r.thresholds[0].built_at, r.thresholds[1].built_at, o, &s);
    bar.finish();
    rs.tptd_fallbacks = s.tptd_fallbacks;
    rs.t_mesh = now() - t_mesh0;
    certify_mesh(rs, v, tris, tets, c, va.threads);
    exit = std::max(exit, rs.exit);
  }
  return exit;
}

}  // namespace

TPTD_COMMAND("certify", "exact global topology of a mesh against the trilinear field", run_certify);

}  // namespace tptd::cli
