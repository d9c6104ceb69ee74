#include "volume_run.h"

#include <unistd.h>

#include <cstdio>

#include "args.h"
#include "volume_stats.h"

namespace tptd::cli {
namespace {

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

}  // namespace

std::string fallback_warning(std::string_view command, const volume::VolumeStats& stats) {
  if (stats.tptd_fallbacks == 0) return "";
  return "tptd " + std::string(command) + ": warning: TPTD failed in " +
         std::to_string(stats.tptd_fallbacks) + " cells (centre fallback)\n";
}

int run_volume_command(const VolumeCommand& command, const std::vector<std::string>& args) {
  for (const auto& arg : args)
    if (is_help(arg)) {
      std::fputs(command.help, stdout);
      return 0;
    }
  VolumeArgs a = parse_volume_args(args, command.name, command.options);
  if (command.complete) command.complete(a);
  check_output(a, command.output);
  double seconds_read = 0;
  const Volume v = load_volume(a, seconds_read);
  volume::VolumeOptions options;
  options.scheme = a.scheme;
  options.threads = a.threads;
  Progress bar(command.name);
  options.progress = [&](double f) { bar(f); };
  volume::VolumeStats stats;
  const VolumeMesh mesh = command.extract(v, a, options, stats);
  bar.finish();
  const double seconds_write = std::visit([&](const auto& m) { return write_mesh(a, m); }, mesh);
  std::fputs(fallback_warning(command.name, stats).c_str(), stderr);
  const StatsReport report{command.name, command.show_interval, &a,           &v,
                           &stats,       seconds_read,          seconds_write};
  std::fputs(format_stats(report).c_str(), stdout);
  return 0;
}

}  // namespace tptd::cli
