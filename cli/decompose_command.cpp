// tptd decompose: every cell of a volume decomposed into one conforming tetrahedral mesh.
#include <cmath>

#include "args.h"
#include "command.h"
#include "volume_run.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd decompose (INPUT | --synthetic NAME [--size N] [--seed S])\n"
    "                      [--scheme tptd|6fold|5fold|std|ctd] [--iso W] [--threads N]\n"
    "                      [-o OUT.vtu|.pvtu|.msh|.mesh] [--msh22] [--stats table|json|none]\n"
    "\n"
    "The whole volume as one conforming tetrahedral mesh (default tptd). std and ctd keep the\n"
    "topology of one isovalue and need --iso W. Inputs as for `tptd intervol --help`.\n";

void complete(VolumeArgs& a) {
  if ((a.scheme == Scheme::std_single || a.scheme == Scheme::ctd) && !a.have_iso)
    throw UsageError("--scheme std/ctd needs --iso W");
}

VolumeMesh extract(const Volume& v, const VolumeArgs& a, const volume::VolumeOptions& o,
                   volume::VolumeStats& s) {
  return volume::decompose_volume(v, o, a.have_iso ? a.iso : NAN, &s);
}

// No --alpha/--beta: the decomposition does not depend on an interval (an unknown option).
volume::StreamStats stream(LayerSource& source, const VolumeArgs& a, const volume::VolumeOptions& o,
                           const volume::StreamOptions& s, TetSink* tets, TriSink* tris) {
  (void)tets;
  (void)tris;
  return volume::stream_decompose_volume(source, a.have_iso ? a.iso : NAN, o, s, *tets);
}

bool needs_magnitude(const VolumeArgs& a) {
  (void)a;
  return false;
}

constexpr AcceptedOptions kOptions{.interval = false, .iso = true, .compress = true};
const VolumeCommand kDecompose{"decompose",
                               kHelp,
                               kOptions,
                               MeshKind::tets,
                               /*show_interval=*/false,
                               complete,
                               extract,
                               stream,
                               needs_magnitude};

int run(const std::vector<std::string>& args) {
  return run_volume_command(kDecompose, args);
}

}  // namespace

TPTD_COMMAND("decompose", "decompose every cell of a volume into one tet mesh", run);

}  // namespace tptd::cli
