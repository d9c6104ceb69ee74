#pragma once
// The one flow of `tptd intervol`, `tptd isosurface` and `tptd decompose`: --help, the arguments,
// the output check (before any work), read or synthesize the volume, the library call with a
// progress bar, write, the TPTD fallback warning, the stats. Each *_command.cpp describes only
// what differs: a VolumeCommand.
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tptd/layer_source.h"
#include "tptd/mesh.h"
#include "tptd/mesh_sink.h"
#include "tptd/volume.h"
#include "tptd/volume/stream_mesh.h"
#include "tptd/volume/volume_mesh.h"
#include "volume_common.h"

namespace tptd::cli {

using VolumeMesh = std::variant<TetMesh, TriMesh>;

struct VolumeCommand {
  std::string_view name;  // "intervol": in messages, the progress bar and the stats
  const char* help;       // printed by --help
  AcceptedOptions options;
  MeshKind output;
  bool show_interval;  // the stats name [alpha, beta]
  // This command's defaults and checks on the parsed arguments; throws UsageError.
  void (*complete)(VolumeArgs& a);
  // The library call: the mesh, with `stats` filled in.
  VolumeMesh (*extract)(const Volume& v, const VolumeArgs& a, const volume::VolumeOptions& options,
                        volume::VolumeStats& stats);
  // The same, streamed (stream_mesh.h) into `tets` or `tris` (the one of this command's kind).
  volume::StreamStats (*stream)(LayerSource& source, const VolumeArgs& a,
                                const volume::VolumeOptions& options,
                                const volume::StreamOptions& stream, TetSink* tets, TriSink* tris);
  // Whether the run depends on the samples' magnitude (the lift off finite levels).
  bool (*needs_magnitude)(const VolumeArgs& a);
};

// Runs `command` on the arguments after its name; returns the exit status (0). Throws UsageError
// on bad arguments and io::InputError / io::OutputError / std::runtime_error on a bad input or
// output (main prints them as one line and exits with 2).
int run_volume_command(const VolumeCommand& command, const std::vector<std::string>& args);

// "tptd <command>: warning: TPTD failed in N cells (centre fallback)\n" when the run counted
// TPTD fallbacks (VolumeStats::tptd_fallbacks), else "".
std::string fallback_warning(std::string_view command, const volume::VolumeStats& stats);

// "tptd <command>: warning: the interval [A, B] is narrower than ..." when
// volume::interval_narrower_than_doubles_resolve(magnitude, a.alpha, a.beta), else "".
std::string thin_interval_warning(std::string_view command, const VolumeArgs& a, double magnitude);

}  // namespace tptd::cli
