#include "volume_common.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>

#include "args.h"
#include "tptd/volume/synthetic.h"

#include "tptd/io/read_volume.h"
#include "tptd/io/write_mesh.h"

namespace tptd::cli {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::size_t parse_size(const std::string& text, const char* what) {
  std::size_t v = 0;
  if (text.empty()) throw UsageError(std::string(what) + ": expected a positive integer");
  for (char c : text) {
    if (c < '0' || c > '9' || v > (std::size_t(1) << 40))
      throw UsageError(std::string(what) + ": expected a positive integer, got '" + text + "'");
    v = v * 10 + std::size_t(c - '0');
  }
  return v;
}

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',' || c == 'x') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// Fails early (before any work) when the output's directory is missing or not writable; the
// writer still reports anything else.
void check_output_directory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    throw std::runtime_error(path + ": cannot write into directory '" + dir + "'");
}

}  // namespace

double parse_bound(const std::string& text, const char* what) {
  if (text == "-inf" || text == "-infinity") return -INFINITY;
  if (text == "inf" || text == "+inf" || text == "infinity") return INFINITY;
  return parse_finite_double(text, what);
}

VolumeArgs parse_volume_args(const std::vector<std::string>& args, const char* command) {
  VolumeArgs a;
  const std::string_view cmd = command;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](const char* name) -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(std::string(name) + " needs a value");
      return args[++i];
    };
    if (s == "--synthetic") a.synthetic = value("--synthetic");
    else if (s == "--size") a.size = parse_size(value("--size"), "--size");
    else if (s == "--seed") a.seed = parse_size(value("--seed"), "--seed");
    else if (s == "--dims") a.raw_dims = value("--dims"), a.raw = true;
    else if (s == "--type") a.raw_type = value("--type"), a.raw = true;
    else if (s == "--spacing") a.raw_spacing = value("--spacing");
    else if (s == "--big-endian") a.big_endian = true;
    else if (s == "--header-bytes") a.header_bytes = parse_size(value("--header-bytes"), s.c_str());
    else if (s == "--scheme") {
      if (!parse_scheme(value("--scheme"), a.scheme))
        throw UsageError("--scheme: expected tptd, ctd, std, 6fold or 5fold, got '" + args[i] + "'");
    } else if (s == "--threads" || s == "-j") {
      a.threads = static_cast<unsigned>(parse_size(value("--threads"), "--threads"));
    } else if (s == "-o" || s == "--output") {
      a.output = value("-o");
    } else if (s == "--msh22") {
      a.msh22 = true;
    } else if (s == "--compress" && cmd != "isosurface") {
      a.compress = true;
    } else if (s == "--stats") {
      const std::string& f = value("--stats");
      if (f == "table") a.stats = StatsFormat::table;
      else if (f == "json") a.stats = StatsFormat::json;
      else if (f == "none") a.stats = StatsFormat::none;
      else throw UsageError("--stats: expected table, json or none, got '" + f + "'");
    } else if ((s == "--alpha") && cmd != "isosurface") {
      a.alpha = parse_bound(value("--alpha"), "--alpha");
      a.have_alpha = true;
    } else if ((s == "--beta") && cmd != "isosurface") {
      a.beta = parse_bound(value("--beta"), "--beta");
      a.have_beta = true;
    } else if (s == "--iso" && cmd != "intervol") {
      a.iso = parse_finite_double(value("--iso"), "--iso");
      a.have_iso = true;
    } else if (!s.empty() && s[0] == '-' && s != "-") {
      std::string msg = "unknown option '";
      msg += s;
      msg += "' (tptd ";
      msg += cmd;
      msg += " --help)";
      throw UsageError(msg);
    } else {
      if (!a.input.empty()) throw UsageError("more than one input file");
      a.input = s;
    }
  }
  if (a.input.empty() == a.synthetic.empty())
    throw UsageError("give exactly one of INPUT or --synthetic NAME");
  if (!a.synthetic.empty() && !volume::find_synthetic(a.synthetic)) {
    std::string names;
    for (const auto& v : volume::synthetic_volumes()) {
      names += ' ';
      names += v.name;
    }
    std::string msg = "unknown synthetic volume '";
    msg += a.synthetic;
    msg += "'; choose one of:";
    msg += names;
    throw UsageError(msg);
  }
  if (!a.synthetic.empty() && a.size == 0) a.size = volume::find_synthetic(a.synthetic)->default_size;
  if (!a.synthetic.empty() && (a.size < 2 || a.size > 1024))
    throw UsageError("--size must be in 2..1024");
  if (a.raw && a.raw_dims.empty()) throw UsageError("raw input needs --dims NX,NY,NZ");
  if (a.have_alpha && a.have_beta && a.alpha > a.beta)
    throw UsageError("--alpha " + format_double(a.alpha) + " is greater than --beta " +
                     format_double(a.beta));
  return a;
}

