#include "memory_budget.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "args.h"
#include "tptd/io/write_mesh.h"
#include "tptd/volume/stream_mesh.h"

namespace tptd::cli {
namespace {

std::string gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f GiB", bytes / double(1ull << 30));
  return buf;
}

bool streamable_output(const std::string& output) {
  if (output.empty()) return true;
  for (const char* ext : {".pvtu", ".msh", ".mesh", ".ply", ".obj"})
    if (has_extension(output, ext)) return true;
  return false;
}

}  // namespace

std::size_t parse_memory_size(const std::string& text, const char* what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  double unit = 1;
  const std::string rest = text.substr(used);
  if (rest == "K" || rest == "k")
    unit = 1024.0;
  else if (rest == "M" || rest == "m")
    unit = 1024.0 * 1024;
  else if (rest == "G" || rest == "g")
    unit = 1024.0 * 1024 * 1024;
  else if (rest == "T" || rest == "t")
    unit = 1024.0 * 1024 * 1024 * 1024;
  else if (!rest.empty())
    used = 0;
  if (used == 0 || !(v > 0) || !std::isfinite(v * unit) || v * unit > 1e18)
    throw UsageError(std::string(what) + ": expected a size such as 4G, 512M or 1000000, got '" +
                     text + "'");
  return static_cast<std::size_t>(v * unit);
}

std::size_t available_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

std::size_t default_memory_limit() {
  const std::size_t a = available_memory();
  return a ? a / 2 : std::size_t(8) << 30;
}

OutputEstimate output_estimate(std::string_view command) {
  if (command == "isosurface") return {4, 64};
  if (command == "decompose") return {120, 480};
  return {24, 320};  // intervol
}

RunPlan plan_run(const VolumeArgs& a, std::string_view command, const VolumeGrid& grid,
                 std::size_t stored_bytes, std::size_t limit, bool must_stream) {
  const double samples = double(grid.dims[0]) * double(grid.dims[1]) * double(grid.dims[2]);
  const double cells =
      double(grid.dims[0] - 1) * double(grid.dims[1] - 1) * double(grid.dims[2] - 1);
  const OutputEstimate est = output_estimate(command);
  RunPlan plan;
  // The samples as read_volume keeps them (their stored type), then the output.
  const double in_memory = samples * double(stored_bytes) + cells * est.in_memory;
  plan.in_memory_bytes = static_cast<std::size_t>(std::min(in_memory, 1e19));
  const std::string source = a.synthetic.empty() ? a.input : "synthetic:" + a.synthetic;
  if (!must_stream && in_memory <= double(limit)) return plan;
  if (!streamable_output(a.output)) {
    if (must_stream)
      throw UsageError(
          "--slab-layers needs a streamed output: -o OUT.pvtu, .msh, .mesh, .ply "
          "or .obj");
    throw std::runtime_error(source + ": needs about " + gib(in_memory) +
                             " in memory, over the --memory limit of " + gib(double(limit)) +
                             "; write OUT.pvtu (or .msh, .mesh, .ply) to stream it in slabs, or "
                             "raise --memory");
  }
  plan.stream = true;
  plan.slab_layers =
      a.slab_layers ? a.slab_layers : volume::slab_layers_for(grid, limit, est.per_slab);
  if (plan.slab_layers == 0) {
    const double one =
        double(grid.dims[0]) * double(grid.dims[1]) * (4 * sizeof(double) + est.per_slab);
    throw std::runtime_error(source + ": one slab of z layers needs about " + gib(one) +
                             ", over the --memory limit of " + gib(double(limit)) +
                             "; raise --memory");
  }
  return plan;
}

}  // namespace tptd::cli
