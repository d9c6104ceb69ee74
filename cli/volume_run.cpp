#include "volume_run.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "args.h"
#include "memory_budget.h"
#include "mpi_context.h"
#include "tptd/text/number.h"
#include "tptd/volume/volume_mesh.h"
#include "volume_stats.h"
#include "volume_stream.h"

namespace tptd::cli {
namespace {

// The options every volume command shares for volumes larger than memory (docs/volumes.md,
// "Streaming and memory").
#define TPTD_STREAMING_HELP(FORMATS)                                                  \
  "\nLarge volumes: [--memory LIMIT] [--slab-layers N], -o OUT.pvtu\n"                \
  "--memory LIMIT: memory to use, e.g. 4G or 512M (default: half the available\n"     \
  "  memory). A run that would not fit is streamed by slabs of z layers when its\n"   \
  "  output can be (" FORMATS                                                         \
  " or none: the same file, byte for byte), else\n"                                   \
  "  refused at once.\n"                                                              \
  "--slab-layers N: stream in slabs of N cell layers, whatever the memory.\n"         \
  "-o OUT.pvtu: always streamed, one .vtu piece per slab in OUT/ (read by ParaView\n" \
  "  and VTK). Under mpirun (a TPTD_MPI build) each rank sweeps its share of the\n"   \
  "  slabs into OUT.pvtu.\n"
const char* const kStreamingHelpTets = TPTD_STREAMING_HELP(".pvtu .msh .mesh");
const char* const kStreamingHelpTriangles = TPTD_STREAMING_HELP(".pvtu .ply .obj");
#undef TPTD_STREAMING_HELP

// How the output file is written (docs/file-formats.md, "How files are written").
const char* const kOutputHelp =
    "\nOutput files appear complete or not at all: written under a temporary name,\n"
    "fsynced, then renamed over OUT.\n"
    "--no-fsync: rename without waiting for the disk (faster on slow disks; after a\n"
    "  power loss soon after, the file may be incomplete).\n";
const char* const kCompressHelp =
    "--compress: .vtu / .pvtu arrays zlib-compressed in blocks (VTK's format).\n";

// A progress bar on stderr when it is a terminal and the run lasts over a second.
class Progress {
 public:
  explicit Progress(std::string_view label)
      : label_(label), start_(seconds_now()), tty_(isatty(2) != 0) {}
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void operator()(double fraction) {
    if (!tty_ || seconds_now() - start_ < 1.0) return;
    const int width = 40, filled = static_cast<int>(fraction * width + 0.5);
    std::fprintf(stderr, "\r%.*s [%.*s%*s] %3d%%", int(label_.size()), label_.data(), filled,
                 "########################################", width - filled, "",
                 static_cast<int>(fraction * 100 + 0.5));
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 60, "");
    shown_ = false;
  }

 private:
  std::string_view label_;
  double start_;
  bool tty_, shown_ = false;
};

// In memory or streamed (memory_budget.h): from the input's header (or the synthetic volume's
// size) before any sample is read. A .vti is read whole anyway: in memory unless told otherwise.
RunPlan plan_volume_run(const VolumeCommand& command, const VolumeArgs& a,
                        const ProcessGroup& group) {
  const bool must_stream = pvtu_output(a) || a.slab_layers != 0 || group.distributed();
  if (!command.stream) {  // a command without a streamed path (the tests' toy commands)
    if (must_stream) throw UsageError("tptd " + std::string(command.name) + " does not stream");
    return RunPlan{};
  }
  if (!must_stream && a.synthetic.empty() && !a.raw && has_extension(a.input, ".vti"))
    return RunPlan{};
  const std::unique_ptr<LayerSource> source = open_layers(a);
  const std::size_t limit = a.memory ? a.memory : default_memory_limit();
  return plan_run(a, command.name, source->grid(), source->stored_sample_bytes(), limit,
                  must_stream);
}

}  // namespace

std::string fallback_warning(std::string_view command, const volume::VolumeStats& stats) {
  if (stats.tptd_fallbacks == 0) return "";
  return "tptd " + std::string(command) + ": warning: TPTD failed in " +
         std::to_string(stats.tptd_fallbacks) + " cells (centre fallback)\n";
}

std::string thin_interval_warning(std::string_view command, const VolumeArgs& a, double magnitude) {
  if (!volume::interval_narrower_than_doubles_resolve(magnitude, a.alpha, a.beta)) return "";
  const double size = std::max({magnitude, std::abs(a.alpha), std::abs(a.beta)});
  return "tptd " + std::string(command) + ": warning: the interval [" +
         text::format_double(a.alpha) + ", " + text::format_double(a.beta) +
         "] is narrower than 2^-40 of the largest magnitude of the samples and the levels (" +
         text::format_double(size) +
         "): the written doubles may merge points of its two levels (flat tets); "
         "check the mesh with tptd certify\n";
}

int run_volume_command(const VolumeCommand& command, const std::vector<std::string>& args) {
  for (const auto& arg : args)
    if (is_help(arg)) {
      std::fputs(command.help, stdout);
      std::fputs(command.output == MeshKind::tets ? kStreamingHelpTets : kStreamingHelpTriangles,
                 stdout);
      std::fputs(kOutputHelp, stdout);
      if (command.options.compress) std::fputs(kCompressHelp, stdout);
      return 0;
    }
  VolumeArgs a = parse_volume_args(args, command.name, command.options);
  if (command.complete) command.complete(a);
  const ProcessGroup& group = ProcessGroup::world();
  if (group.distributed() && !a.output.empty() && !pvtu_output(a))
    throw UsageError("under mpirun (" + std::to_string(group.size()) +
                     " ranks) the output must be a .pvtu (one piece per slab) or none");
  check_output(a, command.output);
  const RunPlan plan = plan_volume_run(command, a, group);
  volume::VolumeOptions options;
  options.scheme = a.scheme;
  options.threads = a.threads;
  Progress bar(command.name);
  if (group.rank() == 0) options.progress = [&](double f) { bar(f); };
  if (plan.stream) return run_streamed(command, a, plan, group, options);
  double seconds_read = 0;
  const Volume v = load_volume(a, seconds_read);
  volume::VolumeStats stats;
  const VolumeMesh mesh = command.extract(v, a, options, stats);
  bar.finish();
  const double seconds_write = std::visit([&](const auto& m) { return write_mesh(a, m); }, mesh);
  std::fputs(fallback_warning(command.name, stats).c_str(), stderr);
  if (command.options.interval && std::isfinite(a.alpha) && std::isfinite(a.beta))
    std::fputs(thin_interval_warning(command.name, a, volume::max_abs_sample(v)).c_str(), stderr);
  const StatsReport report{command.name, command.show_interval, &a, v.dims, &stats,
                           seconds_read, seconds_write,         {}};
  std::fputs(format_stats(report).c_str(), stdout);
  return 0;
}

}  // namespace tptd::cli