Volume load_volume(const VolumeArgs& a, double& seconds) {
  const double t0 = now();
  Volume v;
  if (!a.synthetic.empty()) {
    v = volume::make_synthetic(a.synthetic, a.size, a.seed);
  } else {
    if (a.raw) {
      io::RawOptions o;
      const auto d = split_commas(a.raw_dims);
      if (d.size() != 3) throw UsageError("--dims: expected NX,NY,NZ");
      for (int k = 0; k < 3; ++k) o.dims[k] = parse_size(d[k], "--dims");
      if (!io::parse_sample_type(a.raw_type, o.type))
        throw UsageError("--type: unknown sample type '" + a.raw_type + "'");
      o.big_endian = a.big_endian;
      o.header_bytes = a.header_bytes;
      if (!a.raw_spacing.empty()) {
        const auto sp = split_commas(a.raw_spacing);
        if (sp.size() != 3) throw UsageError("--spacing: expected SX,SY,SZ");
        for (int k = 0; k < 3; ++k) o.spacing[k] = parse_finite_double(sp[k], "--spacing");
      }
      v = io::read_raw(a.input, o);
    } else {
      v = io::read_volume(a.input);
    }
  }
  try {
    volume::check_volume(v);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error((a.input.empty() ? a.synthetic : a.input) + ": " + e.what());
  }
  seconds = now() - t0;
  return v;
}

Progress::Progress(const char* label) : label_(label), start_(now()), tty_(isatty(2) != 0) {}
Progress::~Progress() { finish(); }
void Progress::operator()(double fraction) {
  if (!tty_ || now() - start_ < 1.0) return;
  const int width = 40, filled = static_cast<int>(fraction * width + 0.5);
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_, filled,
               "########################################", width - filled, "",
               static_cast<int>(fraction * 100 + 0.5));
  std::fflush(stderr);
  shown_ = true;
}
void Progress::finish() {
  if (shown_) std::fprintf(stderr, "\r%*s\r", 60, "");
  shown_ = false;
}

void check_tet_output(const VolumeArgs& a) {
  if (a.output.empty()) return;
  if (io::tet_format_for(a.output, a.msh22) != io::TetFormat::vtu && a.compress)
    throw UsageError("--compress needs a .vtu output");
  check_output_directory(a.output);
}

void check_tri_output(const VolumeArgs& a) {
  if (a.output.empty()) return;
  (void)io::surface_format_for(a.output);
  check_output_directory(a.output);
}

double write_tets(const VolumeArgs& a, const TetMesh& m) {
  if (a.output.empty()) return 0;
  const double t0 = now();
  io::write_tet_mesh(a.output, m, io::tet_format_for(a.output, a.msh22), {a.threads, a.compress});
  return now() - t0;
}

double write_tris(const VolumeArgs& a, const TriMesh& m) {
  if (a.output.empty()) return 0;
  const double t0 = now();
  io::write_tri_mesh(a.output, m, io::surface_format_for(a.output), {a.threads, false});
  return now() - t0;
}

