#pragma once
// The report of a volume command (`--stats table|json`): what was read, the cells per case, the
// counts and the timings.
#include <string>
#include <string_view>

#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"
#include "volume_common.h"

namespace tptd::cli {

struct StatsReport {
  std::string_view command;    // "intervol", ...
  bool show_interval = false;  // the report names [alpha, beta]
  const VolumeArgs* args = nullptr;
  const Volume* volume = nullptr;
  const volume::VolumeStats* stats = nullptr;
  double seconds_read = 0, seconds_write = 0;
};

// The report in args->stats's format: a table, one JSON object on one line, or "" for none.
std::string format_stats(const StatsReport& r);

}  // namespace tptd::cli
