// tptd_audit_dump_volume: reads a volume the way the tptd CLI does and writes it with
// tptd::io::write_volume (.nrrd: doubles, raw, little endian, spacings, space origin; or .vti),
// for the peer isosurface programs of benchmarks/audit/. Usage:
//   tptd_audit_dump_volume (INPUT | --synthetic NAME [--size N] [--seed S])
//       [--dims NX,NY,NZ --type T [--big-endian] [--header-bytes B] [--spacing SX,SY,SZ]] -o OUT
// Exit status 0, or 2 with a one-line message on bad input or arguments.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "tptd/io/read_volume.h"
#include "tptd/io/write_volume.h"
#include "tptd/volume/synthetic.h"
#include "tptd/volume/volume_mesh.h"

namespace {

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

std::size_t to_size(const std::string& s, const char* what) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || *end || s[0] == '-')
    throw std::invalid_argument(std::string(what) + ": bad number '" + s + "'");
  return static_cast<std::size_t>(v);
}

double to_double(const std::string& s, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end)
    throw std::invalid_argument(std::string(what) + ": bad number '" + s + "'");
  return v;
}

tptd::Volume load(const std::vector<std::string>& args, std::string& output) {
  std::string input, synthetic, dims, type, spacing;
  std::size_t size = 0, seed = 1, header = 0;
  bool big = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--synthetic")
      synthetic = value();
    else if (a == "--size")
      size = to_size(value(), "--size");
    else if (a == "--seed")
      seed = to_size(value(), "--seed");
    else if (a == "--dims")
      dims = value();
    else if (a == "--type")
      type = value();
    else if (a == "--spacing")
      spacing = value();
    else if (a == "--big-endian")
      big = true;
    else if (a == "--header-bytes")
      header = to_size(value(), "--header-bytes");
    else if (a == "-o")
      output = value();
    else if (!a.empty() && a[0] == '-')
      throw std::invalid_argument("unknown option '" + a + "'");
    else
      input = a;
  }
  if (output.empty()) throw std::invalid_argument("-o OUT.nrrd|.vti is required");
  if (input.empty() == synthetic.empty())
    throw std::invalid_argument("give exactly one of INPUT or --synthetic NAME");
  tptd::Volume v;
  if (!synthetic.empty()) {
    const auto* info = tptd::volume::find_synthetic(synthetic);
    if (!info) throw std::invalid_argument("unknown synthetic volume '" + synthetic + "'");
    v = tptd::volume::make_synthetic(synthetic, size ? size : info->default_size, seed);
  } else if (!dims.empty()) {
    tptd::io::RawOptions o;
    const auto d = split_commas(dims);
    if (d.size() != 3) throw std::invalid_argument("--dims: expected NX,NY,NZ");
    for (int k = 0; k < 3; ++k) o.dims[k] = to_size(d[k], "--dims");
    if (!tptd::io::parse_sample_type(type, o.type))
      throw std::invalid_argument("--type: unknown sample type '" + type + "'");
    o.big_endian = big;
    o.header_bytes = header;
    if (!spacing.empty()) {
      const auto s = split_commas(spacing);
      if (s.size() != 3) throw std::invalid_argument("--spacing: expected SX,SY,SZ");
      for (int k = 0; k < 3; ++k) o.spacing[k] = to_double(s[k], "--spacing");
    }
    v = tptd::io::read_raw(input, o);
  } else {
    v = tptd::io::read_volume(input);
  }
  tptd::volume::check_volume(v);
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::string output;
    const tptd::Volume v = load(std::vector<std::string>(argv + 1, argv + argc), output);
    tptd::io::write_volume(output, v);
    std::printf("%s: %zux%zux%zu\n", output.c_str(), v.dims[0], v.dims[1], v.dims[2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tptd_audit_dump_volume: %s\n", e.what());
    return 2;
  }
}