void print_stats(const char* command, const VolumeArgs& a, const Volume& v, const volume::VolumeStats& s,
                 double seconds_read, double seconds_write) {
  const std::string source = a.synthetic.empty() ? a.input : "synthetic:" + a.synthetic;
  const std::string cmd = command;
  if (a.stats == StatsFormat::none) return;
  if (a.stats == StatsFormat::json) {
    std::ostringstream o;
    o << "{\"command\": \"" << cmd << "\", \"input\": \"";
    for (char c : source) {
      if (c == '"' || c == '\\') o << '\\';
      o << c;
    }
    o << "\", \"dims\": [" << v.dims[0] << ", " << v.dims[1] << ", " << v.dims[2]
      << "], \"scheme\": \"" << to_string(a.scheme) << "\"";
    auto num = [](double x) {
      if (std::isinf(x)) return std::string(x < 0 ? "\"-inf\"" : "\"inf\"");
      return format_double(x);
    };
    if (cmd == "intervol") o << ", \"alpha\": " << num(a.alpha) << ", \"beta\": " << num(a.beta);
    if (a.have_iso) o << ", \"iso\": " << num(a.iso);
    o << ", \"threads\": " << s.threads << ", \"cells\": " << s.cells
      << ", \"cells_met\": " << s.cells_met << ", \"cells_per_case\": {";
    bool first = true;
    for (int c = 0; c < volume::kCaseCodes; ++c) {
      if (volume::case_code_name(c).empty() || s.cells_per_case[c] == 0) continue;
      o << (first ? "" : ", ") << "\"" << volume::case_code_name(c) << "\": " << s.cells_per_case[c];
      first = false;
    }
    o << "}, \"tets\": " << s.tets << ", \"triangles\": " << s.triangles
      << ", \"vertices\": " << s.vertices << ", \"tptd_fallbacks\": " << s.tptd_fallbacks
      << ", \"std_unmatched\": " << s.std_unmatched << ", \"pyramid_fixes\": " << s.pyramid_fixes
      << ", \"cells_no_surface\": " << s.cells_no_surface << ", \"std_forced_apex\": " << s.std_forced_apex
      << ", \"seconds\": {\"read\": " << format_double(seconds_read)
      << ", \"extract\": " << format_double(s.seconds_extract)
      << ", \"merge\": " << format_double(s.seconds_merge)
      << ", \"write\": " << format_double(seconds_write) << "}";
    if (!a.output.empty()) {
      o << ", \"output\": \"";
      for (char c : a.output) {
        if (c == '"' || c == '\\') o << '\\';
        o << c;
      }
      o << "\"";
    }
    o << "}\n";
    std::fputs(o.str().c_str(), stdout);
    return;
  }
  std::printf("tptd %s: %s, %zux%zux%zu samples, scheme %s", command, source.c_str(), v.dims[0],
              v.dims[1], v.dims[2], std::string(to_string(a.scheme)).c_str());
  if (cmd == "intervol")
    std::printf(", interval [%s, %s]", format_double(a.alpha).c_str(),
                format_double(a.beta).c_str());
  if (a.have_iso) std::printf(", iso %s", format_double(a.iso).c_str());
  std::printf("\n\n  %-10s %12s %8s\n", "case", "cells", "share");
  for (int c = 0; c < volume::kCaseCodes; ++c) {
    if (volume::case_code_name(c).empty() || s.cells_per_case[c] == 0) continue;
    std::printf("  %-10s %12llu %7.2f%%\n", volume::case_code_name(c).c_str(),
                static_cast<unsigned long long>(s.cells_per_case[c]),
                s.cells_met ? 100.0 * double(s.cells_per_case[c]) / double(s.cells_met) : 0.0);
  }
  std::printf("  %-10s %12llu %7.2f%%   (of %llu cells)\n\n", "met",
              static_cast<unsigned long long>(s.cells_met),
              s.cells ? 100.0 * double(s.cells_met) / double(s.cells) : 0.0,
              static_cast<unsigned long long>(s.cells));
  if (s.tets) std::printf("  tets       %12llu\n", static_cast<unsigned long long>(s.tets));
  if (s.triangles)
    std::printf("  triangles  %12llu\n", static_cast<unsigned long long>(s.triangles));
  std::printf("  vertices   %12llu\n", static_cast<unsigned long long>(s.vertices));
  if (s.pyramid_fixes)
    std::printf("  CTD pyramid fixes %5llu\n", static_cast<unsigned long long>(s.pyramid_fixes));
  if (s.std_forced_apex)
    std::printf("  STD cells built from a forced face's saddle %llu\n",
                static_cast<unsigned long long>(s.std_forced_apex));
  if (s.cells_no_surface)
    std::printf("  std i cells holding no boundary surface (6-fold) %llu\n",
                static_cast<unsigned long long>(s.cells_no_surface));
  if (s.std_unmatched)
    std::printf("  STD cells without a TPTD-matching candidate %llu\n",
                static_cast<unsigned long long>(s.std_unmatched));
  if (s.tptd_fallbacks)
    std::printf("  WARNING: %llu cells where TPTD failed, decomposed by the centre fallback\n",
                static_cast<unsigned long long>(s.tptd_fallbacks));
  std::printf("\n  time: read %.3f s, extract %.3f s (%u threads), merge %.3f s, write %.3f s\n",
              seconds_read, s.seconds_extract, s.threads, s.seconds_merge, seconds_write);
  const double t = s.seconds_extract + s.seconds_merge;
  if (t > 0 && s.tets)
    std::printf("  %.2f million tets/s\n", double(s.tets) / t / 1e6);
  if (!a.output.empty()) std::printf("  wrote %s\n", a.output.c_str());
}

}  // namespace tptd::cli
