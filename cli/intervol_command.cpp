// tptd intervol: the tetrahedral mesh of the interval volume alpha <= F <= beta.
#include <cmath>

#include "command.h"
#include "tptd/volume/synthetic.h"
#include "volume_run.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd intervol (INPUT | --synthetic NAME [--size N] [--seed S])\n"
    "                     [--alpha A] [--beta B] [--scheme tptd|ctd|std|6fold|5fold]\n"
    "                     [--threads N] [-o OUT.vtu|.pvtu|.msh|.mesh] [--msh22]"
    " [--stats table|json|none]\n"
    "\n"
    "The interval volume V(A, B) = {A <= F <= B} of the trilinear field, as one conforming\n"
    "tetrahedral mesh (Nielson-Sung clipping of the chosen cell decomposition; default tptd).\n"
    "A may be -inf and B inf (defaults: the synthetic volume's interval, else -inf / inf).\n"
    "INPUT: .nii .nii.gz .nrrd .nhdr .mha .mhd .vti, or raw with --dims NX,NY,NZ\n"
    "       [--type uint8|int16|uint16|float32|float64] [--big-endian] [--header-bytes N]\n"
    "       [--spacing SX,SY,SZ].\n"
    "Synthetic volumes: sphere dumbbell marschner-lobb tangle random.\n"
    "--threads N: worker threads (default: all cores); the output does not depend on N.\n"
    "Without -o nothing is written (the stats only).\n";

// A synthetic volume without --alpha and --beta: its own interval.
void complete(VolumeArgs& a) {
  if (a.synthetic.empty() || a.have_alpha || a.have_beta) return;
  const volume::SyntheticInfo* s = volume::find_synthetic(a.synthetic);
  a.alpha = s->alpha;
  a.beta = s->beta;
}

VolumeMesh extract(const Volume& v, const VolumeArgs& a, const volume::VolumeOptions& o,
                   volume::VolumeStats& s) {
  return volume::interval_volume(v, a.alpha, a.beta, o, &s);
}

volume::StreamStats stream(LayerSource& source, const VolumeArgs& a, const volume::VolumeOptions& o,
                           const volume::StreamOptions& s, TetSink* tets, TriSink* tris) {
  (void)tets;
  (void)tris;
  return volume::stream_interval_volume(source, a.alpha, a.beta, o, s, *tets);
}

bool needs_magnitude(const VolumeArgs& a) {
  (void)a;
  return a.alpha < a.beta && (std::isfinite(a.alpha) || std::isfinite(a.beta));
}

constexpr AcceptedOptions kOptions{.interval = true, .iso = false, .compress = true};
const VolumeCommand kIntervol{"intervol",
                              kHelp,
                              kOptions,
                              MeshKind::tets,
                              /*show_interval=*/true,
                              complete,
                              extract,
                              stream,
                              needs_magnitude};

int run(const std::vector<std::string>& args) {
  return run_volume_command(kIntervol, args);
}

}  // namespace

TPTD_COMMAND("intervol", "interval volume alpha <= F <= beta of a volume as a tet mesh", run);

}  // namespace tptd::cli
