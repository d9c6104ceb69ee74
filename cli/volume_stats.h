#pragma once
// The report of a volume command (`--stats table|json`): what was read, the cells per case, the
// counts and the timings.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "tptd/volume.h"
#include "tptd/volume/volume_mesh.h"
#include "volume_common.h"

namespace tptd::cli {

// How a streamed run went (stream_mesh.h); streamed false for the in-memory path.
struct StreamReport {
  bool streamed = false;
  std::uint64_t slabs = 0;
  std::size_t slab_layers = 0;
  unsigned ranks = 1;
};

struct StatsReport {
  std::string_view command;    // "intervol", ...
  bool show_interval = false;  // the report names [alpha, beta]
  const VolumeArgs* args = nullptr;
  std::array<std::size_t, 3> dims{};  // the volume's samples per axis
  const volume::VolumeStats* stats = nullptr;
  double seconds_read = 0, seconds_write = 0;
  StreamReport stream;
};

// The report in args->stats's format: a table, one JSON object on one line, or "" for none.
std::string format_stats(const StatsReport& r);

}  // namespace tptd::cli
