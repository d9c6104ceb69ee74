// tptd intervol: the tetrahedral mesh of the interval volume alpha <= F <= beta.
#include <cstdio>

#include "args.h"
#include "command.h"
#include "tptd/volume/synthetic.h"
#include "volume_common.h"

namespace tptd::cli {
namespace {

const char* kHelp =
    "usage: tptd intervol (INPUT | --synthetic NAME [--size N] [--seed S])\n"
    "                     [--alpha A] [--beta B] [--scheme tptd|ctd|std|6fold|5fold]\n"
    "                     [--threads N] [-o OUT.vtu|.msh|.mesh] [--msh22] [--stats table|json|none]\n"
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

int run_intervol(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (is_help(a)) {
      std::fputs(kHelp, stdout);
      return 0;
    }
  VolumeArgs a = parse_volume_args(args, "intervol");
  if (!a.synthetic.empty()) {
    const volume::SyntheticInfo* s = volume::find_synthetic(a.synthetic);
    if (!a.have_alpha && !a.have_beta) a.alpha = s->alpha, a.beta = s->beta;
  }
  if (a.alpha > a.beta) throw UsageError("--alpha is greater than --beta");
  check_tet_output(a);
  double t_read = 0;
  const Volume v = load_volume(a, t_read);
  volume::VolumeOptions o;
  o.scheme = a.scheme;
  o.threads = a.threads;
  Progress bar("intervol");
  o.progress = [&](double f) { bar(f); };
  volume::VolumeStats s;
  const TetMesh m = volume::interval_volume(v, a.alpha, a.beta, o, &s);
  bar.finish();
  const double t_write = write_tets(a, m);
  if (s.tptd_fallbacks)
    std::fprintf(stderr, "tptd intervol: warning: TPTD failed in %llu cells (centre fallback)\n",
                 static_cast<unsigned long long>(s.tptd_fallbacks));
  print_stats("intervol", a, v, s, t_read, t_write);
  return 0;
}

}  // namespace

TPTD_COMMAND("intervol", "interval volume alpha <= F <= beta of a volume as a tet mesh",
             run_intervol);

}  // namespace tptd::cli
