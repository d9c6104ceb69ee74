#pragma once
// How much memory a volume command may use, what a run would need, and so whether it runs in
// memory, streamed by slabs of z layers, or not at all (a one-line error naming the option that
// makes it fit). The estimates are documented in docs/volumes.md ("Memory").
#include <cstddef>
#include <cstdint>
#include <string>

#include "tptd/layer_source.h"
#include "volume_common.h"

namespace tptd::cli {

// "4G", "512M", "1.5G", "800K", "123456" (bytes); K/M/G/T are powers of 1024. Throws UsageError.
std::size_t parse_memory_size(const std::string& text, const char* what);

// MemAvailable of /proc/meminfo in bytes; 0 when unknown.
std::size_t available_memory();

// The default --memory: half the available memory (8 GiB when it is unknown).
std::size_t default_memory_limit();

// Output bytes per cell assumed by the estimates, per kind of output.
struct OutputEstimate {
  double in_memory;  // a typical run (the guard refuses only what surely cannot fit)
  double per_slab;   // a dense slab (the slab height must not overshoot)
};
OutputEstimate output_estimate(std::string_view command);

struct RunPlan {
  bool stream = false;
  std::size_t slab_layers = 0;      // when streaming
  std::size_t in_memory_bytes = 0;  // the estimate for the whole-volume path
};

// Decides, for a volume of `grid` held with `stored_bytes` per sample (LayerSource's
// stored_sample_bytes: read_volume keeps the file's type), and an output estimated at
// output_estimate(command).in_memory bytes per cell: in memory when it fits in
// `limit` and nothing asks for streaming (a .pvtu output, --slab-layers, several ranks); else
// streamed when the output can be (.pvtu .msh .mesh .ply .obj or none), with a slab height that
// fits; else throws std::runtime_error with the one-line reason and the options that make it fit.
RunPlan plan_run(const VolumeArgs& a, std::string_view command, const VolumeGrid& grid,
                 std::size_t stored_bytes, std::size_t limit, bool must_stream);

}  // namespace tptd::cli
