#include "volume_common.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "args.h"
#include "memory_budget.h"
#include "tptd/io/atomic_file.h"
#include "tptd/io/read_volume.h"
#include "tptd/io/write_mesh.h"
#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

namespace tptd::cli {
namespace {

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

}  // namespace

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double parse_bound(const std::string& text, const char* what) {
  if (text == "-inf" || text == "-infinity") return -INFINITY;
  if (text == "inf" || text == "+inf" || text == "infinity") return INFINITY;
  return parse_finite_double(text, what);
}

io::WriteOptions write_options(const VolumeArgs& a) {
  io::WriteOptions w;
  w.threads = a.threads;
  w.compress = a.compress;
  w.fsync = a.fsync;
  return w;
}

VolumeArgs parse_volume_args(const std::vector<std::string>& args, std::string_view command,
                             AcceptedOptions accepted) {
  VolumeArgs a;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& s = args[i];
    auto value = [&](const char* name) -> const std::string& {
      return option_value(args, i, name);
    };
    if (s == "--synthetic")
      a.synthetic = value("--synthetic");
    else if (s == "--size")
      a.size = parse_size(value("--size"), "--size");
    else if (s == "--seed")
      a.seed = parse_size(value("--seed"), "--seed");
    else if (s == "--dims")
      a.raw_dims = value("--dims"), a.raw = true;
    else if (s == "--type")
      a.raw_type = value("--type"), a.raw = true;
    else if (s == "--spacing")
      a.raw_spacing = value("--spacing");
    else if (s == "--big-endian")
      a.big_endian = true;
    else if (s == "--header-bytes")
      a.header_bytes = parse_size(value("--header-bytes"), s.c_str());
    else if (s == "--scheme") {
      if (!parse_scheme(value("--scheme"), a.scheme))
        throw UsageError("--scheme: expected tptd, ctd, std, 6fold or 5fold, got '" + args[i] +
                         "'");
    } else if (s == "--threads" || s == "-j") {
      a.threads = static_cast<unsigned>(parse_size(value("--threads"), "--threads"));
    } else if (s == "-o" || s == "--output") {
      a.output = value("-o");
    } else if (s == "--memory") {
      a.memory = parse_memory_size(value("--memory"), "--memory");
    } else if (s == "--slab-layers") {
      a.slab_layers = parse_size(value("--slab-layers"), "--slab-layers");
      if (a.slab_layers == 0) throw UsageError("--slab-layers must be >= 1");
    } else if (s == "--msh22") {
      a.msh22 = true;
    } else if (s == "--compress" && accepted.compress) {
      a.compress = true;
    } else if (s == "--no-fsync") {
      a.fsync = false;
    } else if (s == "--stats") {
      const std::string& f = value("--stats");
      if (f == "table")
        a.stats = StatsFormat::table;
      else if (f == "json")
        a.stats = StatsFormat::json;
      else if (f == "none")
        a.stats = StatsFormat::none;
      else
        throw UsageError("--stats: expected table, json or none, got '" + f + "'");
    } else if (s == "--alpha" && accepted.interval) {
      a.alpha = parse_bound(value("--alpha"), "--alpha");
      a.have_alpha = true;
    } else if (s == "--beta" && accepted.interval) {
      a.beta = parse_bound(value("--beta"), "--beta");
      a.have_beta = true;
    } else if (s == "--iso" && accepted.iso) {
      a.iso = parse_finite_double(value("--iso"), "--iso");
      a.have_iso = true;
    } else if (!s.empty() && s[0] == '-' && s != "-") {
      std::string msg = "unknown option '";
      msg += s;
      msg += "' (tptd ";
      msg += command;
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
  if (!a.synthetic.empty() && a.size == 0)
    a.size = volume::find_synthetic(a.synthetic)->default_size;
  if (!a.synthetic.empty() && (a.size < 2 || a.size > 1024))
    throw UsageError("--size must be in 2..1024");
  if (a.raw && a.raw_dims.empty()) throw UsageError("raw input needs --dims NX,NY,NZ");
  if (a.have_alpha && a.have_beta && a.alpha > a.beta)
    throw UsageError("--alpha " + format_double(a.alpha) + " is greater than --beta " +
                     format_double(a.beta));
  return a;
}

io::RawOptions raw_options(const VolumeArgs& a) {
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
  return o;
}

Volume load_volume(const VolumeArgs& a, double& seconds) {
  const double t0 = seconds_now();
  Volume v;
  if (!a.synthetic.empty())
    v = volume::make_synthetic(a.synthetic, a.size, a.seed);
  else if (a.raw)
    v = io::read_raw(a.input, raw_options(a));
  else
    v = io::read_volume(a.input);
  try {
    volume::check_volume(v);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error((a.input.empty() ? a.synthetic : a.input) + ": " + e.what());
  }
  seconds = seconds_now() - t0;
  return v;
}

bool pvtu_output(const VolumeArgs& a) {
  return has_extension(a.output, ".pvtu");
}

void check_output(const VolumeArgs& a, MeshKind kind) {
  if (a.output.empty()) return;
  if (pvtu_output(a)) {
    // pieces of .vtu: --compress applies to them
  } else if (kind == MeshKind::triangles) {
    (void)io::surface_format_for(a.output);
  } else if (io::tet_format_for(a.output, a.msh22) != io::TetFormat::vtu && a.compress) {
    throw UsageError("--compress needs a .vtu output");
  }
  io::check_output_writable(a.output);
}

double write_mesh(const VolumeArgs& a, const TetMesh& m) {
  if (a.output.empty()) return 0;
  const double t0 = seconds_now();
  io::write_tet_mesh(a.output, m, io::tet_format_for(a.output, a.msh22), write_options(a));
  return seconds_now() - t0;
}

double write_mesh(const VolumeArgs& a, const TriMesh& m) {
  if (a.output.empty()) return 0;
  const double t0 = seconds_now();
  io::write_tri_mesh(a.output, m, io::surface_format_for(a.output), {a.threads, false});
  return seconds_now() - t0;
}

}  // namespace tptd::cli
